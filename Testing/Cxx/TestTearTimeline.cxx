// SPDX-License-Identifier: GPL-3.0-or-later
// The tearing of paper 4.3 over time (TearTimeline), without VTK: a bar of tetrahedra
// driven by a row of particles tears once, where and when a pair passes the threshold;
// every point then moves with its own side's particle (checked against the translation
// each particle gives its area); torn stays torn; checkpoints replay the very same steps;
// broken links tear and bad ones are refused; the per-step limit holds.
#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMTearTimeline.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
constexpr int Nx = 8, Ny = 2, Nz = 2;

/// The bar [0, 8] x [0, 2] x [0, 2] in 8 x 2 x 2 cubes of 6 tetrahedra, 8 particles on its
/// axis (ids 10, 12, ...), each point associated with its nearest particle (ties: lower).
struct Bar
{
  mgm::VolumeCells Cells = mgm::test::Box(Nx, Ny, Nz, true);
  std::vector<double> Rest, Particles;
  std::vector<std::int64_t> Ids, Association;

  Bar()
  {
    for (std::size_t v = 0; v < this->Cells.NumberOfPoints; ++v)
    {
      this->Rest.push_back(static_cast<double>(v % (Nx + 1)));
      this->Rest.push_back(static_cast<double>((v / (Nx + 1)) % (Ny + 1)));
      this->Rest.push_back(static_cast<double>(v / ((Nx + 1) * (Ny + 1))));
    }
    for (int p = 0; p < Nx; ++p)
    {
      this->Particles.insert(this->Particles.end(), { p + 0.5, 1.0, 1.0 });
      this->Ids.push_back(10 + 2 * p);
    }
    for (std::size_t v = 0; v < this->Cells.NumberOfPoints; ++v)
    {
      // nearest particle along x; x = p + 1 is as near to p as to p + 1: the lower wins
      const double x = this->Rest[3 * v];
      this->Association.push_back(
        std::min<std::int64_t>(Nx - 1, std::max(0.0, std::ceil(x - 1.0))));
    }
  }

  /// The particles at a time: `shift(p, t)` added to particle p's x.
  std::vector<double> ParticlesAt(double t, const std::function<double(int, double)>& shift) const
  {
    std::vector<double> x(this->Particles);
    for (int p = 0; p < Nx; ++p)
    {
      x[3 * p] += shift(p, t);
    }
    return x;
  }

  /// The mesh as a mean (direct) mapping of one particle per point moves it: each point by
  /// its particle's displacement.
  std::vector<double> MovedMesh(const std::vector<double>& particles) const
  {
    std::vector<double> moved(this->Rest);
    for (std::size_t v = 0; v < this->Cells.NumberOfPoints; ++v)
    {
      const std::int64_t p = this->Association[v];
      for (int k = 0; k < 3; ++k)
      {
        moved[3 * v + k] += particles[3 * p + k] - this->Particles[3 * p + k];
      }
    }
    return moved;
  }

  void Reset(mgm::TearTimeline& timeline) const
  {
    mgm::TearMotion motion;
    motion.Parameters.Method = mgm::MotionMethod::Mean;
    timeline.Reset(this->Cells,
      this->Rest,
      this->MovedMesh(this->Particles),
      this->Association.data(),
      nullptr,
      1,
      this->Particles,
      this->Ids,
      motion);
  }
};

/// The right half moves away along x at speed 0.5: the pair (3, 4) is 1 + 0.5 t long.
double PullRightHalf(int p, double t)
{
  return p >= Nx / 2 ? 0.5 * t : 0.0;
}

struct Step
{
  std::vector<double> Particles, Moved;
  mgm::TearFrame Frame;
};

Step MakeStep(const Bar& bar, double t, const std::function<double(int, double)>& shift)
{
  Step s;
  s.Particles = bar.ParticlesAt(t, shift);
  s.Moved = bar.MovedMesh(s.Particles);
  s.Frame.Time = t;
  s.Frame.Particles = s.Particles.data();
  s.Frame.MovedMesh = s.Moved.data();
  return s;
}

std::int64_t Fragments(const mgm::TearingMesh& mesh)
{
  std::vector<std::int64_t> labels, boundary;
  std::int64_t n = 0;
  mgm::FaceConnectivity(mesh, labels, n, boundary);
  return n;
}

/// Every point of the torn mesh sits where its own particle's translation takes its rest
/// position (the only particle of its association), to 1e-12.
void ExpectEveryPointFollowsItsParticle(const mgm::TearTimeline& timeline,
  const Bar& bar,
  const std::vector<double>& particles)
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  const std::vector<double>& x = timeline.Positions();
  ASSERT_EQ(x.size(), 3 * mesh.NumberOfPoints());
  for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const std::int64_t p = mesh.Ids[v * mesh.Width];
    ASSERT_GE(p, 0) << "point " << v << " lost its particle";
    for (int k = 0; k < 3; ++k)
    {
      const double expected =
        mesh.Rest[3 * v + k] + particles[3 * p + k] - bar.Particles[3 * p + k];
      EXPECT_NEAR(x[3 * v + k], expected, 1e-12) << "point " << v << ", axis " << k;
    }
  }
}
} // namespace

