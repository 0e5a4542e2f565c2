// SPDX-License-Identifier: GPL-3.0-or-later
// Kernels are open (vtkMGMKernel): a kernel defined here, outside the module, works in the
// weighted mean and in RBFs, and the tear rebuilds its motion with it.
// - A custom copy of the gaussian gives, bit for bit, what the built-in gaussian gives,
//   through the motion map and through the tear.
// - A custom Wendland kernel moves every vertex where the weighted mean of eq. 4-5,
//   computed here from the association and the particles, puts it.
// - A custom kernel that does not say it decreases is refused by the weighted mean, by name.
// Usage: TestCustomKernel <beam.vtu>
#include "vtkMGMFilter.h"
#include "vtkMGMFlood.h"
#include "vtkMGMGaussianKernel.h"
#include "vtkMGMKernel.h"
#include "vtkMGMMassInteractionSource.h"
#include "vtkMGMMotionMap.h"
#include "vtkMGMTear.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>

namespace
{
/// exp(-(e r)^2), written as the core writes it, but as a custom kernel.
class GaussianCopyKernel : public vtkMGMKernel
{
public:
  static GaussianCopyKernel* New();
  vtkTypeMacro(GaussianCopyKernel, vtkMGMKernel);
  double EvaluateFunction(double r) const override
  {
    const double s = (this->ShapeParameter * r) * (this->ShapeParameter * r);
    return std::exp(-s);
  }
  bool IsDecreasing() const override { return true; }
};
vtkStandardNewMacro(GaussianCopyKernel);

/// Wendland's C2 function (1 - e r)^4 (4 e r + 1) for e r < 1, else 0: compact support.
class WendlandKernel : public vtkMGMKernel
{
public:
  static WendlandKernel* New();
  vtkTypeMacro(WendlandKernel, vtkMGMKernel);
  double EvaluateFunction(double r) const override
  {
    const double q = this->ShapeParameter * r;
    return q < 1.0 ? std::pow(1.0 - q, 4) * (4.0 * q + 1.0) : 0.0;
  }
  bool IsDecreasing() const override { return true; }
};
vtkStandardNewMacro(WendlandKernel);

/// A bump that does not say whether it decreases.
class BumpKernel : public vtkMGMKernel
{
public:
  static BumpKernel* New();
  vtkTypeMacro(BumpKernel, vtkMGMKernel);
  double EvaluateFunction(double r) const override { return 1.0 / (1.0 + r * r); }
};
vtkStandardNewMacro(BumpKernel);

class ErrorText : public vtkCommand
{
public:
  static ErrorText* New() { return new ErrorText; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += static_cast<const char*>(data);
  }
  std::string Text;
};

int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "TestCustomKernel: " << what << std::endl;
    ++failures;
  }
}

/// The chain on the beam, driven by the mass source pulling it apart.
struct Chain
{
  vtkNew<vtkXMLUnstructuredGridReader> Mesh;
  vtkNew<vtkMGMMassInteractionSource> Particles;
  vtkNew<vtkMGMFlood> Flood;
  vtkNew<vtkMGMFilter> Filter;
  vtkNew<vtkMGMMotionMap> Motion;
  vtkNew<vtkMGMTear> Tear;
  Chain(const char* beam, vtkMGMKernel* kernel, int method)
  {
    this->Mesh->SetFileName(beam);
    this->Particles->SetScenarioToPullApart();
    this->Particles->SetInputConnection(this->Mesh->GetOutputPort());
    this->Particles->SetLatticeSpacing(1.0);
    this->Particles->SetNumberOfOutputs(8);
    this->Flood->SetInputConnection(this->Mesh->GetOutputPort());
    this->Flood->SetSourceConnection(this->Particles->GetOutputPort());
    this->Flood->SetMaximumNumberOfParticles(6);
    this->Filter->SetInputConnection(this->Flood->GetOutputPort());
    this->Filter->SetSourceConnection(this->Particles->GetOutputPort());
    this->Filter->SetModeToCount();
    this->Filter->SetCount(6);
    this->Motion->SetInputConnection(this->Filter->GetOutputPort());
    this->Motion->SetSourceConnection(this->Particles->GetOutputPort());
    this->Motion->SetMethod(method);
    this->Motion->SetKernel(kernel);
    this->Tear->SetInputConnection(this->Motion->GetOutputPort());
    this->Tear->SetSourceConnection(this->Particles->GetOutputPort());
    this->Tear->SetElongationThreshold(1.3);
  }
  double LastTime()
  {
    this->Particles->UpdateInformation();
    vtkInformation* info = this->Particles->GetOutputInformation(0);
    return info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
      [info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) - 1];
  }
};

