// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendSurfaceReader.h"

#include "vtkSpringBlendOBJReader.h"
#include "vtkSpringBlendOFFReader.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkSpringBlendSurfaceReader);

namespace
{
const char* const Extensions[] = { ".ply", ".obj", ".off", ".vtp", ".vtk" };
const char* const Formats = "PLY, OBJ, OFF, VTP or legacy VTK";

std::string LowerCaseExtension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

template <class Reader>
vtkSmartPointer<Reader> ReaderOf(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

/// The reader of extension `ext` (one read here).
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& ext, const std::string& path)
{
  if (ext == ".ply")
  {
    auto reader = ReaderOf<vtkPLYReader>(path);
    reader->SetDuplicatePointsForFaceTexture(false); // one point per vertex, not per corner
    return reader;
  }
  if (ext == ".obj")
  {
    return ReaderOf<vtkSpringBlendOBJReader>(path);
  }
  if (ext == ".off")
  {
    return ReaderOf<vtkSpringBlendOFFReader>(path);
  }
  if (ext == ".vtp")
  {
    return ReaderOf<vtkXMLPolyDataReader>(path);
  }
  return ReaderOf<vtkPolyDataReader>(path);
}
} // namespace

vtkSpringBlendSurfaceReader::vtkSpringBlendSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

std::string vtkSpringBlendSurfaceReader::GetSupportedExtensions()
{
  std::string list;
  for (const char* ext : Extensions)
  {
    list += (list.empty() ? "" : ", ") + std::string(ext);
  }
  return list;
}

std::string vtkSpringBlendSurfaceReader::GetRefusal(const std::string& fileName)
{
  const std::string ext = LowerCaseExtension(fileName);
  if (std::find(std::begin(Extensions), std::end(Extensions), ext) != std::end(Extensions))
  {
    return std::string();
  }
  if (ext == ".stl")
  {
    return fileName +
      ": STL files cannot carry a vertex correspondence (every triangle has its own three "
      "corners); use " +
      Formats;
  }
  if (ext == ".vtu")
  {
    return fileName +
      ": a .vtu file is a volume grid (what `springblend blend` writes); give the surface, in " +
      Formats;
  }
  return fileName + ": not a surface format SpringBlend reads ('" +
    (ext.empty() ? std::string("no extension") : ext) + "'; it reads " + GetSupportedExtensions() +
    ")";
}

int vtkSpringBlendSurfaceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const std::string refusal = GetRefusal(this->FileName);
  if (!refusal.empty())
  {
    vtkErrorMacro(<< refusal);
    return 1;
  }
  vtkSmartPointer<vtkAlgorithm> reader =
    MakeReader(LowerCaseExtension(this->FileName), this->FileName);
  reader->Update();
  if (vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)))
  {
    output->ShallowCopy(read);
  }
  return 1;
}

void vtkSpringBlendSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
