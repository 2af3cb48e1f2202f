// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's shape files: one surface read by its extension with the readers the
// springblend tool uses (PLY, VTP, legacy VTK, OBJ through vtkSpringBlendOBJReader, which keeps
// the `v` list as the points, and OFF through vtkSpringBlendOFFReader).
#ifndef SurfaceReading_h
#define SurfaceReading_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace springblend_viewer
{

/// The surface in `path` (.ply, .obj, .off, .vtp or .vtk, in any case). Null, after a message
/// `springblend-viewer: error: PATH: ...` on stderr, when the file is missing, a folder, of
/// another format (STL is refused with the reason) or gives no points.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

} // namespace springblend_viewer

#endif
