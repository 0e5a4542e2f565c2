// SPDX-License-Identifier: GPL-3.0-or-later
// The stage contract (vtkMGMStage) from C++: a stage of another library, derived from it,
// gets the two ports, the time rules and the error path. A rest stage's output carries
// no time and it receives the particles at their first step; a temporal stage reports the
// particles' time steps. Whatever the stage throws (mgm::Error, std::bad_alloc, another
// std::exception) becomes one error message naming the stage, a failed update and an
// empty output; the next update that does not throw works again.
#include "MGMError.h"
#include "vtkMGMMassInteractionSource.h"
#include "vtkMGMStage.h"

#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTetra.h"
#include "vtkTrivialProducer.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

namespace
{
/// A stage that copies its input, records the particles' time, or throws on request.
class EchoStage : public vtkMGMStage
{
public:
  static EchoStage* New();
  vtkTypeMacro(EchoStage, vtkMGMStage);
  int Throw = 0; ///< 0: none, 1: mgm::Error, 2: std::bad_alloc, 3: std::runtime_error
  double ParticlesTime = -1.0;
  double Wanted = 0.0;
  bool Temporal = false;
  static EchoStage* Make(const char* name, TimeRole role)
  {
    auto* stage = new EchoStage(name, role);
    stage->InitializeObjectBase();
    return stage;
  }

protected:
  EchoStage(const char* name = "Echo Stage", TimeRole role = REST)
    : vtkMGMStage(name, role)
  {
  }
  int RequestUpdateExtent(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      // a temporal stage asks for the time asked of it
      this->Wanted = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      this->Temporal = true;
      inputVector[1]->GetInformationObject(0)->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Wanted);
    }
    return 1;
  }
  int Execute(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    int result = 0;
    if (this->Temporal && !this->InputsArrived(request, inputVector, this->Wanted, false, result))
    {
      return result; // the shared source gave the rest stage's time: one more pass
    }
    switch (this->Throw)
    {
      case 1:
        throw mgm::Error("the particles are in a bad mood; cheer them up.");
      case 2:
        throw std::bad_alloc();
      case 3:
        throw std::runtime_error("something else");
      default:
        break;
    }
    vtkPointSet* particles = vtkPointSet::GetData(inputVector[1], 0);
    this->ParticlesTime = particles->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
    vtkUnstructuredGrid::GetData(outputVector, 0)
      ->ShallowCopy(vtkUnstructuredGrid::GetData(inputVector[0], 0));
    return 1;
  }
};
vtkStandardNewMacro(EchoStage);

class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last = static_cast<const char*>(data);
  }
  int Count = 0;
  std::string Last;
};

int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "TestMGMStage: " << what << std::endl;
    ++failures;
  }
}
} // namespace

int main()
{
  vtkNew<vtkUnstructuredGrid> tetra;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  tetra->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  tetra->InsertNextCell(VTK_TETRA, 4, ids);
  vtkNew<vtkTrivialProducer> mesh;
  mesh->SetOutput(tetra);
  vtkNew<vtkMGMMassInteractionSource> particles; // temporal: 4 frames from t = 0
  particles->SetScenarioToDrop();
  particles->SetLatticeSpacing(0.5);
  particles->SetNumberOfOutputs(4);
  particles->UpdateInformation();
  const double* steps =
    particles->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double first = steps[0], last = steps[3];

  vtkSmartPointer<EchoStage> rest =
    vtkSmartPointer<EchoStage>::Take(EchoStage::Make("Echo Rest", EchoStage::REST));
  rest->SetInputConnection(mesh->GetOutputPort());
  rest->SetSourceConnection(particles->GetOutputPort());
  vtkSmartPointer<EchoStage> temporal =
    vtkSmartPointer<EchoStage>::Take(EchoStage::Make("Echo Temporal", EchoStage::TEMPORAL));
  temporal->SetInputConnection(rest->GetOutputPort());
  temporal->SetSourceConnection(particles->GetOutputPort());

  temporal->UpdateTimeStep(last);
  Check(!rest->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "a rest stage's output carries time steps");
  Check(rest->ParticlesTime == first, "the rest stage did not get the first time step");
  Check(
    temporal->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 4,
    "the temporal stage does not report the particles' time steps");
  Check(temporal->ParticlesTime == last,
    "the temporal stage got the particles at " + std::to_string(temporal->ParticlesTime) + ", not " + std::to_string(last));
  Check(temporal->GetOutput()->GetNumberOfCells() == 1, "the chain lost the mesh");

  vtkNew<ErrorCounter> errors;
  rest->AddObserver(vtkCommand::ErrorEvent, errors);
  temporal->AddObserver(vtkCommand::ErrorEvent, errors);
  const char* expected[] = { "",
    "Echo Rest: the particles are in a bad mood; cheer them up.",
    "Echo Rest: out of memory",
    "Echo Rest: unexpected failure: something else" };
  for (int kind = 1; kind <= 3; ++kind)
  {
    rest->Throw = kind;
    rest->Modified();
    const int before = errors->Count;
    const int ok = temporal->GetExecutive()->Update();
    Check(!ok, "a stage that threw reported success (kind " + std::to_string(kind) + ")");
    Check(errors->Count == before + 1, "not one error message (kind " + std::to_string(kind) + ")");
    Check(errors->Last.find(expected[kind]) != std::string::npos,
      "the message does not say what happened: " + errors->Last);
    Check(rest->GetOutput()->GetNumberOfPoints() == 0, "a failed stage left an output");
    rest->Throw = 0;
    rest->Modified();
    Check(temporal->GetExecutive()->Update() && temporal->GetOutput()->GetNumberOfCells() == 1,
      "the update after a failure does not work (kind " + std::to_string(kind) + ")");
  }
  if (failures == 0)
  {
    std::cout << "TestMGMStage: passed" << std::endl;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
