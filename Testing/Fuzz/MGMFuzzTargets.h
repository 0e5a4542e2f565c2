// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMFuzzTargets.h
 * @brief What the fuzz targets run on one input: the CSV motion parser, the network text
 * parser (and the network's checks and a short simulation), the boundary checks on raw
 * mesh and id arrays, and the tear's event table over a few frames.
 *
 * Bad input must end in mgm::Error (caught here) or in a result; anything else (another
 * exception, a sanitizer report, a hang) is a bug. The libFuzzer targets (Fuzz*.cxx,
 * preset "fuzz") and the ordinary test TestFuzzCorpus (every committed corpus and
 * regression input) call the same functions.
 */
#ifndef MGMFuzzTargets_h
#define MGMFuzzTargets_h

#include "MGMError.h"
#include "MGMMassInteraction.h"
#include "MGMMotionCSV.h"
#include "MGMTearTimeline.h"
#include "MGMTestUtilities.h"
#include "MGMValidation.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace mgm
{
namespace fuzz
{
inline void MotionCSV(const std::uint8_t* data, std::size_t size)
{
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    for (const MotionFrame& frame : ReadMotionCSV(text, "fuzz.csv"))
    {
      if (frame.Points.size() != 3 * frame.Ids.size() || !std::isfinite(frame.Time))
      {
        throw std::logic_error("a frame whose points do not match its ids, or a non-finite time");
      }
    }
  }
  catch (const Error&)
  {
  }
}

inline void MassNetwork(const std::uint8_t* data, std::size_t size)
{
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    mgm::MassNetwork network = ReadMassNetwork(text, "fuzz.txt");
    SimulationParameters parameters;
    parameters.NumberOfOutputs = 3;
    parameters.StepsPerOutput = 2;
    parameters.TimeStep = 1e-4;
    if (network.Size() <= 200 && network.Links.size() <= 1000)
    {
      Simulate(network, parameters); // checks the network first
    }
    else
    {
      CheckNetwork(network, parameters);
    }
  }
  catch (const Error&)
  {
  }
}

/// Reads typed values from the input, zeros once it runs out.
class Reader
{
public:
  Reader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template<typename T>
  T Next()
  {
    T value{};
    const std::size_t n = std::min(sizeof(T), this->Size - this->Position);
    std::memcpy(&value, this->Data + this->Position, n);
    this->Position += n;
    return value;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size, Position = 0;
};

inline void Validation(const std::uint8_t* data, std::size_t size)
{
  Reader in(data, size);
  const std::size_t points = in.Next<std::uint8_t>() % 32, cells = in.Next<std::uint8_t>() % 16;
  std::vector<std::int64_t> offsets(cells + 1);
  for (std::int64_t& o : offsets)
  {
    o = in.Next<std::int8_t>();
  }
  std::vector<std::int64_t> connectivity(in.Next<std::uint8_t>() % 64);
  for (std::int64_t& id : connectivity)
  {
    id = in.Next<std::int16_t>();
  }
  CheckConnectivity(offsets.data(), cells, connectivity.data(), connectivity.size(), points);

  std::vector<double> xyz(3 * points);
  for (double& x : xyz)
  {
    x = in.Next<double>();
  }
  CheckCoordinates(xyz.data(), points, [](std::size_t i) { return std::to_string(i); });
  std::int64_t id;
  for (double x : xyz)
  {
    if (IdFromDouble(x, id) && (id < 0 || static_cast<double>(id) != x))
    {
      throw std::logic_error("IdFromDouble changed a value");
    }
  }

  const int width = 1 + in.Next<std::uint8_t>() % 4;
  std::unordered_map<std::int64_t, std::int64_t> indexOfId;
  const std::size_t particles = in.Next<std::uint8_t>() % 8;
  for (std::size_t p = 0; p < particles && (in.Next<std::uint8_t>() & 1); ++p)
  {
    indexOfId.emplace(in.Next<std::int16_t>(), static_cast<std::int64_t>(p));
  }
  std::vector<std::int64_t> association(width * (in.Next<std::uint8_t>() % 8));
  for (std::int64_t& a : association)
  {
    a = in.Next<std::int16_t>();
  }
  std::vector<std::int64_t> indices;
  const std::string problem = IdsToIndices(association.data(),
    association.size(),
    width,
    indexOfId,
    indexOfId.empty() ? particles : indexOfId.size(),
    "fuzz",
    indices);
  for (std::size_t k = 0; problem.empty() && k < indices.size(); ++k)
  {
    if (indices[k] < -1 ||
        indices[k] >= static_cast<std::int64_t>(std::max(particles, indexOfId.size())))
    {
      throw std::logic_error("IdsToIndices gave an index out of range");
    }
  }
  CheckFinite({ { "a", in.Next<double>() }, { "b", in.Next<double>() } });
  CheckMemory(in.Next<double>(), "fuzz", "none");
  Excerpt(std::string(reinterpret_cast<const char*>(data), size), in.Next<std::uint8_t>());
}
/**
 * The tear's event table over a few frames (paper 4.3): a bar of 4 x 1 x 1 cubes of
 * tetrahedra, 4 particles on its axis (each point follows its nearest one, the direct
 * mapping), moved frame by frame by the input; the input's thresholds, limits and broken
 * links (any ids and times: NaN, out of range, to themselves). Each frame is one Advance.
 */
inline void TearEvents(const std::uint8_t* data, std::size_t size)
{
  Reader in(data, size);
  constexpr int Nx = 4;
  const VolumeCells cells = test::Box(Nx, 1, 1, true);
  std::vector<double> rest, particles;
  std::vector<std::int64_t> ids, association;
  for (std::size_t v = 0; v < cells.NumberOfPoints; ++v)
  {
    const double x = static_cast<double>(v % (Nx + 1));
    rest.insert(rest.end(),
      { x, static_cast<double>((v / (Nx + 1)) % 2), static_cast<double>(v / (2 * (Nx + 1))) });
    association.push_back(
      std::min<std::int64_t>(Nx - 1, static_cast<std::int64_t>(std::max(0.0, std::ceil(x - 1.0)))));
  }
  for (int p = 0; p < Nx; ++p)
  {
    particles.insert(particles.end(), { p + 0.5, 0.5, 0.5 });
    ids.push_back(3 * p + 1);
  }
  TearParameters parameters;
  parameters.ElongationThreshold =
    in.Next<std::uint8_t>() % 2 ? 1.0 + in.Next<std::uint8_t>() / 64.0 : 0.0;
  parameters.CompressionThreshold = in.Next<std::uint8_t>() / 255.0;
  parameters.MaximumTearsPerStep = 1 + in.Next<std::uint8_t>() % 8;
  const std::uint8_t flags = in.Next<std::uint8_t>();
  parameters.ParticleEvents = flags & 1;
  parameters.EdgeEvents = flags & 2;
  parameters.BrokenLinkEvents = flags & 4;
  parameters.PartialCracks = flags & 8;
  auto moved = [&](const std::vector<double>& now)
  {
    std::vector<double> x(rest);
    for (std::size_t v = 0; v < cells.NumberOfPoints; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        x[3 * v + k] += now[3 * association[v] + k] - particles[3 * association[v] + k];
      }
    }
    return x;
  };
  try
  {
    TearTimeline timeline;
    TearMotion motion;
    motion.Parameters.Method = MotionMethod::Mean;
    timeline.Reset(
      cells, rest, moved(particles), association.data(), nullptr, 1, particles, ids, motion);
    const int frames = 1 + in.Next<std::uint8_t>() % 4;
    for (int f = 1; f <= frames; ++f)
    {
      std::vector<double> now(particles);
      for (double& x : now)
      {
        x += (flags & 16) ? in.Next<double>() : in.Next<std::int8_t>() / 16.0;
      }
      std::vector<double> links(3 * (in.Next<std::uint8_t>() % 6));
      for (std::size_t k = 0; k < links.size(); ++k)
      {
        links[k] = (flags & 32) ? in.Next<double>() : static_cast<double>(in.Next<std::int8_t>());
      }
      const std::vector<double> mesh = moved(now);
      TearFrame frame;
      frame.Time = f;
      frame.Particles = now.data();
      frame.MovedMesh = mesh.data();
      frame.BrokenLinks = links.data();
      frame.NumberOfBrokenLinks = links.size() / 3;
      timeline.Advance(f, parameters, frame);
      if (timeline.LastIndex() != f)
      {
        throw std::logic_error("a step that did not throw left the timeline elsewhere");
      }
    }
  }
  catch (const Error&)
  {
  }
}
} // namespace fuzz
} // namespace mgm

#endif
