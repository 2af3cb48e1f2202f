// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringBlendFilter's accessors: inputs, obstacles, anchors, weights, network sizes and
// outputs (the pipeline side is vtkSpringBlendFilter.cxx).
#include "vtkSpringBlendFilterInternals.h"
#include "vtkSpringBlendWeights.h"

#include "vtkIdList.h"
#include "vtkImplicitFunction.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

vtkCxxSetObjectMacro(vtkSpringBlendFilter, ObstacleFunction, vtkImplicitFunction);

vtkMTimeType vtkSpringBlendFilter::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->ObstacleFunction)
  {
    time = std::max(time, this->ObstacleFunction->GetMTime());
  }
  return time;
}

void vtkSpringBlendFilter::AddObstacleData(vtkPolyData* obstacle)
{
  this->AddInputDataInternal(2, obstacle);
}

void vtkSpringBlendFilter::AddObstacleConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(2, output);
}

void vtkSpringBlendFilter::RemoveAllObstacles()
{
  this->SetInputConnection(2, nullptr);
}

int vtkSpringBlendFilter::GetNumberOfObstacles()
{
  return this->GetNumberOfInputConnections(2);
}

void vtkSpringBlendFilter::SetAnchorPointIds(vtkIdList* ids)
{
  std::vector<vtkIdType> anchors;
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfIds(); ++i)
  {
    anchors.push_back(ids->GetId(i));
  }
  if (anchors != this->Impl->Anchors)
  {
    this->Impl->Anchors = anchors;
    this->Modified();
  }
}

void vtkSpringBlendFilter::GetAnchorPointIds(vtkIdList* ids)
{
  ids->Reset();
  for (vtkIdType id : this->Impl->Anchors)
  {
    ids->InsertNextId(id);
  }
}

void vtkSpringBlendFilter::SetNumberOfAnchorPointIds(int count)
{
  if (static_cast<size_t>(std::max(count, 0)) != this->Impl->Anchors.size())
  {
    this->Impl->Anchors.resize(std::max(count, 0), 0);
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetAnchorPointId(int index, vtkIdType id)
{
  if (index < 0)
  {
    vtkErrorMacro(<< "anchor index " << index << " is negative");
    return;
  }
  std::vector<vtkIdType>& anchors = this->Impl->Anchors;
  if (static_cast<size_t>(index) >= anchors.size())
  {
    anchors.resize(index + 1, 0);
  }
  if (anchors[index] != id)
  {
    anchors[index] = id;
    this->Modified();
  }
}

int vtkSpringBlendFilter::GetNumberOfAnchorPointIds()
{
  return static_cast<int>(this->Impl->Anchors.size());
}

void vtkSpringBlendFilter::RemoveAllAnchorPointIds()
{
  if (!this->Impl->Anchors.empty())
  {
    this->Impl->Anchors.clear();
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputDataInternal(0, source);
}

void vtkSpringBlendFilter::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkSpringBlendFilter::SetTargetData(vtkPolyData* target)
{
  this->SetInputDataInternal(1, target);
}

void vtkSpringBlendFilter::SetTargetConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSpringBlendFilter::AddTargetData(vtkPolyData* target)
{
  this->AddInputDataInternal(1, target);
}

void vtkSpringBlendFilter::AddTargetConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(1, output);
}

void vtkSpringBlendFilter::RemoveAllTargets()
{
  this->SetInputConnection(1, nullptr);
}

int vtkSpringBlendFilter::GetNumberOfTargets()
{
  return this->GetNumberOfInputConnections(1);
}

void vtkSpringBlendFilter::SetChannelsData(vtkTable* channels)
{
  this->SetInputDataInternal(4, channels);
}

void vtkSpringBlendFilter::SetChannelsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(4, output);
}

void vtkSpringBlendFilter::RemoveChannels()
{
  this->SetInputConnection(4, nullptr);
}

bool vtkSpringBlendFilter::HasChannels()
{
  return this->GetNumberOfInputConnections(4) > 0;
}

vtkSpringBlendCxxWeightsMacro(vtkSpringBlendFilter, Impl->Weights);

vtkIdType vtkSpringBlendFilter::GetNumberOfNetworkPoints()
{
  return this->Impl->Blender.IsBuilt() ? this->Impl->Blender.Network().NumberOfPoints : 0;
}

vtkIdType vtkSpringBlendFilter::GetNumberOfSprings()
{
  return this->Impl->Blender.IsBuilt() ? this->Impl->Blender.Network().NumberOfSprings() : 0;
}

vtkIdType vtkSpringBlendFilter::GetNumberOfTets()
{
  return this->Impl->Blender.IsBuilt() ? this->Impl->Blender.Network().Tets.rows() : 0;
}

vtkUnstructuredGrid* vtkSpringBlendFilter::GetMeshOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(0));
}

vtkUnstructuredGrid* vtkSpringBlendFilter::GetSpringsOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkSpringBlendFilter::GetSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}
