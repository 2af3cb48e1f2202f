#include "vtkSpringBlendFilter.h"

#include "vtkSpringBlendConversion.h"
#include "vtkSpringBlendObstacles.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/Blend.h"
#include "springblend/Geometry.h"
#include "springblend/SpringBlender.h"

#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkSpringBlendFilter);

namespace
{

/// The network properties: a change of any of them rebuilds the network.
struct NetworkParameters
{
  int Mode = -1;
  double StructureStiffness = 0.0;
  double BendingStiffness = 0.0;
  double RadiusEdgeRatio = 0.0;
  double MaxTetVolume = 0.0;
  bool operator==(const NetworkParameters& o) const
  {
    return Mode == o.Mode && StructureStiffness == o.StructureStiffness &&
      BendingStiffness == o.BendingStiffness && RadiusEdgeRatio == o.RadiusEdgeRatio &&
      MaxTetVolume == o.MaxTetVolume;
  }
};

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fd->AddArray(array);
}

std::string InputName(int port, int index)
{
  return port == 0 ? std::string("the source") : "target " + std::to_string(index + 1);
}

} // namespace

struct vtkSpringBlendFilter::Internals
{
  springblend::SpringBlender Blender;
  std::vector<double> Weights;
  std::vector<vtkIdType> Anchors;
  bool WarnedDefaultAnchors = false;

  // What the network was built from.
  bool Built = false;
  std::vector<vtkDataObject*> BuiltInputs;
  std::vector<vtkMTimeType> BuiltInputTimes;
  NetworkParameters BuiltParameters;
  springblend::Triangles Triangles;
  std::vector<springblend::Points> Surfaces; ///< per shape, the surface points
  std::vector<Eigen::VectorXd> ShapeTetVolumes;
};

vtkSpringBlendFilter::vtkSpringBlendFilter()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

vtkSpringBlendFilter::~vtkSpringBlendFilter()
{
  this->SetObstacleFunction(nullptr);
}

vtkCxxSetObjectMacro(vtkSpringBlendFilter, ObstacleFunction, vtkImplicitFunction);

vtkMTimeType vtkSpringBlendFilter::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->ObstacleFunction)
  {
    time = std::max(time, this->ObstacleFunction->GetMTime());
  }
  return time;
}

void vtkSpringBlendFilter::AddObstacleData(vtkPolyData* obstacle)
{
  this->AddInputDataInternal(2, obstacle);
}

void vtkSpringBlendFilter::AddObstacleConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(2, output);
}

void vtkSpringBlendFilter::RemoveAllObstacles()
{
  this->SetInputConnection(2, nullptr);
}

int vtkSpringBlendFilter::GetNumberOfObstacles()
{
  return this->GetNumberOfInputConnections(2);
}

void vtkSpringBlendFilter::SetAnchorPointIds(vtkIdList* ids)
{
  std::vector<vtkIdType> anchors;
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfIds(); ++i)
  {
    anchors.push_back(ids->GetId(i));
  }
  if (anchors != this->Impl->Anchors)
  {
    this->Impl->Anchors = anchors;
    this->Modified();
  }
}

void vtkSpringBlendFilter::GetAnchorPointIds(vtkIdList* ids)
{
  ids->Reset();
  for (vtkIdType id : this->Impl->Anchors)
  {
    ids->InsertNextId(id);
  }
}

