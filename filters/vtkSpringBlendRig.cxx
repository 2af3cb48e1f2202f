// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendRig.h"

#include "vtkSpringBlendConversion.h"

#include "vtkDataArray.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <string>

namespace springblend_vtk
{

std::vector<Eigen::VectorXd> CollectWeightMaps(
  const std::vector<vtkPolyData*>& inputs, const char* name)
{
  std::vector<Eigen::VectorXd> maps(inputs.size() - 1);
  if (!name || !*name)
  {
    return maps;
  }
  for (size_t k = 1; k < inputs.size(); ++k)
  {
    vtkDataArray* array = inputs[k]->GetPointData()->GetArray(name);
    if (!array)
    {
      continue; // this target applies everywhere
    }
    const std::string label =
      "the weight map '" + std::string(name) + "' of target " + std::to_string(k);
    if (array->GetNumberOfComponents() != 1 ||
      array->GetNumberOfTuples() != inputs[k]->GetNumberOfPoints())
    {
      throw springblend::Error(label + " must have one value per point (it has " +
        std::to_string(array->GetNumberOfComponents()) + " components and " +
        std::to_string(array->GetNumberOfTuples()) + " tuples)");
    }
    maps[k - 1].resize(array->GetNumberOfTuples());
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      maps[k - 1][i] = array->GetComponent(i, 0);
      if (!std::isfinite(maps[k - 1][i]))
      {
        throw springblend::Error(label + " has a non-finite value at point " + std::to_string(i));
      }
    }
  }
  return maps;
}

std::vector<std::vector<springblend::InBetween>> CollectInBetweens(vtkInformationVector* port,
  const std::vector<int>& targets, const std::vector<double>& positions, vtkPolyData* source,
  size_t targetCount)
{
  std::vector<std::vector<springblend::InBetween>> inBetweens(targetCount);
  const int count = port ? port->GetNumberOfInformationObjects() : 0;
  for (int i = 0; i < count; ++i)
  {
    const std::string name = "in-between " + std::to_string(i + 1);
    const int target = static_cast<size_t>(i) < targets.size() ? targets[i] : 1;
    if (target < 1 || static_cast<size_t>(target) > targetCount)
    {
      throw springblend::Error(name + " belongs to target " + std::to_string(target) +
        ", but there are " + std::to_string(targetCount) + " targets");
    }
    if (static_cast<size_t>(i) >= positions.size())
    {
      throw springblend::Error(name + " has no position: set InBetweenPosition(" +
        std::to_string(i) + ", p) with 0 < p < 1");
    }
    std::vector<springblend::Points> shapes;
    springblend::Triangles triangles;
    const std::string fault = ExtractCorrespondingShapes(
      { source, vtkPolyData::GetData(port, i) }, { "the source", name }, shapes, triangles);
    if (!fault.empty())
    {
      throw springblend::Error(fault);
    }
    inBetweens[target - 1].push_back({ positions[i], shapes[1] });
  }
  return inBetweens;
}

} // namespace springblend_vtk

// The in-between settings of vtkSpringBlendFilter (its header documents them).
#include "vtkSpringBlendFilter.h"

#include "vtkAlgorithmOutput.h"

namespace
{

template <class T>
bool SetIndexed(std::vector<T>& values, int index, T value, T fill)
{
  if (index < 0)
  {
    return false;
  }
  if (static_cast<size_t>(index) >= values.size())
  {
    values.resize(index + 1, fill);
  }
  if (values[index] == value)
  {
    return false;
  }
  values[index] = value;
  return true;
}

template <class T>
bool Resize(std::vector<T>& values, int count, T fill)
{
  if (count < 0 || static_cast<size_t>(count) == values.size())
  {
    return false;
  }
  values.resize(count, fill);
  return true;
}

} // namespace

void vtkSpringBlendFilter::AddInBetweenData(int target, double position, vtkPolyData* shape)
{
  const int index = this->GetNumberOfInBetweens();
  this->SetInBetweenTarget(index, target);
  this->SetInBetweenPosition(index, position);
  this->AddInputDataInternal(3, shape);
}

void vtkSpringBlendFilter::AddInBetweenConnection(
  int target, double position, vtkAlgorithmOutput* output)
{
  const int index = this->GetNumberOfInBetweens();
  this->SetInBetweenTarget(index, target);
  this->SetInBetweenPosition(index, position);
  this->AddInputConnection(3, output);
}

void vtkSpringBlendFilter::RemoveAllInBetweens()
{
  // The settings stay (AddInBetween* overwrites them): ParaView calls this as the clean
  // command of the input and sets the targets and positions as properties of their own.
  this->SetInputConnection(3, nullptr);
}

int vtkSpringBlendFilter::GetNumberOfInBetweens()
{
  return this->GetNumberOfInputConnections(3);
}

void vtkSpringBlendFilter::SetInBetweenTarget(int index, int target)
{
  if (SetIndexed(this->InBetweenTargets, index, target, 1))
  {
    this->Modified();
  }
}

int vtkSpringBlendFilter::GetInBetweenTarget(int index) const
{
  return index >= 0 && static_cast<size_t>(index) < this->InBetweenTargets.size()
    ? this->InBetweenTargets[index]
    : 1;
}

void vtkSpringBlendFilter::SetNumberOfInBetweenTargets(int count)
{
  if (Resize(this->InBetweenTargets, count, 1))
  {
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetInBetweenPosition(int index, double position)
{
  if (SetIndexed(this->InBetweenPositions, index, position, 0.5))
  {
    this->Modified();
  }
}

double vtkSpringBlendFilter::GetInBetweenPosition(int index) const
{
  return index >= 0 && static_cast<size_t>(index) < this->InBetweenPositions.size()
    ? this->InBetweenPositions[index]
    : 0.0;
}

void vtkSpringBlendFilter::SetNumberOfInBetweenPositions(int count)
{
  if (Resize(this->InBetweenPositions, count, 0.5))
  {
    this->Modified();
  }
}
