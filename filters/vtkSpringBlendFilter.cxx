// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringBlendFilter: the pipeline side. The network build and the solve are the solver's
// (springblend::SpringBlender); the outputs are made in vtkSpringBlendOutputs.
#include "vtkSpringBlendFilter.h"

#include "vtkSpringBlendChannels.h"
#include "vtkSpringBlendConversion.h"
#include "vtkSpringBlendFilterInternals.h"
#include "vtkSpringBlendObstacles.h"
#include "vtkSpringBlendOutputs.h"
#include "vtkSpringBlendRig.h"
#include "vtkSpringBlendWeights.h"
#include "vtkSpringNetworkData.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkIdList.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/blend/SpringBlender.h"
#include "springblend/geometry/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <numeric>
#include <string>

vtkStandardNewMacro(vtkSpringBlendFilter);

namespace
{

/// The source (input 0) and the targets (input 1), in weight order.
std::vector<vtkPolyData*> CollectShapes(vtkInformationVector** inputVector)
{
  return springblend_vtk::CollectShapes(inputVector[0], inputVector[1]);
}

/// Input 0's network, or null where input 0 is a surface (the source). Throws for an
/// unstructured grid that is not a network, and for targets beside a network.
vtkUnstructuredGrid* NetworkInput(vtkInformationVector** inputVector)
{
  vtkDataObject* first = vtkDataObject::GetData(inputVector[0], 0);
  if (springblend_vtk::IsNetwork(first))
  {
    if (inputVector[1]->GetNumberOfInformationObjects() > 0)
    {
      throw springblend::Error("input 0 is a spring network, which carries its shapes: "
                               "disconnect the targets from input 1");
    }
    return vtkUnstructuredGrid::SafeDownCast(first);
  }
  if (vtkUnstructuredGrid::SafeDownCast(first))
  {
    throw springblend::Error(
      "input 0 is an unstructured grid but not a spring network (no 'SpringNetworkVersion' field "
      "data): connect the source surface, or a network from vtkSpringNetworkFilter");
  }
  return nullptr;
}

/// The shapes a blend weighs: a network's own, or the source and the targets connected.
size_t ShapeCount(vtkInformationVector** inputVector)
{
  vtkUnstructuredGrid* network = NetworkInput(inputVector);
  return network ? springblend_vtk::NetworkShapeCount(network)
                 : CollectShapes(inputVector).size(); // throws where there is no target
}

/// The network stage's progress as the first half of the blend filter's (`clientData`), and
/// the blend filter's stop as the stage's.
void ForwardBuildProgress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<vtkSpringBlendFilter*>(clientData);
  auto* builder = static_cast<vtkAlgorithm*>(caller);
  self->SetProgressText(builder->GetProgressText());
  self->UpdateProgress(0.5 * builder->GetProgress());
  if (self->CheckAbort())
  {
    builder->SetAbortExecute(1);
  }
}

/// The network stage's errors and warnings are the blend filter's to say (BuildNetwork).
void Hush(vtkObject*, unsigned long, void*, void*) {}

/// Warnings on a blend that is the best the solver could do, not an exact one.
void WarnAbout(vtkSpringBlendFilter* self, const springblend::BlendResult& blend)
{
  if (blend.ClampedRestLengths > 0)
  {
    vtkWarningWithObjectMacro(
      self, << "these weights extrapolate so far that " << blend.ClampedRestLengths
            << " rest lengths would be (nearly) negative; they are kept at 5 % of their "
               "shortest length in the shapes");
  }
  for (const std::string& warning : blend.Warnings)
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  if (!blend.Report.Converged)
  {
    vtkWarningWithObjectMacro(
      self, << "the equilibrium did not converge in " << blend.Report.Iterations
            << " iterations (step " << blend.Report.Step << " of the diagonal, residual "
            << blend.Report.Residual << "): the output is the best iterate");
  }
}

} // namespace