void vtkSpringBlendFilter::SetNumberOfAnchorPointIds(int count)
{
  if (static_cast<size_t>(std::max(count, 0)) != this->Impl->Anchors.size())
  {
    this->Impl->Anchors.resize(std::max(count, 0), 0);
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetAnchorPointId(int index, vtkIdType id)
{
  if (index < 0)
  {
    vtkErrorMacro(<< "anchor index " << index << " is negative");
    return;
  }
  std::vector<vtkIdType>& anchors = this->Impl->Anchors;
  if (static_cast<size_t>(index) >= anchors.size())
  {
    anchors.resize(index + 1, 0);
  }
  if (anchors[index] != id)
  {
    anchors[index] = id;
    this->Modified();
  }
}

int vtkSpringBlendFilter::GetNumberOfAnchorPointIds()
{
  return static_cast<int>(this->Impl->Anchors.size());
}

void vtkSpringBlendFilter::RemoveAllAnchorPointIds()
{
  if (!this->Impl->Anchors.empty())
  {
    this->Impl->Anchors.clear();
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputDataInternal(0, source);
}

void vtkSpringBlendFilter::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkSpringBlendFilter::SetTargetData(vtkPolyData* target)
{
  this->SetInputDataInternal(1, target);
}

void vtkSpringBlendFilter::SetTargetConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSpringBlendFilter::AddTargetData(vtkPolyData* target)
{
  this->AddInputDataInternal(1, target);
}

void vtkSpringBlendFilter::AddTargetConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(1, output);
}

void vtkSpringBlendFilter::RemoveAllTargets()
{
  this->SetInputConnection(1, nullptr);
}

int vtkSpringBlendFilter::GetNumberOfTargets()
{
  return this->GetNumberOfInputConnections(1);
}

void vtkSpringBlendFilter::SetWeights(const std::vector<double>& weights)
{
  if (weights != this->Impl->Weights)
  {
    this->Impl->Weights = weights;
    this->Modified();
  }
}

void vtkSpringBlendFilter::SetWeights(vtkDoubleArray* weights)
{
  std::vector<double> values;
  if (weights)
  {
    for (vtkIdType i = 0; i < weights->GetNumberOfValues(); ++i)
    {
      values.push_back(weights->GetValue(i));
    }
  }
  this->SetWeights(values);
}

std::vector<double> vtkSpringBlendFilter::GetWeights() const
{
  return this->Impl->Weights;
}

void vtkSpringBlendFilter::SetNumberOfWeights(int count)
{
  std::vector<double> weights = this->Impl->Weights;
  weights.resize(std::max(count, 0), 0.0);
  this->SetWeights(weights);
}

void vtkSpringBlendFilter::SetWeight(int index, double weight)
{
  if (index < 0)
  {
    vtkErrorMacro(<< "weight index " << index << " is negative");
    return;
  }
  std::vector<double> weights = this->Impl->Weights;
  if (static_cast<size_t>(index) >= weights.size())
  {
    weights.resize(index + 1, 0.0);
  }
  weights[index] = weight;
  this->SetWeights(weights);
}

int vtkSpringBlendFilter::GetNumberOfWeights() const
{
  return static_cast<int>(this->Impl->Weights.size());
}

void vtkSpringBlendFilter::RemoveAllWeights()
{
  this->SetWeights(std::vector<double>());
}

vtkIdType vtkSpringBlendFilter::GetNumberOfNetworkPoints()
{
  return this->Impl->Built ? this->Impl->Blender.Network().NumberOfPoints : 0;
}

vtkIdType vtkSpringBlendFilter::GetNumberOfSprings()
{
  return this->Impl->Built ? this->Impl->Blender.Network().NumberOfSprings() : 0;
}

vtkIdType vtkSpringBlendFilter::GetNumberOfTets()
{
  return this->Impl->Built ? this->Impl->Blender.Network().Tets.rows() : 0;
}

vtkUnstructuredGrid* vtkSpringBlendFilter::GetMeshOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(0));
}

vtkUnstructuredGrid* vtkSpringBlendFilter::GetSpringsOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkSpringBlendFilter::GetSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkSpringBlendFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port >= 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    // Targets are required in practice, but checked in RequestData so the error says what to
    // do; obstacles are optional.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSpringBlendFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

int vtkSpringBlendFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if (this->UseTimeAsAlpha)
    {
      std::vector<double> times(this->NumberOfTimeSteps);
      for (int i = 0; i < this->NumberOfTimeSteps; ++i)
      {
        times[i] = static_cast<double>(i) / (this->NumberOfTimeSteps - 1);
      }
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
        static_cast<int>(times.size()));
      const double range[2] = { 0.0, 1.0 };
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
    else
    {
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    }
  }
  return 1;
}

int vtkSpringBlendFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* springs = vtkUnstructuredGrid::GetData(outputVector, 1);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 2);
  mesh->Initialize();
  springs->Initialize();
  surface->Initialize();
  Internals& impl = *this->Impl;

  // Inputs.
  std::vector<vtkPolyData*> inputs;
  inputs.push_back(vtkPolyData::GetData(inputVector[0], 0));
  const int targetCount = inputVector[1]->GetNumberOfInformationObjects();
  for (int t = 0; t < targetCount; ++t)
  {
    inputs.push_back(vtkPolyData::GetData(inputVector[1], t));
  }
  if (targetCount == 0)
  {
    vtkErrorMacro(<< "no target shape: connect at least one to input 1");
    return 0;
  }

  // Weights.
  double alpha = this->Alpha;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->UseTimeAsAlpha && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    alpha = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  std::vector<double> weights;
  const std::string weightFault =
    springblend_vtk::ResolveWeights(impl.Weights, alpha, inputs.size(), weights);
  if (!weightFault.empty())
  {
    vtkErrorMacro(<< weightFault);
    return 0;
  }
  if (!impl.Weights.empty())
  {
    alpha = 1.0 - weights[0];
  }

  // The network: rebuilt only when an input or a network property changed.
  NetworkParameters parameters;
  parameters.Mode = this->NetworkMode;
  parameters.StructureStiffness = this->StructureStiffness;
  parameters.BendingStiffness = this->BendingStiffness;
  parameters.RadiusEdgeRatio = this->TetGenRadiusEdgeRatio;
  parameters.MaxTetVolume = this->MaxTetVolume;
  std::vector<vtkDataObject*> inputObjects(inputs.begin(), inputs.end());
  std::vector<vtkMTimeType> inputTimes;
  for (vtkPolyData* input : inputs)
  {
    inputTimes.push_back(input ? input->GetMTime() : 0);
  }
  const bool rebuild = !impl.Built || inputObjects != impl.BuiltInputs ||
    inputTimes != impl.BuiltInputTimes || !(parameters == impl.BuiltParameters);
  if (rebuild)
  {
    impl.Built = false;
    std::vector<std::string> names;
    for (size_t k = 0; k < inputs.size(); ++k)
    {
      names.push_back(InputName(k == 0 ? 0 : 1, static_cast<int>(k) - 1));
    }
    const std::string fault =
      springblend_vtk::ExtractCorrespondingShapes(inputs, names, impl.Surfaces, impl.Triangles);
    if (!fault.empty())
    {
      vtkErrorMacro(<< fault);
      return 0;
    }
    springblend::BuildOptions options;
    options.Mode = static_cast<springblend::NetworkMode>(this->NetworkMode);
    options.Stiffness.Structure = this->StructureStiffness;
    options.Stiffness.Bending = this->BendingStiffness;
    options.Tetrahedralization.RadiusEdgeRatio = this->TetGenRadiusEdgeRatio;
    options.Tetrahedralization.MaxVolumeFraction = this->MaxTetVolume;
    options.Embedding.Tolerance = this->Tolerance;
    options.Embedding.GradientTolerance = this->Tolerance;
    options.Embedding.MaxIterations = this->MaxIterations;
    this->UpdateProgress(0.0);
    springblend::BuildReport report;
    try
    {
      report = impl.Blender.Build(impl.Surfaces, impl.Triangles, options,
        [this](double fraction)
        {
          this->UpdateProgress(0.5 * fraction);
          return !this->GetAbortExecute();
        });
    }
    catch (const springblend::Error& error)
    {
      vtkErrorMacro(<< error.what());
      return 0;
    }
    for (const std::string& warning : report.Warnings)
    {
      vtkWarningMacro(<< warning);
    }
    impl.ShapeTetVolumes.clear();
    for (const springblend::Points& shape : impl.Blender.ShapeCoordinates())
    {
      impl.ShapeTetVolumes.push_back(
        springblend::TetrahedronVolumes(shape, impl.Blender.Network().Tets));
    }
    impl.Built = true;
    impl.BuiltInputs = inputObjects;
    impl.BuiltInputTimes = inputTimes;
    impl.BuiltParameters = parameters;
    ++this->NetworkBuildCount;
  }

  // Obstacles: the surfaces on port 2 and the implicit function.
  std::vector<std::unique_ptr<springblend::ObstacleField>> obstacles;
  std::vector<std::string> obstacleNames;
  for (int o = 0; o < inputVector[2]->GetNumberOfInformationObjects(); ++o)
  {
    auto obstacle = std::unique_ptr<springblend_vtk::SurfaceObstacle>(
      new springblend_vtk::SurfaceObstacle);
    const std::string name = "obstacle " + std::to_string(o + 1);
    const std::string fault = obstacle->SetSurface(vtkPolyData::GetData(inputVector[2], o), name);
    if (!fault.empty())
    {
      vtkErrorMacro(<< fault);
      return 0;
    }
    obstacles.push_back(std::move(obstacle));
    obstacleNames.push_back(name);
  }
  if (this->ObstacleFunction)
  {
    obstacles.emplace_back(new springblend_vtk::ImplicitFunctionObstacle(this->ObstacleFunction));
    obstacleNames.push_back("the obstacle function");
  }
  for (size_t o = 0; o < obstacles.size(); ++o)
  {
    // An obstacle that holds the whole source leaves the blend nowhere to go.
    const springblend::Points& source = impl.Surfaces[0];
    bool inside = true;
    for (Eigen::Index p = 0; p < source.rows() && inside; ++p)
    {
      Eigen::Vector3d normal;
      inside = obstacles[o]->SignedDistance(source.row(p).transpose(), normal) < 0.0;
    }
    if (inside)
    {
      vtkErrorMacro(<< obstacleNames[o] << " contains the whole source shape: move it or make it "
                                           "smaller");
      return 0;
    }
  }

  // Anchors.
  std::vector<int> anchors(impl.Anchors.begin(), impl.Anchors.end());
  if (anchors.empty() && !obstacles.empty())
  {
    anchors = impl.Blender.LeastMovingPoints();
    if (rebuild || !impl.WarnedDefaultAnchors)
    {
      vtkWarningMacro(<< "obstacles without AnchorPointIds: anchoring the " << anchors.size()
                      << " surface points that move least across the shapes");
      impl.WarnedDefaultAnchors = true;
    }
  }
  try
  {
    impl.Blender.SetAnchors(anchors);
  }
  catch (const springblend::Error& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }

  // The equilibrium.
  springblend::EquilibriumOptions options;
  options.Tolerance = this->Tolerance;
  options.GradientTolerance = this->Tolerance;
  options.MaxIterations = this->MaxIterations;
  options.Hessian = this->UseExactHessian ? springblend::HessianMode::ExactWhereDefinite
                                          : springblend::HessianMode::Projected;
  springblend::BlendResult blend;
  try
  {
    springblend::ContactOptions contact;
    contact.Tolerance = this->ContactTolerance;
    for (const auto& obstacle : obstacles)
    {
      contact.Obstacles.push_back(obstacle.get());
    }
    blend = impl.Blender.Blend(
      weights, options,
      [this](double fraction)
      {
        this->UpdateProgress(0.5 + 0.45 * fraction);
        return !this->GetAbortExecute();
      },
      obstacles.empty() ? nullptr : &contact);
  }
  catch (const springblend::Error& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  if (blend.ClampedRestLengths > 0)
  {
    vtkWarningMacro(<< "these weights extrapolate so far that " << blend.ClampedRestLengths
                    << " rest lengths would be (nearly) negative; they are kept at 5 % of their "
                       "shortest length in the shapes");
  }
  if (!blend.Report.Converged)
  {
    vtkWarningMacro(<< "the equilibrium did not converge in " << blend.Report.Iterations
                    << " iterations (step " << blend.Report.Step << " of the diagonal, residual "
                    << blend.Report.Residual << "): the output is the best iterate");
  }

  // Output 0: the equilibrium mesh.
  const springblend::SpringNetwork& network = impl.Blender.Network();
  const vtkIdType pointCount = network.NumberOfPoints;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    points->SetPoint(i, blend.Coordinates(i, 0), blend.Coordinates(i, 1), blend.Coordinates(i, 2));
  }
  mesh->SetPoints(points);
  if (network.IsVolumetric())
  {
    const Eigen::VectorXd volumes = springblend::TetrahedronVolumes(blend.Coordinates, network.Tets);
    const Eigen::VectorXd reference = springblend::WeightedSum(impl.ShapeTetVolumes, weights);
    vtkNew<vtkDoubleArray> volumeError;
    volumeError->SetName("VolumeError");
    volumeError->SetNumberOfTuples(network.Tets.rows());
    vtkNew<vtkUnsignedCharArray> inverted;
    inverted->SetName("Inverted");
    inverted->SetNumberOfTuples(network.Tets.rows());
    mesh->Allocate(network.Tets.rows());
    for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
    {
      const vtkIdType ids[4] = { network.Tets(t, 0), network.Tets(t, 1), network.Tets(t, 2),
        network.Tets(t, 3) };
      mesh->InsertNextCell(VTK_TETRA, 4, ids);
      volumeError->SetValue(t, volumes[t] / reference[t] - 1.0);
      inverted->SetValue(t, volumes[t] <= 0.0 ? 1 : 0);
    }
    mesh->GetCellData()->AddArray(volumeError);
    mesh->GetCellData()->AddArray(inverted);
  }
  else
  {
    mesh->Allocate(network.SurfaceTriangles.rows());
    for (Eigen::Index f = 0; f < network.SurfaceTriangles.rows(); ++f)
    {
      const vtkIdType ids[3] = { network.SurfaceTriangles(f, 0), network.SurfaceTriangles(f, 1),
        network.SurfaceTriangles(f, 2) };
      mesh->InsertNextCell(VTK_TRIANGLE, 3, ids);
    }
  }

  // Output 1: the springs.
  const Eigen::VectorXd lengths = network.Lengths(blend.Coordinates);
  springs->SetPoints(points);
  springs->Allocate(network.NumberOfSprings());
  vtkNew<vtkDoubleArray> strain, restLength, length, stiffness;
  vtkNew<vtkIntArray> springType;
  strain->SetName("Strain");
  restLength->SetName("RestLength");
  length->SetName("Length");
  stiffness->SetName("Stiffness");
  springType->SetName("SpringType");
  for (vtkDoubleArray* array : { strain.Get(), restLength.Get(), length.Get(), stiffness.Get() })
  {
    array->SetNumberOfTuples(network.NumberOfSprings());
  }
  springType->SetNumberOfTuples(network.NumberOfSprings());
  std::vector<double> pointStrain(pointCount, 0.0);
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    const vtkIdType ids[2] = { network.Ends(s, 0), network.Ends(s, 1) };
    springs->InsertNextCell(VTK_LINE, 2, ids);
    const double e = (lengths[s] - blend.RestLengths[s]) / blend.RestLengths[s];
    strain->SetValue(s, e);
    restLength->SetValue(s, blend.RestLengths[s]);
    length->SetValue(s, lengths[s]);
    stiffness->SetValue(s, network.Stiffness[s]);
    springType->SetValue(s, static_cast<int>(network.Types[s]));
    for (vtkIdType id : ids)
    {
      pointStrain[id] = std::max(pointStrain[id], std::abs(e));
    }
  }
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{ strain.Get(), restLength.Get(),
         length.Get(), springType.Get(), stiffness.Get() })
  {
    springs->GetCellData()->AddArray(array);
  }

  // Point data, shared by outputs 0 and 2.
  vtkNew<vtkDoubleArray> pointStrainArray;
  pointStrainArray->SetName("Strain");
  pointStrainArray->SetNumberOfTuples(pointCount);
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
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    pointStrainArray->SetValue(i, pointStrain[i]);
    const Eigen::RowVector3d d = blend.Coordinates.row(i) - blend.LinearCoordinates.row(i);
    displacement->SetTuple3(i, d[0], d[1], d[2]);
    const bool held = i < blend.ContactDepth.size() && blend.ContactDepth[i] > 0.0;
    contact->SetValue(i, held ? 1 : 0);
    contactForce->SetValue(i, held ? blend.ContactForce[i] : 0.0);
  }
  mesh->GetPointData()->AddArray(pointStrainArray);
  mesh->GetPointData()->AddArray(displacement);
  mesh->GetPointData()->AddArray(contact);
  mesh->GetPointData()->AddArray(contactForce);
  mesh->GetPointData()->SetActiveScalars("Strain");

  // Output 2: the blended surface with the source's cells.
  const vtkIdType surfaceCount = network.NumberOfSurfacePoints;
  vtkNew<vtkPoints> surfacePoints;
  surfacePoints->SetDataTypeToDouble();
  surfacePoints->SetNumberOfPoints(surfaceCount);
  for (vtkIdType i = 0; i < surfaceCount; ++i)
  {
    surfacePoints->SetPoint(i, points->GetPoint(i));
  }
  surface->SetPoints(surfacePoints);
  surface->SetPolys(inputs[0]->GetPolys());
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{
         pointStrainArray.Get(), displacement.Get(), contact.Get(), contactForce.Get() })
  {
    vtkSmartPointer<vtkDataArray> part = vtk::TakeSmartPointer(array->NewInstance());
    part->SetName(array->GetName());
    part->SetNumberOfComponents(array->GetNumberOfComponents());
    part->SetNumberOfTuples(surfaceCount);
    for (vtkIdType i = 0; i < surfaceCount; ++i)
    {
      part->SetTuple(i, i, array);
    }
    surface->GetPointData()->AddArray(part);
  }
  surface->GetPointData()->SetActiveScalars("Strain");

  // Field data: the global metrics.
  std::vector<const springblend::Points*> references;
  for (const springblend::Points& shape : impl.Surfaces)
  {
    references.push_back(&shape);
  }
  const springblend::DistortionMetrics metrics =
    springblend::ComputeDistortion(blend.Coordinates, impl.Triangles, references, weights);
  const springblend::DistortionMetrics linear =
    springblend::ComputeDistortion(blend.LinearCoordinates, impl.Triangles, references, weights);
  int invertedTets = 0;
  if (network.IsVolumetric())
  {
    invertedTets = springblend::CountInvertedTetrahedra(
      springblend::TetrahedronVolumes(blend.Coordinates, network.Tets), impl.ShapeTetVolumes[0]);
  }
  vtkNew<vtkFieldData> fieldData;
  AddFieldValue(fieldData, "Alpha", alpha);
  vtkNew<vtkDoubleArray> weightArray;
  weightArray->SetName("Weights");
  for (double w : weights)
  {
    weightArray->InsertNextValue(w);
  }
  fieldData->AddArray(weightArray);
  AddFieldValue(fieldData, "Converged", blend.Report.Converged ? 1.0 : 0.0);
  AddFieldValue(fieldData, "Iterations", blend.TotalIterations);
  AddFieldValue(fieldData, "Factorizations", blend.TotalFactorizations);
  AddFieldValue(fieldData, "Residual", blend.Report.Residual);
  AddFieldValue(fieldData, "Energy", blend.Report.Energy);
  AddFieldValue(fieldData, "VolumeError", metrics.VolumeError);
  AddFieldValue(fieldData, "AreaError", metrics.AreaError);
  AddFieldValue(fieldData, "TriangleAreaDistortionMean", metrics.TriangleAreaDistortionMean);
  AddFieldValue(fieldData, "TriangleAreaDistortionMax", metrics.TriangleAreaDistortionMax);
  AddFieldValue(fieldData, "MaxPenetration", blend.MaxPenetration);
  AddFieldValue(fieldData, "ContactPoints", (blend.ContactDepth.array() > 0.0).count());
  AddFieldValue(fieldData, "SolveSeconds", blend.Seconds);
  vtkNew<vtkDoubleArray> timings; // where SolveSeconds went
  timings->SetName("SolveTimings");
  timings->SetNumberOfComponents(5);
  timings->SetComponentName(0, "Assembly");
  timings->SetComponentName(1, "Factorization");
  timings->SetComponentName(2, "Triangular");
  timings->SetComponentName(3, "Energy");
  timings->SetComponentName(4, "TriangularSolves");
  const double timingValues[5] = { blend.TotalTimings.Assembly, blend.TotalTimings.Factorization,
    blend.TotalTimings.Triangular, blend.TotalTimings.Energy,
    static_cast<double>(blend.TotalTimings.TriangularSolves) };
  timings->InsertNextTuple(timingValues);
  fieldData->AddArray(timings);
  AddFieldValue(fieldData, "InvertedTets", invertedTets);
  AddFieldValue(fieldData, "ClampedRestLengths", blend.ClampedRestLengths);
  AddFieldValue(fieldData, "LinearVolumeError", linear.VolumeError);
  AddFieldValue(fieldData, "LinearAreaError", linear.AreaError);
  AddFieldValue(fieldData, "LinearTriangleAreaDistortionMean", linear.TriangleAreaDistortionMean);
  AddFieldValue(fieldData, "LinearTriangleAreaDistortionMax", linear.TriangleAreaDistortionMax);
  mesh->SetFieldData(fieldData);
  vtkNew<vtkFieldData> surfaceFieldData;
  surfaceFieldData->DeepCopy(fieldData);
  surface->SetFieldData(surfaceFieldData);

  if (this->UseTimeAsAlpha)
  {
    for (int port = 0; port < 3; ++port)
    {
      vtkDataObject* output = vtkDataObject::GetData(outputVector, port);
      output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), alpha);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSpringBlendFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Weights:";
  for (double w : this->Impl->Weights)
  {
    os << " " << w;
  }
  os << "\n";
  os << indent << "StructureStiffness: " << this->StructureStiffness << "\n";
  os << indent << "BendingStiffness: " << this->BendingStiffness << "\n";
  os << indent << "NetworkMode: " << this->NetworkMode << "\n";
  os << indent << "TetGenRadiusEdgeRatio: " << this->TetGenRadiusEdgeRatio << "\n";
  os << indent << "MaxTetVolume: " << this->MaxTetVolume << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "UseExactHessian: " << this->UseExactHessian << "\n";
  os << indent << "UseTimeAsAlpha: " << this->UseTimeAsAlpha << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "ObstacleFunction: " << this->ObstacleFunction << "\n";
  os << indent << "ContactTolerance: " << this->ContactTolerance << "\n";
  os << indent << "AnchorPointIds: " << this->Impl->Anchors.size() << "\n";
}
