// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the mass-interaction model: ~50,000 masses, ~620,000 links, 1,000 steps
// (velocity Verlet, damped links that may break). Prints time per step, link updates per
// second, and peak memory. Usage: MGMBenchmarkMassInteraction [--quick]
#include "MGMBenchmarkMeshes.h"
#include "MGMMassInteraction.h"
#include "MGMMassNetworks.h"

#include <omp.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int n = quick ? 12 : 37; // n^3 masses
  const int steps = quick ? 50 : 1000;
  // the lattice of the mass-interaction source: n^3 masses of spacing 1, each linked to
  // its 26 neighbours (13 links per mass)
  mgm::MassNetwork network;
  const double box[6] = { 0, n - 1.0, 0, n - 1.0, 0, n - 1.0 };
  mgm::MassLink link;
  link.Stiffness = 100.0;
  link.Damping = 0.5;
  link.BreakingElongation = 0.5;
  mgm::BuildLatticeNetwork(
    box, 1.0, [](const double*) { return true; }, link, 1.0, network);
  network.Gravity[2] = -9.81;
  network.Floor = true;
  network.FloorHeight = -1.0;
  mgm::SimulationParameters parameters;
  parameters.TimeStep = 0.002;
  parameters.StepsPerOutput = steps / 10;
  parameters.NumberOfOutputs = 11; // t = 0 and every 100 steps
  std::printf("MGMBenchmarkMassInteraction: %u cores, %d OpenMP threads\n",
    std::thread::hardware_concurrency(),
    omp_get_max_threads());
  std::printf("%zu masses, %zu links, %d steps of %g s (stability bound %.4f s)\n",
    network.Size(),
    network.Links.size(),
    steps,
    parameters.TimeStep,
    mgm::StabilityBound(network));
  mgm::Motion motion;
  const double seconds = mgm::benchmark::MedianSeconds(
    quick ? 1 : 3, [&] { motion = mgm::Simulate(network, parameters); });
  std::printf("  total %8.2f s (median of %d), %.2f ms per step, %.1f M link updates per second\n",
    seconds,
    quick ? 1 : 3,
    1e3 * seconds / steps,
    network.Links.size() * double(steps) / seconds / 1e6);
  std::printf(
    "  %zu links broke; peak memory %.1f MiB (11 frames of positions and velocities kept)\n",
    motion.Broken.size(),
    mgm::benchmark::PeakMemoryMiB());
  // the same while another process keeps one core busy (OMP_WAIT_POLICY decides whether
  // the waiting threads spin or sleep; mgm's Python package makes them sleep)
  const pid_t busy = fork();
  if (busy == 0)
  {
    for (volatile unsigned long spin = 0;; ++spin)
    {
    }
  }
  const double loaded = mgm::benchmark::MedianSeconds(
    quick ? 1 : 3, [&] { motion = mgm::Simulate(network, parameters); });
  kill(busy, SIGKILL);
  waitpid(busy, nullptr, 0);
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  std::printf("  with another process busy on one core: %.2f ms per step, %.1f M link updates per "
              "second, %.2fx the time alone (OMP_WAIT_POLICY=%s)\n",
    1e3 * loaded / steps,
    network.Links.size() * double(steps) / loaded / 1e6,
    loaded / seconds,
    policy ? policy : "unset");
  return 0;
}
