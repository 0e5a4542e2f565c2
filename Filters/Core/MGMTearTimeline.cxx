// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTearTimeline.h"

#include "MGMError.h"
#include "MGMValidation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mgm
{
TearTimeline::TearTimeline() = default;
TearTimeline::~TearTimeline() = default;

void TearTimeline::Reset(const VolumeCells& cells,
  const std::vector<double>& restPoints,
  const std::vector<double>& movedPoints,
  const std::int64_t* association,
  const double* weights,
  int width,
  const std::vector<double>& restParticles,
  const std::vector<std::int64_t>& restIds,
  const TearMotion& motion)
{
  this->Mesh.reset();
  this->Checkpoints.clear();
  this->UseBuildOmega = false;
  this->RestParticles = restParticles;
  this->RestIds = restIds;
  this->RestIndex.clear();
  this->RestIndex.reserve(restIds.size());
  for (std::size_t i = 0; i < restIds.size(); ++i)
  {
    this->RestIndex.emplace(restIds[i], static_cast<std::int64_t>(i));
  }
  this->Motion = motion;
  if (cells.NumberOfCells() == 0)
  {
    throw Error("the mesh has no volumetric cell to tear.");
  }
  this->Mesh.reset(
    new TearingMesh(cells, restPoints.data(), association, weights, width, restIds.size()));
  this->Pairs = NeighbourPairs(*this->Mesh, restParticles.data());
  this->State = Kept();
  this->State.Current = movedPoints;
  this->State.PreviousPositions = restPoints;
  this->State.PreviousParticles = restParticles;
  ++this->Version;
}

void TearTimeline::Forget()
{
  this->State.Last = -1;
  this->Checkpoints.clear();
}

void TearTimeline::MoveChangedPoints(const TearFrame& frame)
{
  const TearingMesh& mesh = *this->Mesh;
  Kept& s = this->State;
  const std::size_t m = s.ChangedPoints.size(), w = static_cast<std::size_t>(mesh.Width);
  if (m == 0)
  {
    return;
  }
  // the changed points' reference: the rest shape, or the previous frame (eq. 2)
  const bool previous = this->Motion.PreviousReference;
  const std::vector<double>& reference = previous ? s.PreviousPositions : mesh.Rest;
  const std::vector<double>& referenceParticles =
    previous ? s.PreviousParticles : this->RestParticles;
  std::vector<double> nodes(3 * m), movedNodes(3 * m);
  for (std::size_t k = 0; k < m; ++k)
  {
    std::copy_n(&reference[3 * s.ChangedPoints[k]], 3, &nodes[3 * k]);
  }
  if (previous || !s.FunctionBuilt)
  {
    std::vector<std::int64_t> ids(w * m);
    for (std::size_t k = 0; k < m; ++k)
    {
      std::copy_n(&mesh.Ids[w * s.ChangedPoints[k]], w, &ids[w * k]);
    }
    std::vector<double> omega;
    if (this->UseBuildOmega && !previous)
    {
      omega = s.BuildOmega;
    }
    else if (frame.Omega)
    {
      omega = frame.Omega();
    }
    s.BuildOmega = omega;
    this->UseBuildOmega = false;
    this->Function.Build(this->Motion.Parameters,
      Association{ ids.data(), m, mesh.Width },
      nodes.data(),
      referenceParticles.data(),
      this->RestIds.size(),
      omega.empty() ? nullptr : omega.data());
    s.FunctionBuilt = true;
  }
  this->Function.Apply(
    nodes.data(), m, referenceParticles.data(), frame.Particles, movedNodes.data());
  for (std::size_t k = 0; k < m; ++k)
  {
    std::copy_n(&movedNodes[3 * k], 3, &s.Current[3 * s.ChangedPoints[k]]);
  }
}

void TearTimeline::PlaceNewPoints(const TearResult& result)
{
  const TearingMesh& mesh = *this->Mesh;
  std::vector<double>& x = this->State.Current;
  x.resize(3 * mesh.NumberOfPoints());
  // points on edges first (copies may copy them), then the copies
  for (const auto& inserted : mesh.Inserted)
  {
    const std::int64_t v = inserted.first;
    if (!std::binary_search(result.ChangedPoints.begin(), result.ChangedPoints.end(), v))
    {
      continue;
    }
    const auto& e = inserted.second;
    for (int k = 0; k < 3; ++k)
    {
      x[3 * v + k] = (1 - e.T) * x[3 * e.A + k] + e.T * x[3 * e.B + k];
    }
  }
  for (const auto& copy : result.Copies)
  {
    std::copy_n(&x[3 * copy.second], 3, &x[3 * copy.first]);
  }
}

void TearTimeline::CollectEvents(const TearParameters& parameters,
  const TearFrame& frame,
  std::vector<TearEvent>& events,
  std::vector<std::string>& warnings)
{
  const double elongation = parameters.ElongationThreshold;
  const double compression = parameters.CompressionThreshold;
  if (parameters.ParticleEvents)
  {
    std::size_t skipped = 0;
    ParticleEvents(this->Pairs, frame.Particles, elongation, compression, events, skipped);
  }
  if (parameters.EdgeEvents)
  {
    EdgeEvents(*this->Mesh, this->State.Current.data(), elongation, compression, events);
  }
  for (std::size_t k = 0; parameters.BrokenLinkEvents && k < frame.NumberOfBrokenLinks; ++k)
  {
    const double* link = frame.BrokenLinks + 3 * k;
    std::int64_t a, b;
    if (!IdFromDouble(link[0], a) || !IdFromDouble(link[1], b) || a == b || std::isnan(link[2]))
    {
      throw Error("the broken link " + std::to_string(k) + " of BrokenLinks is (" +
                  Number(link[0]) + ", " + Number(link[1]) + ", " + Number(link[2]) +
                  "): a link joins two different particle ids (integers >= 0) and has a "
                  "time; fix the motion's BrokenLinks.");
    }
    if (link[2] > frame.Time)
    {
      continue;
    }
    TearEvent event;
    event.Kind = EventKind::BrokenLink;
    event.Ratio = 0.0;
    event.Severity = std::numeric_limits<double>::infinity();
    for (int end = 0; end < 2; ++end)
    {
      const auto found = this->RestIndex.find(end == 0 ? a : b);
      const std::int64_t index = found == this->RestIndex.end() ? -1 : found->second;
      (end == 0 ? event.Pi : event.Pj) = index;
      (end == 0 ? event.A : event.B) = index;
    }
    if (event.Pi < 0 || event.Pj < 0)
    {
      if (!this->State.WarnedUnknownLink)
      {
        std::ostringstream message;
        message << "MGM Tear: a broken link names particles " << link[0] << " and " << link[1]
                << ", which are not both among the rest particles; it is ignored.";
        warnings.push_back(message.str());
        this->State.WarnedUnknownLink = true;
      }
      continue;
    }
    events.push_back(event);
  }
  SortEvents(events);
}

void TearTimeline::LogTear(const TearFrame& frame,
  const TearPlan& plan,
  const std::vector<TearEvent>& chosen,
  const TearResult& result,
  std::vector<std::string>& warnings)
{
  Kept& s = this->State;
  for (std::size_t n = 0; n < plan.Events.size(); ++n)
  {
    // the plan's first event carries what the tear did
    const TearEvent& e = chosen[plan.Events[n]];
    const bool particlesNamed =
      e.Kind != EventKind::EdgeElongation && e.Kind != EventKind::EdgeCompression;
    const bool first = n == 0;
    const auto record = static_cast<std::int64_t>(s.Log.size());
    s.Log.push_back(TearRecord{ frame.Time,
      e.Kind,
      particlesNamed ? this->IdOf(e.A) : e.A,
      particlesNamed ? this->IdOf(e.B) : e.B,
      this->IdOf(e.Pi),
      this->IdOf(e.Pj),
      e.Ratio,
      result.Type,
      first ? static_cast<std::int64_t>(result.SplitCells) : 0,
      first ? static_cast<std::int64_t>(result.Inserted) : 0,
      first ? static_cast<std::int64_t>(result.Duplicated) : 0 });
    for (std::size_t c = 0; first && c < result.SourceCells.size(); ++c)
    {
      s.LogCells.emplace_back(record, result.SourceCells[c]);
    }
    if (result.Type == Frontier::NoCells && !s.WarnedNoCells)
    {
      std::ostringstream message;
      message << "MGM Tear at time " << frame.Time << ": particles " << this->IdOf(e.Pi) << " and "
              << this->IdOf(e.Pj)
              << " passed a threshold, but one of them drives no point of the mesh: nothing "
                 "to tear.";
      warnings.push_back(message.str());
      s.WarnedNoCells = true;
    }
  }
}

std::vector<std::string> TearTimeline::Advance(int index,
  const TearParameters& parameters,
  const TearFrame& frame)
{
  TearingMesh& mesh = *this->Mesh;
  Kept& s = this->State;
  std::vector<std::string> warnings;
  // 1. where the torn points are at this step
  s.Current.resize(3 * mesh.NumberOfPoints());
  for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (!mesh.Changed[v])
    {
      std::copy_n(&frame.MovedMesh[3 * mesh.SourcePoint[v]], 3, &s.Current[3 * v]);
    }
  }
  this->MoveChangedPoints(frame);

  // 2. the events (paper 4.3)
  std::vector<TearEvent> events;
  this->CollectEvents(parameters, frame, events, warnings);

  // 3. the tears, most severe first, at most MaximumTearsPerStep
  std::vector<TearEvent> chosen;
  std::size_t waiting = 0;
  const std::size_t n = this->RestIds.size();
  // the pieces of the motion model: an event inside one waits (without partial cracks)
  std::vector<std::int64_t> piece;
  if (!parameters.PartialCracks && !frame.IntactLinks.empty())
  {
    piece = PiecesOf(frame.IntactLinks, n);
  }
  for (const TearEvent& e : events)
  {
    const auto key = std::make_pair(std::min(e.Pi, e.Pj), std::max(e.Pi, e.Pj));
    if (s.Handled.count(key) || (!piece.empty() && piece[e.Pi] == piece[e.Pj]))
    {
      continue;
    }
    if (static_cast<int>(chosen.size()) >= parameters.MaximumTearsPerStep)
    {
      ++waiting;
      continue;
    }
    s.Handled.insert(key);
    chosen.push_back(e);
  }
  bool changed = false;
  // the pieces the particles make: the motion model's intact links when it gives them,
  // else the neighbour pairs not torn
  const auto plans = frame.IntactLinks.empty() ? PlanTears(this->Pairs, s.Handled, chosen, n)
                                               : PlanTears(frame.IntactLinks, {}, chosen, n);
  for (const TearPlan& plan : plans)
  {
    const TearResult result = mesh.Tear(plan.GroupI, plan.GroupJ, this->RestParticles.data());
    this->LogTear(frame, plan, chosen, result, warnings);
    if (!result.ChangedPoints.empty())
    {
      changed = true;
      this->PlaceNewPoints(result);
    }
    if (result.SplitCells > 0 || result.Duplicated > 0)
    {
      ++this->Version;
    }
  }
  if (waiting > 0 && !s.WarnedLimit)
  {
    const int torn = static_cast<int>(chosen.size());
    std::ostringstream message;
    message << "MGM Tear at time " << frame.Time << ": " << torn + static_cast<int>(waiting)
            << " events passed the thresholds; " << torn
            << " tore (MaximumTearsPerStep = " << parameters.MaximumTearsPerStep
            << "), the others wait for the next time steps. Raise the thresholds if the whole "
               "mesh should not tear at once.";
    warnings.push_back(message.str());
    s.WarnedLimit = true;
  }

  // 4. from now on the changed points follow their new particles
  if (changed)
  {
    s.ChangedPoints.clear();
    for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (mesh.Changed[v])
      {
        s.ChangedPoints.push_back(static_cast<std::int64_t>(v));
      }
    }
    s.FunctionBuilt = false;
    if (!this->Motion.PreviousReference)
    {
      this->MoveChangedPoints(frame);
    }
  }
  s.PreviousPositions = s.Current;
  s.PreviousParticles.assign(frame.Particles, frame.Particles + 3 * n);
  s.Last = index;
  return warnings;
}