TEST(TearTimeline, TearsOnceWhereAndWhenThePairPassesTheThreshold)
{
  const Bar bar;
  mgm::TearTimeline timeline;
  bar.Reset(timeline);
  mgm::TearParameters parameters; // elongation 1.5
  for (int index = 0; index <= 4; ++index)
  {
    Step s = MakeStep(bar, index, PullRightHalf);
    EXPECT_TRUE(timeline.Advance(index, parameters, s.Frame).empty());
    EXPECT_EQ(timeline.LastIndex(), index);
    // the pair (3, 4) is 1 + 0.5 t long: past 1.5 from t = 2 on, and alone past it
    EXPECT_EQ(timeline.Records().size(), index < 2 ? 0u : 1u) << "t = " << index;
    EXPECT_EQ(Fragments(timeline.Torn()), index < 2 ? 1 : 2) << "t = " << index;
    ExpectEveryPointFollowsItsParticle(timeline, bar, s.Particles);
  }
  const mgm::TearRecord& r = timeline.Records().front();
  EXPECT_EQ(r.Time, 2.0);
  EXPECT_EQ(r.Kind, mgm::EventKind::ParticleElongation);
  EXPECT_EQ(std::min(r.ParticleI, r.ParticleJ), 16); // the ids of particles 3 and 4
  EXPECT_EQ(std::max(r.ParticleI, r.ParticleJ), 18);
  EXPECT_DOUBLE_EQ(r.Ratio, 2.0);
  EXPECT_GT(r.DuplicatedPoints + r.InsertedPoints, 0);
  EXPECT_FALSE(timeline.RecordCells().empty());
}

TEST(TearTimeline, TornStaysTornWhenTheParticlesComeBack)
{
  const Bar bar;
  mgm::TearTimeline timeline;
  bar.Reset(timeline);
  // out to 2.5 at t = 3, then back to rest at t = 6
  auto outAndBack = [](int p, double t) { return PullRightHalf(p, t <= 3 ? t : 6 - t); };
  for (int index = 0; index <= 6; ++index)
  {
    Step s = MakeStep(bar, index, outAndBack);
    timeline.Advance(index, mgm::TearParameters(), s.Frame);
    EXPECT_EQ(Fragments(timeline.Torn()), index < 2 ? 1 : 2) << "t = " << index;
    ExpectEveryPointFollowsItsParticle(timeline, bar, s.Particles);
  }
  EXPECT_EQ(timeline.Records().size(), 1u);
}

TEST(TearTimeline, CheckpointsReplayTheVerySameSteps)
{
  const Bar bar;
  const int steps = 20;
  // pull every half apart in turn, slowly: tears at several steps
  auto staggered = [](int p, double t) { return 0.12 * t * p; };
  mgm::TearParameters parameters;
  parameters.ElongationThreshold = 1.4;
  parameters.MaximumTearsPerStep = 1;
  mgm::TearTimeline straight, replayed;
  bar.Reset(straight);
  bar.Reset(replayed);
  std::vector<std::vector<double>> positions;
  for (int index = 0; index < steps; ++index)
  {
    Step s = MakeStep(bar, 0.5 * index, staggered);
    straight.Advance(index, parameters, s.Frame);
    positions.push_back(straight.Positions());
    replayed.Advance(index, parameters, s.Frame);
    replayed.KeepCheckpoint(steps);
  }
  ASSERT_GE(straight.Records().size(), 3u) << "the scene should tear at several steps";
  for (int back : { 13, 7, 2 })
  {
    ASSERT_TRUE(replayed.RestoreCheckpoint(back)) << "a checkpoint at or before " << back;
    EXPECT_LE(replayed.LastIndex(), back);
    EXPECT_EQ(replayed.Positions(), positions[replayed.LastIndex()]);
    for (int index = replayed.LastIndex() + 1; index < steps; ++index)
    {
      Step s = MakeStep(bar, 0.5 * index, staggered);
      replayed.Advance(index, parameters, s.Frame);
      replayed.KeepCheckpoint(steps);
      EXPECT_EQ(replayed.Positions(), positions[index])
        << "step " << index << " after going back to " << back;
    }
    ASSERT_EQ(replayed.Records().size(), straight.Records().size());
    for (std::size_t k = 0; k < straight.Records().size(); ++k)
    {
      EXPECT_EQ(replayed.Records()[k].Time, straight.Records()[k].Time);
      EXPECT_EQ(replayed.Records()[k].ParticleI, straight.Records()[k].ParticleI);
      EXPECT_EQ(replayed.Records()[k].ParticleJ, straight.Records()[k].ParticleJ);
    }
    EXPECT_EQ(replayed.RecordCells(), straight.RecordCells());
  }
  replayed.Forget();
  EXPECT_EQ(replayed.LastIndex(), -1);
  EXPECT_FALSE(replayed.RestoreCheckpoint(steps - 1)) << "Forget drops the checkpoints";
}

