// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: what a vtkSpringBlendFilter keeps between updates (the
// solver's blender on the network it restored, the properties that are lists, the network
// stage it runs for shapes), shared by its units:
// vtkSpringBlendFilter.cxx (the pipeline) and vtkSpringBlendFilterProperties.cxx (the
// accessors).
#ifndef vtkSpringBlendFilterInternals_h
#define vtkSpringBlendFilterInternals_h

#include "vtkSpringBlendFilter.h"
#include "vtkSpringNetworkFilter.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "springblend/blend/SpringBlender.h"

#include <vector>

struct vtkSpringBlendFilter::Internals
{
  springblend::SpringBlender Blender;
  std::vector<double> Weights;
  std::vector<vtkIdType> Anchors;
  bool WarnedDefaultAnchors = false;

  // The network stage the filter runs where input 0 is the source surface (the pipeline
  // decides when it builds again), and the network the blender was restored from: a data
  // object and its modification time (input 0's own network, or that stage's output).
  vtkNew<vtkSpringNetworkFilter> Builder;
  vtkDataObject* RestoredFrom = nullptr;
  vtkMTimeType RestoredTime = 0;
  /// The source surface of the network (its points and polygons), for the outputs' cells and
  /// the in-betweens' check.
  vtkSmartPointer<vtkPolyData> Source;
  springblend::Triangles Triangles;
  std::vector<springblend::Points> Surfaces; ///< per shape, the surface points
  double TetrahedralizeSeconds = 0.0;        ///< the network build's phases
  double EmbedSeconds = 0.0;

  // What the in-betweens were set from (UpdateRig).
  std::vector<vtkMTimeType> InBetweenKey;
  bool HasInBetweens = false;
};

#endif
