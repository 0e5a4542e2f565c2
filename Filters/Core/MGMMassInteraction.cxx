// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMassInteraction.h"

#include "MGMGeometry.h"
#include "MGMLinkForces.h"

#include "MGMError.h"
#include "MGMValidation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace mgm
{
namespace
{
// The loops run in chunks that the threads take in turn (schedule dynamic): while another
// process shares a core, the thread there takes fewer, instead of holding up every step
// with a fixed half of the work (static halves make such a step twice as long). Links
// in multiples of 4 (the four-at-a-time blocks); a few hundred chunks a step.
constexpr std::int64_t LinkChunk = 4096;
constexpr std::int64_t MassChunk = 2048;

/// For every mass, its links (ascending) and the sign of the link's force on it: entry
/// 2 k + 0 for link k's end A (+1), 2 k + 1 for its end B (-1). 32-bit entries: the loop
/// over the masses reads 4 bytes per end, not 16.
struct Incidence
{
  std::vector<std::int64_t> Offsets;
  std::vector<std::uint32_t> Ends;

  explicit Incidence(const MassNetwork& network)
  {
    if (2 * network.Links.size() > std::numeric_limits<std::uint32_t>::max() ||
        network.Size() > std::numeric_limits<std::uint32_t>::max())
    {
      throw Error("the network has " + std::to_string(network.Size()) + " masses and " +
                  std::to_string(network.Links.size()) +
                  " links; at most 2^31 links and 2^32 masses can be simulated");
    }
    const std::size_t n = network.Size();
    Offsets.assign(n + 1, 0);
    for (const MassLink& l : network.Links)
    {
      ++Offsets[l.A + 1];
      ++Offsets[l.B + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      Offsets[i + 1] += Offsets[i];
    }
    Ends.resize(Offsets[n]);
    std::vector<std::int64_t> fill(Offsets.begin(), Offsets.end() - 1);
    for (std::size_t k = 0; k < network.Links.size(); ++k)
    {
      const MassLink& l = network.Links[k];
      Ends[fill[l.A]++] = static_cast<std::uint32_t>(2 * k);
      Ends[fill[l.B]++] = static_cast<std::uint32_t>(2 * k + 1);
    }
  }
};

/// Rodrigues' rotation of v about the unit axis by angle.
void Rotate(const double axis[3], double angle, const double v[3], double out[3])
{
  const double c = std::cos(angle), s = std::sin(angle);
  const double dot = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  const double cross[3] = { axis[1] * v[2] - axis[2] * v[1],
    axis[2] * v[0] - axis[0] * v[2],
    axis[0] * v[1] - axis[1] * v[0] };
  for (int k = 0; k < 3; ++k)
  {
    out[k] = v[k] * c + cross[k] * s + axis[k] * dot * (1.0 - c);
  }
}

void Drive(const MassDrive& drive, const double* x0, double t, double* x, double* v)
{
  double axis[3] = { drive.Axis[0], drive.Axis[1], drive.Axis[2] };
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis)
  {
    a = norm > 0 ? a / norm : 0.0;
  }
  const double r0[3] = {
    x0[0] - drive.Center[0], x0[1] - drive.Center[1], x0[2] - drive.Center[2]
  };
  double r[3];
  Rotate(axis, drive.AngularVelocity * t, r0, r);
  const double w = drive.AngularVelocity;
  for (int k = 0; k < 3; ++k)
  {
    x[k] = drive.Center[k] + r[k] + drive.Velocity[k] * t;
  }
  v[0] = drive.Velocity[0] + w * (axis[1] * r[2] - axis[2] * r[1]);
  v[1] = drive.Velocity[1] + w * (axis[2] * r[0] - axis[0] * r[2]);
  v[2] = drive.Velocity[2] + w * (axis[0] * r[1] - axis[1] * r[0]);
}

double Length(const std::vector<double>& x, std::int64_t a, std::int64_t b)
{
  return Distance(&x[3 * a], &x[3 * b]);
}

class Integrator
{
public:
  Integrator(const MassNetwork& network, const SimulationParameters& parameters)
    : Network(network)
    , Parameters(parameters)
    , Links(network)
    , Hot(network.Links.size())
    , Rest(network.Links.size())
    , Intact(network.Links.size(), 1)
    , LinkForces(3 * network.Links.size())
    , Accelerations(3 * network.Size())
    , Contacts(network.Contact)
  {
    X = network.Positions;
    V = network.Velocities.empty() ? std::vector<double>(X.size(), 0.0) : network.Velocities;
    for (std::size_t k = 0; k < network.Links.size(); ++k)
    {
      const MassLink& l = network.Links[k];
      Rest[k] = l.RestLength >= 0 ? l.RestLength : Length(X, l.A, l.B);
      Hot[k] = { static_cast<std::uint32_t>(l.A),
        static_cast<std::uint32_t>(l.B),
        l.Stiffness,
        l.Damping,
        l.BreakingElongation,
        l.PlasticYield };
    }
    ApplyDrives(0.0);
    ComputeAccelerations(V);
  }

  /// One velocity Verlet step; links that break are appended to `broken`.
  void Step(double t, std::vector<std::int64_t>& broken)
  {
    const double dt = Parameters.TimeStep;
    Time = t + dt;
    const std::int64_t n = static_cast<std::int64_t>(Network.Size());
#pragma omp parallel for schedule(dynamic, MassChunk) if (n > ParallelThreshold)
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        V[3 * i + k] += 0.5 * dt * Accelerations[3 * i + k];
        X[3 * i + k] += dt * V[3 * i + k];
      }
    }
    ApplyDrives(t + dt);
    ComputeAccelerations(V, &broken);
#pragma omp parallel for schedule(dynamic, MassChunk) if (n > ParallelThreshold)
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        V[3 * i + k] += 0.5 * dt * Accelerations[3 * i + k];
      }
    }
    ApplyDrives(t + dt);
  }

  std::vector<double> X, V;
  std::vector<char> Intact;

