// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: vtkSpringBlendFilter's outputs.
#include "vtkSpringBlendOutputs.h"

#include "vtkSpringBlendConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/geometry/Geometry.h"

#include <initializer_list>

namespace springblend_vtk
{

namespace
{

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fd->AddArray(array);
}

/// Cells of one size, a row of point ids each, in one connectivity array (not cell by cell:
/// inserting the ICT face's tets and springs one by one was a noticeable part of every update;
/// bench/README.md).
template <class Rows>
vtkSmartPointer<vtkCellArray> FixedSizeCells(const Rows& rows)
{
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(rows.rows() * rows.cols());
  vtkIdType* ids = connectivity->GetPointer(0);
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
  {
    for (Eigen::Index c = 0; c < rows.cols(); ++c)
    {
      *ids++ = rows(r, c);
    }
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(static_cast<vtkIdType>(rows.cols()), connectivity);
  return cells;
}

/// The tets (or triangles) of the network, with VolumeError and Inverted per tet.
void AddMeshCells(const BlendOutputs& blend, vtkUnstructuredGrid* mesh)
{
  const springblend::SpringNetwork& network = blend.Network;
  if (!network.IsVolumetric())
  {
    mesh->SetCells(VTK_TRIANGLE, FixedSizeCells(network.SurfaceTriangles));
    return;
  }
  const Eigen::VectorXd volumes =
    springblend::TetrahedronVolumes(blend.Blend.Coordinates, network.Tets);
  const std::vector<bool> inverted =
    springblend::InvertedTetrahedra(volumes, blend.ShapeTetVolumes[0]);
  vtkNew<vtkUnsignedCharArray> invertedArray;
  invertedArray->SetName("Inverted");
  invertedArray->SetNumberOfTuples(network.Tets.rows());
  // Where an embedding left a tet inverted: the target surface did not allow it there.
  vtkNew<vtkUnsignedCharArray> embeddingInverted;
  embeddingInverted->SetName("EmbeddingInverted");
  embeddingInverted->SetNumberOfTuples(network.Tets.rows());
  embeddingInverted->Fill(0);
  for (size_t k = 1; k < blend.ShapeTetVolumes.size(); ++k)
  {
    const std::vector<bool> inShape =
      springblend::InvertedTetrahedra(blend.ShapeTetVolumes[k], blend.ShapeTetVolumes[0]);
    for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
    {
      if (inShape[t])
      {
        embeddingInverted->SetValue(t, 1);
      }
    }
  }
  mesh->SetCells(VTK_TETRA, FixedSizeCells(network.Tets));
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    invertedArray->SetValue(t, inverted[t] ? 1 : 0);
  }
  mesh->GetCellData()->AddArray(ToArray("VolumeError",
    springblend::TetrahedronVolumeErrors(
      volumes, springblend::WeightedSum(blend.ShapeTetVolumes, blend.Weights))));
  mesh->GetCellData()->AddArray(invertedArray);
  mesh->GetCellData()->AddArray(embeddingInverted);
}

/// Output 1; returns the per-spring strains.
Eigen::VectorXd WriteSprings(
  const BlendOutputs& blend, vtkPoints* points, vtkUnstructuredGrid* springs)
{
  const springblend::SpringNetwork& network = blend.Network;
  const Eigen::VectorXd lengths = network.Lengths(blend.Blend.Coordinates);
  const Eigen::VectorXd strains = springblend::SpringStrains(lengths, blend.Blend.RestLengths);
  springs->SetPoints(points);
  springs->SetCells(VTK_LINE, FixedSizeCells(network.Ends));
  vtkNew<vtkIntArray> springType;
  springType->SetName("SpringType");
  springType->SetNumberOfTuples(network.NumberOfSprings());
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    springType->SetValue(s, static_cast<int>(network.Types[s]));
  }
  vtkCellData* cellData = springs->GetCellData();
  cellData->AddArray(ToArray("Strain", strains));
  cellData->AddArray(ToArray("RestLength", blend.Blend.RestLengths));
  cellData->AddArray(ToArray("Length", lengths));
  cellData->AddArray(springType);
  cellData->AddArray(ToArray("Stiffness", network.Stiffness));
  return strains;
}

