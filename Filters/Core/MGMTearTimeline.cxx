// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTearTimeline.h"

#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMValidation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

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
  const TearMotion& motion,
  const TearPieceNumbering* piece,
  TearExchange* exchange)
{
  this->Mesh.reset();
  this->Numbering.reset(piece ? new TearPieceNumbering(*piece) : nullptr);
  this->Exchange = piece ? exchange : nullptr;
  if (this->Numbering)
  {
    this->Numbering->Index();
  }
  if (this->Numbering || !this->Mesh)
  {
    this->Checkpoints.clear(); // (the whole mesh's, kept: going to the first step replays)
  }
  this->Edits = 0;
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
  const std::size_t numberOfCells =
    this->Exchange
      ? UnionOverPieces(*this->Exchange, { static_cast<std::int64_t>(cells.NumberOfCells()) })
          .back()
      : cells.NumberOfCells();
  if (numberOfCells == 0)
  {
    throw Error("the mesh has no volumetric cell to tear.");
  }
  this->Mesh.reset(
    new TearingMesh(cells, restPoints.data(), association, weights, width, restIds.size()));
  this->Pairs = NeighbourPairs(*this->Mesh, restParticles.data());
  if (this->Numbering)
  {
    // the piece's source points and cells in the whole mesh's numbering; the pairs of
    // every piece
    TearingMesh& mesh = *this->Mesh;
    for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      mesh.SourcePoint[v] = mesh.DataPoint[v] = this->Numbering->WholePoint[v];
    }
    for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
    {
      mesh.SourceCell[c] = this->Numbering->WholeCell[c];
    }
    std::vector<std::int64_t> ends;
    for (const ParticlePair& pair : this->Pairs)
    {
      ends.insert(ends.end(), { pair.A, pair.B });
    }
    const std::vector<std::int64_t> all = this->Exchange->AllGather(ends);
    std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
    for (std::size_t k = 0; k < all.size(); k += 2)
    {
      pairs.emplace_back(all[k], all[k + 1]);
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    this->Pairs.clear();
    for (const auto& p : pairs)
    {
      this->Pairs.push_back(
        { p.first, p.second, Distance(&restParticles[3 * p.first], &restParticles[3 * p.second]) });
    }
  }
  this->SourceInput.clear();
  this->MapSourcePoints();
  this->RegionRings = 1;
  this->State = Kept();
  this->State.Current = movedPoints;
  this->State.PreviousPositions = restPoints;
  this->State.PreviousParticles = restParticles;
  ++this->Version;
}

void TearTimeline::Forget()
{
  ++this->Generation;
  this->State.Last = -1;
  this->Checkpoints.clear();
  this->Margins.clear();
  this->CheckpointSpacing = 1;
}

void TearTimeline::MapSourcePoints()
{
  const TearingMesh& mesh = *this->Mesh;
  if (this->SourceInput.size() > mesh.NumberOfPoints())
  {
    this->SourceInput.clear(); // (a checkpoint restored)
  }
  for (std::size_t v = this->SourceInput.size(); v < mesh.NumberOfPoints(); ++v)
  {
    const std::int64_t source = mesh.SourcePoint[v];
    this->SourceInput.push_back(source < 0        ? -1
                                : this->Numbering ? this->Numbering->LocalPoint(source)
                                                  : source);
  }
}

