// Helpers for the vtkSpringBlendFilter tests: shapes as vtkPolyData, an observer that
// collects errors and warnings, field data access.
#pragma once

#include "TestShapes.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace springblend_test
{

inline vtkSmartPointer<vtkPolyData> ToPolyData(const Surface& surface)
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

/// The points of a vtkPolyData as the solver's #P by 3 array.
inline springblend::Points ToPoints(vtkPolyData* data)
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

inline vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(reader->GetOutput());
  return output;
}

/// Collects error and warning messages of the objects it observes.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string message = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? Errors : Warnings).push_back(message);
  }
  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool HasError(const std::string& text) const { return Contains(Errors, text); }
  bool HasWarning(const std::string& text) const { return Contains(Warnings, text); }
  std::string AllErrors() const
  {
    std::string all;
    for (const std::string& e : Errors)
    {
      all += e + "\n";
    }
    return all;
  }
  std::vector<std::string> Errors, Warnings;

private:
  static bool Contains(const std::vector<std::string>& messages, const std::string& text)
  {
    for (const std::string& m : messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

inline double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

} // namespace springblend_test
