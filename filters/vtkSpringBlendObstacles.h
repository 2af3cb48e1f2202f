// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: VTK obstacles as the solver's signed distance fields.
#ifndef vtkSpringBlendObstacles_h
#define vtkSpringBlendObstacles_h

#include "springblend/energy/Contact.h"

#include "vtkImplicitFunction.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkInformationVector;
class vtkPolyData;

namespace springblend_vtk
{

/// A vtkImplicitFunction (negative inside) as a field: value / |gradient| approximates the
/// signed distance near the surface (vtkSphere's value is r^2 - R^2, vtkPlane's a distance).
class ImplicitFunctionObstacle : public springblend::ObstacleField
{
public:
  explicit ImplicitFunctionObstacle(vtkImplicitFunction* function);
  double SignedDistance(const Eigen::Vector3d& point, Eigen::Vector3d& gradient) const override;

private:
  vtkSmartPointer<vtkImplicitFunction> Function;
};

/// A closed surface as a field, by vtkImplicitPolyDataDistance (closest point through a cell
/// locator, signed by the surface normals). Points outside the surface's bounding box are not
/// queried: their distance to the box is a lower bound, and only penetrations matter.
class SurfaceObstacle : public springblend::ObstacleField
{
public:
  SurfaceObstacle();
  ~SurfaceObstacle() override;
  /// Returns an empty string, or the fault (naming `name`): empty, not polygons, not closed.
  std::string SetSurface(vtkPolyData* surface, const std::string& name);
  double SignedDistance(const Eigen::Vector3d& point, Eigen::Vector3d& gradient) const override;

private:
  vtkSmartPointer<vtkImplicitFunction> Distance;
  Eigen::Vector3d Lower, Upper; ///< the surface's bounding box
};

/// The obstacle surfaces of `obstacleInputs` (the filter's input 2, named "obstacle k") and
/// `function` (may be null), each checked. Throws springblend::Error naming the obstacle that
/// is not a closed surface or that holds every point of `source` (#P by 3).
std::vector<std::unique_ptr<springblend::ObstacleField>> CollectObstacles(
  vtkInformationVector* obstacleInputs, vtkImplicitFunction* function,
  const springblend::Points& source);

} // namespace springblend_vtk

#endif
