// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOFFWriter.h"

#include "vtkSpringBlendSurfaceFile.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cstdio>

vtkStandardNewMacro(vtkSpringBlendOFFWriter);

int vtkSpringBlendOFFWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSpringBlendOFFWriter::WriteData()
{
  vtkPolyData* input = nullptr;
  FILE* file =
    springblend_io::OpenSurfaceFile(this, this->GetInput(), this->FileName, "OFF", input);
  if (!file)
  {
    if (input)
    {
      this->SetErrorCode(1); // there was a surface, but its file could not be opened
    }
    return;
  }
  std::fprintf(file, "OFF\n%lld %lld 0\n", static_cast<long long>(input->GetNumberOfPoints()),
    static_cast<long long>(input->GetNumberOfPolys()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    std::fprintf(file, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  auto iter = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    std::fprintf(file, "%lld", static_cast<long long>(size));
    for (vtkIdType c = 0; c < size; ++c)
    {
      std::fprintf(file, " %lld", static_cast<long long>(ids[c]));
    }
    std::fputc('\n', file);
  }
  if (std::fclose(file) != 0)
  {
    vtkErrorMacro(<< "cannot write the OFF file '" << this->FileName << "'");
    this->SetErrorCode(1);
  }
}

void vtkSpringBlendOFFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
