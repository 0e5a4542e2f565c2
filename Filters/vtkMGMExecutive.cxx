// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMExecutive.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMExecutive);
vtkInformationKeyMacro(vtkMGMExecutive, ABORTED, Integer);

vtkTypeBool vtkMGMExecutive::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  const vtkTypeBool result = this->Superclass::ProcessRequest(request, inInfo, outInfo);
  if (request->Has(REQUEST_DATA()) && this->GetAlgorithm())
  {
    // an abort asked once the execution was over (at the executive's last progress event)
    // has nothing left to stop: it must not stop the next one
    this->GetAlgorithm()->SetAbortExecute(0);
  }
  if (request->Has(ABORTED()))
  {
    // what an aborted request gave is recorded as up to date: make it stale
    request->Remove(ABORTED());
    this->ContinueExecuting = 0;
    if (vtkAlgorithm* algorithm = this->GetAlgorithm())
    {
      algorithm->Modified();
    }
  }
  if (!result && request->Has(REQUEST_DATA()))
  {
    // the request failed (here or upstream): end the walk through time steps and leave
    // no half-computed output behind
    this->ContinueExecuting = 0;
    for (int port = 0; port < outInfo->GetNumberOfInformationObjects(); ++port)
    {
      if (vtkDataObject* data =
            outInfo->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
      {
        data->Initialize();
      }
    }
  }
  return result;
}

int vtkMGMExecutive::CallAlgorithm(vtkInformation* request,
  int direction,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  this->CopyDefaultInformation(request, direction, inInfo, outInfo);
  this->InAlgorithm = 1;
  const int result = this->Algorithm->ProcessRequest(request, inInfo, outInfo);
  this->InAlgorithm = 0;
  return result;
}

void vtkMGMExecutive::AcknowledgeAbort(vtkAlgorithm* algorithm, vtkInformation* request)
{
  algorithm->SetAbortExecute(0);
  request->Set(ABORTED(), 1);
}

void vtkMGMExecutive::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
