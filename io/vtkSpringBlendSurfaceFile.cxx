// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendSurfaceFile.h"

#include "vtkAlgorithm.h"
#include "vtkPolyData.h"

namespace springblend_io
{

FILE* OpenSurfaceFile(vtkAlgorithm* writer, vtkDataObject* data, const std::string& fileName,
  const char* format, vtkPolyData*& surface)
{
  surface = vtkPolyData::SafeDownCast(data);
  if (!surface)
  {
    vtkErrorWithObjectMacro(writer, << "no surface to write");
    return nullptr;
  }
  FILE* file = std::fopen(fileName.c_str(), "w");
  if (!file)
  {
    vtkErrorWithObjectMacro(
      writer, << "cannot write the " << format << " file '" << fileName << "'");
  }
  return file;
}

} // namespace springblend_io