TEST(TearTimeline, BrokenLinksTearAndBadOnesAreRefused)
{
  const Bar bar;
  mgm::TearTimeline timeline;
  bar.Reset(timeline);
  mgm::TearParameters parameters;
  parameters.ParticleEvents = false;
  // particles 1 and 2 (ids 12, 14) broken at t = 1; a link to id 99, which is no particle
  const std::vector<double> links = { 12, 14, 1.0, 10, 99, 0.0 };
  for (int index = 0; index <= 2; ++index)
  {
    Step s = MakeStep(bar, index, [](int, double) { return 0.0; });
    s.Frame.BrokenLinks = links.data();
    s.Frame.NumberOfBrokenLinks = 2;
    const std::vector<std::string> warnings = timeline.Advance(index, parameters, s.Frame);
    ASSERT_EQ(warnings.size(), index == 0 ? 1u : 0u) << "said once";
    if (index == 0)
    {
      EXPECT_NE(warnings[0].find("99"), std::string::npos) << warnings[0];
    }
    EXPECT_EQ(timeline.Records().size(), index < 1 ? 0u : 1u);
  }
  EXPECT_EQ(timeline.Records().front().Kind, mgm::EventKind::BrokenLink);
  EXPECT_EQ(timeline.Records().front().Time, 1.0);
  EXPECT_EQ(Fragments(timeline.Torn()), 2);

  for (const std::vector<double>& bad : { std::vector<double>{ 12, 12, 0 },
         std::vector<double>{ std::nan(""), 14, 0 },
         std::vector<double>{ 12, -3, 0 },
         std::vector<double>{ 12, 14, std::nan("") } })
  {
    Step s = MakeStep(bar, 3, [](int, double) { return 0.0; });
    s.Frame.BrokenLinks = bad.data();
    s.Frame.NumberOfBrokenLinks = 1;
    EXPECT_THROW(timeline.Advance(3, parameters, s.Frame), mgm::Error);
  }
}

TEST(TearTimeline, WithoutPartialCracksALinkWaitsUntilItsPieceBreaksOff)
{
  // links along the row and one bypass 1-4; 2-3 breaks at t = 1, the bypass at t = 2:
  // with partial cracks the event tears at t = 1, without only at t = 2, when the
  // particles fall in two pieces, and then between the pieces: the bar in two
  for (bool partial : { true, false })
  {
    const Bar bar;
    mgm::TearTimeline timeline;
    bar.Reset(timeline);
    mgm::TearParameters parameters;
    parameters.ParticleEvents = false;
    parameters.PartialCracks = partial;
    const std::vector<double> links = { 14, 16, 1.0, 12, 18, 2.0 };
    for (int index = 0; index <= 3; ++index)
    {
      Step s = MakeStep(bar, index, [](int, double) { return 0.0; });
      s.Frame.BrokenLinks = links.data();
      s.Frame.NumberOfBrokenLinks = index >= 2 ? 2 : index >= 1 ? 1 : 0;
      for (std::int64_t p = 0; p + 1 < Nx; ++p)
        if (p != 2)
          s.Frame.IntactLinks.push_back({ p, p + 1, 1.0 });
      if (index < 2)
        s.Frame.IntactLinks.push_back({ 1, 4, 3.0 });
      timeline.Advance(index, parameters, s.Frame);
      const std::int64_t fragments = Fragments(timeline.Torn());
      if (index == 1 && !partial)
        EXPECT_EQ(fragments, 1) << "waits while 1-4 holds";
      if (index >= 2 && !partial)
        EXPECT_EQ(fragments, 2) << "t = " << index;
    }
    ASSERT_FALSE(timeline.Records().empty());
    EXPECT_EQ(timeline.Records().front().Time, partial ? 1.0 : 2.0);
  }
}

TEST(TearTimeline, AtMostSoManyTearsPerStepTheOthersWait)
{
  const Bar bar;
  mgm::TearTimeline timeline;
  bar.Reset(timeline);
  mgm::TearParameters parameters;
  parameters.MaximumTearsPerStep = 2;
  // every neighbour pair 3 times as long from t = 1 on: 7 events at once
  auto stretch = [](int p, double t) { return t > 0 ? 2.0 * p : 0.0; };
  std::size_t before = 0;
  for (int index = 0; index <= 5; ++index)
  {
    Step s = MakeStep(bar, index, stretch);
    const std::vector<std::string> warnings = timeline.Advance(index, parameters, s.Frame);
    const std::size_t torn = timeline.Records().size() - before;
    before = timeline.Records().size();
    EXPECT_LE(torn, 2u) << "t = " << index;
    if (index == 1)
    {
      ASSERT_EQ(warnings.size(), 1u);
      EXPECT_NE(warnings[0].find("MaximumTearsPerStep = 2"), std::string::npos) << warnings[0];
    }
    ExpectEveryPointFollowsItsParticle(timeline, bar, s.Particles);
  }
  EXPECT_EQ(timeline.Records().size(), 7u) << "every pair tore in the end";
  EXPECT_EQ(Fragments(timeline.Torn()), 8);
}
