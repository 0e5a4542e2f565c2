// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMParticleReader.h"

#include "MGMError.h"
#include "MGMMotionCSV.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMGMParticleReader);

vtkExecutive* vtkMGMParticleReader::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

struct vtkMGMParticleReader::Frames
{
  std::string FileName;
  vtkMTimeType ReadTime = 0;
  std::vector<mgm::MotionFrame> Frames;
  std::vector<double> Times;
};

vtkMGMParticleReader::vtkMGMParticleReader()
  : Motion(new Frames)
{
  this->SetNumberOfInputPorts(0);
}

vtkMGMParticleReader::~vtkMGMParticleReader()
{
  this->SetFileName(nullptr);
}

int vtkMGMParticleReader::CanReadFile(const char* fileName)
{
  std::ifstream file(fileName ? fileName : "");
  std::string line;
  while (std::getline(file, line))
  {
    if (!line.empty() && line[0] != '#')
    {
      for (char separator : { ',', ';', '\t' })
      {
        if (std::count(line.begin(), line.end(), separator) >= 4)
        {
          return 1;
        }
      }
      return 0;
    }
  }
  return 0;
}

vtkTypeBool vtkMGMParticleReader::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  try
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  catch (const mgm::vtk::PiecesFailure& failure)
  {
    this->Motion->Frames.clear(); // nothing of a reading that did not end on every process
    this->Motion->Times.clear();
    this->Motion->FileName.clear();
    return mgm::vtk::EndSourceStep(this, failure, outputVector);
  }
  catch (const std::exception& e)
  {
    this->Motion->Frames.clear();
    this->Motion->Times.clear();
    this->Motion->FileName.clear();
    return mgm::vtk::EndSourceStep(this, "MGM Particle Reader", e, outputVector);
  }
}