// The filter's enums name the solver's values: a change on either side fails here.
#define SPRINGBLEND_SAME_VALUE(filterValue, solverValue)                                           \
  static_assert(static_cast<int>(vtkSpringBlendFilter::filterValue) ==                             \
      static_cast<int>(springblend::solverValue),                                                  \
    #filterValue " must equal " #solverValue)
SPRINGBLEND_SAME_VALUE(NETWORK_AUTO, NetworkMode::Auto);
SPRINGBLEND_SAME_VALUE(NETWORK_VOLUMETRIC, NetworkMode::Volumetric);
SPRINGBLEND_SAME_VALUE(NETWORK_SURFACE, NetworkMode::Surface);
SPRINGBLEND_SAME_VALUE(NETWORK_SHELL, NetworkMode::Shell);
SPRINGBLEND_SAME_VALUE(NEWTON, EquilibriumMethod::TruncatedNewton);
SPRINGBLEND_SAME_VALUE(LAPLACIAN_QUASI_NEWTON, EquilibriumMethod::QuasiNewton);
SPRINGBLEND_SAME_VALUE(FACTORED_QUASI_NEWTON, EquilibriumMethod::FactoredQuasiNewton);
SPRINGBLEND_SAME_VALUE(CHOLESKY, LinearSolver::Cholesky);
SPRINGBLEND_SAME_VALUE(MULTIGRID, LinearSolver::Multigrid);
SPRINGBLEND_SAME_VALUE(AUTOMATIC, LinearSolver::Automatic);
#undef SPRINGBLEND_SAME_VALUE

vtkSpringBlendFilter::vtkSpringBlendFilter()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(5);
  this->SetNumberOfOutputPorts(3);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(ForwardBuildProgress);
  progress->SetClientData(this);
  this->Impl->Builder->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<vtkCallbackCommand> hush;
  hush->SetCallback(Hush);
  this->Impl->Builder->AddObserver(vtkCommand::ErrorEvent, hush);
  this->Impl->Builder->AddObserver(vtkCommand::WarningEvent, hush);
  // Every default is the solver's own (one source): the panel's and the command line's are
  // checked against these.
  const springblend::BuildOptions build;
  const springblend::EquilibriumOptions solve;
  const springblend::SelfContactOptions selfContact;
  this->StructureStiffness = build.Stiffness.Structure;
  this->BendingStiffness = build.Stiffness.Bending;
  this->NetworkMode = static_cast<int>(build.Mode);
  this->TetGenRadiusEdgeRatio = build.Tetrahedralization.RadiusEdgeRatio;
  this->MaxTetVolume = build.Tetrahedralization.MaxVolumeFraction;
  this->ShellThickness = build.Shell.Thickness;
  this->Tolerance = solve.Tolerance;
  this->MaxIterations = solve.MaxIterations;
  this->UseExactHessian = solve.Hessian == springblend::HessianMode::ExactWhereDefinite;
  this->EquilibriumMethod = static_cast<int>(solve.Method);
  this->LinearSolver = static_cast<int>(solve.Linear);
  this->VolumeStiffness = springblend::SpringBlender::DefaultVolumeStiffness;
  this->AreaStiffness = springblend::SpringBlender::DefaultAreaStiffness;
  this->SelfCollision = selfContact.Enabled;
  this->SelfContactDistance = selfContact.Distance;
  this->ContactTolerance = springblend::ContactOptions().Tolerance;
}

vtkSpringBlendFilter::~vtkSpringBlendFilter()
{
  this->SetObstacleFunction(nullptr);
  this->SetWeightMapArrayName(nullptr);
}

int vtkSpringBlendFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 4)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 0)
  {
    // The source surface, or a network (vtkSpringNetworkFilter's output, or its file read).
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  }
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

vtkTable* vtkSpringBlendFilter::UpdateChannels(vtkInformationVector* channels)
{
  // The time steps are the table's frames, so its data are needed before RequestData: the
  // table's producer (a reader, which does not depend on this filter's requests) is brought up
  // to date here, whole, as RequestUpdateExtent asks for it later.
  int producerPort = 0;
  vtkAlgorithm* producer = channels->GetNumberOfInformationObjects() > 0
    ? this->GetInputAlgorithm(4, 0, producerPort)
    : nullptr;
  if (producer)
  {
    vtkNew<vtkInformationVector> requests;
    requests->SetNumberOfInformationObjects(producer->GetNumberOfOutputPorts());
    vtkInformation* request = requests->GetInformationObject(producerPort);
    request->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    request->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    request->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    producer->Update(producerPort, requests);
  }
  return vtkTable::GetData(channels, 0);
}

int vtkSpringBlendFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::vector<double> times;
  if (inputVector[4]->GetNumberOfInformationObjects() > 0)
  {
    try
    {
      times = springblend_vtk::ReadChannelFrames(this->UpdateChannels(inputVector[4]));
    }
    catch (const springblend::Error&)
    {
      // No time steps; RequestData reports the fault.
    }
  }
  else if (this->UseTimeAsAlpha)
  {
    for (int i = 0; i < this->NumberOfTimeSteps; ++i)
    {
      times.push_back(static_cast<double>(i) / (this->NumberOfTimeSteps - 1));
    }
  }
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if (!times.empty())
    {
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
        static_cast<int>(times.size()));
      const double range[2] = { times.front(), times.back() };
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

