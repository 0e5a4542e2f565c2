// SPDX-License-Identifier: GPL-3.0-or-later
// TearTimeline's checkpoints (MGMTearTimeline.h): kept along the walk over time within
// their memory, restored for a jump, and a threshold change that walks again only from the
// first step it changes.
#include "MGMTearTimeline.h"

#include <algorithm>
#include <memory>

namespace mgm
{
double TearTimeline::CheckpointBytes(double meshBytes, double stateBytes) const
{
  double bytes = 0.0;
  const TearingMesh* last = nullptr;
  for (const Checkpoint& c : this->Checkpoints)
  {
    bytes += stateBytes + (c.Mesh.get() != last ? meshBytes : 0.0);
    last = c.Mesh.get();
  }
  return bytes;
}

void TearTimeline::KeepCheckpoint(int numberOfSteps)
{
  const TearingMesh& mesh = *this->Mesh;
  const int last = this->State.Last;
  // (the mesh: its faces, cells and points' arrays, as they are; the state: its positions
  // and particles)
  const auto size = [](const auto& v) { return static_cast<double>(v.size() * sizeof(v[0])); };
  double meshBytes = size(mesh.Cells.FacePoints) + size(mesh.Cells.FaceOffsets) +
                     size(mesh.Cells.CellFaceOffsets) + size(mesh.Alive) + size(mesh.SourceCell) +
                     size(mesh.SourcePoint) + size(mesh.DataPoint) + size(mesh.Rest) +
                     size(mesh.Ids) + size(mesh.Weights) + size(mesh.Changed) +
                     size(mesh.FaceCrack) + 48.0 * static_cast<double>(mesh.Inserted.size());
  const double stateBytes =
    8.0 * static_cast<double>(this->State.Current.size() + this->State.PreviousPositions.size() +
                              this->State.PreviousParticles.size() + this->State.BuildOmega.size());
  const double budget = this->CheckpointBudget;
  if (this->Numbering)
  {
    // a piece: at most 16, evenly spaced, the largest piece's size deciding for all (every
    // piece keeps the same checkpoints)
    if (this->Exchange)
    {
      const std::vector<double> all = this->Exchange->AllGather(std::vector<double>{ meshBytes });
      meshBytes = *std::max_element(all.begin(), all.end());
    }
    const int most = static_cast<int>(std::min(16.0, budget / meshBytes));
    if (most < 1 || numberOfSteps < 2)
    {
      return;
    }
    const int spacing = (numberOfSteps + most - 1) / most;
    if (last == 0 || last % spacing != 0 ||
        (!this->Checkpoints.empty() && this->Checkpoints.back().State.Last >= last))
    {
      return;
    }
    this->Checkpoints.push_back(Checkpoint{
      std::make_shared<const TearingMesh>(mesh), this->Edits, this->State, *this->Numbering });
    return;
  }
  // the whole mesh: every CheckpointSpacing steps, the first too (a Reset costs more), the
  // mesh shared with the checkpoint before when no tear lies between
  const auto at = std::lower_bound(this->Checkpoints.begin(),
    this->Checkpoints.end(),
    last,
    [](const Checkpoint& c, int step) { return c.State.Last < step; });
  if (last < 0 || last % this->CheckpointSpacing != 0 || meshBytes + stateBytes > budget ||
      (at != this->Checkpoints.end() && at->State.Last == last))
  {
    return;
  }
  std::shared_ptr<const TearingMesh> shared;
  for (const auto* neighbour : { at != this->Checkpoints.begin() ? &*(at - 1) : nullptr,
         at != this->Checkpoints.end() ? &*at : nullptr })
  {
    shared = !shared && neighbour && neighbour->Edits == this->Edits ? neighbour->Mesh : shared;
  }
  this->Checkpoints.insert(at,
    Checkpoint{ shared ? shared : std::make_shared<const TearingMesh>(mesh),
      this->Edits,
      this->State,
      TearPieceNumbering() });
  // over the budget: every other one goes, the spacing doubles
  while (this->CheckpointBytes(meshBytes, stateBytes) > budget && this->Checkpoints.size() > 1)
  {
    this->CheckpointSpacing *= 2;
    const int spacing = this->CheckpointSpacing;
    this->Checkpoints.erase(
      std::remove_if(this->Checkpoints.begin(),
        this->Checkpoints.end(),
        [spacing](const Checkpoint& c) { return c.State.Last % spacing != 0; }),
      this->Checkpoints.end());
  }
  (void)numberOfSteps;
}

int TearTimeline::LatestCheckpoint(int index) const
{
  int latest = -1;
  for (const Checkpoint& c : this->Checkpoints)
  {
    latest = c.State.Last <= index ? c.State.Last : latest;
  }
  return latest;
}

bool TearTimeline::RestoreCheckpoint(int index)
{
  if (this->Numbering)
  {
    while (!this->Checkpoints.empty() && this->Checkpoints.back().State.Last > index)
    {
      this->Checkpoints.pop_back(); // a piece's: made again on the way forward
    }
  }
  auto found = std::find_if(this->Checkpoints.rbegin(),
    this->Checkpoints.rend(),
    [index](const Checkpoint& c) { return c.State.Last <= index; });
  if (found == this->Checkpoints.rend() || !this->Mesh)
  {
    return false;
  }
  const Checkpoint& checkpoint = *found;
  if (!this->Numbering && checkpoint.Edits == this->Edits && !this->Motion.PreviousReference &&
      checkpoint.State.FunctionBuilt == this->State.FunctionBuilt)
  {
    // no tear between: the mesh and the motion function are those of now; the state alone
    this->State = checkpoint.State;
    return true;
  }
  *this->Mesh = *checkpoint.Mesh;
  this->State = checkpoint.State;
  this->Edits = checkpoint.Edits;
  if (this->Numbering)
  {
    *this->Numbering = checkpoint.Numbering;
  }
  this->MapSourcePoints();
  // the motion function is built again, from the same inputs
  this->UseBuildOmega = this->State.FunctionBuilt;
  this->State.FunctionBuilt = false;
  ++this->Version;
  return true;
}
int TearTimeline::FirstStepChangedBy(const TearParameters& now) const
{
  const TearParameters& was = this->Walked;
  const bool same = was.ParticleEvents == now.ParticleEvents && was.EdgeEvents == now.EdgeEvents &&
                    was.BrokenLinkEvents == now.BrokenLinkEvents &&
                    was.MaximumTearsPerStep == now.MaximumTearsPerStep &&
                    was.PartialCracks == now.PartialCracks &&
                    (was.ElongationThreshold > 0.0) == (now.ElongationThreshold > 0.0) &&
                    (was.CompressionThreshold > 0.0) == (now.CompressionThreshold > 0.0);
  if (!same || this->Numbering)
  {
    return 0; // (another setting, or a piece: from the first step)
  }
  const double e0 = was.ElongationThreshold, e1 = now.ElongationThreshold;
  const double c0 = was.CompressionThreshold, c1 = now.CompressionThreshold;
  for (std::size_t k = 0; k < this->Margins.size(); ++k)
  {
    const StepMargins& m = this->Margins[k];
    // a ratio between the two thresholds flips an event; with events of both kinds, their
    // order (severity: past the threshold) may change
    const bool elongation =
      e1 > e0 ? m.Ratios.ElongationAbove <= e1 : m.Ratios.ElongationBelow > e1;
    const bool compression =
      c1 < c0 ? m.Ratios.CompressionBelow >= c1 : m.Ratios.CompressionAbove < c1;
    const bool order = m.Elongations && m.Compressions && (e1 != e0 || c1 != c0);
    if ((e1 != e0 && elongation) || (c1 != c0 && compression) || order)
    {
      return static_cast<int>(k);
    }
  }
  return static_cast<int>(this->Margins.size());
}

bool TearTimeline::ChangeThresholds(const TearParameters& now)
{
  const int first = this->FirstStepChangedBy(now);
  if (first <= 0 || this->State.Last < 0)
  {
    return false; // from the first step: Forget
  }
  // the steps before `first` stay as they are; from it on they are walked again
  this->Checkpoints.erase(std::remove_if(this->Checkpoints.begin(),
                            this->Checkpoints.end(),
                            [first](const Checkpoint& c) { return c.State.Last >= first; }),
    this->Checkpoints.end());
  this->Margins.resize(static_cast<std::size_t>(std::min<int>(first, this->Margins.size())));
  this->Walked = now;
  ++this->Generation; // (the states from `first` on are other ones)
  if (this->State.Last >= first && !this->RestoreCheckpoint(first - 1))
  {
    this->Rewind();
  }
  return true;
}
} // namespace mgm