bool SamePoints(vtkPointSet* a, vtkPointSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPoints() == 0)
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      return false;
    }
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestCustomKernel <beam.vtu>" << std::endl;
    return EXIT_FAILURE;
  }
  // 1. a custom copy of the gaussian is the gaussian, in both methods and through the tear
  for (int method : { vtkMGMMotionMap::WEIGHTED_MEAN, vtkMGMMotionMap::RBF })
  {
    vtkNew<vtkMGMGaussianKernel> builtIn;
    vtkNew<GaussianCopyKernel> copy;
    builtIn->SetShapeParameter(0.7);
    copy->SetShapeParameter(0.7);
    Chain a(argv[1], builtIn, method), b(argv[1], copy, method);
    const double t = a.LastTime();
    a.Tear->UpdateTimeStep(t);
    b.Tear->UpdateTimeStep(t);
    const std::string name = method == vtkMGMMotionMap::RBF ? "RBF" : "weighted mean";
    Check(SamePoints(a.Motion->GetOutput(), b.Motion->GetOutput()),
      name + ": the custom gaussian does not move the mesh as the built-in one");
    Check(SamePoints(a.Tear->GetOutput(), b.Tear->GetOutput()),
      name + ": the torn mesh differs with the custom gaussian");
    vtkDataArray* events = b.Tear->GetOutput()->GetFieldData()->GetArray("MGM_TearEvents");
    Check(events && events->GetNumberOfTuples() > 0, name + ": the pulled beam did not tear");
  }

  // 2. Wendland's kernel: eq. 4-5 computed here
  vtkNew<WendlandKernel> wendland;
  wendland->SetShapeParameter(0.4); // support 2.5
  Chain w(argv[1], wendland, vtkMGMMotionMap::WEIGHTED_MEAN);
  const double t = w.LastTime();
  w.Motion->UpdateTimeStep(t);
  vtkUnstructuredGrid* moved = w.Motion->GetOutput();
  vtkUnstructuredGrid* rest = w.Filter->GetOutput();
  w.Particles->UpdateTimeStep(0.0);
  vtkNew<vtkPolyData> restParticles;
  restParticles->DeepCopy(w.Particles->GetOutput());
  w.Particles->UpdateTimeStep(t);
  vtkPolyData* now = w.Particles->GetOutput();
  std::map<vtkIdType, vtkIdType> indexOf; // ParticleId -> index
  vtkDataArray* particleIds = restParticles->GetPointData()->GetArray("ParticleId");
  for (vtkIdType i = 0; i < particleIds->GetNumberOfTuples(); ++i)
  {
    indexOf[static_cast<vtkIdType>(particleIds->GetTuple1(i))] = i;
  }
  vtkDataArray* association = rest->GetPointData()->GetArray("MGM_ParticleIds");
  double largest = 0.0;
  for (vtkIdType v = 0; v < rest->GetNumberOfPoints(); ++v)
  {
    double x[3], expected[3], total = 0.0, sum[3] = { 0, 0, 0 };
    rest->GetPoint(v, x);
    for (int k = 0; k < association->GetNumberOfComponents(); ++k)
    {
      const auto id = static_cast<vtkIdType>(association->GetComponent(v, k));
      if (id < 0)
      {
        continue;
      }
      double p0[3], p1[3];
      restParticles->GetPoint(indexOf[id], p0);
      now->GetPoint(indexOf[id], p1);
      const double r = std::sqrt(vtkMath::Distance2BetweenPoints(x, p0));
      const double phi = wendland->EvaluateFunction(r);
      total += phi;
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += phi * (p1[c] - p0[c]);
      }
    }
    if (total == 0.0)
    {
      continue; // the fallback to the mean (counted by the motion map)
    }
    double y[3];
    moved->GetPoint(v, y);
    for (int c = 0; c < 3; ++c)
    {
      expected[c] = x[c] + sum[c] / total;
      largest = std::max(largest, std::abs(y[c] - expected[c]));
    }
  }
  Check(largest < 1e-12, "Wendland weighted mean off by " + std::to_string(largest));

  // 3. a custom kernel that does not say it decreases: the weighted mean refuses it by name
  vtkNew<BumpKernel> bump;
  Chain r(argv[1], bump, vtkMGMMotionMap::WEIGHTED_MEAN);
  vtkNew<ErrorText> errors;
  r.Motion->AddObserver(vtkCommand::ErrorEvent, errors);
  r.Motion->UpdateTimeStep(0.0);
  Check(errors->Text.find("BumpKernel") != std::string::npos,
    "the refusal does not name the kernel: " + errors->Text);
  r.Motion->SetMethodToRBF();
  errors->Text.clear();
  r.Motion->UpdateTimeStep(0.0);
  Check(errors->Text.empty(), "RBF refused a custom kernel: " + errors->Text);

  if (failures == 0)
  {
    std::cout << "TestCustomKernel: passed (Wendland within " << largest << ")" << std::endl;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