private:
  bool Driven(std::size_t i) const
  {
    return !Network.DriveOfMass.empty() && Network.DriveOfMass[i] >= 0 &&
           Time <= Network.Drives[Network.DriveOfMass[i]].Until;
  }

  void ApplyDrives(double t)
  {
    if (Network.DriveOfMass.empty())
    {
      return;
    }
    if (Released.empty()) // the driven masses, ascending: the only ones to visit
    {
      Released.assign(Network.Size(), 0);
      for (std::size_t i = 0; i < Network.Size(); ++i)
      {
        if (Network.DriveOfMass[i] >= 0)
        {
          DrivenMasses.push_back(i);
        }
      }
    }
    for (std::size_t i : DrivenMasses)
    {
      if (Driven(i))
      {
        Drive(Network.Drives[Network.DriveOfMass[i]],
          &Network.Positions[3 * i],
          t,
          &X[3 * i],
          &V[3 * i]);
      }
      else if (!Released[i])
      {
        Released[i] = 1; // the drive stops, then lets go
        V[3 * i] = V[3 * i + 1] = V[3 * i + 2] = 0.0;
      }
    }
  }

  /// The accelerations, from the links' forces. After a step (`broken` given) each link
  /// first breaks (removed for good, listed in `broken` in link order) or yields (its rest
  /// length follows) from its own length: one pass over the links does both.
  void ComputeAccelerations(const std::vector<double>& velocities,
    std::vector<std::int64_t>* broken = nullptr)
  {
    const std::int64_t links = static_cast<std::int64_t>(Network.Links.size());
    if (broken)
    {
      BrokeNow.assign(Network.Links.size(), 0);
    }
    bool any = false;
    const LinkState state{ Rest.data(), Intact.data(), BrokeNow.data() };
    // chunks of links taken in turn (each link's force is its own: the same for any
    // thread count and order)
    const std::int64_t chunks = (links + LinkChunk - 1) / LinkChunk;
#pragma omp parallel for schedule(dynamic, 1) reduction(|| : any) if (links > ParallelThreshold)
    for (std::int64_t c = 0; c < chunks; ++c)
    {
      any = ComputeLinkForces(Hot.data(),
              static_cast<std::size_t>(c * LinkChunk),
              static_cast<std::size_t>(std::min(links, (c + 1) * LinkChunk)),
              X.data(),
              velocities.data(),
              broken != nullptr,
              state,
              LinkForces.data()) ||
            any;
    }
    for (std::int64_t k = 0; any && k < links; ++k) // in link order: the same for any thread count
    {
      if (BrokeNow[k])
      {
        broken->push_back(k);
      }
    }
    const std::int64_t n = static_cast<std::int64_t>(Network.Size());
    const bool contact = Network.Contact.Distance > 0.0;
    if (contact)
    {
      Contacts.Locate(X.data(), Network.Size());
    }
#pragma omp parallel for schedule(dynamic, MassChunk) if (n > ParallelThreshold)
    for (std::int64_t i = 0; i < n; ++i)
    {
      double* a = &Accelerations[3 * i];
      if (Driven(i))
      {
        a[0] = a[1] = a[2] = 0.0;
        continue;
      }
      double f[3] = { 0, 0, 0 };
      for (std::int64_t e = Links.Offsets[i]; e < Links.Offsets[i + 1]; ++e)
      {
        // + on end A, - on end B: (-1) * F is -F exactly
        const std::uint32_t end = Links.Ends[e];
        const double* force = &LinkForces[3 * static_cast<std::size_t>(end >> 1)];
        for (int c = 0; c < 3; ++c)
        {
          f[c] += (end & 1) ? -force[c] : force[c];
        }
      }
      if (contact)
      {
        Contacts.AddForce(i, X.data(), velocities.data(), f);
      }
      const double m = Network.Masses[i];
      if (Network.Floor && X[3 * i + 2] < Network.FloorHeight)
      {
        f[2] += Network.FloorStiffness * (Network.FloorHeight - X[3 * i + 2]) -
                Network.FloorDamping * velocities[3 * i + 2];
      }
      for (int c = 0; c < 3; ++c)
      {
        a[c] = (f[c] - Network.Drag * velocities[3 * i + c]) / m + Network.Gravity[c];
      }
    }
  }

  const MassNetwork& Network;
  const SimulationParameters& Parameters;
  double Time = 0.0;
  std::vector<char> Released, BrokeNow;
  std::vector<std::size_t> DrivenMasses; ///< those with a drive (DriveOfMass >= 0)
  Incidence Links;
  std::vector<HotLink> Hot;
  std::vector<double> Rest;
  std::vector<double> LinkForces, Accelerations;
  MassContacts Contacts;
};
} // namespace

