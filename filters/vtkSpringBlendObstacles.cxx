// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: VTK obstacles as the solver's signed distance fields.
#include "vtkSpringBlendObstacles.h"

#include "vtkSpringBlendConversion.h"

#include "vtkImplicitPolyDataDistance.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"

#include "springblend/energy/SpringNetwork.h"

namespace springblend_vtk
{

ImplicitFunctionObstacle::ImplicitFunctionObstacle(vtkImplicitFunction* function)
  : Function(function)
{
}

double ImplicitFunctionObstacle::SignedDistance(
  const Eigen::Vector3d& point, Eigen::Vector3d& gradient) const
{
  double x[3] = { point.x(), point.y(), point.z() };
  double g[3];
  const double value = this->Function->FunctionValue(x);
  this->Function->FunctionGradient(x, g);
  const Eigen::Vector3d grad(g[0], g[1], g[2]);
  const double norm = grad.norm();
  if (!(norm > 0.0) || !std::isfinite(value))
  {
    gradient.setZero();
    return std::isfinite(value) ? value : 0.0;
  }
  gradient = grad / norm;
  return value / norm;
}

SurfaceObstacle::SurfaceObstacle() = default;
SurfaceObstacle::~SurfaceObstacle() = default;

std::string SurfaceObstacle::SetSurface(vtkPolyData* surface, const std::string& name)
{
  springblend::Points points;
  springblend::Triangles triangles;
  std::string fault = ExtractPoints(surface, name, points);
  if (fault.empty())
  {
    fault = ExtractTriangles(surface, name, triangles);
  }
  if (!fault.empty())
  {
    return fault;
  }
  if (!points.allFinite())
  {
    return name + " has non-finite point coordinates";
  }
  const springblend::SurfaceTopology topology = springblend::AnalyzeTopology(triangles);
  if (!topology.IsClosedManifold())
  {
    return name + " " + topology.Describe() + ": an obstacle must enclose a volume";
  }
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(surface);
  this->Distance = distance;
  this->Lower = points.colwise().minCoeff().transpose();
  this->Upper = points.colwise().maxCoeff().transpose();
  return std::string();
}

double SurfaceObstacle::SignedDistance(
  const Eigen::Vector3d& point, Eigen::Vector3d& gradient) const
{
  const Eigen::Vector3d outside = (point - this->Upper).cwiseMax(this->Lower - point).cwiseMax(0.0);
  if (outside.squaredNorm() > 0.0)
  {
    gradient.setZero();
    return outside.norm(); // outside the box, so outside the surface
  }
  double x[3] = { point.x(), point.y(), point.z() };
  double closest[3];
  auto* distance = static_cast<vtkImplicitPolyDataDistance*>(this->Distance.Get());
  const double value = distance->EvaluateFunctionAndGetClosestPoint(x, closest);
  // The outward normal from the closest point: one locator query for value and gradient.
  gradient = point - Eigen::Vector3d(closest[0], closest[1], closest[2]);
  const double norm = gradient.norm();
  if (norm > 1e-12 * (this->Upper - this->Lower).norm())
  {
    gradient *= (value < 0.0 ? -1.0 : 1.0) / norm;
  }
  else
  {
    double g[3];
    distance->EvaluateGradient(x, g);
    gradient = Eigen::Vector3d(g[0], g[1], g[2]).normalized();
  }
  return value;
}

/// The obstacle surfaces of input 2 and the obstacle function, each checked; none may hold
/// the whole source (the blend would have nowhere to go).
std::vector<std::unique_ptr<springblend::ObstacleField>> CollectObstacles(
  vtkInformationVector* obstacleInputs, vtkImplicitFunction* function,
  const springblend::Points& source)
{
  std::vector<std::unique_ptr<springblend::ObstacleField>> obstacles;
  std::vector<std::string> names;
  for (int o = 0; o < obstacleInputs->GetNumberOfInformationObjects(); ++o)
  {
    std::unique_ptr<springblend_vtk::SurfaceObstacle> obstacle(
      new springblend_vtk::SurfaceObstacle);
    names.push_back("obstacle " + std::to_string(o + 1));
    const std::string fault =
      obstacle->SetSurface(vtkPolyData::GetData(obstacleInputs, o), names.back());
    if (!fault.empty())
    {
      throw springblend::Error(fault);
    }
    obstacles.push_back(std::move(obstacle));
  }
  if (function)
  {
    obstacles.emplace_back(new springblend_vtk::ImplicitFunctionObstacle(function));
    names.push_back("the obstacle function");
  }
  for (size_t o = 0; o < obstacles.size(); ++o)
  {
    bool inside = true;
    for (Eigen::Index p = 0; p < source.rows() && inside; ++p)
    {
      Eigen::Vector3d normal;
      inside = obstacles[o]->SignedDistance(source.row(p).transpose(), normal) < 0.0;
    }
    if (inside)
    {
      throw springblend::Error(
        names[o] + " contains the whole source shape: move it or make it smaller");
    }
  }
  return obstacles;
}

} // namespace springblend_vtk
