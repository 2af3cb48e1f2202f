// SPDX-License-Identifier: BSD-3-Clause
// VTK helpers for the tests and the benchmark (see TestPolyData.h).
#include "TestPolyData.h"

#include "vtkAbstractArray.h"
#include "vtkBlendDistortionFilter.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSpringBlendFilter.h"
#include "vtkSpringBlendSurfaceReader.h"
#include "vtkSpringNetworkFilter.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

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

springblend::Triangles Triangulate(vtkPolyData* data)
{
  std::vector<std::array<int, 3>> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetPolys()->GetNumberOfCells(); ++c)
  {
    data->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType i = 1; i + 1 < ids->GetNumberOfIds(); ++i)
    {
      triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(i)),
        static_cast<int>(ids->GetId(i + 1)) });
    }
  }
  springblend::Triangles result(triangles.size(), 3);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    result.row(t) << triangles[t][0], triangles[t][1], triangles[t][2];
  }
  return result;
}

Surface ToSurface(vtkPolyData* data)
{
  Surface surface;
  if (data && data->GetNumberOfPoints() > 0)
  {
    surface.Points = ToPoints(data);
    surface.Triangles = Triangulate(data);
  }
  return surface;
}

namespace
{
/// The output of a reader of type Reader for `path`, copied (the reader goes).
template <class Reader>
vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(reader->GetOutput());
  return output;
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  return Read<vtkSpringBlendSurfaceReader>(path);
}

vtkIdType FirstDifferentPolygon(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPolys() != b->GetNumberOfPolys())
  {
    return 0;
  }
  vtkNew<vtkIdList> x, y;
  for (vtkIdType c = 0; c < a->GetNumberOfPolys(); ++c)
  {
    a->GetPolys()->GetCellAtId(c, x);
    b->GetPolys()->GetCellAtId(c, y);
    if (x->GetNumberOfIds() != y->GetNumberOfIds())
    {
      return c;
    }
    for (vtkIdType i = 0; i < x->GetNumberOfIds(); ++i)
    {
      if (x->GetId(i) != y->GetId(i))
      {
        return c;
      }
    }
  }
  return -1;
}

double MaxPointDistance(vtkPolyData* a, vtkPolyData* b)
{
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return largest;
}

std::pair<double, double> MeanAreaDistortionAndBound(
  vtkPolyData* blend, vtkPolyData* source, vtkPolyData* target, double alpha)
{
  vtkNew<vtkBlendDistortionFilter> distortion;
  distortion->SetBlendData(blend);
  distortion->AddReferenceData(source);
  distortion->AddReferenceData(target);
  distortion->SetAlpha(alpha);
  distortion->Update();
  vtkTable* table = distortion->GetOutput();
  const auto metric = [table](const char* name)
  { return table->GetColumnByName(name)->GetVariantValue(0).ToDouble(); };
  return { metric("TriangleAreaDistortionMean"),
    metric("InterpolatedLengthTriangleAreaDistortionMean") };
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

double NetworkFileDeviation(const std::vector<vtkPolyData*>& shapes,
  const std::vector<std::vector<double>>& weights, const std::string& file,
  const std::function<void(vtkSpringBlendFilter*)>& configure)
{
  vtkNew<vtkSpringNetworkFilter> network;
  network->SetSourceData(shapes[0]);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    network->AddTargetData(shapes[k]);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputConnection(network->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  if (writer->Write() != 1)
  {
    return INFINITY;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkSpringBlendFilter> direct, saved;
  direct->SetSourceData(shapes[0]);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    direct->AddTargetData(shapes[k]);
  }
  saved->SetInputConnection(0, reader->GetOutputPort());
  double diagonal = 0.0;
  {
    double bounds[6];
    shapes[0]->GetBounds(bounds);
    diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
      std::pow(bounds[5] - bounds[4], 2));
  }
  double largest = 0.0;
  for (vtkSpringBlendFilter* filter : { direct.Get(), saved.Get() })
  {
    if (configure)
    {
      configure(filter);
    }
  }
  for (const std::vector<double>& w : weights)
  {
    for (vtkSpringBlendFilter* filter : { direct.Get(), saved.Get() })
    {
      filter->SetWeights(w);
      filter->Update();
    }
    if (direct->GetSurfaceOutput()->GetNumberOfPoints() == 0 ||
      direct->GetSurfaceOutput()->GetNumberOfPoints() !=
        saved->GetSurfaceOutput()->GetNumberOfPoints())
    {
      return INFINITY;
    }
    largest = std::max(
      largest, MaxPointDistance(direct->GetSurfaceOutput(), saved->GetSurfaceOutput()) / diagonal);
  }
  return largest;
}

} // namespace springblend_test