/// At most the pairs of masses within `distance` at `positions` (xyz): the masses of each
/// grid cell of that size times those of the 27 cells around, halved. O(n).
double ContactPairsBound(const std::vector<double>& positions, double distance)
{
  std::unordered_map<std::uint64_t, double> cells;
  const std::size_t n = positions.size() / 3;
  auto key = [distance](const double* p, int dx, int dy, int dz)
  {
    std::uint64_t k = 0;
    const int offsets[3] = { dx, dy, dz };
    for (int c = 0; c < 3; ++c)
    {
      // (clamped: a coordinate of 1e150 over a distance of 1e-10 is no int64)
      const double cell = std::min(std::max(std::floor(p[c] / distance), -4e15), 4e15);
      const auto i = static_cast<std::int64_t>(cell) + offsets[c];
      k = (k << 21) ^ (static_cast<std::uint64_t>(i) & 0x1FFFFF);
    }
    return k;
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    cells[key(&positions[3 * i], 0, 0, 0)] += 1.0;
  }
  double pairs = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto found = cells.find(key(&positions[3 * i], dx, dy, dz));
          pairs += found == cells.end() ? 0.0 : found->second;
        }
      }
    }
  }
  return 0.5 * (pairs - static_cast<double>(n));
}

double StabilityBound(const MassNetwork& network)
{
  std::vector<double> stiffness(network.Size(), 0.0), damping(network.Size(), 0.0);
  const auto n = static_cast<std::int64_t>(network.Size());
  for (const MassLink& l : network.Links)
  {
    for (std::int64_t i : { l.A, l.B })
    {
      if (i >= 0 && i < n) // CheckNetwork reports the others
      {
        stiffness[i] += l.Stiffness;
        damping[i] += l.Damping;
      }
    }
  }
  double omega2 = 0.0, gamma = 0.0;
  for (std::size_t i = 0; i < network.Size(); ++i)
  {
    if ((!network.DriveOfMass.empty() && network.DriveOfMass[i] >= 0) || !(network.Masses[i] > 0.0))
    {
      continue;
    }
    const bool contact = network.Contact.Distance > 0.0;
    const double floorK = (network.Floor ? network.FloorStiffness : 0.0) +
                          (contact ? 12.0 * network.Contact.Stiffness : 0.0);
    const double floorC = (network.Floor ? network.FloorDamping : 0.0) +
                          (contact ? 12.0 * network.Contact.Damping : 0.0);
    omega2 = std::max(omega2, (2.0 * stiffness[i] + floorK) / network.Masses[i]);
    gamma = std::max(gamma, (2.0 * damping[i] + floorC + network.Drag) / network.Masses[i]);
  }
  const double infinity = std::numeric_limits<double>::infinity();
  return std::min(
    omega2 > 0 ? 2.0 / std::sqrt(omega2) : infinity, gamma > 0 ? 2.0 / gamma : infinity);
}

