// Private to SpringBlend::Filters: VTK obstacles as the solver's signed distance fields.
#ifndef vtkSpringBlendObstacles_h
#define vtkSpringBlendObstacles_h

#include "springblend/Contact.h"

#include "vtkImplicitFunction.h"
#include "vtkSmartPointer.h"

#include <string>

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

} // namespace springblend_vtk

#endif
