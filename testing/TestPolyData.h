// SPDX-License-Identifier: BSD-3-Clause
// VTK helpers for the tests and the benchmark: shapes as vtkPolyData, PLY reading, field data.
#pragma once

#include "TestShapes.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkDataObject;
class vtkSpringBlendFilter;

namespace springblend_test
{

/// The surface as a vtkPolyData with double-precision points and one triangle per row.
vtkSmartPointer<vtkPolyData> ToPolyData(const Surface& surface);

/// The points of a vtkPolyData as the solver's #P by 3 array.
springblend::Points ToPoints(vtkPolyData* data);
/// The polygons of a vtkPolyData split as fans, as the solver's #F by 3 array.
springblend::Triangles Triangulate(vtkPolyData* data);
/// Both: the solver's surface (empty for an empty or missing input).
Surface ToSurface(vtkPolyData* data);

/// A surface file read by vtkSpringBlendSurfaceReader, the product's one reader by extension
/// (the vertex list kept in file order); empty where it is refused.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);
/// The same, named for the PLY files most tests read.
inline vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path)
{
  return ReadSurface(path);
}

/// The first polygon of `a` that is not the same point-id list in `b`, or -1 where all of
/// them are (and there are as many).
vtkIdType FirstDifferentPolygon(vtkPolyData* a, vtkPolyData* b);

/// The largest distance between the same point of `a` and `b` (the same point count).
double MaxPointDistance(vtkPolyData* a, vtkPolyData* b);

/// The mean triangle area distortion of `blend` against the two-shape blend of `source` and
/// `target` at `alpha`, and the interpolated-length bound's (vtkBlendDistortionFilter).
std::pair<double, double> MeanAreaDistortionAndBound(
  vtkPolyData* blend, vtkPolyData* source, vtkPolyData* target, double alpha);

/// The largest distance between the blended surfaces of a vtkSpringBlendFilter on `shapes`
/// (source first) and of one on their network (vtkSpringNetworkFilter) written to `file` by
/// VTK's XML writer and read back, over the blends at `weights` (one list per blend, in
/// order), relative to the source's bounding-box diagonal; `configure` sets up both blend
/// filters alike (in-betweens, say). Infinite where a blend fails.
double NetworkFileDeviation(const std::vector<vtkPolyData*>& shapes,
  const std::vector<std::vector<double>>& weights, const std::string& file,
  const std::function<void(vtkSpringBlendFilter*)>& configure = {});

/// The first value of the field-data array `name`, NaN where there is none.
double Field(vtkDataObject* data, const char* name);

} // namespace springblend_test
