// SPDX-License-Identifier: BSD-3-Clause
// VTK helpers for the tests and the benchmark (see TestPolyData.h).
#include "TestPolyData.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkSpringBlendOBJReader.h"

#include <cmath>

namespace springblend_test
{

vtkSmartPointer<vtkPolyData> ToPolyData(const Surface& surface)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (Eigen::Index i = 0; i < surface.Points.rows(); ++i)
  {
    points->InsertNextPoint(surface.Points(i, 0), surface.Points(i, 1), surface.Points(i, 2));
  }
  vtkNew<vtkCellArray> polys;
  for (Eigen::Index f = 0; f < surface.Triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { surface.Triangles(f, 0), surface.Triangles(f, 1),
      surface.Triangles(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}

springblend::Points ToPoints(vtkPolyData* data)
{
  springblend::Points points(data->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    points.row(i) << p[0], p[1], p[2];
  }
  return points;
}

vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(reader->GetOutput());
  return output;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  if (path.size() < 4 || path.substr(path.size() - 4) != ".obj")
  {
    return ReadPly(path);
  }
  vtkNew<vtkSpringBlendOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(reader->GetOutput());
  return output;
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

} // namespace springblend_test
