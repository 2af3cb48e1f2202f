// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringNetworkData.h"

#include "vtkSpringBlendConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/geometry/Geometry.h"

#include <array>
#include <cmath>
#include <limits>

namespace springblend_vtk
{

namespace
{

/// The kinds of cell in a network grid (cell data NetworkCell).
enum NetworkCell : int
{
  TetCell = 0,
  StructureSpringCell = 1,
  BendingSpringCell = 2,
  SurfaceTriangleCell = 3
};

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

std::string ShapeArrayName(size_t shape)
{
  return "Shape" + std::to_string(shape);
}

/// The field data name of target `target`'s (1-based) point array `name`.
std::string TargetArrayName(size_t target, const std::string& name)
{
  return "Target" + std::to_string(target) + "/" + name;
}

void AddField(vtkFieldData* field, const char* name, double value)
{
  field->AddArray(ToArray(name, Eigen::VectorXd::Constant(1, value)));
}

void AddIntField(vtkFieldData* field, const char* name, const std::vector<int>& values)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  field->AddArray(array);
}

void AddIdField(vtkFieldData* field, const char* name, vtkDataArray* ids)
{
  vtkNew<vtkIdTypeArray> array;
  array->DeepCopy(ids);
  array->SetName(name);
  field->AddArray(array);
}

/// The field data array `name` with `count` values (any count where `count` < 0); throws.
vtkDataArray* FieldArray(vtkUnstructuredGrid* grid, const char* name, vtkIdType count = -1)
{
  vtkDataArray* array = grid->GetFieldData()->GetArray(name);
  if (!array)
  {
    throw springblend::Error(std::string("the network has no '") + name +
      "' field data: it was not written by vtkSpringNetworkFilter, or it was edited");
  }
  if (count >= 0 && array->GetNumberOfValues() != count)
  {
    throw springblend::Error(std::string("the network's '") + name + "' field data has " +
      std::to_string(array->GetNumberOfValues()) + " values where " + std::to_string(count) +
      " belong");
  }
  return array;
}

double FieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  return FieldArray(grid, name, 1)->GetComponent(0, 0);
}

int FieldInt(vtkUnstructuredGrid* grid, const char* name)
{
  return static_cast<int>(std::lround(FieldValue(grid, name)));
}

std::vector<int> FieldInts(vtkUnstructuredGrid* grid, const char* name, vtkIdType count = -1)
{
  vtkDataArray* array = FieldArray(grid, name, count);
  std::vector<int> values(static_cast<size_t>(array->GetNumberOfValues()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = static_cast<int>(std::lround(array->GetComponent(static_cast<vtkIdType>(i), 0)));
  }
  return values;
}

Eigen::VectorXd FieldVector(vtkUnstructuredGrid* grid, const char* name, vtkIdType count)
{
  vtkDataArray* array = FieldArray(grid, name, count);
  Eigen::VectorXd values(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    values[i] = array->GetComponent(i, 0);
  }
  return values;
}

springblend::Points PointsOf(vtkDataArray* array)
{
  springblend::Points points(array->GetNumberOfTuples(), 3);
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      points(i, c) = array->GetComponent(i, c);
    }
  }
  return points;
}

vtkSmartPointer<vtkDoubleArray> CoordinateArray(const char* name, const springblend::Points& points)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    array->SetTuple3(i, points(i, 0), points(i, 1), points(i, 2));
  }
  return array;
}

