// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMParticleWriter.h"

#include "MGMMotionCSV.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMGMParticleWriter);

vtkMGMParticleWriter::vtkMGMParticleWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

vtkMGMParticleWriter::~vtkMGMParticleWriter()
{
  this->SetFileName(nullptr);
}

int vtkMGMParticleWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

namespace
{
/// Write the frames to `name` (.csv, or .pvd and its .vtp files); empty, or what failed.
std::string WriteFiles(const std::string& name,
  const std::vector<double>& times,
  const std::vector<mgm::MotionFrame>& frames,
  const std::vector<vtkSmartPointer<vtkPolyData>>& copies)
{
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0)
  {
    std::ofstream out(name);
    mgm::WriteMotionCSV(out, frames);
    return out ? std::string() : "could not write '" + name + "'; check the folder and the disk.";
  }
  const std::size_t slash = name.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "" : name.substr(0, slash + 1);
  const std::string stem = name.substr(directory.size(), name.size() - directory.size() - 4);
  std::ofstream collection(name);
  collection
    << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t f = 0; f < copies.size(); ++f)
  {
    char file[64];
    std::snprintf(file, sizeof file, "_%04zu.vtp", f);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName((directory + stem + file).c_str());
    writer->SetInputData(copies[f]);
    writer->SetDataModeToAppended();
    if (!writer->Write())
    {
      return "could not write '" + directory + stem + file + "'.";
    }
    char time[64];
    std::snprintf(time, sizeof time, "%.17g", times[f]);
    collection << "    <DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << stem + file
               << "\"/>\n";
  }
  collection << "  </Collection>\n</VTKFile>\n";
  return collection ? std::string() : "could not write '" + name + "'.";
}
} // namespace

int vtkMGMParticleWriter::Write()
{
  const std::string name = this->FileName ? this->FileName : "";
  const auto ends = [&](const char* suffix)
  {
    const std::string s(suffix);
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (!ends(".csv") && !ends(".pvd"))
  {
    vtkErrorMacro("MGM Particle Writer: FileName '" << name << "' must end in .csv or .pvd.");
    return 0;
  }
  vtkAlgorithmOutput* connection =
    this->GetNumberOfInputConnections(0) ? this->GetInputConnection(0, 0) : nullptr;
  if (!connection)
  {
    vtkErrorMacro("MGM Particle Writer: no input; connect a particle source.");
    return 0;
  }
  vtkAlgorithm* source = connection->GetProducer();
  const int port = connection->GetIndex();
  source->UpdateInformation();
  vtkInformation* info = source->GetOutputInformation(port);
  std::vector<double> times;
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    times.assign(steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  const bool temporal = !times.empty();
  if (!temporal)
  {
    times.push_back(0.0);
  }

  std::vector<mgm::MotionFrame> frames;
  std::vector<vtkSmartPointer<vtkPolyData>> copies;
  for (double t : times)
  {
    if (temporal)
    {
      source->UpdateTimeStep(t);
    }
    else
    {
      source->Update(port);
    }
    auto* data = vtkPointSet::SafeDownCast(source->GetOutputDataObject(port));
    mgm::vtk::Particles particles;
    const std::string problem = mgm::vtk::ExtractParticles(data, "particles", particles);
    if (!problem.empty())
    {
      vtkErrorMacro("MGM Particle Writer at time " << t << ": " << problem);
      return 0;
    }
    mgm::MotionFrame frame;
    frame.Time = t;
    frame.Ids = particles.Ids;
    frame.Points = particles.Points;
    frames.push_back(std::move(frame));
    if (ends(".pvd"))
    {
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->SetPoints(data->GetPoints());
      copy->GetPointData()->ShallowCopy(data->GetPointData());
      vtkNew<vtkCellArray> vertices;
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        vertices->InsertNextCell(1, &i);
      }
      copy->SetVerts(vertices);
      vtkNew<vtkPolyData> deep;
      deep->DeepCopy(copy);
      copies.push_back(deep.GetPointer());
    }
  }

  // the motion is the same on every process: the first writes it, the others take its word
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() < 2)
  {
    controller = nullptr;
  }
  bool aborted = false;
  std::string problem;
  try
  {
    problem = mgm::vtk::OnFirstForAll(
      controller, [&](bool&) { return WriteFiles(name, times, frames, copies); }, [] {}, aborted);
  }
  catch (const mgm::vtk::PiecesFailure& failure)
  {
    return mgm::vtk::EndSourceStep(this, failure, nullptr);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Particle Writer: " << problem);
    return 0;
  }
  return 1;
}

void vtkMGMParticleWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
