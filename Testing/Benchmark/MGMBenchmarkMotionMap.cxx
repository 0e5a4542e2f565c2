// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the motion mapping (paper 4.2), per frame, medians of the frames:
//   - 1M vertices, K = 4, WeightedMean (gaussian): time, bytes moved, the machine's copy
//     bandwidth; vtkPointInterpolator (gaussian kernel, 4 closest) computing the same
//     displacements, ratio and largest difference;
//   - a global thin-plate RBF (affine term) on 100k vertices and 30 particles against
//     vtkThinPlateSplineTransform (R2LogR basis), ratio and largest difference;
//   - RBF (gaussian) and ShapeMatching (rigid, linear) on 100k vertices in 1000 clusters.
// Usage: MGMBenchmarkMotionMap [--quick]
#include "MGMBenchmarkMeshes.h"
#include "MGMGeometricFlood.h"
#include "MGMInterpolation.h"
#include "MGMFilter.h"
#include "MGMShapeMatching.h"

#include "vtkDoubleArray.h"
#include "vtkGaussianKernel.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointInterpolator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkThinPlateSplineTransform.h"

#include <omp.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>

using namespace mgm;
using namespace mgm::benchmark;

namespace
{
std::vector<double> Random(std::size_t n, unsigned seed, double scale)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, scale);
  std::vector<double> v(3 * n);
  for (double& x : v)
    x = u(rng);
  return v;
}

vtkNew<vtkPolyData> PointSet(const std::vector<double>& xyz)
{
  vtkNew<vtkDoubleArray> a;
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), a->GetPointer(0));
  vtkNew<vtkPoints> p;
  p->SetData(a);
  vtkNew<vtkPolyData> set;
  set->SetPoints(p);
  return set;
}