/// The cells: tets, springs, surface triangles, in the network's order.
void WriteCells(const springblend::SpringNetwork& network, vtkUnstructuredGrid* grid)
{
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> types;
  vtkNew<vtkIntArray> kinds;
  kinds->SetName("NetworkCell");
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    const vtkIdType ids[4] = { network.Tets(t, 0), network.Tets(t, 1), network.Tets(t, 2),
      network.Tets(t, 3) };
    cells->InsertNextCell(4, ids);
    types->InsertNextValue(VTK_TETRA);
    kinds->InsertNextValue(TetCell);
  }
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    const vtkIdType ids[2] = { network.Ends(s, 0), network.Ends(s, 1) };
    cells->InsertNextCell(2, ids);
    types->InsertNextValue(VTK_LINE);
    kinds->InsertNextValue(network.Types[s] == springblend::SpringType::Structure
        ? StructureSpringCell
        : BendingSpringCell);
  }
  for (Eigen::Index f = 0; f < network.SurfaceTriangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { network.SurfaceTriangles(f, 0), network.SurfaceTriangles(f, 1),
      network.SurfaceTriangles(f, 2) };
    cells->InsertNextCell(3, ids);
    types->InsertNextValue(VTK_TRIANGLE);
    kinds->InsertNextValue(SurfaceTriangleCell);
  }
  grid->SetCells(types, cells);
  grid->GetCellData()->AddArray(kinds);
}

/// Cell data to look at: the springs' stiffness; per target, each tet's volume and each
/// spring's rest length over the source's, and per tet the targets that invert it.
void WriteQuality(const springblend::BuiltNetwork& built, vtkUnstructuredGrid* grid)
{
  const springblend::SpringNetwork& network = built.Network;
  const vtkIdType tets = network.Tets.rows(), springs = network.NumberOfSprings();
  const vtkIdType cells = grid->GetNumberOfCells();
  vtkNew<vtkDoubleArray> stiffness;
  stiffness->SetName("Stiffness");
  stiffness->SetNumberOfTuples(cells);
  stiffness->Fill(NaN);
  for (vtkIdType s = 0; s < springs; ++s)
  {
    stiffness->SetValue(tets + s, network.Stiffness[s]);
  }
  grid->GetCellData()->AddArray(stiffness);
  const Eigen::VectorXd sourceVolumes =
    springblend::TetrahedronVolumes(built.Shapes[0], network.Tets);
  const Eigen::VectorXd sourceLengths = network.Lengths(built.Shapes[0]);
  vtkNew<vtkIntArray> inverted;
  inverted->SetName("InvertingShapes");
  inverted->SetNumberOfTuples(cells);
  inverted->Fill(0);
  for (size_t k = 1; k < built.Shapes.size(); ++k)
  {
    const Eigen::VectorXd volumes = springblend::TetrahedronVolumes(built.Shapes[k], network.Tets);
    const Eigen::VectorXd lengths = network.Lengths(built.Shapes[k]);
    vtkNew<vtkDoubleArray> ratio;
    ratio->SetName(("VolumeRatio" + std::to_string(k)).c_str());
    ratio->SetNumberOfTuples(cells);
    ratio->Fill(NaN);
    vtkNew<vtkDoubleArray> lengthRatio;
    lengthRatio->SetName(("RestLengthRatio" + std::to_string(k)).c_str());
    lengthRatio->SetNumberOfTuples(cells);
    lengthRatio->Fill(NaN);
    for (vtkIdType t = 0; t < tets; ++t)
    {
      ratio->SetValue(t, volumes[t] / sourceVolumes[t]);
      if (!(volumes[t] / sourceVolumes[t] > 0.0))
      {
        inverted->SetValue(t, inverted->GetValue(t) + 1);
      }
    }
    for (vtkIdType s = 0; s < springs; ++s)
    {
      lengthRatio->SetValue(tets + s, lengths[s] / sourceLengths[s]);
    }
    grid->GetCellData()->AddArray(ratio);
    grid->GetCellData()->AddArray(lengthRatio);
  }
  grid->GetCellData()->AddArray(inverted);
  grid->GetCellData()->SetActiveScalars(built.Shapes.size() > 1 ? "VolumeRatio1" : "NetworkCell");
}

