// SPDX-License-Identifier: GPL-3.0-or-later
// The Flood -> Filter -> MotionMap -> Tear chain from C++: a rigid translation of the
// particles moves every vertex of the beam by exactly that translation, at every time
// step; then the beam's two halves move apart and the tear cuts it in two.
// Usage: TestMGMPipeline <beam.vtu> <scratch directory>
#include "vtkMGMFilter.h"
#include "vtkMGMFlood.h"
#include "vtkMGMMotionMap.h"
#include "vtkMGMParticleReader.h"
#include "vtkMGMTear.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
const double Translation[3][3] = { { 0, 0, 0 }, { 0.5, 0, 0 }, { 1.0, -2.0, 0.25 } };

int Fail(const std::string& message)
{
  std::cerr << "TestMGMPipeline: " << message << std::endl;
  return EXIT_FAILURE;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    return Fail("usage: TestMGMPipeline <beam.vtu> <scratch directory>");
  }
  const std::string csv = std::string(argv[2]) + "/TestMGMPipeline-motion.csv";
  {
    std::ofstream out(csv);
    out << "time,id,x,y,z\n";
    for (int t = 0; t < 3; ++t)
    {
      for (int i = 0; i < 10; ++i) // ten particles along the beam's axis, ids from 100
      {
        out << t << "," << 100 + i << "," << 0.5 + i + Translation[t][0] << "," << Translation[t][1]
            << "," << Translation[t][2] << "\n";
      }
    }
  }

  vtkNew<vtkXMLUnstructuredGridReader> mesh;
  mesh->SetFileName(argv[1]);
  vtkNew<vtkMGMParticleReader> particles;
  particles->SetFileName(csv.c_str());
  vtkNew<vtkMGMFlood> flood;
  flood->SetInputConnection(mesh->GetOutputPort());
  flood->SetSourceConnection(particles->GetOutputPort());
  flood->SetMetricToGeometric();
  flood->SetMaximumNumberOfParticles(3);
  vtkNew<vtkMGMFilter> filter;
  filter->SetInputConnection(flood->GetOutputPort());
  filter->SetSourceConnection(particles->GetOutputPort());
  filter->SetModeToNearest();
  vtkNew<vtkMGMMotionMap> motion;
  motion->SetInputConnection(filter->GetOutputPort());
  motion->SetSourceConnection(particles->GetOutputPort());
  motion->SetMethodToMean();
  motion->SetReferenceToInitial();

  motion->UpdateInformation();
  vtkInformation* info = motion->GetOutputInformation(0);
  if (info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) != 3)
  {
    return Fail("the motion map does not report the particles' 3 time steps");
  }
  flood->UpdateInformation();
  if (flood->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    return Fail("the flood reports TIME_STEPS: moving in time would re-execute it");
  }
  for (int t : { 2, 1, 0, 2 })
  {
    motion->UpdateTimeStep(t);
    vtkUnstructuredGrid* moved = motion->GetOutput();
    vtkUnstructuredGrid* rest = mesh->GetOutput();
    vtkDataArray* ids = moved->GetPointData()->GetArray("MGM_ParticleIds");
    if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetRange()[0] < 100 ||
        ids->GetRange()[1] > 109)
    {
      return Fail("MGM_ParticleIds is missing or does not hold the ParticleId values 100-109");
    }
    for (vtkIdType i = 0; i < rest->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      rest->GetPoint(i, a);
      moved->GetPoint(i, b);
      for (int c = 0; c < 3; ++c)
      {
        if (std::abs(b[c] - a[c] - Translation[t][c]) > 1e-12)
        {
          return Fail("time " + std::to_string(t) + ": point " + std::to_string(i) +
                      " is not translated rigidly");
        }
      }
    }
  }
  // the right half pulled away at t = 2: the tear cuts the beam in two, and stays cut
  {
    std::ofstream out(csv);
    out << "time,id,x,y,z\n";
    for (int t = 0; t < 3; ++t)
    {
      for (int i = 0; i < 10; ++i)
      {
        out << t << "," << 100 + i << "," << 0.5 + i + (i >= 5 ? 1.5 * t : 0.0) << ",0,0\n";
      }
    }
  }
  particles->Modified();
  vtkNew<vtkMGMTear> tear;
  tear->SetInputConnection(motion->GetOutputPort());
  tear->SetSourceConnection(particles->GetOutputPort());
  tear->SetElongationThreshold(1.5);
  for (int t : { 2, 0, 2 })
  {
    tear->UpdateTimeStep(t);
    vtkDataArray* fragment = tear->GetOutput()->GetCellData()->GetArray("MGM_Fragment");
    vtkDataArray* events = tear->GetOutput()->GetFieldData()->GetArray("MGM_TearEvents");
    const int expected = t == 2 ? 2 : 1;
    if (!fragment || !events || static_cast<int>(fragment->GetRange()[1]) + 1 != expected)
    {
      return Fail("time " + std::to_string(t) + ": the torn beam is not in " +
                  std::to_string(expected) + " piece(s)");
    }
  }
  std::remove(csv.c_str());
  std::cout << "TestMGMPipeline: rigid translation reproduced at every time step; the beam tore"
            << std::endl;
  return EXIT_SUCCESS;
}