double MaxDifference(const double* a, const double* b, std::size_t n)
{
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

/// Frames of particle motion: rest + a smooth random displacement per frame.
std::vector<std::vector<double>> Frames(const std::vector<double>& rest, int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.05);
  std::vector<std::vector<double>> frames(count, rest);
  for (auto& f : frames)
    for (double& x : f)
      x += n(rng);
  return frames;
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int frames = quick ? 3 : 11;
  std::printf("MGMBenchmarkMotionMap: %u cores, %d OpenMP threads; medians of %d frames\n",
    std::thread::hardware_concurrency(),
    omp_get_max_threads(),
    frames);

  // 1. 1M vertices, K = 4, weighted mean, against vtkPointInterpolator.
  {
    const std::size_t n = quick ? 100000 : 1000000, p = 1000;
    const auto nodes = Random(n, 1, 10.0), rest = Random(p, 2, 10.0);
    const auto motion = Frames(rest, frames, 3);
    std::vector<std::int64_t> ids(n * 4);
    std::vector<double> distances(n * 4);
    FloodParameters flood;
    flood.MaximumNumberOfParticles = 4;
    GeometricFlood(nodes.data(), n, rest.data(), p, flood, ids.data(), distances.data());
    const double shape = 0.8;
    const Kernel gaussian{ KernelType::Gaussian, shape };
    const LinearMapping mapping =
      WeightedMeanMapping({ ids.data(), n, 4 }, nodes.data(), rest.data(), gaussian);
    std::vector<double> moved(3 * n), displacement(3 * n);
    int f = 0;
    const double ours = MedianSeconds(frames,
      [&]
      {
        ApplyLinearMapping(mapping,
          nodes.data(),
          n,
          rest.data(),
          motion[f++ % frames].data(),
          moved.data(),
          displacement.data());
      });
    // memory traffic per vertex: reads of the rest point, 4 ids and 4 coefficients; writes of
    // the moved point and the displacement, each write also reading its line first
    const double bytes = n * (24.0 + 4 * 8.0 + 4 * 8.0 + 2 * (24.0 + 24.0));
    std::vector<char> a(256u << 20, 1), b(256u << 20);
    const double copy = MedianSeconds(5, [&] { // on every thread, as the mapping runs
#pragma omp parallel
      {
        const std::size_t chunk = a.size() / omp_get_num_threads(),
                          begin = chunk * omp_get_thread_num();
        std::memcpy(b.data() + begin, a.data() + begin, chunk);
      }
    });
    const double bandwidth = 3.0 * a.size() / copy; // read, and write (with its read for ownership)
    std::printf("%zu vertices, %zu particles, K = 4, WeightedMean (gaussian):\n", n, p);
    std::printf("  MGM                   %8.2f ms per frame (target <= 10 ms), %.0f MB moved: %.1f "
                "GB/s, %.0f %% of "
                "the copy bandwidth (%.1f GB/s)\n",
      1e3 * ours,
      bytes / 1e6,
      bytes / ours / 1e9,
      100.0 * bytes / ours / bandwidth,
      bandwidth / 1e9);

    // vtkPointInterpolator: the same normalised gaussian weights of the 4 closest particles.
    auto source = PointSet(rest);
    vtkNew<vtkDoubleArray> particleDisplacement;
    particleDisplacement->SetName("D");
    particleDisplacement->SetNumberOfComponents(3);
    particleDisplacement->SetNumberOfTuples(static_cast<vtkIdType>(p));
    source->GetPointData()->AddArray(particleDisplacement);
    auto targets = PointSet(nodes);
    vtkNew<vtkGaussianKernel> kernel;
    kernel->SetKernelFootprintToNClosest();
    kernel->SetNumberOfPoints(4);
    kernel->SetSharpness(2.0); // exp(-(s r / R)^2) = exp(-(e r)^2) with R = s / e (s is at least 1)
    kernel->SetRadius(2.0 / shape);
    kernel->NormalizeWeightsOn();
    vtkNew<vtkStaticPointLocator> locator;
    vtkNew<vtkPointInterpolator> interpolator;
    interpolator->SetInputData(targets);
    interpolator->SetSourceData(source);
    interpolator->SetKernel(kernel);
    interpolator->SetLocator(locator);
    f = 0;
    const double theirs = MedianSeconds(frames,
      [&]
      {
        const auto& current = motion[f++ % frames];
        for (std::size_t i = 0; i < 3 * p; ++i)
          particleDisplacement->SetValue(static_cast<vtkIdType>(i), current[i] - rest[i]);
        particleDisplacement->Modified();
        interpolator->Update();
      });
    ApplyLinearMapping(mapping,
      nodes.data(),
      n,
      rest.data(),
      motion[(f - 1) % frames].data(),
      moved.data(),
      displacement.data());
    auto* theirDisplacement =
      vtkDoubleArray::SafeDownCast(interpolator->GetOutput()->GetPointData()->GetArray("D"));
    std::printf(
      "  vtkPointInterpolator  %8.2f ms per frame: MGM is %.1f x faster, largest difference %.2g\n",
      1e3 * theirs,
      theirs / ours,
      MaxDifference(displacement.data(), theirDisplacement->GetPointer(0), 3 * n));
  }

  // 2. A global thin-plate RBF against vtkThinPlateSplineTransform.
  {
    const std::size_t n = quick ? 20000 : 100000, p = 30;
    const auto nodes = Random(n, 4, 10.0), rest = Random(p, 5, 10.0);
    const auto motion = Frames(rest, frames, 6);
    std::vector<std::int64_t> ids(n * p), clusters(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < p; ++j)
        ids[i * p + j] = static_cast<std::int64_t>(j);
    const Kernel thinPlate{ KernelType::ThinPlateSpline, 1.0 };
    LinearMapping mapping;
    const double setup = MedianSeconds(1,
      [&]
      {
        mapping = RBFMapping({ ids.data(), n, static_cast<int>(p) },
          clusters.data(),
          nodes.data(),
          rest.data(),
          thinPlate,
          true);
      });
    std::vector<double> moved(3 * n);
    int f = 0;
    const double ours = MedianSeconds(frames,
      [&]
      {
        ApplyLinearMapping(mapping,
          nodes.data(),
          n,
          rest.data(),
          motion[f++ % frames].data(),
          moved.data(),
          nullptr);
      });
    vtkNew<vtkPoints> sourceLandmarks, targetLandmarks, in, out;
    for (std::size_t j = 0; j < p; ++j)
    {
      sourceLandmarks->InsertNextPoint(&rest[3 * j]);
      targetLandmarks->InsertNextPoint(&rest[3 * j]);
    }
    in->SetDataTypeToDouble();
    for (std::size_t i = 0; i < n; ++i)
      in->InsertNextPoint(&nodes[3 * i]);
    vtkNew<vtkThinPlateSplineTransform> tps;
    tps->SetBasisToR2LogR();
    tps->SetSourceLandmarks(sourceLandmarks);
    tps->SetTargetLandmarks(targetLandmarks);
    f = 0;
    const double theirs = MedianSeconds(frames,
      [&]
      {
        const auto& current = motion[f++ % frames];
        for (std::size_t j = 0; j < p; ++j)
          targetLandmarks->SetPoint(static_cast<vtkIdType>(j), &current[3 * j]);
        targetLandmarks->Modified();
        out->Reset();
        out->SetDataTypeToDouble();
        tps->TransformPoints(in, out);
      });
    ApplyLinearMapping(mapping,
      nodes.data(),
      n,
      rest.data(),
      motion[(f - 1) % frames].data(),
      moved.data(),
      nullptr);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      double x[3];
      out->GetPoint(static_cast<vtkIdType>(i), x);
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(x[c] - moved[3 * i + c]));
    }
    std::printf("%zu vertices, %zu particles, global thin-plate RBF with its affine term:\n", n, p);
    std::printf("  MGM                          %8.2f ms per frame (%.0f ms once at rest)\n",
      1e3 * ours,
      1e3 * setup);
    std::printf("  vtkThinPlateSplineTransform  %8.2f ms per frame: MGM is %.1f x faster, largest "
                "difference %.2g\n",
      1e3 * theirs,
      theirs / ours,
      worst);
  }

  // 3. RBF and shape matching on 100k vertices in 1000 clusters of 8 particles.
  {
    const std::size_t n = quick ? 20000 : 100000, p = 2000, centres = 1000;
    const auto nodes = Random(n, 7, 10.0), rest = Random(p, 8, 10.0),
               centre = Random(centres, 9, 10.0);
    const auto motion = Frames(rest, frames, 10);
    // each vertex takes the particle set (8 nearest particles) of its nearest centre
    std::vector<std::int64_t> centreIds(centres * 8), nearestCentre(n);
    std::vector<double> unused(std::max(centres * 8, n));
    FloodParameters eight, one;
    eight.MaximumNumberOfParticles = 8;
    one.MaximumNumberOfParticles = 1;
    GeometricFlood(centre.data(), centres, rest.data(), p, eight, centreIds.data(), unused.data());
    GeometricFlood(
      nodes.data(), n, centre.data(), centres, one, nearestCentre.data(), unused.data());
    std::vector<std::int64_t> ids(n * 8), clusters(n);
    for (std::size_t i = 0; i < n; ++i)
      std::copy_n(&centreIds[8 * nearestCentre[i]], 8, &ids[8 * i]);
    const std::int64_t count = LabelClusters(ids.data(), n, 8, clusters.data());
    const Association association{ ids.data(), n, 8 };
    const Kernel gaussian{ KernelType::Gaussian, 0.5 };
    LinearMapping mapping;
    const double setup = MedianSeconds(1,
      [&] {
        mapping =
          RBFMapping(association, clusters.data(), nodes.data(), rest.data(), gaussian, true);
      });
    std::vector<double> moved(3 * n);
    int f = 0;
    const double rbf = MedianSeconds(frames,
      [&]
      {
        ApplyLinearMapping(mapping,
          nodes.data(),
          n,
          rest.data(),
          motion[f++ % frames].data(),
          moved.data(),
          nullptr);
      });
    std::printf(
      "%zu vertices in %lld clusters of 8 particles:\n", n, static_cast<long long>(count));
    std::printf("  RBF (gaussian, affine)       %8.2f ms per frame (%.0f ms once at rest)\n",
      1e3 * rbf,
      1e3 * setup);
    for (auto mode : { ShapeMatchingMode::Rigid, ShapeMatchingMode::Linear })
    {
      ShapeMatching matching(
        association, clusters.data(), nodes.data(), rest.data(), p, nullptr, mode, 0.5);
      f = 0;
      const double t = MedianSeconds(frames,
        [&] { matching.Apply(nodes.data(), motion[f++ % frames].data(), moved.data(), nullptr); });
      std::printf("  ShapeMatching (%s)       %8.2f ms per frame\n",
        mode == ShapeMatchingMode::Rigid ? "rigid " : "linear",
        1e3 * t);
    }
  }
  return 0;
}