void WriteShell(const springblend::Shell& shell, vtkFieldData* field)
{
  field->AddArray(ToArray("ShellDepth", shell.Depth));
  field->AddArray(ToArray("ShellSmoothing", shell.Smoothing));
  AddField(field, "ShellSide", shell.Side);
  AddIntField(field, "ShellLayers", { shell.Layers });
  AddIntField(field, "ShellNormalSmoothing", { shell.NormalSmoothing });
  AddIntField(field, "ShellThinnedPoints", { shell.ThinnedPoints });
  AddIntField(field, "ShellDroppedTets", { shell.DroppedTets });
  vtkNew<vtkIntArray> tets;
  tets->SetName("ShellTets");
  tets->SetNumberOfComponents(4);
  tets->SetNumberOfTuples(shell.Tets.rows());
  for (Eigen::Index t = 0; t < shell.Tets.rows(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      tets->SetComponent(t, c, shell.Tets(t, c));
    }
  }
  field->AddArray(tets);
  vtkNew<vtkStringArray> warning;
  warning->SetName("ShellWarning");
  warning->InsertNextValue(shell.Warning);
  field->AddArray(warning);
}

springblend::Shell ReadShell(
  vtkUnstructuredGrid* grid, const springblend::Points& source, int surface)
{
  springblend::Shell shell;
  shell.Coordinates = source;
  shell.Depth = FieldVector(grid, "ShellDepth", surface);
  shell.Smoothing = FieldVector(grid, "ShellSmoothing", surface);
  shell.Side = FieldValue(grid, "ShellSide");
  shell.Layers = FieldInt(grid, "ShellLayers");
  shell.NormalSmoothing = FieldInt(grid, "ShellNormalSmoothing");
  shell.ThinnedPoints = FieldInt(grid, "ShellThinnedPoints");
  shell.DroppedTets = FieldInt(grid, "ShellDroppedTets");
  vtkDataArray* tets = FieldArray(grid, "ShellTets");
  if (tets->GetNumberOfComponents() != 4)
  {
    throw springblend::Error("the network's 'ShellTets' field data is not 4 corners per tet");
  }
  shell.Tets.resize(tets->GetNumberOfTuples(), 4);
  for (vtkIdType t = 0; t < tets->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      shell.Tets(t, c) = static_cast<int>(tets->GetComponent(t, c));
    }
  }
  auto* warning =
    vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("ShellWarning"));
  shell.Warning = warning && warning->GetNumberOfValues() > 0 ? warning->GetValue(0) : "";
  return shell;
}

/// The network's cells back: tets, springs and surface triangles, by their NetworkCell.
void ReadCells(vtkUnstructuredGrid* grid, springblend::SpringNetwork& network)
{
  vtkDataArray* kinds = grid->GetCellData()->GetArray("NetworkCell");
  if (!kinds || kinds->GetNumberOfTuples() != grid->GetNumberOfCells())
  {
    throw springblend::Error(
      "the network has no 'NetworkCell' cell data: it was not written by vtkSpringNetworkFilter, "
      "or it was edited");
  }
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<int, 2>> ends;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    const int kind = static_cast<int>(kinds->GetComponent(c, 0));
    const vtkIdType expected = kind == TetCell ? 4 : (kind == SurfaceTriangleCell ? 3 : 2);
    if (kind < TetCell || kind > SurfaceTriangleCell || ids->GetNumberOfIds() != expected)
    {
      throw springblend::Error("the network's cell " + std::to_string(c) +
        " is not a tet, a spring or a surface triangle as its NetworkCell says");
    }
    if (kind == TetCell)
    {
      tets.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
        static_cast<int>(ids->GetId(2)), static_cast<int>(ids->GetId(3)) });
    }
    else if (kind == SurfaceTriangleCell)
    {
      triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
        static_cast<int>(ids->GetId(2)) });
    }
    else
    {
      ends.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)) });
      network.Types.push_back(kind == StructureSpringCell ? springblend::SpringType::Structure
                                                          : springblend::SpringType::Bending);
    }
  }
  network.Tets.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    network.Tets.row(t) << tets[t][0], tets[t][1], tets[t][2], tets[t][3];
  }
  network.SurfaceTriangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    network.SurfaceTriangles.row(f) << triangles[f][0], triangles[f][1], triangles[f][2];
  }
  network.Ends.resize(static_cast<Eigen::Index>(ends.size()), 2);
  for (size_t s = 0; s < ends.size(); ++s)
  {
    network.Ends.row(s) << ends[s][0], ends[s][1];
  }
  vtkDataArray* stiffness = grid->GetCellData()->GetArray("Stiffness");
  if (!stiffness || stiffness->GetNumberOfTuples() != grid->GetNumberOfCells())
  {
    throw springblend::Error("the network has no 'Stiffness' cell data");
  }
  network.Stiffness.resize(network.NumberOfSprings());
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    network.Stiffness[s] = stiffness->GetComponent(network.Tets.rows() + s, 0);
  }
}

} // namespace

