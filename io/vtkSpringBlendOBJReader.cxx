// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOBJReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSpringBlendOBJReader);

vtkSpringBlendOBJReader::vtkSpringBlendOBJReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkSpringBlendOBJReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  std::string line;
  for (int n = 0; n < 200 && std::getline(in, line); ++n)
  {
    if (line.rfind("v ", 0) == 0 || line.rfind("f ", 0) == 0)
    {
      return 1;
    }
  }
  return 0;
}

int vtkSpringBlendOBJReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  std::ifstream in(this->FileName);
  if (this->FileName.empty() || !in)
  {
    vtkErrorMacro(<< "cannot open the OBJ file '" << this->FileName << "'");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  std::string line, keyword, corner;
  vtkIdType count = 0;
  for (long number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    if (!(words >> keyword))
    {
      continue;
    }
    if (keyword == "v")
    {
      double p[3];
      if (!(words >> p[0] >> p[1] >> p[2]))
      {
        vtkErrorMacro(<< this->FileName << ":" << number << ": a vertex needs three numbers");
        return 0;
      }
      points->InsertNextPoint(p);
      ++count;
    }
    else if (keyword == "f")
    {
      ids.clear();
      while (words >> corner)
      {
        char* end = nullptr;
        const long index = std::strtol(corner.c_str(), &end, 10);
        if (end == corner.c_str() || (*end != '\0' && *end != '/'))
        {
          vtkErrorMacro(<< this->FileName << ":" << number << ": bad face corner '" << corner
                        << "'");
          return 0;
        }
        const vtkIdType id = index > 0 ? index - 1 : count + index;
        if (index == 0 || id < 0 || id >= count)
        {
          vtkErrorMacro(<< this->FileName << ":" << number << ": face refers to vertex " << corner
                        << " that does not exist");
          return 0;
        }
        ids.push_back(id);
      }
      if (ids.size() < 3)
      {
        vtkErrorMacro(<< this->FileName << ":" << number << ": a face needs at least 3 corners");
        return 0;
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

void vtkSpringBlendOBJReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
