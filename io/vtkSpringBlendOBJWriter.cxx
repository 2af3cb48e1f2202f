// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOBJWriter.h"

#include "vtkSpringBlendSurfaceFile.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSpringBlendOBJWriter);

namespace
{

/// Where the text after the keyword and the three coordinates of a `v` line starts, or npos
/// when `line` is not a `v` line.
size_t VertexLineTail(const std::string& line, size_t& keyword)
{
  const char* blanks = " \t";
  keyword = line.find_first_not_of(blanks);
  if (keyword == std::string::npos || line.compare(keyword, 1, "v") != 0 ||
    line.size() == keyword + 1 || (line[keyword + 1] != ' ' && line[keyword + 1] != '\t'))
  {
    return std::string::npos;
  }
  size_t position = keyword + 1;
  for (int c = 0; c < 3 && position != std::string::npos; ++c)
  {
    position = line.find_first_not_of(blanks, position);
    position = position == std::string::npos ? position : line.find_first_of(" \t\r", position);
  }
  return position == std::string::npos ? line.size() : position;
}

} // namespace

int vtkSpringBlendOBJWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSpringBlendOBJWriter::WriteData()
{
  vtkPolyData* input = nullptr;
  FILE* file =
    springblend_io::OpenSurfaceFile(this, this->GetInput(), this->FileName, "OBJ", input);
  if (!file)
  {
    if (input)
    {
      this->SetErrorCode(1); // there was a surface, but its file could not be opened
    }
    return;
  }
  if (!this->TemplateFileName.empty())
  {
    const bool written = this->WriteFromTemplate(input, file);
    if (std::fclose(file) != 0 || !written)
    {
      if (written)
      {
        vtkErrorMacro(<< "cannot write the OBJ file '" << this->FileName << "'");
      }
      this->SetErrorCode(1);
    }
    return;
  }
  std::fprintf(file, "# written by SpringBlend: vertex order and faces of the source kept\n");
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    std::fprintf(file, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  auto iter = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    std::fputc('f', file);
    for (vtkIdType c = 0; c < size; ++c)
    {
      std::fprintf(file, " %lld", static_cast<long long>(ids[c] + 1));
    }
    std::fputc('\n', file);
  }
  if (std::fclose(file) != 0)
  {
    vtkErrorMacro(<< "cannot write the OBJ file '" << this->FileName << "'");
    this->SetErrorCode(1);
  }
}

bool vtkSpringBlendOBJWriter::WriteFromTemplate(vtkPolyData* input, FILE* file)
{
  std::ifstream in(this->TemplateFileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< "cannot open the OBJ template '" << this->TemplateFileName << "'");
    return false;
  }
  std::vector<std::string> lines;
  vtkIdType vertices = 0;
  for (std::string line; std::getline(in, line);)
  {
    size_t keyword;
    vertices += VertexLineTail(line, keyword) != std::string::npos ? 1 : 0;
    lines.push_back(line);
  }
  if (vertices != input->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "the OBJ template '" << this->TemplateFileName << "' has " << vertices
                  << " v lines, the surface has " << input->GetNumberOfPoints() << " points");
    return false;
  }
  in.clear();
  in.seekg(-1, std::ios::end);
  const bool finalNewline = in && in.get() == '\n';
  vtkIdType point = 0;
  for (size_t l = 0; l < lines.size(); ++l)
  {
    const std::string& line = lines[l];
    size_t keyword;
    const size_t tail = VertexLineTail(line, keyword);
    if (tail != std::string::npos)
    {
      double p[3];
      input->GetPoint(point++, p);
      std::fprintf(file, "%sv %.9g %.9g %.9g%s", line.substr(0, keyword).c_str(), p[0], p[1], p[2],
        line.substr(tail).c_str());
    }
    else
    {
      std::fputs(line.c_str(), file);
    }
    if (l + 1 < lines.size() || finalNewline)
    {
      std::fputc('\n', file);
    }
  }
  return true;
}

void vtkSpringBlendOBJWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "TemplateFileName: " << this->TemplateFileName << "\n";
}