springblend::BuildOptions BuildOptionsOf(const NetworkParameters& parameters)
{
  springblend::BuildOptions options;
  options.Mode = static_cast<springblend::NetworkMode>(parameters.Mode);
  options.Stiffness.Structure = parameters.StructureStiffness;
  options.Stiffness.Bending = parameters.BendingStiffness;
  options.Tetrahedralization.RadiusEdgeRatio = parameters.RadiusEdgeRatio;
  options.Tetrahedralization.MaxVolumeFraction = parameters.MaxTetVolume;
  options.Shell.Thickness = parameters.ShellThickness;
  options.Embedding.Equilibrium.Tolerance = parameters.Tolerance;
  options.Embedding.Equilibrium.GradientTolerance = parameters.Tolerance;
  options.Embedding.Equilibrium.MaxIterations = parameters.MaxIterations;
  options.Embedding.Equilibrium.Linear =
    static_cast<springblend::LinearSolver>(parameters.LinearSolver);
  return options;
}

size_t NetworkShapeCount(vtkUnstructuredGrid* network)
{
  return static_cast<size_t>(std::max(FieldInt(network, "NumberOfShapes"), 0));
}

void WriteTargetArrays(const std::vector<vtkPolyData*>& shapes, vtkUnstructuredGrid* grid)
{
  for (size_t t = 1; t < shapes.size(); ++t)
  {
    vtkPointData* data = shapes[t]->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = data->GetArray(a);
      if (array && array->GetName() && array->GetNumberOfComponents() == 1 &&
        array->GetNumberOfTuples() == shapes[0]->GetNumberOfPoints())
      {
        vtkNew<vtkDoubleArray> copy;
        copy->DeepCopy(array);
        copy->SetName(TargetArrayName(t, array->GetName()).c_str());
        grid->GetFieldData()->AddArray(copy);
      }
    }
  }
}

std::vector<Eigen::VectorXd> NetworkWeightMaps(vtkUnstructuredGrid* network, const char* name)
{
  const size_t shapes = NetworkShapeCount(network);
  const int surface = FieldInt(network, "NumberOfSurfacePoints");
  std::vector<Eigen::VectorXd> maps(shapes > 0 ? shapes - 1 : 0);
  for (size_t k = 1; name && *name && k <= maps.size(); ++k)
  {
    vtkDataArray* array = network->GetFieldData()->GetArray(TargetArrayName(k, name).c_str());
    if (!array)
    {
      continue; // this target applies everywhere
    }
    if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != surface)
    {
      throw springblend::Error("the weight map '" + std::string(name) + "' of target " +
        std::to_string(k) + " in the network is not one value per surface point");
    }
    maps[k - 1].resize(surface);
    for (int i = 0; i < surface; ++i)
    {
      maps[k - 1][i] = array->GetComponent(i, 0);
      if (!std::isfinite(maps[k - 1][i]))
      {
        throw springblend::Error("the weight map '" + std::string(name) + "' of target " +
          std::to_string(k) + " in the network has non-finite values");
      }
    }
  }
  return maps;
}

