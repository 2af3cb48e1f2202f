// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOFFReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSpringBlendOFFReader);

namespace
{

/// The OFF file's lines without comments and blank lines, with their line numbers.
class OFFLines
{
public:
  explicit OFFLines(std::istream& in)
    : In(in)
  {
  }

  /// The next line holding something, as a stream of words; false at the end of the file.
  bool Next(std::istringstream& words)
  {
    std::string line;
    while (std::getline(this->In, line))
    {
      ++this->Number;
      const size_t hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        words.clear();
        words.str(line);
        return true;
      }
    }
    return false;
  }

  long Number = 0;

private:
  std::istream& In;
};

/// Whether `word` is an OFF header keyword: OFF with optional ST, C, N, 4 prefixes.
bool IsHeader(const std::string& word)
{
  return word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0 &&
    word.find_first_not_of("STCN4nOFF") == std::string::npos;
}

} // namespace

vtkSpringBlendOFFReader::vtkSpringBlendOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkSpringBlendOFFReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  OFFLines lines(in);
  std::istringstream words;
  std::string first;
  return lines.Next(words) && (words >> first) && IsHeader(first) ? 1 : 0;
}

int vtkSpringBlendOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  std::ifstream in(this->FileName);
  if (this->FileName.empty() || !in)
  {
    vtkErrorMacro(<< "cannot open the OFF file '" << this->FileName << "'");
    return 0;
  }
  OFFLines lines(in);
  std::istringstream words;
  std::string header;
  if (!lines.Next(words) || !(words >> header) || !IsHeader(header))
  {
    vtkErrorMacro(<< this->FileName << ":" << lines.Number
                  << ": not an OFF file (the first line must be OFF)");
    return 0;
  }
  long vertices = 0, faces = 0;
  if (!(words >> vertices)) // the counts may follow the header on its line
  {
    if (!lines.Next(words) || !(words >> vertices))
    {
      vtkErrorMacro(<< this->FileName << ":" << lines.Number
                    << ": expected the counts '#vertices #faces #edges'");
      return 0;
    }
  }
  if (!(words >> faces) || vertices < 0 || faces < 0)
  {
    vtkErrorMacro(<< this->FileName << ":" << lines.Number
                  << ": expected the counts '#vertices #faces #edges'");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(vertices);
  for (long v = 0; v < vertices; ++v)
  {
    double p[3];
    if (!lines.Next(words) || !(words >> p[0] >> p[1] >> p[2]))
    {
      vtkErrorMacro(<< this->FileName << ":" << lines.Number << ": vertex " << v << " of "
                    << vertices << " needs three numbers");
      return 0;
    }
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (long f = 0; f < faces; ++f)
  {
    long corners = 0;
    if (!lines.Next(words) || !(words >> corners) || corners < 3)
    {
      vtkErrorMacro(<< this->FileName << ":" << lines.Number << ": face " << f << " of " << faces
                    << " needs at least 3 corners");
      return 0;
    }
    ids.resize(corners);
    for (long c = 0; c < corners; ++c)
    {
      long id = -1;
      if (!(words >> id) || id < 0 || id >= vertices)
      {
        vtkErrorMacro(<< this->FileName << ":" << lines.Number << ": face " << f
                      << " refers to a vertex that does not exist (there are " << vertices
                      << ", counted from 0)");
        return 0;
      }
      ids[c] = static_cast<vtkIdType>(id);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

void vtkSpringBlendOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
