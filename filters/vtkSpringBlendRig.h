// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: the rig inputs of vtkSpringBlendFilter (painted weight maps
// on the targets, in-between shapes on input 3) as the solver takes them.
#ifndef vtkSpringBlendRig_h
#define vtkSpringBlendRig_h

#include "springblend/blend/SpringBlender.h"

#include <vector>

class vtkInformationVector;
class vtkPolyData;

namespace springblend_vtk
{

/// Per target (inputs[1..]), the values of its point-data array `name`, or an empty vector
/// where the target has no such array (or `name` is null or empty). Throws springblend::Error
/// for an array with more than one component or non-finite values.
std::vector<Eigen::VectorXd> CollectWeightMaps(
  const std::vector<vtkPolyData*>& inputs, const char* name);

/// Per target (index 0 is target 1), its in-betweens: connection i of `port` belongs to target
/// targets[i] (1 where not given) at positions[i]. Every shape must have the source's points
/// and cells. Throws springblend::Error naming the in-between at fault.
std::vector<std::vector<springblend::InBetween>> CollectInBetweens(vtkInformationVector* port,
  const std::vector<int>& targets, const std::vector<double>& positions, vtkPolyData* source,
  size_t targetCount);

} // namespace springblend_vtk

#endif
