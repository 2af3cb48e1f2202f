// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: what a vtkSpringBlendFilter keeps between updates (the
// solver's blender, the properties that are lists, the rebuild key), shared by its units:
// vtkSpringBlendFilter.cxx (the pipeline) and vtkSpringBlendFilterProperties.cxx (the
// accessors).
#ifndef vtkSpringBlendFilterInternals_h
#define vtkSpringBlendFilterInternals_h

#include "vtkSpringBlendFilter.h"

#include "springblend/blend/SpringBlender.h"

#include <vector>

namespace springblend_vtk
{

/// The network properties: a change of any of them rebuilds the network.
struct NetworkParameters
{
  int Mode = -1;
  double StructureStiffness = 0.0;
  double BendingStiffness = 0.0;
  double RadiusEdgeRatio = 0.0;
  double MaxTetVolume = 0.0;
  double ShellThickness = 0.0;
  bool operator==(const NetworkParameters& o) const
  {
    return Mode == o.Mode && StructureStiffness == o.StructureStiffness &&
      BendingStiffness == o.BendingStiffness && RadiusEdgeRatio == o.RadiusEdgeRatio &&
      MaxTetVolume == o.MaxTetVolume && ShellThickness == o.ShellThickness;
  }
};

} // namespace springblend_vtk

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
  springblend_vtk::NetworkParameters BuiltParameters;
  springblend::Triangles Triangles;
  std::vector<springblend::Points> Surfaces; ///< per shape, the surface points
  double TetrahedralizeSeconds = 0.0;        ///< the last build's phases
  double EmbedSeconds = 0.0;

  // What the in-betweens were set from (UpdateRig).
  std::vector<vtkMTimeType> InBetweenKey;
  bool HasInBetweens = false;
};

#endif