void CheckNetwork(const MassNetwork& network, const SimulationParameters& parameters)
{
  const std::size_t n = network.Size();
  if (n == 0)
  {
    throw Error(
      "the network has no masses: give at least one (a lattice, samples, or 'mass' lines).");
  }
  if (network.Positions.size() != 3 * n ||
      (!network.Velocities.empty() && network.Velocities.size() != 3 * n) ||
      (!network.DriveOfMass.empty() && network.DriveOfMass.size() != n))
  {
    throw Error("internal: the network's arrays do not match its number of masses");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!(network.Masses[i] > 0.0) || !std::isfinite(network.Masses[i]))
    {
      throw Error("mass " + std::to_string(i) + " is " + std::to_string(network.Masses[i]) +
                  " kg: masses must be finite and > 0.");
    }
    if (!network.DriveOfMass.empty() &&
        network.DriveOfMass[i] >= static_cast<int>(network.Drives.size()))
    {
      throw Error("internal: mass " + std::to_string(i) + " refers to a missing drive");
    }
  }
  for (std::size_t k = 0; k < network.Links.size(); ++k)
  {
    const MassLink& l = network.Links[k];
    auto name = [&] // written only for the message
    {
      return "link " + std::to_string(k) + " (" + std::to_string(l.A) + "-" + std::to_string(l.B) +
             ")";
    };
    if (l.A < 0 || l.B < 0 || static_cast<std::size_t>(l.A) >= n ||
        static_cast<std::size_t>(l.B) >= n || l.A == l.B)
    {
      throw Error(name() + " does not join two different masses of the " + std::to_string(n) + ".");
    }
    if (!(l.Stiffness >= 0.0) || !std::isfinite(l.Stiffness) || !(l.Damping >= 0.0) ||
        !std::isfinite(l.Damping))
    {
      throw Error(name() + " has stiffness " + std::to_string(l.Stiffness) + " and damping " +
                  std::to_string(l.Damping) + ": both must be finite and >= 0.");
    }
    if (!(std::fabs(l.RestLength) <= CoordinateLimit) ||
        !(l.BreakingElongation >= 0.0 && l.BreakingElongation <= CoordinateLimit) ||
        !(l.PlasticYield >= 0.0 && l.PlasticYield <= CoordinateLimit))
    {
      throw Error(name() + " has rest length " + Number(l.RestLength) + ", breaking elongation " +
                  Number(l.BreakingElongation) + " and plastic yield " + Number(l.PlasticYield) +
                  ": the rest length is finite (< 0: the initial distance), the others finite "
                  "and >= 0 (0: off).");
    }
  }
  // one link per pair of masses (a repeated one is a second spring there: say so, in O(links))
  std::unordered_map<std::uint64_t, std::size_t> pairs;
  pairs.reserve(network.Links.size());
  for (std::size_t k = 0; k < network.Links.size(); ++k)
  {
    const auto lo = static_cast<std::uint64_t>(std::min(network.Links[k].A, network.Links[k].B));
    const auto hi = static_cast<std::uint64_t>(std::max(network.Links[k].A, network.Links[k].B));
    const auto first = pairs.emplace((lo << 32) ^ hi, k);
    if (!first.second) // (mass numbers are below 2^32: the key is the pair)
    {
      throw Error("links " + std::to_string(first.first->second) + " and " + std::to_string(k) +
                  " both join masses " + std::to_string(lo) + " and " + std::to_string(hi) +
                  ": give each pair one link (two springs in parallel are one of their summed "
                  "stiffness and damping).");
    }
  }
  std::string problem = CheckCoordinates(
    network.Positions.data(), n, [](std::size_t i) { return "mass " + std::to_string(i); });
  if (problem.empty() && !network.Velocities.empty())
  {
    problem = CheckCoordinates(network.Velocities.data(),
      n,
      [](std::size_t i) { return "the velocity of mass " + std::to_string(i); });
  }
  if (problem.empty())
  {
    problem = CheckFinite({ { "gravity x", network.Gravity[0] },
      { "gravity y", network.Gravity[1] },
      { "gravity z", network.Gravity[2] },
      { "floor height", network.Floor ? network.FloorHeight : 0.0 } });
  }
  if (problem.empty() && network.Floor &&
      !(network.FloorStiffness >= 0.0 && std::isfinite(network.FloorStiffness) &&
        network.FloorDamping >= 0.0 && std::isfinite(network.FloorDamping)))
  {
    problem = "the floor has stiffness " + Number(network.FloorStiffness) + " and damping " +
              Number(network.FloorDamping) + ": both must be finite and >= 0.";
  }
  const ContactLaw& contact = network.Contact;
  if (problem.empty() &&
      !(std::isfinite(contact.Distance) && std::fabs(contact.Distance) <= CoordinateLimit &&
        contact.Stiffness >= 0.0 && std::isfinite(contact.Stiffness) && contact.Damping >= 0.0 &&
        std::isfinite(contact.Damping)))
  {
    problem = "the contact has distance " + Number(contact.Distance) + ", stiffness " +
              Number(contact.Stiffness) + " and damping " + Number(contact.Damping) +
              ": all must be finite, the stiffness and damping >= 0 (distance <= 0: no contact).";
  }
  if (!problem.empty())
  {
    throw Error(problem);
  }
  if (!(network.Drag >= 0.0) || !std::isfinite(network.Drag))
  {
    throw Error("the drag is " + std::to_string(network.Drag) + ": it must be finite and >= 0.");
  }
  if (!(parameters.TimeStep > 0.0) || !std::isfinite(parameters.TimeStep) ||
      parameters.StepsPerOutput < 1 || parameters.NumberOfOutputs < 1)
  {
    throw Error("the time step must be finite and > 0, and the steps per output and number of "
                "outputs >= 1.");
  }
  const double steps =
    static_cast<double>(parameters.NumberOfOutputs - 1) * parameters.StepsPerOutput;
  // a step costs about one update per mass, link and touching pair (those at rest), and ten
  // for its own overhead
  const double touching = network.Contact.Distance > 0.0
                            ? ContactPairsBound(network.Positions, network.Contact.Distance)
                            : 0.0;
  const double work = steps * (static_cast<double>(n + network.Links.size()) + touching + 10.0);
  if (work > WorkLimit())
  {
    char figures[128];
    std::snprintf(figures,
      sizeof figures,
      "%.3g integration steps of %zu masses, %zu links and %.3g touching pairs (%.3g updates, "
      "past the limit of %.3g)",
      steps,
      n,
      network.Links.size(),
      touching,
      work,
      WorkLimit());
    throw Error(std::string("the simulation would run ") + figures +
                ": lower StepsPerOutput or NumberOfOutputs, or use a coarser network (or raise "
                "the limit with the environment variable MGM_WORK_LIMIT).");
  }
  // every output frame keeps positions and velocities (48 bytes per mass) and the links'
  // states (1 byte per link)
  problem =
    CheckMemory(static_cast<double>(parameters.NumberOfOutputs) *
                  (48.0 * static_cast<double>(n) + static_cast<double>(network.Links.size())),
      "keeping " + std::to_string(parameters.NumberOfOutputs) + " output frames of " +
        std::to_string(n) + " masses",
      "lower NumberOfOutputs or use a coarser network");
  if (!problem.empty())
  {
    throw Error(problem);
  }
  const double bound = StabilityBound(network);
  if (parameters.TimeStep >= bound)
  {
    std::ostringstream message;
    message
      << "the time step " << parameters.TimeStep << " s is beyond the integrator's stability bound "
      << bound
      << " s for this network (2 / the highest frequency of its stiffest, lightest masses): use a "
      << "time step below " << bound << " s, or softer links, or heavier masses.";
    throw Error(message.str());
  }
}

