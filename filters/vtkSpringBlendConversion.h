// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: moving shapes between VTK data and the solver's arrays.
#ifndef vtkSpringBlendConversion_h
#define vtkSpringBlendConversion_h

#include "vtkSmartPointer.h"

#include "springblend/Types.h"

#include <cstdio>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkDoubleArray;
class vtkInformationVector;
class vtkPoints;
class vtkPolyData;

namespace springblend_vtk
{

/// `coordinates` as double-precision vtkPoints.
vtkSmartPointer<vtkPoints> ToPoints(const springblend::Points& coordinates);

/// A one-component array named `name` with the values of `values`.
vtkSmartPointer<vtkDoubleArray> ToArray(const char* name, const Eigen::VectorXd& values);

/// The points of `input`. Returns an empty string, or the fault (naming `name`).
std::string ExtractPoints(vtkPolyData* input, const std::string& name, springblend::Points& points);

/// Triangulate the polygons of `input` without reordering points (quads and polygons as fans
/// from their first point). Returns an empty string, or the fault (naming `name`): no
/// polygons, or cells that are not polygons.
std::string ExtractTriangles(
  vtkPolyData* input, const std::string& name, springblend::Triangles& triangles);

/// Whether the polygons of two inputs are the same cells in the same order.
bool SamePolygons(vtkPolyData* a, vtkPolyData* b);

/// The source (on `source`) and the targets (on `targets`), in weight order, with the names
/// messages give them ("the source", "target 1", ...). Throws springblend::Error where there is
/// no target.
std::vector<vtkPolyData*> CollectShapes(vtkInformationVector* source, vtkInformationVector* targets,
  std::vector<std::string>* names = nullptr);

/// The corresponding shapes of `inputs` (the first one defines the cells, the others must have
/// its point count and cells): their points and the first one's triangulation. `names[k]`
/// names input k in the messages. Returns an empty string, or the first fault found.
std::string ExtractCorrespondingShapes(const std::vector<vtkPolyData*>& inputs,
  const std::vector<std::string>& names, std::vector<springblend::Points>& shapes,
  springblend::Triangles& triangles);

/// The blend weights: `weights` when given (their number must be `shapes`), else
/// (1 - alpha, alpha) for two shapes. Returns an empty string, or the fault.
std::string ResolveWeights(
  const std::vector<double>& weights, double alpha, size_t shapes, std::vector<double>& resolved);

} // namespace springblend_vtk

#endif
