// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's shape files: picks the reader by the file's extension.
#include "SurfaceReading.h"

#include "vtkSpringBlendOBJReader.h"
#include "vtkSpringBlendOFFReader.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sys/stat.h>

namespace springblend_viewer
{
namespace
{

template <class Reader>
vtkSmartPointer<vtkPolyData> ReadWith(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::string LowerCaseExtension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

} // namespace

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
  const std::string ext = LowerCaseExtension(path);
  vtkSmartPointer<vtkPolyData> surface;
  if (ext == "ply")
  {
    surface = ReadWith<vtkPLYReader>(path);
  }
  else if (ext == "obj")
  {
    surface = ReadWith<vtkSpringBlendOBJReader>(path);
  }
  else if (ext == "off")
  {
    surface = ReadWith<vtkSpringBlendOFFReader>(path);
  }
  else if (ext == "vtp")
  {
    surface = ReadWith<vtkXMLPolyDataReader>(path);
  }
  else if (ext == "vtk")
  {
    surface = ReadWith<vtkPolyDataReader>(path);
  }
  else if (ext == "stl")
  {
    std::cerr << error << path
              << ": STL files cannot carry a vertex correspondence (every triangle has its own "
                 "three corners); use PLY, OBJ, OFF, VTP or legacy VTK\n";
    return nullptr;
  }
  else
  {
    std::cerr << error << path
              << ": not a surface format the viewer reads (.ply, .obj, .off, .vtp or .vtk)\n";
    return nullptr;
  }
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    // A reader's own error (printed above, naming the line) says why.
    std::cerr << error << path << ": no surface points could be read\n";
    return nullptr;
  }
  return surface;
}

} // namespace springblend_viewer
