// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: vtkSpringBlendFilter's three outputs and their arrays,
// made from a solved blend (the arrays and field data are defined in docs/method.md).
#ifndef vtkSpringBlendOutputs_h
#define vtkSpringBlendOutputs_h

#include "springblend/blend/SpringBlender.h"

#include <vector>

class vtkCellArray;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace springblend_vtk
{

/// What the outputs are made of.
struct BlendOutputs
{
  const springblend::SpringNetwork& Network;
  const springblend::BlendResult& Blend;
  /// Per shape (source first), the surface points, and the tet volumes of its network.
  const std::vector<springblend::Points>& Surfaces;
  const std::vector<Eigen::VectorXd>& ShapeTetVolumes;
  const springblend::Triangles& Triangles;
  const std::vector<double>& Weights;
  double Alpha;
  /// The network build's phases (the last build's, for every blend on that network).
  double TetrahedralizeSeconds = 0.0;
  double EmbedSeconds = 0.0;
};

/// Output 0, the equilibrium mesh (tets, or triangles for a surface network) with cell data
/// VolumeError and Inverted, point data Strain, Displacement, Contact and ContactForce;
/// output 1, the springs as lines with Strain, RestLength, Length, SpringType and Stiffness;
/// output 2, the blended surface with `sourcePolys` and the surface points' point data. Both
/// 0 and 2 carry the field data (global metrics, solve report).
void WriteBlendOutputs(const BlendOutputs& blend, vtkCellArray* sourcePolys,
  vtkUnstructuredGrid* mesh, vtkUnstructuredGrid* springs, vtkPolyData* surface);

} // namespace springblend_vtk

#endif