/// The point data of output 0 (the surface points' part of it goes to output 2).
std::vector<vtkSmartPointer<vtkDataArray>> MakePointData(
  const BlendOutputs& blend, const Eigen::VectorXd& springStrains)
{
  const springblend::BlendResult& result = blend.Blend;
  const vtkIdType pointCount = blend.Network.NumberOfPoints;
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(pointCount);
  vtkNew<vtkUnsignedCharArray> contact;
  contact->SetName("Contact");
  contact->SetNumberOfTuples(pointCount);
  vtkNew<vtkDoubleArray> contactForce;
  contactForce->SetName("ContactForce");
  contactForce->SetNumberOfTuples(pointCount);
  vtkNew<vtkUnsignedCharArray> selfContact;
  selfContact->SetName("SelfContact");
  selfContact->SetNumberOfTuples(pointCount);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    const Eigen::RowVector3d d = result.Coordinates.row(i) - result.LinearCoordinates.row(i);
    displacement->SetTuple3(i, d[0], d[1], d[2]);
    const bool held = i < result.ContactDepth.size() && result.ContactDepth[i] > 0.0;
    contact->SetValue(i, held ? 1 : 0);
    contactForce->SetValue(i, held ? result.ContactForce[i] : 0.0);
    const bool selfHeld =
      static_cast<size_t>(i) < result.SelfContact.size() && result.SelfContact[i];
    selfContact->SetValue(i, selfHeld ? 1 : 0);
  }
  const vtkSmartPointer<vtkDoubleArray> strain = ToArray(
    "Strain", springblend::LargestAbsoluteAtPoints(blend.Network.Ends, springStrains, pointCount));
  return { strain, displacement, contact, contactForce, selfContact };
}

/// The first `count` tuples of each array.
void AddLeadingTuples(const std::vector<vtkSmartPointer<vtkDataArray>>& arrays, vtkIdType count,
  vtkPointData* pointData)
{
  for (vtkDataArray* array : arrays)
  {
    vtkSmartPointer<vtkDataArray> part = vtk::TakeSmartPointer(array->NewInstance());
    part->SetName(array->GetName());
    part->SetNumberOfComponents(array->GetNumberOfComponents());
    part->SetNumberOfTuples(count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      part->SetTuple(i, i, array);
    }
    pointData->AddArray(part);
  }
}

vtkSmartPointer<vtkDoubleArray> MakeTimings(const springblend::SolveTimings& timings)
{
  vtkNew<vtkDoubleArray> array; // where SolveSeconds went
  array->SetName("SolveTimings");
  array->SetNumberOfComponents(5);
  array->SetComponentName(0, "Assembly");
  array->SetComponentName(1, "Factorization");
  array->SetComponentName(2, "Triangular");
  array->SetComponentName(3, "Energy");
  array->SetComponentName(4, "TriangularSolves");
  const double values[5] = { timings.Assembly, timings.Factorization, timings.Triangular,
    timings.Energy, static_cast<double>(timings.TriangularSolves) };
  array->InsertNextTuple(values);
  return array;
}

void AddDistortion(
  vtkFieldData* fieldData, const char* prefix, const springblend::DistortionMetrics& metrics)
{
  const std::string p = prefix;
  AddFieldValue(fieldData, (p + "VolumeError").c_str(), metrics.VolumeError);
  AddFieldValue(fieldData, (p + "AreaError").c_str(), metrics.AreaError);
  AddFieldValue(
    fieldData, (p + "TriangleAreaDistortionMean").c_str(), metrics.TriangleAreaDistortionMean);
  AddFieldValue(
    fieldData, (p + "TriangleAreaDistortionMax").c_str(), metrics.TriangleAreaDistortionMax);
  // The worst triangle, under the name the summaries use.
  AddFieldValue(
    fieldData, (p + "MaxTriangleDistortion").c_str(), metrics.TriangleAreaDistortionMax);
  AddFieldValue(fieldData, (p + "TrianglesLeftOut").c_str(), metrics.TrianglesLeftOut);
}