bool IsNetwork(vtkDataObject* data)
{
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  return grid && grid->GetFieldData()->GetAbstractArray(NetworkVersionName) != nullptr;
}

void WriteNetwork(const NetworkData& network, vtkUnstructuredGrid* grid)
{
  const springblend::BuiltNetwork& built = network.Built;
  grid->Initialize();
  grid->SetPoints(ToPoints(built.Shapes[0]));
  WriteCells(built.Network, grid);
  WriteQuality(built, grid);
  for (size_t k = 1; k < built.Shapes.size(); ++k)
  {
    grid->GetPointData()->AddArray(CoordinateArray(ShapeArrayName(k).c_str(), built.Shapes[k]));
  }
  vtkFieldData* field = grid->GetFieldData();
  const NetworkParameters& p = network.Parameters;
  AddIntField(field, NetworkVersionName, { NetworkVersion });
  AddIntField(field, "NumberOfShapes", { static_cast<int>(built.Shapes.size()) });
  AddIntField(field, "NumberOfSurfacePoints", { built.Network.NumberOfSurfacePoints });
  AddIntField(field, "NetworkMode", { p.Mode });
  AddField(field, "StructureStiffness", p.StructureStiffness);
  AddField(field, "BendingStiffness", p.BendingStiffness);
  AddField(field, "TetGenRadiusEdgeRatio", p.RadiusEdgeRatio);
  AddField(field, "MaxTetVolume", p.MaxTetVolume);
  AddField(field, "ShellThickness", p.ShellThickness);
  AddField(field, "Tolerance", p.Tolerance);
  AddIntField(field, "MaxIterations", { p.MaxIterations });
  AddIntField(field, "LinearSolver", { p.LinearSolver });
  AddField(field, "TetrahedralizeSeconds", network.TetrahedralizeSeconds);
  AddField(field, "EmbedSeconds", network.EmbedSeconds);
  AddIntField(field, "InvertedTets", network.InvertedTets);
  AddIntField(field, "Representative", built.Representative);
  AddIntField(
    field, "Cleaning", { built.WeldedPoints, built.UnreferencedPoints, built.DroppedTriangles });
  AddIdField(field, "SourcePolygonOffsets", network.SourcePolys->GetOffsetsArray());
  AddIdField(field, "SourcePolygonConnectivity", network.SourcePolys->GetConnectivityArray());
  AddIntField(field, "HasShell", { built.HasShell ? 1 : 0 });
  if (built.HasShell)
  {
    WriteShell(built.ShellGeometry, field);
  }
}

