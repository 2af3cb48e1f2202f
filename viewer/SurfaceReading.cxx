// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's shape files, read by vtkSpringBlendSurfaceReader (the reader by the
// file's extension) with the viewer's own one-line errors.
#include "SurfaceReading.h"

#include "vtkSpringBlendSurfaceReader.h"

#include "vtkNew.h"

#include <iostream>
#include <sys/stat.h>

namespace springblend_viewer
{

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  const char* error = "springblend-viewer: error: ";
  struct stat status;
  if (stat(path.c_str(), &status) != 0)
  {
    std::cerr << error << path << ": no such file\n";
    return nullptr;
  }
  if (S_ISDIR(status.st_mode))
  {
    std::cerr << error << path << ": is a folder, not a surface file\n";
    return nullptr;
  }
  const std::string refusal = vtkSpringBlendSurfaceReader::GetRefusal(path);
  if (!refusal.empty())
  {
    std::cerr << error << refusal << "\n";
    return nullptr;
  }
  vtkNew<vtkSpringBlendSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> surface = reader->GetOutput();
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    // A reader's own error (printed above, naming the line) says why.
    std::cerr << error << path << ": no surface points could be read\n";
    return nullptr;
  }
  return surface;
}

} // namespace springblend_viewer