void TearTimeline::KeepCheckpoint(int numberOfSteps)
{
  // at most 16 checkpoints, in at most 256 MiB: evenly spaced over the steps (not the
  // first: going back there starts again anyway)
  const TearingMesh& mesh = *this->Mesh;
  // (faces and their offsets; per point its stars, neighbours, particles and positions)
  const double bytes = 8.0 * (3.0 * static_cast<double>(mesh.Cells.FacePoints.size()) +
                               64.0 * static_cast<double>(mesh.NumberOfPoints()));
  const int most = static_cast<int>(std::min(16.0, 256.0 * 1024 * 1024 / bytes));
  if (most < 1 || numberOfSteps < 2)
  {
    return;
  }
  const int spacing = (numberOfSteps + most - 1) / most;
  const int last = this->State.Last;
  if (last == 0 || last % spacing != 0 ||
      (!this->Checkpoints.empty() && this->Checkpoints.back().State.Last >= last))
  {
    return;
  }
  this->Checkpoints.push_back(Checkpoint{ mesh, this->State });
}

bool TearTimeline::RestoreCheckpoint(int index)
{
  while (!this->Checkpoints.empty() && this->Checkpoints.back().State.Last > index)
  {
    this->Checkpoints.pop_back(); // the later ones are made again on the way forward
  }
  if (this->Checkpoints.empty() || !this->Mesh)
  {
    return false;
  }
  *this->Mesh = this->Checkpoints.back().Mesh;
  this->State = this->Checkpoints.back().State;
  // the motion function is built again, from the same inputs
  this->UseBuildOmega = this->State.FunctionBuilt;
  this->State.FunctionBuilt = false;
  ++this->Version;
  return true;
}
} // namespace mgm
