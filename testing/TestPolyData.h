// SPDX-License-Identifier: BSD-3-Clause
// VTK helpers for the tests and the benchmark: shapes as vtkPolyData, PLY reading, field data.
#pragma once

#include "TestShapes.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;

namespace springblend_test
{

/// The surface as a vtkPolyData with double-precision points and one triangle per row.
vtkSmartPointer<vtkPolyData> ToPolyData(const Surface& surface);

/// The points of a vtkPolyData as the solver's #P by 3 array.
springblend::Points ToPoints(vtkPolyData* data);

/// A PLY file read by vtkPLYReader (its vertex list kept in file order).
vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path);

/// A surface file by its extension: OBJ by vtkSpringBlendOBJReader (the vertex list as in the
/// file, which VTK's OBJ reader does not keep), anything else as PLY.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

/// The first value of the field-data array `name`, NaN where there is none.
double Field(vtkDataObject* data, const char* name);

} // namespace springblend_test
