// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOBJWriter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cstdio>

vtkStandardNewMacro(vtkSpringBlendOBJWriter);

int vtkSpringBlendOBJWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSpringBlendOBJWriter::WriteData()
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (!input)
  {
    vtkErrorMacro(<< "no surface to write");
    return;
  }
  FILE* file = std::fopen(this->FileName.c_str(), "w");
  if (!file)
  {
    vtkErrorMacro(<< "cannot write the OBJ file '" << this->FileName << "'");
    this->SetErrorCode(1);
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

void vtkSpringBlendOBJWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