int vtkSpringBlendFilter::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  for (int i = 0; i < inputVector[4]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = inputVector[4]->GetInformationObject(i);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

vtkUnstructuredGrid* vtkSpringBlendFilter::BuildNetwork(vtkInformationVector** inputVector)
{
  Internals& impl = *this->Impl;
  const std::vector<vtkPolyData*> inputs = CollectShapes(inputVector);
  vtkSpringNetworkFilter* builder = impl.Builder;
  // The shapes as the stage's inputs, connected again only where they changed (a connection
  // is a change the stage builds again for).
  if (builder->GetNumberOfInputConnections(0) == 0 ||
    builder->GetInputDataObject(0, 0) != inputs[0])
  {
    builder->SetSourceData(inputs[0]);
  }
  bool sameTargets = builder->GetNumberOfTargets() == static_cast<int>(inputs.size()) - 1;
  for (size_t t = 1; sameTargets && t < inputs.size(); ++t)
  {
    sameTargets = builder->GetInputDataObject(1, static_cast<int>(t) - 1) == inputs[t];
  }
  if (!sameTargets)
  {
    builder->RemoveAllTargets();
    for (size_t t = 1; t < inputs.size(); ++t)
    {
      builder->AddTargetData(inputs[t]);
    }
  }
  builder->SetNetworkMode(this->NetworkMode);
  builder->SetStructureStiffness(this->StructureStiffness);
  builder->SetBendingStiffness(this->BendingStiffness);
  builder->SetTetGenRadiusEdgeRatio(this->TetGenRadiusEdgeRatio);
  builder->SetMaxTetVolume(this->MaxTetVolume);
  builder->SetShellThickness(this->ShellThickness);
  builder->SetTolerance(this->Tolerance);
  builder->SetMaxIterations(this->MaxIterations);
  builder->SetLinearSolver(this->LinearSolver);
  builder->SetAbortExecute(0); // a stop is this update's (ForwardBuildProgress)
  builder->Update();
  const vtkSpringNetworkFilter::Messages& said = *builder->Said;
  if (said.Aborted || !said.Error.empty())
  {
    builder->Modified(); // tried again at the next update
    if (said.Aborted)
    {
      throw springblend::Aborted();
    }
    throw springblend::Error(said.Error);
  }
  vtkUnstructuredGrid* network = builder->GetOutput();
  if (network != impl.RestoredFrom || network->GetMTime() != impl.RestoredTime)
  {
    for (const std::string& warning : said.Warnings)
    {
      vtkWarningMacro(<< warning); // once per build, as the stage's own
    }
  }
  return network;
}

void vtkSpringBlendFilter::UpdateNetwork(vtkInformationVector** inputVector)
{
  Internals& impl = *this->Impl;
  vtkUnstructuredGrid* network = NetworkInput(inputVector);
  if (!network)
  {
    network = this->BuildNetwork(inputVector);
  }
  if (network == impl.RestoredFrom && network->GetMTime() == impl.RestoredTime)
  {
    return;
  }
  impl.RestoredFrom = nullptr;
  springblend_vtk::NetworkData data = springblend_vtk::ReadNetwork(network);
  impl.Blender.Restore(data.Built);
  impl.Surfaces = std::move(data.Surfaces);
  impl.Triangles = std::move(data.Triangles);
  impl.Source = vtkSmartPointer<vtkPolyData>::New();
  impl.Source->SetPoints(springblend_vtk::ToPoints(impl.Surfaces[0]));
  impl.Source->SetPolys(data.SourcePolys);
  impl.TetrahedralizeSeconds = data.TetrahedralizeSeconds;
  impl.EmbedSeconds = data.EmbedSeconds;
  impl.RestoredFrom = network;
  impl.RestoredTime = network->GetMTime();
  impl.WarnedDefaultAnchors = false;
  ++this->NetworkBuildCount;
}

void vtkSpringBlendFilter::UpdateAnchors(bool obstacles)
{
  Internals& impl = *this->Impl;
  std::vector<int> anchors(impl.Anchors.begin(), impl.Anchors.end());
  if (anchors.empty() && obstacles)
  {
    anchors = impl.Blender.LeastMovingPoints();
    if (!impl.WarnedDefaultAnchors)
    {
      vtkWarningMacro(<< "obstacles without AnchorPointIds: anchoring the " << anchors.size()
                      << " surface points that move least across the shapes");
      impl.WarnedDefaultAnchors = true;
    }
  }
  impl.Blender.SetAnchors(anchors);
}

void vtkSpringBlendFilter::UpdateRig(vtkInformationVector** inputVector)
{
  Internals& impl = *this->Impl;
  vtkInformationVector* inBetweens = inputVector[3];
  // The weight maps are painted on the targets; a network carries its targets' maps.
  vtkUnstructuredGrid* network = NetworkInput(inputVector);
  impl.Blender.SetWeightMaps(network
      ? springblend_vtk::NetworkWeightMaps(network, this->WeightMapArrayName)
      : springblend_vtk::CollectWeightMaps(CollectShapes(inputVector), this->WeightMapArrayName));
  // The in-betweens are embedded again only when they, their settings or the network changed.
  std::vector<vtkMTimeType> key = { static_cast<vtkMTimeType>(this->NetworkBuildCount) };
  for (int i = 0; i < inBetweens->GetNumberOfInformationObjects(); ++i)
  {
    vtkPolyData* shape = vtkPolyData::GetData(inBetweens, i);
    key.push_back(reinterpret_cast<vtkMTimeType>(shape));
    key.push_back(shape ? shape->GetMTime() : 0);
  }
  for (size_t i = 0; i < this->InBetweenTargets.size() || i < this->InBetweenPositions.size(); ++i)
  {
    key.push_back(i < this->InBetweenTargets.size() ? this->InBetweenTargets[i] : 0);
    const double p = i < this->InBetweenPositions.size() ? this->InBetweenPositions[i] : -1.0;
    key.push_back(static_cast<vtkMTimeType>(std::llround(p * 1e15)));
  }
  if (key == impl.InBetweenKey)
  {
    return;
  }
  const auto shapes = springblend_vtk::CollectInBetweens(inBetweens, this->InBetweenTargets,
    this->InBetweenPositions, impl.Source, impl.Blender.ShapeCoordinates().size() - 1);
  const bool any = inBetweens->GetNumberOfInformationObjects() > 0;
  const bool sameNetwork = !impl.InBetweenKey.empty() && impl.InBetweenKey[0] == key[0];
  impl.InBetweenKey.clear(); // until they are set
  for (size_t t = 0; (any || (impl.HasInBetweens && sameNetwork)) && t < shapes.size(); ++t)
  {
    const std::vector<int> inverted =
      impl.Blender.SetInBetweens(static_cast<int>(t + 1), shapes[t]);
    for (size_t i = 0; i < inverted.size(); ++i)
    {
      if (inverted[i] > 0)
      {
        vtkWarningMacro(<< "embedding the interior in the in-between at " << shapes[t][i].Position
                        << " of target " << t + 1 << " left " << inverted[i] << " tets inverted");
      }
    }
  }
  impl.HasInBetweens = any;
  impl.InBetweenKey = key;
}

void vtkSpringBlendFilter::Blend(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& impl = *this->Impl;
  std::vector<double> weights;
  double alpha = 0.0, time = 0.0;
  this->ResolveWeights(inputVector[4], outputVector->GetInformationObject(0),
    ShapeCount(inputVector), weights, alpha, time);

  this->UpdateNetwork(inputVector);
  const auto obstacles =
    springblend_vtk::CollectObstacles(inputVector[2], this->ObstacleFunction, impl.Surfaces[0]);
  this->UpdateRig(inputVector);
  this->UpdateAnchors(!obstacles.empty());
  impl.Blender.SetVolumeStiffness(this->VolumeStiffness);
  impl.Blender.SetAreaStiffness(this->AreaStiffness);
  springblend::SelfContactOptions selfContact;
  selfContact.Enabled = this->SelfCollision;
  selfContact.Distance = this->SelfContactDistance;
  impl.Blender.SetSelfContact(selfContact);

  springblend::EquilibriumOptions options;
  options.Tolerance = this->Tolerance;
  options.GradientTolerance = this->Tolerance;
  options.MaxIterations = this->MaxIterations;
  options.Hessian = this->UseExactHessian ? springblend::HessianMode::ExactWhereDefinite
                                          : springblend::HessianMode::Projected;
  options.Method = static_cast<springblend::EquilibriumMethod>(this->EquilibriumMethod);
  options.Linear = static_cast<springblend::LinearSolver>(this->LinearSolver);
  springblend::ContactOptions contact;
  contact.Tolerance = this->ContactTolerance;
  for (const auto& obstacle : obstacles)
  {
    contact.Obstacles.push_back(obstacle.get());
  }
  const springblend::BlendResult blend = impl.Blender.Blend(
    weights, options,
    [this](double fraction, const std::string& phase)
    {
      this->SetProgressText(phase.c_str());
      this->UpdateProgress(0.5 + 0.45 * fraction);
      return !this->CheckAbort();
    },
    obstacles.empty() ? nullptr : &contact);
  if (blend.Report.Aborted)
  {
    throw springblend::Aborted();
  }
  WarnAbout(this, blend);
  springblend_vtk::WriteBlendOutputs(
    { impl.Blender.Network(), blend, impl.Surfaces, impl.Blender.ShapeTetVolumes(), impl.Triangles,
      weights, alpha, impl.TetrahedralizeSeconds, impl.EmbedSeconds },
    impl.Source->GetPolys(), vtkUnstructuredGrid::GetData(outputVector, 0),
    vtkUnstructuredGrid::GetData(outputVector, 1), vtkPolyData::GetData(outputVector, 2));
  if (!std::isnan(time))
  {
    for (int port = 0; port < 3; ++port)
    {
      vtkDataObject::GetData(outputVector, port)
        ->GetInformation()
        ->Set(vtkDataObject::DATA_TIME_STEP(), time);
    }
  }
}

void vtkSpringBlendFilter::ResolveWeights(vtkInformationVector* channels, vtkInformation* request,
  size_t shapes, std::vector<double>& weights, double& alpha, double& time)
{
  const bool timed = request->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  const double requested =
    timed ? request->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) : 0.0;
  if (channels->GetNumberOfInformationObjects() > 0)
  {
    const springblend_vtk::Channels table =
      springblend_vtk::ReadChannels(vtkTable::GetData(channels, 0), shapes - 1);
    const size_t row = timed ? springblend_vtk::ChannelRowAtTime(table.Frames, requested) : 0;
    const std::vector<double>& targets = table.Weights[row];
    weights = { 1.0 - std::accumulate(targets.begin(), targets.end(), 0.0) };
    weights.insert(weights.end(), targets.begin(), targets.end());
    alpha = 1.0 - weights[0];
    time = table.Frames[row];
    return;
  }
  alpha = this->UseTimeAsAlpha && timed ? requested : this->Alpha;
  const std::string fault =
    springblend_vtk::ResolveWeights(this->Impl->Weights, alpha, shapes, weights);
  if (!fault.empty())
  {
    throw springblend::Error(fault);
  }
  alpha = this->Impl->Weights.empty() ? alpha : 1.0 - weights[0];
  time = this->UseTimeAsAlpha ? alpha : std::numeric_limits<double>::quiet_NaN();
}

int vtkSpringBlendFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto clearOutputs = [&]
  {
    for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
    {
      vtkDataObject::GetData(outputVector, port)->Initialize();
    }
  };
  clearOutputs();
  try
  {
    this->Blend(inputVector, outputVector);
  }
  catch (const springblend::Aborted&)
  {
    clearOutputs(); // the user stopped it: empty outputs, no error
    return 1;
  }
  catch (const springblend::Error& error)
  {
    vtkErrorMacro(<< error.what());
    clearOutputs();
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory for a network of "
                  << (this->Impl->Blender.IsBuilt() ? this->Impl->Blender.Network().NumberOfPoints
                                                    : 0)
                  << " points: coarsen the shapes or raise TetGenRadiusEdgeRatio");
    clearOutputs();
    return 0;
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
  os << indent << "ShellThickness: " << this->ShellThickness << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "UseExactHessian: " << this->UseExactHessian << "\n";
  os << indent << "VolumeStiffness: " << this->VolumeStiffness << "\n";
  os << indent << "AreaStiffness: " << this->AreaStiffness << "\n";
  os << indent << "EquilibriumMethod: " << this->EquilibriumMethod << "\n";
  os << indent << "LinearSolver: " << this->LinearSolver << "\n";
  os << indent << "SelfCollision: " << this->SelfCollision << "\n";
  os << indent << "SelfContactDistance: " << this->SelfContactDistance << "\n";
  os << indent << "UseTimeAsAlpha: " << this->UseTimeAsAlpha << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "ObstacleFunction: " << this->ObstacleFunction << "\n";
  os << indent << "ContactTolerance: " << this->ContactTolerance << "\n";
  os << indent << "AnchorPointIds: " << this->Impl->Anchors.size() << "\n";
  os << indent
     << "WeightMapArrayName: " << (this->WeightMapArrayName ? this->WeightMapArrayName : "(none)")
     << "\n";
  os << indent << "InBetweens: " << this->InBetweenPositions.size() << "\n";
  os << indent << "Channels: " << (this->GetNumberOfInputConnections(4) > 0 ? "on" : "none")
     << "\n";
}