vtkSmartPointer<vtkFieldData> MakeFieldData(const BlendOutputs& blend)
{
  const springblend::BlendResult& result = blend.Blend;
  std::vector<const springblend::Points*> references;
  for (const springblend::Points& shape : blend.Surfaces)
  {
    references.push_back(&shape);
  }
  // Inverted tets of the result, of the linear blend and of the embeddings (any target).
  int invertedTets = 0, linearInvertedTets = 0, embeddingInvertedTets = 0;
  if (blend.Network.IsVolumetric())
  {
    const Eigen::VectorXd& sourceVolumes = blend.ShapeTetVolumes[0];
    auto inverted = [&](const springblend::Points& x)
    {
      return springblend::CountInvertedTetrahedra(
        springblend::TetrahedronVolumes(x, blend.Network.Tets), sourceVolumes);
    };
    invertedTets = inverted(result.Coordinates);
    linearInvertedTets = inverted(result.LinearCoordinates);
    for (size_t k = 1; k < blend.ShapeTetVolumes.size(); ++k)
    {
      embeddingInvertedTets +=
        springblend::CountInvertedTetrahedra(blend.ShapeTetVolumes[k], sourceVolumes);
    }
  }
  vtkNew<vtkFieldData> fieldData;
  AddFieldValue(fieldData, "Alpha", blend.Alpha);
  fieldData->AddArray(ToArray(
    "Weights", Eigen::Map<const Eigen::VectorXd>(blend.Weights.data(), blend.Weights.size())));
  AddFieldValue(fieldData, "Converged", result.Report.Converged ? 1.0 : 0.0);
  AddFieldValue(fieldData, "Iterations", result.TotalIterations);
  AddFieldValue(fieldData, "Factorizations", result.TotalFactorizations);
  // 0 Cholesky, 1 multigrid (vtkSpringBlendFilter::LinearSolvers): what Automatic chose.
  AddFieldValue(fieldData, "LinearSolver", static_cast<double>(result.Report.Linear));
  // The path the final solve took, in words (minimizers, linear algebra, and why).
  vtkNew<vtkStringArray> path;
  path->SetName("SolvePath");
  path->InsertNextValue(result.Report.Path);
  fieldData->AddArray(path);
  AddFieldValue(fieldData, "Residual", result.Report.Residual);
  AddFieldValue(fieldData, "Energy", result.Report.Energy);
  AddDistortion(fieldData, "",
    springblend::ComputeDistortion(result.Coordinates, blend.Triangles, references, blend.Weights));
  AddFieldValue(fieldData, "MaxPenetration", result.MaxPenetration);
  AddFieldValue(fieldData, "ContactPoints", (result.ContactDepth.array() > 0.0).count());
  AddFieldValue(fieldData, "SolveSeconds", result.Seconds);
  fieldData->AddArray(MakeTimings(result.TotalTimings));
  AddFieldValue(fieldData, "TetrahedralizeSeconds", blend.TetrahedralizeSeconds);
  AddFieldValue(fieldData, "EmbedSeconds", blend.EmbedSeconds);
  AddFieldValue(fieldData, "InvertedTets", invertedTets);
  AddFieldValue(fieldData, "LinearInvertedTets", linearInvertedTets);
  AddFieldValue(fieldData, "EmbeddingInvertedTets", embeddingInvertedTets);
  AddFieldValue(fieldData, "ClampedRestLengths", result.ClampedRestLengths);
  AddFieldValue(fieldData, "SelfIntersections", result.SelfIntersections);
  AddFieldValue(fieldData, "OwnSelfIntersections", result.OwnSelfIntersections);
  AddFieldValue(fieldData, "SelfContactPairs", result.SelfContactPairs);
  AddDistortion(fieldData, "Linear",
    springblend::ComputeDistortion(
      result.LinearCoordinates, blend.Triangles, references, blend.Weights));
  return fieldData;
}

} // namespace

void WriteBlendOutputs(const BlendOutputs& blend, vtkCellArray* sourcePolys,
  vtkUnstructuredGrid* mesh, vtkUnstructuredGrid* springs, vtkPolyData* surface)
{
  const vtkSmartPointer<vtkPoints> points = ToPoints(blend.Blend.Coordinates);
  mesh->SetPoints(points);
  AddMeshCells(blend, mesh);
  const Eigen::VectorXd strains = WriteSprings(blend, points, springs);
  const std::vector<vtkSmartPointer<vtkDataArray>> pointData = MakePointData(blend, strains);
  for (vtkDataArray* array : pointData)
  {
    mesh->GetPointData()->AddArray(array);
  }
  mesh->GetPointData()->SetActiveScalars("Strain");

  const vtkIdType surfaceCount = blend.Network.NumberOfSurfacePoints;
  surface->SetPoints(ToPoints(blend.Blend.Coordinates.topRows(surfaceCount)));
  surface->SetPolys(sourcePolys);
  AddLeadingTuples(pointData, surfaceCount, surface->GetPointData());
  surface->GetPointData()->SetActiveScalars("Strain");

  const vtkSmartPointer<vtkFieldData> fieldData = MakeFieldData(blend);
  mesh->SetFieldData(fieldData);
  vtkNew<vtkFieldData> surfaceFieldData;
  surfaceFieldData->DeepCopy(fieldData);
  surface->SetFieldData(surfaceFieldData);
}

} // namespace springblend_vtk