void TearTimeline::GatherChangedPoints(const std::vector<double>& reference,
  std::vector<std::int64_t>& whole,
  std::vector<double>& nodes,
  std::vector<std::int64_t>& ids) const
{
  const TearingMesh& mesh = *this->Mesh;
  const auto w = static_cast<std::size_t>(mesh.Width);
  std::vector<std::int64_t> mine;
  std::vector<double> at;
  for (std::int64_t v : this->State.ChangedPoints)
  {
    mine.push_back(this->Numbering->WholePoint[v]);
    mine.insert(mine.end(), &mesh.Ids[w * v], &mesh.Ids[w * v] + w);
    at.insert(at.end(), &reference[3 * v], &reference[3 * v] + 3);
  }
  const std::vector<std::int64_t> allIds = this->Exchange->AllGather(mine);
  const std::vector<double> allAt = this->Exchange->AllGather(at);
  // each point once (a point on a border is on several pieces), by whole index
  std::vector<std::pair<std::int64_t, std::size_t>> order;
  for (std::size_t k = 0; k < allAt.size() / 3; ++k)
  {
    order.emplace_back(allIds[(w + 1) * k], k);
  }
  std::sort(order.begin(), order.end());
  whole.clear();
  nodes.clear();
  ids.clear();
  for (const auto& o : order)
  {
    if (!whole.empty() && whole.back() == o.first)
    {
      continue;
    }
    whole.push_back(o.first);
    nodes.insert(nodes.end(), &allAt[3 * o.second], &allAt[3 * o.second] + 3);
    ids.insert(ids.end(), &allIds[(w + 1) * o.second + 1], &allIds[(w + 1) * o.second + 1] + w);
  }
}

