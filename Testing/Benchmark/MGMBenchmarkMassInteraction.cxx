// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the mass-interaction model: ~100,000 masses, ~600,000 links, 1,000 steps
// (velocity Verlet, damped links that may break). Prints time per step, link updates per
// second, and peak memory. Usage: MGMBenchmarkMassInteraction [--quick]
#include "MGMBenchmarkMeshes.h"
#include "MGMMassInteraction.h"

#include <omp.h>

#include <cstdio>
#include <string>
#include <thread>

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int n = quick ? 12 : 47; // n^3 masses
  const int steps = quick ? 50 : 1000;
  mgm::MassNetwork network;
  auto id = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + n * (j + n * k)); };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        network.Positions.insert(network.Positions.end(), { double(i), double(j), double(k) });
        network.Masses.push_back(1.0);
      }
  // six links per mass: along x, y, z and the three face diagonals
  const int offsets[6][3] = {
    { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 }
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& o : offsets)
          if (i + o[0] < n && j + o[1] < n && k + o[2] < n)
          {
            mgm::MassLink l;
            l.A = id(i, j, k);
            l.B = id(i + o[0], j + o[1], k + o[2]);
            l.Stiffness = 100.0;
            l.Damping = 0.5;
            l.BreakingElongation = 0.5;
            network.Links.push_back(l);
          }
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
  return 0;
}
