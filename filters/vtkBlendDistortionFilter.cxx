// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlendDistortionFilter.h"

#include "vtkSpringBlendConversion.h"
#include "vtkSpringBlendWeights.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"

#include <algorithm>
#include <cmath>
#include <set>

vtkStandardNewMacro(vtkBlendDistortionFilter);

vtkBlendDistortionFilter::vtkBlendDistortionFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkBlendDistortionFilter::SetBlendData(vtkPolyData* blend)
{
  this->SetInputDataInternal(0, blend);
}

void vtkBlendDistortionFilter::SetBlendConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkBlendDistortionFilter::AddReferenceData(vtkPolyData* reference)
{
  this->AddInputDataInternal(1, reference);
}

void vtkBlendDistortionFilter::AddReferenceConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(1, output);
}

void vtkBlendDistortionFilter::RemoveAllReferences()
{
  this->SetInputConnection(1, nullptr);
}

vtkSpringBlendCxxWeightsMacro(vtkBlendDistortionFilter, Weights);

vtkTable* vtkBlendDistortionFilter::GetMetricsOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkBlendDistortionFilter::GetSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkBlendDistortionFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // checked in RequestData, with a message
  }
  return 1;
}

int vtkBlendDistortionFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkBlendDistortionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  table->Initialize();
  surface->Initialize();

  std::vector<vtkPolyData*> inputs = { vtkPolyData::GetData(inputVector[0], 0) };
  std::vector<std::string> names = { "the blend" };
  const int referenceCount = inputVector[1]->GetNumberOfInformationObjects();
  if (referenceCount == 0)
  {
    vtkErrorMacro(<< "no reference shape: connect the shapes that were blended to input 1");
    return 0;
  }
  for (int r = 0; r < referenceCount; ++r)
  {
    inputs.push_back(vtkPolyData::GetData(inputVector[1], r));
    names.push_back("reference " + std::to_string(r));
  }
  std::vector<springblend::Points> shapes;
  springblend::Triangles triangles;
  std::string fault = springblend_vtk::ExtractCorrespondingShapes(inputs, names, shapes, triangles);
  std::vector<double> weights;
  if (fault.empty())
  {
    fault = springblend_vtk::ResolveWeights(this->Weights, this->Alpha, shapes.size() - 1, weights);
  }
  if (fault.empty() && weights.size() != shapes.size() - 1)
  {
    fault = "expected " + std::to_string(shapes.size() - 1) +
      " weights (one per reference, source first), got " + std::to_string(weights.size());
  }
  if (!fault.empty())
  {
    vtkErrorMacro(<< fault);
    return 0;
  }

  std::vector<const springblend::Points*> references;
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    references.push_back(&shapes[k]);
  }
  const springblend::Points& blend = shapes[0];
  const springblend::DistortionMetrics metrics =
    springblend::ComputeDistortion(blend, triangles, references, weights);
  const Eigen::VectorXd areaDistortion =
    springblend::TriangleAreaDistortion(blend, triangles, references, weights);
  const auto edges = springblend::UniqueEdges(triangles);
  const Eigen::VectorXd strains = springblend::EdgeStrains(blend, edges, references, weights);

  auto column = [&](const char* name, double value)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    table->AddColumn(array);
  };
  column("VolumeError", metrics.VolumeError);
  column("AreaError", metrics.AreaError);
  column("TriangleAreaDistortionMean", metrics.TriangleAreaDistortionMean);
  column("TriangleAreaDistortionMax", metrics.TriangleAreaDistortionMax);
  column("TrianglesLeftOut", metrics.TrianglesLeftOut);
  // Triangles that cross another one (the peers' "self-intersecting faces").
  std::set<int> crossing;
  for (const auto& pair : springblend::SelfIntersectingTrianglePairs(blend, triangles))
  {
    crossing.insert(pair.first);
    crossing.insert(pair.second);
  }
  column("SelfIntersectingTriangles", static_cast<double>(crossing.size()));
  column("EdgeStrainMean", strains.size() ? strains.cwiseAbs().mean() : 0.0);
  column("EdgeStrainMax", strains.size() ? strains.cwiseAbs().maxCoeff() : 0.0);
  // What a blend with exactly the interpolated edge lengths would have (no shape needed).
  double boundMean = 0.0, boundMax = 0.0;
  int boundLeftOut = 0;
  springblend::FiniteMeanAndMax(
    springblend::InterpolatedLengthAreaDistortion(triangles, references, weights), boundMean,
    boundMax, boundLeftOut);
  column("InterpolatedLengthTriangleAreaDistortionMean", boundMean);

  // The triangulated surface, coloured.
  vtkNew<vtkPoints> points;
  points->DeepCopy(inputs[0]->GetPoints());
  surface->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkDoubleArray> cellDistortion;
  cellDistortion->SetName("AreaDistortion");
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    polys->InsertNextCell(3, ids);
    cellDistortion->InsertNextValue(areaDistortion[f]);
  }
  surface->SetPolys(polys);
  surface->GetCellData()->AddArray(cellDistortion);
  surface->GetCellData()->SetActiveScalars("AreaDistortion");
  const vtkSmartPointer<vtkDoubleArray> pointStrain = springblend_vtk::ToArray("EdgeStrain",
    springblend::LargestAbsoluteAtPoints(edges, strains, points->GetNumberOfPoints()));
  surface->GetPointData()->AddArray(pointStrain);
  return 1;
}

void vtkBlendDistortionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Weights:";
  for (double w : this->Weights)
  {
    os << " " << w;
  }
  os << "\n";
}