int vtkMGMParticleReader::RequestInformation(vtkInformation* request,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  // a file that cannot be read leaves nothing of the one read before: no particles, no
  // time steps (the output would otherwise keep showing the previous motion)
  auto forget = [this, outputVector]
  {
    this->Motion->Frames.clear();
    this->Motion->Times.clear();
    this->Motion->FileName.clear();
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, 0))
    {
      output->Initialize();
    }
    return 0;
  };
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(
      "MGM Particle Reader: no FileName; set it to a CSV file of time, id, x, y, z rows.");
    return forget();
  }
  // under MPI with ReadOnce: the first process reads, the others receive (all agree first
  // on whether to read again)
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!this->ReadOnce || !controller || controller->GetNumberOfProcesses() < 2)
  {
    controller = nullptr;
  }
  bool stale =
    this->Motion->FileName != this->FileName || this->Motion->ReadTime < this->GetMTime();
  if (controller)
  {
    stale = mgm::vtk::SumOverPieces(controller, stale ? 1 : 0) > 0;
  }
  if (stale)
  {
    bool aborted = false;
    const std::string problem = mgm::vtk::OnFirstForAll(
      controller,
      [this](bool& stopped) { return this->Read(stopped); },
      [this, controller] { this->ShareFrames(controller); },
      aborted);
    if (aborted)
    {
      // no frames, no time steps: nothing is kept of the stopped reading, and the next
      // update reads again
      vtkMGMExecutive::AcknowledgeAbort(this, request);
      return forget();
    }
    if (!problem.empty())
    {
      vtkErrorMacro("MGM Particle Reader: " << problem);
      return forget();
    }
    this->Motion->Times.clear();
    for (const auto& frame : this->Motion->Frames)
    {
      this->Motion->Times.push_back(frame.Time);
    }
    this->Motion->FileName = this->FileName;
    this->Motion->ReadTime = this->GetMTime();
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // every piece of a split pipeline gets every particle (the motion is small next to the
  // mesh, and each piece's vertices may follow any particle)
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  const std::vector<double>& times = this->Motion->Times;
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

std::string vtkMGMParticleReader::Read(bool& aborted)
{
  // a FIFO, a device or a file larger than the memory limit would never end or not fit
  const std::string refused = mgm::CheckReadableFile(this->FileName, "the motion file");
  if (!refused.empty())
  {
    return refused;
  }
  std::ifstream file(this->FileName);
  if (!file || vtksys::SystemTools::FileIsDirectory(this->FileName))
  {
    // a relative path (a state file's) is resolved from the working directory: name it
    const std::string where =
      vtksys::SystemTools::FileIsFullPath(this->FileName)
        ? std::string()
        : " (relative to the working directory " +
            vtksys::SystemTools::GetCurrentWorkingDirectory() +
            "; a state file's relative paths are resolved from the directory ParaView starts in)";
    return std::string("cannot open '") + this->FileName + "'" + where +
           (file ? ": it is a directory" : "") +
           "; check the path: it names a CSV file of time, id, x, y, z rows.";
  }
  this->Motion->Frames.clear();
  this->Motion->Times.clear();
  this->Motion->FileName.clear();
  try
  {
    // progress every 1 % of the rows; an abort stops the reading (read again next time)
    this->Motion->Frames = mgm::ReadMotionCSV(file,
      this->FileName,
      [this](double done)
      {
        this->UpdateProgress(done);
        return !this->GetAbortExecute();
      });
  }
  catch (const mgm::Error& e)
  {
    aborted = this->GetAbortExecute() != 0;
    return e.what();
  }
  catch (const std::ios_base::failure& e)
  {
    return std::string("cannot read '") + mgm::Excerpt(this->FileName, 200) + "': " + e.what() +
           "; give a regular file.";
  }
  return {};
}

void vtkMGMParticleReader::ShareFrames(vtkMultiProcessController* controller)
{
  // the first process's frames: times, particles per frame, ids, positions
  auto& frames = this->Motion->Frames;
  std::vector<double> times, points;
  std::vector<std::int64_t> counts, ids;
  for (const auto& frame : frames)
  {
    times.push_back(frame.Time);
    counts.push_back(static_cast<std::int64_t>(frame.Ids.size()));
    ids.insert(ids.end(), frame.Ids.begin(), frame.Ids.end());
    points.insert(points.end(), frame.Points.begin(), frame.Points.end());
  }
  mgm::vtk::BroadcastFromFirst(controller, times);
  mgm::vtk::BroadcastFromFirst(controller, counts);
  mgm::vtk::BroadcastFromFirst(controller, ids);
  mgm::vtk::BroadcastFromFirst(controller, points);
  if (controller->GetLocalProcessId() == 0)
  {
    return;
  }
  frames.assign(times.size(), mgm::MotionFrame());
  std::size_t at = 0;
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    const auto n = static_cast<std::size_t>(counts[f]);
    frames[f].Time = times[f];
    frames[f].Ids.assign(ids.begin() + at, ids.begin() + at + n);
    frames[f].Points.assign(points.begin() + 3 * at, points.begin() + 3 * (at + n));
    at += n;
  }
}

int vtkMGMParticleReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (this->Motion->Frames.empty())
  {
    return 0;
  }
  double step = this->Motion->Times.front();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    mgm::vtk::SnapToTimeStep(
      outInfo, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()), step);
  }
  const auto& times = this->Motion->Times;
  const std::size_t index = std::lower_bound(times.begin(), times.end(), step) - times.begin();
  const mgm::MotionFrame& frame = this->Motion->Frames[index];
  const vtkIdType n = static_cast<vtkIdType>(frame.Ids.size());

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(frame.Points.begin(), frame.Points.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mgm::vtk::ParticleIdArrayName);
  ids->SetNumberOfTuples(n);
  std::copy(frame.Ids.begin(), frame.Ids.end(), ids->GetPointer(0));
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < n; ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(ids);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame.Time);
  return 1;
}

void vtkMGMParticleReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Frames: " << this->Motion->Frames.size() << "\n";
  os << indent << "ReadOnce: " << this->ReadOnce << "\n";
}
