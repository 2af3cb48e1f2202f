// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringNetworkFilter: the network build as a pipeline stage (the build is the solver's
// SpringBlender::Build; the grid it becomes, vtkSpringNetworkData).
#include "vtkSpringNetworkFilter.h"

#include "vtkSpringBlendConversion.h"
#include "vtkSpringNetworkData.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/blend/SpringBlender.h"

#include <new>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSpringNetworkFilter);

vtkSpringNetworkFilter::vtkSpringNetworkFilter()
  : Said(new Messages)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
  // Every default is the solver's own (one source), as vtkSpringBlendFilter's.
  const springblend::BuildOptions build;
  const springblend::EquilibriumOptions solve;
  this->NetworkMode = static_cast<int>(build.Mode);
  this->StructureStiffness = build.Stiffness.Structure;
  this->BendingStiffness = build.Stiffness.Bending;
  this->TetGenRadiusEdgeRatio = build.Tetrahedralization.RadiusEdgeRatio;
  this->MaxTetVolume = build.Tetrahedralization.MaxVolumeFraction;
  this->ShellThickness = build.Shell.Thickness;
  this->Tolerance = solve.Tolerance;
  this->MaxIterations = solve.MaxIterations;
  this->LinearSolver = static_cast<int>(solve.Linear);
}

vtkSpringNetworkFilter::~vtkSpringNetworkFilter() = default;

bool vtkSpringNetworkFilter::IsNetwork(vtkDataObject* data)
{
  return springblend_vtk::IsNetwork(data);
}

void vtkSpringNetworkFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputData(0, source);
}

void vtkSpringNetworkFilter::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkSpringNetworkFilter::AddTargetData(vtkPolyData* target)
{
  this->AddInputData(1, target);
}

void vtkSpringNetworkFilter::AddTargetConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(1, output);
}

void vtkSpringNetworkFilter::RemoveAllTargets()
{
  this->SetInputConnection(1, nullptr);
}

int vtkSpringNetworkFilter::GetNumberOfTargets()
{
  return this->GetNumberOfInputConnections(1);
}

int vtkSpringNetworkFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    // Required in practice, checked in RequestData so that the error says what to do.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSpringNetworkFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  *this->Said = Messages();
  try
  {
    std::vector<std::string> names;
    const std::vector<vtkPolyData*> inputs =
      springblend_vtk::CollectShapes(inputVector[0], inputVector[1], &names);
    springblend_vtk::NetworkData network;
    const std::string fault = springblend_vtk::ExtractCorrespondingShapes(
      inputs, names, network.Surfaces, network.Triangles);
    if (!fault.empty())
    {
      throw springblend::Error(fault);
    }
    springblend_vtk::NetworkParameters& p = network.Parameters;
    p.Mode = this->NetworkMode;
    p.StructureStiffness = this->StructureStiffness;
    p.BendingStiffness = this->BendingStiffness;
    p.RadiusEdgeRatio = this->TetGenRadiusEdgeRatio;
    p.MaxTetVolume = this->MaxTetVolume;
    p.ShellThickness = this->ShellThickness;
    p.Tolerance = this->Tolerance;
    p.MaxIterations = this->MaxIterations;
    p.LinearSolver = this->LinearSolver;
    this->UpdateProgress(0.0);
    springblend::BuildReport report;
    network.Built = springblend::SpringBlender::BuildNetwork(
      network.Surfaces, network.Triangles, springblend_vtk::BuildOptionsOf(p),
      [this](double fraction, const std::string& phase)
      {
        this->SetProgressText(phase.c_str());
        this->UpdateProgress(fraction);
        return !this->CheckAbort();
      },
      &report);
    for (const std::string& warning : report.Warnings)
    {
      this->Said->Warnings.push_back(warning);
      vtkWarningMacro(<< warning);
    }
    network.SourcePolys = vtkSmartPointer<vtkCellArray>::New();
    network.SourcePolys->DeepCopy(inputs[0]->GetPolys());
    network.InvertedTets = report.InvertedTets;
    network.TetrahedralizeSeconds = report.TetrahedralizeSeconds;
    network.EmbedSeconds = report.EmbedSeconds;
    springblend_vtk::WriteNetwork(network, output);
    springblend_vtk::WriteTargetArrays(inputs, output);
    ++this->BuildCount;
  }
  catch (const springblend::Aborted&)
  {
    this->Said->Aborted = true; // the user stopped it: an empty output, no error
    output->Initialize();
    return 1;
  }
  catch (const springblend::Error& error)
  {
    this->Said->Error = error.what();
    vtkErrorMacro(<< error.what());
    output->Initialize();
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    this->Said->Error = "out of memory for the network: coarsen the shapes or raise "
                        "TetGenRadiusEdgeRatio";
    vtkErrorMacro(<< this->Said->Error);
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSpringNetworkFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NetworkMode: " << this->NetworkMode << "\n";
  os << indent << "StructureStiffness: " << this->StructureStiffness << "\n";
  os << indent << "BendingStiffness: " << this->BendingStiffness << "\n";
  os << indent << "TetGenRadiusEdgeRatio: " << this->TetGenRadiusEdgeRatio << "\n";
  os << indent << "MaxTetVolume: " << this->MaxTetVolume << "\n";
  os << indent << "ShellThickness: " << this->ShellThickness << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "LinearSolver: " << this->LinearSolver << "\n";
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
