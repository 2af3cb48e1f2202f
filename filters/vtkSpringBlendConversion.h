// Private to SpringBlend::Filters: moving shapes between VTK data and the solver's arrays.
#ifndef vtkSpringBlendConversion_h
#define vtkSpringBlendConversion_h

#include "springblend/Types.h"

#include <string>

class vtkPolyData;

namespace springblend_vtk
{

/// The points of `input`. Returns an empty string, or the fault (naming `name`).
std::string ExtractPoints(vtkPolyData* input, const std::string& name, springblend::Points& points);

/// Triangulate the polygons of `input` without reordering points (quads and polygons as fans
/// from their first point). Returns an empty string, or the fault (naming `name`): no
/// polygons, or cells that are not polygons.
std::string ExtractTriangles(vtkPolyData* input, const std::string& name, springblend::Triangles& triangles);

/// Whether the polygons of two inputs are the same cells in the same order.
bool SamePolygons(vtkPolyData* a, vtkPolyData* b);

} // namespace springblend_vtk

#endif