Motion Simulate(const MassNetwork& network, const SimulationParameters& parameters)
{
  CheckNetwork(network, parameters);
  Integrator integrator(network, parameters);
  Motion motion;
  std::vector<std::int64_t> pending;
  double t = 0.0;
  for (int frame = 0; frame < parameters.NumberOfOutputs; ++frame)
  {
    if (frame > 0)
    {
      for (int s = 0; s < parameters.StepsPerOutput; ++s)
      {
        integrator.Step(t, pending);
        t = (static_cast<double>(frame - 1) * parameters.StepsPerOutput + s + 1) *
            parameters.TimeStep;
      }
      if (parameters.Progress &&
          !parameters.Progress(static_cast<double>(frame) / parameters.NumberOfOutputs))
      {
        throw Error("the simulation was stopped at frame " + std::to_string(frame) + ".");
      }
      const std::string diverged = CheckCoordinates(integrator.X.data(),
        network.Size(),
        [](std::size_t i) { return "mass " + std::to_string(i); });
      if (!diverged.empty())
      {
        throw Error("the simulation diverged at output frame " + std::to_string(frame) + ": " +
                    diverged.substr(0, diverged.find(';')) +
                    "; use a smaller time step, softer links or heavier masses.");
      }
    }
    const double time =
      static_cast<double>(frame) * parameters.StepsPerOutput * parameters.TimeStep;
    for (std::int64_t k : pending)
    {
      motion.Broken.push_back({ network.Links[k].A, network.Links[k].B, time });
    }
    pending.clear();
    motion.Times.push_back(time);
    motion.Positions.push_back(integrator.X);
    motion.Velocities.push_back(integrator.V);
    motion.Intact.push_back(integrator.Intact);
  }
  return motion;
}