NetworkData ReadNetwork(vtkUnstructuredGrid* grid)
{
  if (!IsNetwork(grid))
  {
    throw springblend::Error("not a spring network: no '" + std::string(NetworkVersionName) +
      "' field data (make one with vtkSpringNetworkFilter or `springblend network`)");
  }
  const int version = FieldInt(grid, NetworkVersionName);
  if (version != NetworkVersion)
  {
    throw springblend::Error("the network is format version " + std::to_string(version) +
      "; this SpringBlend reads version " + std::to_string(NetworkVersion));
  }
  NetworkData network;
  springblend::BuiltNetwork& built = network.Built;
  const int shapes = FieldInt(grid, "NumberOfShapes");
  const vtkIdType count = grid->GetNumberOfPoints();
  built.Network.NumberOfPoints = static_cast<int>(count);
  built.Network.NumberOfSurfacePoints = FieldInt(grid, "NumberOfSurfacePoints");
  if (count == 0 || shapes < 2 || built.Network.NumberOfSurfacePoints > count ||
    built.Network.NumberOfSurfacePoints <= 0)
  {
    throw springblend::Error("the network has " + std::to_string(count) + " points, " +
      std::to_string(built.Network.NumberOfSurfacePoints) + " of them on the surface, and " +
      std::to_string(shapes) + " shapes");
  }
  ReadCells(grid, built.Network);
  built.Shapes.push_back(PointsOf(grid->GetPoints()->GetData()));
  for (int k = 1; k < shapes; ++k)
  {
    vtkDataArray* array = grid->GetPointData()->GetArray(ShapeArrayName(k).c_str());
    if (!array || array->GetNumberOfComponents() != 3 || array->GetNumberOfTuples() != count)
    {
      throw springblend::Error("the network's '" + ShapeArrayName(k) +
        "' point data is missing or not one point per network point (" + std::to_string(count) +
        ")");
    }
    built.Shapes.push_back(PointsOf(array));
  }
  NetworkParameters& p = network.Parameters;
  p.Mode = FieldInt(grid, "NetworkMode");
  p.StructureStiffness = FieldValue(grid, "StructureStiffness");
  p.BendingStiffness = FieldValue(grid, "BendingStiffness");
  p.RadiusEdgeRatio = FieldValue(grid, "TetGenRadiusEdgeRatio");
  p.MaxTetVolume = FieldValue(grid, "MaxTetVolume");
  p.ShellThickness = FieldValue(grid, "ShellThickness");
  p.Tolerance = FieldValue(grid, "Tolerance");
  p.MaxIterations = FieldInt(grid, "MaxIterations");
  p.LinearSolver = FieldInt(grid, "LinearSolver");
  built.Embedding = BuildOptionsOf(p).Embedding;
  network.TetrahedralizeSeconds = FieldValue(grid, "TetrahedralizeSeconds");
  network.EmbedSeconds = FieldValue(grid, "EmbedSeconds");
  network.InvertedTets = FieldInts(grid, "InvertedTets", shapes);
  built.Representative = FieldInts(grid, "Representative");
  const std::vector<int> cleaning = FieldInts(grid, "Cleaning", 3);
  built.WeldedPoints = cleaning[0];
  built.UnreferencedPoints = cleaning[1];
  built.DroppedTriangles = cleaning[2];
  built.HasShell = FieldInt(grid, "HasShell") != 0;
  const int surface = static_cast<int>(built.Representative.size());
  if (surface != built.Network.NumberOfSurfacePoints)
  {
    throw springblend::Error("the network's 'Representative' field data has " +
      std::to_string(surface) + " values for " +
      std::to_string(built.Network.NumberOfSurfacePoints) + " surface points");
  }
  if (built.HasShell)
  {
    built.ShellGeometry = ReadShell(grid, built.Shapes[0], surface);
  }
  // The source's polygons, as the source had them, and their triangulation.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->DeepCopy(FieldArray(grid, "SourcePolygonOffsets"));
  connectivity->DeepCopy(FieldArray(grid, "SourcePolygonConnectivity"));
  network.SourcePolys = vtkSmartPointer<vtkCellArray>::New();
  if (offsets->GetNumberOfValues() < 2 || offsets->GetValue(0) != 0 ||
    offsets->GetValue(offsets->GetNumberOfValues() - 1) != connectivity->GetNumberOfValues() ||
    (connectivity->GetNumberOfValues() > 0 &&
      (connectivity->GetRange()[0] < 0 || connectivity->GetRange()[1] >= surface)))
  {
    throw springblend::Error("the network's source polygons are not polygons over its " +
      std::to_string(surface) + " surface points");
  }
  network.SourcePolys->SetData(offsets, connectivity);
  for (const springblend::Points& shape : built.Shapes)
  {
    network.Surfaces.push_back(shape.topRows(surface));
  }
  vtkNew<vtkPolyData> source;
  vtkNew<vtkPoints> sourcePoints;
  sourcePoints->SetNumberOfPoints(surface);
  source->SetPoints(sourcePoints);
  source->SetPolys(network.SourcePolys);
  const std::string fault = ExtractTriangles(source, "the network's source", network.Triangles);
  if (!fault.empty())
  {
    throw springblend::Error(fault);
  }
  return network;
}

} // namespace springblend_vtk