void TearTimeline::MoveChangedPoints(const TearFrame& frame)
{
  const TearingMesh& mesh = *this->Mesh;
  Kept& s = this->State;
  const std::size_t w = static_cast<std::size_t>(mesh.Width);
  // the changed points' reference: the rest shape, or the previous frame (eq. 2)
  const bool previous = this->Motion.PreviousReference;
  const std::vector<double>& reference = previous ? s.PreviousPositions : mesh.Rest;
  const std::vector<double>& referenceParticles =
    previous ? s.PreviousParticles : this->RestParticles;
  // a piece's: every piece's, merged (the function is built from all of them); kept while
  // the function is (the rest shape as reference: the same nodes every step)
  std::vector<std::int64_t>& whole = this->ChangedWhole;
  std::vector<double>& pieceNodes = this->ChangedNodes;
  std::vector<std::int64_t> pieceIds;
  if (this->Numbering && (previous || !s.FunctionBuilt))
  {
    this->GatherChangedPoints(reference, whole, pieceNodes, pieceIds);
  }
  const std::size_t m = this->Numbering ? whole.size() : s.ChangedPoints.size();
  if (m == 0)
  {
    return;
  }
  std::vector<double> nodes(3 * m), movedNodes(3 * m);
  for (std::size_t k = 0; k < m; ++k)
  {
    std::copy_n(
      this->Numbering ? &pieceNodes[3 * k] : &reference[3 * s.ChangedPoints[k]], 3, &nodes[3 * k]);
  }
  if (previous || !s.FunctionBuilt)
  {
    std::vector<std::int64_t> ids(w * m);
    for (std::size_t k = 0; k < m; ++k)
    {
      std::copy_n(
        this->Numbering ? &pieceIds[w * k] : &mesh.Ids[w * s.ChangedPoints[k]], w, &ids[w * k]);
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
  for (std::size_t k = 0; k < s.ChangedPoints.size(); ++k)
  {
    const std::size_t at =
      this->Numbering
        ? static_cast<std::size_t>(
            std::lower_bound(
              whole.begin(), whole.end(), this->Numbering->WholePoint[s.ChangedPoints[k]]) -
            whole.begin())
        : k;
    std::copy_n(&movedNodes[3 * at], 3, &s.Current[3 * s.ChangedPoints[k]]);
  }
}

void PlaceTornPoints(const TearingMesh& mesh, const TearResult& result, std::vector<double>& x)
{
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
  // (how near the thresholds this step's ratios came: a change of a threshold walks again
  // from the first step it changes, ChangeThresholds)
  StepMargins margins;
  if (parameters.ParticleEvents)
  {
    std::size_t skipped = 0;
    ParticleEvents(
      this->Pairs, frame.Particles, elongation, compression, events, skipped, &margins.Ratios);
  }
  if (parameters.EdgeEvents)
  {
    std::vector<TearEvent> edges;
    EdgeEvents(
      *this->Mesh, this->State.Current.data(), elongation, compression, edges, &margins.Ratios);
    if (this->Numbering)
    {
      this->GatherEdgeEvents(edges);
    }
    events.insert(events.end(), edges.begin(), edges.end());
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
  for (const TearEvent& e : events)
  {
    const bool compressed =
      e.Kind == EventKind::ParticleCompression || e.Kind == EventKind::EdgeCompression;
    const bool elongated =
      e.Kind == EventKind::ParticleElongation || e.Kind == EventKind::EdgeElongation;
    margins.Compressions = margins.Compressions || compressed;
    margins.Elongations = margins.Elongations || elongated;
  }
  const auto step = static_cast<std::size_t>(std::max(0, this->State.Last + 1));
  this->Margins.resize(step);
  this->Margins.push_back(margins);
}

void TearTimeline::GatherEdgeEvents(std::vector<TearEvent>& edges) const
{
  // every piece's, by whole index, each edge once (an edge on a border is on two pieces)
  std::vector<std::int64_t> ids;
  std::vector<double> values;
  for (const TearEvent& e : edges)
  {
    ids.insert(ids.end(),
      { static_cast<std::int64_t>(e.Kind),
        this->Numbering->WholePoint[e.A],
        this->Numbering->WholePoint[e.B],
        e.Pi,
        e.Pj });
    values.insert(values.end(), { e.Ratio, e.Severity });
  }
  const std::vector<std::int64_t> allIds = this->Exchange->AllGather(ids);
  const std::vector<double> allValues = this->Exchange->AllGather(values);
  edges.clear();
  for (std::size_t k = 0; k < allValues.size() / 2; ++k)
  {
    TearEvent e;
    e.Kind = static_cast<EventKind>(allIds[5 * k]);
    e.A = std::min(allIds[5 * k + 1], allIds[5 * k + 2]);
    e.B = std::max(allIds[5 * k + 1], allIds[5 * k + 2]);
    e.Pi = allIds[5 * k + 3];
    e.Pj = allIds[5 * k + 4];
    e.Ratio = allValues[2 * k];
    e.Severity = allValues[2 * k + 1];
    edges.push_back(e);
  }
  std::stable_sort(edges.begin(),
    edges.end(),
    [](const TearEvent& a, const TearEvent& b)
    { return std::make_tuple(a.A, a.B, a.Kind) < std::make_tuple(b.A, b.B, b.Kind); });
  edges.erase(std::unique(edges.begin(),
                edges.end(),
                [](const TearEvent& a, const TearEvent& b)
                { return a.A == b.A && a.B == b.B && a.Kind == b.Kind; }),
    edges.end());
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
  this->Walked = parameters;
  // 1. where the torn points are at this step
  s.Current.resize(3 * mesh.NumberOfPoints());
  for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (!mesh.Changed[v])
    {
      std::copy_n(&frame.MovedMesh[3 * this->SourceInput[v]], 3, &s.Current[3 * v]);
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
  // a piece's tears: on one region for the step, found across the pieces; they place
  // their new points themselves (their edges' ends may be on other pieces)
  TearRegionStatistics region;
  const std::vector<TearResult> pieceResults =
    this->Numbering ? TearPieceByRegions({ &mesh, this->Numbering.get(), this->Exchange },
                        plans,
                        this->RestParticles.data(),
                        s.Current,
                        &region,
                        this->RegionRings)
                    : std::vector<TearResult>();
  this->RegionRings = plans.empty() || !this->Numbering ? this->RegionRings : region.Rings;
  for (std::size_t k = 0; k < plans.size(); ++k)
  {
    const TearPlan& plan = plans[k];
    const TearResult result = this->Numbering
                                ? pieceResults[k]
                                : mesh.Tear(plan.GroupI, plan.GroupJ, this->RestParticles.data());
    this->LogTear(frame, plan, chosen, result, warnings);
    if (!result.ChangedPoints.empty())
    {
      changed = true;
      if (!this->Numbering)
      {
        PlaceTornPoints(mesh, result, s.Current);
      }
    }
    if (result.SplitCells > 0 || result.Duplicated > 0)
    {
      ++this->Version;
    }
  }
  this->Edits += plans.empty() ? 0 : 1; // (a tear may change the mesh's association only)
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
  this->MapSourcePoints();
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
} // namespace mgm
