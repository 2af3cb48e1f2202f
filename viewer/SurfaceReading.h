// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's shape files: one surface read by its extension (PLY, VTP, legacy VTK,
// or OBJ through vtkSpringBlendOBJReader, which keeps the `v` list as the points).
#ifndef SurfaceReading_h
#define SurfaceReading_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace springblend_viewer
{

/// The surface in `path` (.ply, .vtp, .vtk or .obj, in any case). Null, after a message on
/// stderr that names the file, when the extension is none of these or the file gives no points.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

} // namespace springblend_viewer

#endif