double Energy(const MassNetwork& network,
  const std::vector<double>& positions,
  const std::vector<double>& velocities,
  const std::vector<char>& intact)
{
  double energy = 0.0;
  for (std::size_t i = 0; i < network.Size(); ++i)
  {
    const double m = network.Masses[i];
    for (int c = 0; c < 3; ++c)
    {
      energy += 0.5 * m * velocities[3 * i + c] * velocities[3 * i + c] -
                m * network.Gravity[c] * positions[3 * i + c];
    }
    if (network.Floor && positions[3 * i + 2] < network.FloorHeight)
    {
      const double depth = network.FloorHeight - positions[3 * i + 2];
      energy += 0.5 * network.FloorStiffness * depth * depth;
    }
  }
  for (std::size_t k = 0; k < network.Links.size(); ++k)
  {
    const MassLink& l = network.Links[k];
    if (intact.empty() || intact[k])
    {
      const double rest = l.RestLength >= 0 ? l.RestLength : Length(network.Positions, l.A, l.B);
      const double stretch = Length(positions, l.A, l.B) - rest;
      energy += 0.5 * l.Stiffness * stretch * stretch;
    }
  }
  if (network.Contact.Distance > 0.0)
  {
    MassContacts contacts(network.Contact);
    contacts.Locate(positions.data(), network.Size());
    energy += contacts.Energy(positions.data());
  }
  return energy;
}
} // namespace mgm
