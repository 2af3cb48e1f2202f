// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::IO: what the OBJ and OFF writers share.
#ifndef vtkSpringBlendSurfaceFile_h
#define vtkSpringBlendSurfaceFile_h

#include <cstdio>
#include <string>

class vtkAlgorithm;
class vtkDataObject;
class vtkPolyData;

namespace springblend_io
{

/// For a writer: `data` as the surface to write (`surface`, null after an error on `writer` when
/// it is none) and `fileName` opened for writing (null after an error naming the `format`
/// file when it cannot be opened).
FILE* OpenSurfaceFile(vtkAlgorithm* writer, vtkDataObject* data, const std::string& fileName,
  const char* format, vtkPolyData*& surface);

} // namespace springblend_io

#endif
