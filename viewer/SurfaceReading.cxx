// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's shape files: picks the reader by the file's extension.
#include "SurfaceReading.h"

#include "vtkSpringBlendOBJReader.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>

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
  if (!std::ifstream(path))
  {
    std::cerr << "springblend-viewer: cannot open " << path << "\n";
    return nullptr;
  }
  const std::string ext = LowerCaseExtension(path);
  vtkSmartPointer<vtkPolyData> surface;
  if (ext == "ply")
  {
    surface = ReadWith<vtkPLYReader>(path);
  }
  else if (ext == "vtp")
  {
    surface = ReadWith<vtkXMLPolyDataReader>(path);
  }
  else if (ext == "vtk")
  {
    surface = ReadWith<vtkPolyDataReader>(path);
  }
  else if (ext == "obj")
  {
    surface = ReadWith<vtkSpringBlendOBJReader>(path);
  }
  else
  {
    std::cerr << "springblend-viewer: cannot read " << path
              << ": not a surface file the viewer knows (.ply, .vtp, .vtk or .obj)\n";
    return nullptr;
  }
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    std::cerr << "springblend-viewer: cannot read " << path << ": it holds no surface points\n";
    return nullptr;
  }
  return surface;
}

} // namespace springblend_viewer
