// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendConversion.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

namespace springblend_vtk
{

std::vector<vtkPolyData*> CollectShapes(
  vtkInformationVector* source, vtkInformationVector* targets, std::vector<std::string>* names)
{
  std::vector<vtkPolyData*> shapes = { vtkPolyData::GetData(source, 0) };
  const int targetCount = targets->GetNumberOfInformationObjects();
  if (targetCount == 0)
  {
    throw springblend::Error("no target shape: connect at least one to input 1");
  }
  for (int t = 0; t < targetCount; ++t)
  {
    shapes.push_back(vtkPolyData::GetData(targets, t));
  }
  if (names)
  {
    names->assign({ "the source" });
    for (int t = 1; t <= targetCount; ++t)
    {
      names->push_back("target " + std::to_string(t));
    }
  }
  return shapes;
}

vtkSmartPointer<vtkPoints> ToPoints(const springblend::Points& coordinates)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(coordinates.rows());
  for (vtkIdType i = 0; i < coordinates.rows(); ++i)
  {
    points->SetPoint(i, coordinates(i, 0), coordinates(i, 1), coordinates(i, 2));
  }
  return points;
}

vtkSmartPointer<vtkDoubleArray> ToArray(const char* name, const Eigen::VectorXd& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    array->SetValue(i, values[i]);
  }
  return array;
}

std::string ExtractPoints(vtkPolyData* input, const std::string& name, springblend::Points& points)
{
  const vtkIdType count = input ? input->GetNumberOfPoints() : 0;
  if (count == 0)
  {
    return name + " is empty (no points)";
  }
  points.resize(count, 3);
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    points.row(i) << p[0], p[1], p[2];
  }
  return std::string();
}

std::string ExtractTriangles(
  vtkPolyData* input, const std::string& name, springblend::Triangles& triangles)
{
  const vtkIdType others =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (others > 0)
  {
    return name + " has " + std::to_string(others) +
      " vertex, line or strip cells: only polygons can be blended";
  }
  vtkCellArray* polys = input->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
  {
    return name + " has no polygons";
  }
  std::vector<int> corners;
  corners.reserve(3 * polys->GetNumberOfCells());
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType cell = 0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cell)
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    if (size < 3)
    {
      return name + " has a polygon with fewer than 3 points (cell " + std::to_string(cell) + ")";
    }
    for (vtkIdType c = 1; c + 1 < size; ++c)
    {
      corners.push_back(static_cast<int>(ids[0]));
      corners.push_back(static_cast<int>(ids[c]));
      corners.push_back(static_cast<int>(ids[c + 1]));
    }
  }
  triangles.resize(static_cast<Eigen::Index>(corners.size() / 3), 3);
  std::copy(corners.begin(), corners.end(), triangles.data());
  return std::string();
}

bool SamePolygons(vtkPolyData* a, vtkPolyData* b)
{
  vtkCellArray* pa = a->GetPolys();
  vtkCellArray* pb = b->GetPolys();
  if (pa->GetNumberOfCells() != pb->GetNumberOfCells() ||
    pa->GetNumberOfConnectivityIds() != pb->GetNumberOfConnectivityIds())
  {
    return false;
  }
  auto ia = vtk::TakeSmartPointer(pa->NewIterator());
  auto ib = vtk::TakeSmartPointer(pb->NewIterator());
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell())
  {
    vtkIdType na, nb;
    const vtkIdType* ida;
    const vtkIdType* idb;
    ia->GetCurrentCell(na, ida);
    ib->GetCurrentCell(nb, idb);
    if (na != nb || !std::equal(ida, ida + na, idb))
    {
      return false;
    }
  }
  return true;
}

std::string ExtractCorrespondingShapes(const std::vector<vtkPolyData*>& inputs,
  const std::vector<std::string>& names, std::vector<springblend::Points>& shapes,
  springblend::Triangles& triangles)
{
  shapes.assign(inputs.size(), springblend::Points());
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    std::string fault = ExtractPoints(inputs[k], names[k], shapes[k]);
    if (fault.empty() && k == 0)
    {
      fault = ExtractTriangles(inputs[0], names[0], triangles);
    }
    if (fault.empty() && k > 0)
    {
      if (inputs[k]->GetNumberOfPoints() != inputs[0]->GetNumberOfPoints())
      {
        fault = names[k] + " has " + std::to_string(inputs[k]->GetNumberOfPoints()) + " points, " +
          names[0] + " has " + std::to_string(inputs[0]->GetNumberOfPoints());
      }
      else if (inputs[k]->GetNumberOfCells() != inputs[0]->GetNumberOfCells() ||
        !SamePolygons(inputs[0], inputs[k]))
      {
        fault = names[k] + " does not have the cells of " + names[0] +
          " (same polygons in the same order)";
      }
    }
    if (!fault.empty())
    {
      return fault;
    }
  }
  return std::string();
}

std::string ResolveWeights(
  const std::vector<double>& weights, double alpha, size_t shapes, std::vector<double>& resolved)
{
  if (!weights.empty())
  {
    resolved = weights;
    return std::string();
  }
  if (shapes != 2)
  {
    return "with " + std::to_string(shapes) +
      " shapes, set Weights (one per shape, source first); Alpha blends two shapes only";
  }
  if (!std::isfinite(alpha))
  {
    return "Alpha is not a finite number";
  }
  resolved = { 1.0 - alpha, alpha };
  return std::string();
}

} // namespace springblend_vtk
