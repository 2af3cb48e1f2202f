// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: weight maps and in-betweens (RigWeights.h, docs/method.md section 4).
#include "blend/RigWeights.h"

#include "springblend/geometry/Geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace springblend
{

namespace
{

/// The scale of every element from the scales of its corner points: their mean.
template <class Corners>
Eigen::VectorXd CornerMean(const Corners& corners, const Eigen::VectorXd& pointScales)
{
  Eigen::VectorXd scales(corners.rows());
  for (Eigen::Index e = 0; e < corners.rows(); ++e)
  {
    double sum = 0.0;
    for (Eigen::Index c = 0; c < corners.cols(); ++c)
    {
      sum += pointScales[corners(e, c)];
    }
    scales[e] = sum / static_cast<double>(corners.cols());
  }
  return scales;
}

/// The smallest value of every element over the shapes and the in-betweens.
Eigen::VectorXd Smallest(const std::vector<Eigen::VectorXd>& shapeValues,
  const std::vector<const Eigen::VectorXd*>& inBetweenValues)
{
  Eigen::VectorXd smallest = shapeValues[0];
  for (const Eigen::VectorXd& values : shapeValues)
  {
    smallest = smallest.cwiseMin(values);
  }
  for (const Eigen::VectorXd* values : inBetweenValues)
  {
    smallest = smallest.cwiseMin(*values);
  }
  return smallest;
}

/// An in-between's values of the element kind (rest lengths, tet volumes or points).
const Eigen::VectorXd& InBetweenValues(
  const EmbeddedInBetween& shape, RigElement element, const Eigen::VectorXd*)
{
  return element == RigElement::Springs ? shape.RestLengths : shape.TetVolumes;
}
const Points& InBetweenValues(const EmbeddedInBetween& shape, RigElement, const Points*)
{
  return shape.Coordinates;
}

/// For every interior point, the surface point nearest to it in the source.
std::vector<int> NearestSurfacePoints(const SpringNetwork& network, const Points& source)
{
  const int surfaceCount = network.NumberOfSurfacePoints;
  std::vector<int> nearest;
  for (int p = surfaceCount; p < network.NumberOfPoints; ++p)
  {
    Eigen::Index closest = 0;
    (source.topRows(surfaceCount).rowwise() - source.row(p))
      .rowwise()
      .squaredNorm()
      .minCoeff(&closest);
    nearest.push_back(static_cast<int>(closest));
  }
  return nearest;
}

} // namespace

EmbeddedInBetween EmbedInBetween(const SpringNetwork& network, const Points& source,
  double position, const Points& surface, const EmbeddingOptions& options, int& inverted)
{
  if (surface.rows() != network.NumberOfSurfacePoints || !surface.allFinite())
  {
    throw Error("the in-between at position " + std::to_string(position) + " has " +
      std::to_string(surface.rows()) + " points (finite ones needed), the source has " +
      std::to_string(network.NumberOfSurfacePoints));
  }
  EmbeddedInBetween shape;
  shape.Position = position;
  inverted = 0;
  if (network.IsVolumetric())
  {
    EmbeddingResult embedding = EmbedInterior(network, source, surface, options);
    inverted = embedding.InvertedTets;
    shape.Coordinates = std::move(embedding.Coordinates);
  }
  else
  {
    shape.Coordinates = surface;
  }
  shape.RestLengths = network.Lengths(shape.Coordinates);
  shape.TetVolumes = TetrahedronVolumes(shape.Coordinates, network.Tets);
  return shape;
}

void RigWeights::Clear(int targetCount)
{
  this->PointScales.assign(targetCount, Eigen::VectorXd());
  this->SpringScales.assign(targetCount, Eigen::VectorXd());
  this->TetScales.assign(targetCount, Eigen::VectorXd());
  this->InBetweens.assign(targetCount, {});
  this->NearestSurfacePoint.clear();
}

bool RigWeights::IsPlain() const
{
  for (size_t k = 0; k < this->PointScales.size(); ++k)
  {
    if (this->PointScales[k].size() > 0 || !this->InBetweens[k].empty())
    {
      return false;
    }
  }
  return true;
}

bool RigWeights::SetWeightMaps(
  const SpringNetwork& network, const Points& source, const std::vector<Eigen::VectorXd>& scales)
{
  const size_t targetCount = this->PointScales.size();
  if (scales.size() != targetCount)
  {
    throw Error("expected one weight map (or none) per target (" + std::to_string(targetCount) +
      " targets), got " + std::to_string(scales.size()));
  }
  std::vector<Eigen::VectorXd> points(targetCount);
  std::vector<int>& nearest = this->NearestSurfacePoint;
  for (size_t k = 0; k < targetCount; ++k)
  {
    const Eigen::VectorXd& surface = scales[k];
    if (surface.size() == 0)
    {
      continue;
    }
    if (surface.size() != network.NumberOfSurfacePoints || !surface.allFinite())
    {
      throw Error("the weight map of target " + std::to_string(k + 1) + " has " +
        std::to_string(surface.size()) + " values (finite ones needed), the surface has " +
        std::to_string(network.NumberOfSurfacePoints) + " points");
    }
    if (nearest.empty() && network.NumberOfPoints > network.NumberOfSurfacePoints)
    {
      nearest = NearestSurfacePoints(network, source);
    }
    points[k].resize(network.NumberOfPoints);
    points[k].head(surface.size()) = surface;
    for (int p = network.NumberOfSurfacePoints; p < network.NumberOfPoints; ++p)
    {
      points[k][p] = surface[nearest[p - network.NumberOfSurfacePoints]];
    }
  }
  bool changed = false;
  for (size_t k = 0; k < targetCount; ++k)
  {
    changed = changed || points[k].size() != this->PointScales[k].size() ||
      points[k] != this->PointScales[k];
  }
  if (!changed)
  {
    return false;
  }
  this->PointScales = std::move(points);
  for (size_t k = 0; k < targetCount; ++k)
  {
    const bool mapped = this->PointScales[k].size() > 0;
    this->SpringScales[k] =
      mapped ? CornerMean(network.Ends, this->PointScales[k]) : Eigen::VectorXd();
    this->TetScales[k] =
      mapped ? CornerMean(network.Tets, this->PointScales[k]) : Eigen::VectorXd();
  }
  return true;
}

void RigWeights::SetInBetweens(int target, std::vector<EmbeddedInBetween> inBetweens)
{
  if (target < 1 || target > static_cast<int>(this->InBetweens.size()))
  {
    throw Error("in-between for target " + std::to_string(target) + ", but there are " +
      std::to_string(this->InBetweens.size()) + " targets");
  }
  std::sort(inBetweens.begin(), inBetweens.end(),
    [](const EmbeddedInBetween& a, const EmbeddedInBetween& b) { return a.Position < b.Position; });
  for (size_t i = 0; i < inBetweens.size(); ++i)
  {
    const double p = inBetweens[i].Position;
    if (!(p > 0.0 && p < 1.0))
    {
      throw Error("an in-between of target " + std::to_string(target) + " is at position " +
        std::to_string(p) + ": positions must lie strictly between 0 and 1");
    }
    if (i > 0 && p == inBetweens[i - 1].Position)
    {
      throw Error("target " + std::to_string(target) + " has two in-betweens at position " +
        std::to_string(p));
    }
  }
  this->InBetweens[target - 1] = std::move(inBetweens);
}

std::vector<Points> RigWeights::InBetweenCoordinates() const
{
  std::vector<Points> coordinates;
  for (const auto& target : this->InBetweens)
  {
    for (const EmbeddedInBetween& shape : target)
    {
      coordinates.push_back(shape.Coordinates);
    }
  }
  return coordinates;
}

/// v = v_0 + sum_k (path_k(w_k m_k) - v_0) per element (row): path_k is piecewise linear
/// through (0, v_0), (p_i, in-between i), (1, v_k), extended linearly beyond its ends.
template <class Matrix>
Matrix RigWeights::PathBlend(
  const std::vector<Matrix>& shapes, const std::vector<double>& weights, RigElement element) const
{
  const Matrix& source = shapes[0];
  Matrix result = source;
  for (size_t k = 0; k + 1 < shapes.size(); ++k)
  {
    std::vector<double> positions = { 0.0 };
    std::vector<const Matrix*> stops = { &source };
    for (const EmbeddedInBetween& shape : this->InBetweens[k])
    {
      positions.push_back(shape.Position);
      stops.push_back(&InBetweenValues(shape, element, static_cast<const Matrix*>(nullptr)));
    }
    positions.push_back(1.0);
    stops.push_back(&shapes[k + 1]);
    const Eigen::VectorXd& scales = element == RigElement::Springs ? this->SpringScales[k]
      : element == RigElement::Tets                                ? this->TetScales[k]
                                                                   : this->PointScales[k];
    for (Eigen::Index e = 0; e < source.rows(); ++e)
    {
      const double u = weights[k + 1] * (scales.size() > 0 ? scales[e] : 1.0);
      size_t segment = 0;
      while (segment + 2 < positions.size() && u >= positions[segment + 1])
      {
        ++segment;
      }
      const double t = (u - positions[segment]) / (positions[segment + 1] - positions[segment]);
      result.row(e) += (1.0 - t) * (stops[segment]->row(e) - source.row(e)) +
        t * (stops[segment + 1]->row(e) - source.row(e));
    }
  }
  return result;
}

BlendedRestLengths RigWeights::RestLengths(
  const std::vector<Eigen::VectorXd>& shapeRestLengths, const std::vector<double>& weights) const
{
  if (this->IsPlain())
  {
    return BlendRestLengths(shapeRestLengths, weights);
  }
  BlendedRestLengths blend;
  blend.RestLengths = this->PathBlend(shapeRestLengths, weights, RigElement::Springs);
  std::vector<const Eigen::VectorXd*> inBetweens;
  for (const auto& target : this->InBetweens)
  {
    for (const EmbeddedInBetween& shape : target)
    {
      inBetweens.push_back(&shape.RestLengths);
    }
  }
  const Eigen::VectorXd floor = 0.05 * Smallest(shapeRestLengths, inBetweens);
  for (Eigen::Index s = 0; s < blend.RestLengths.size(); ++s)
  {
    if (blend.RestLengths[s] < floor[s])
    {
      blend.RestLengths[s] = floor[s];
      ++blend.Clamped;
    }
  }
  return blend;
}

Eigen::VectorXd RigWeights::RestVolumes(
  const std::vector<Eigen::VectorXd>& shapeVolumes, const std::vector<double>& weights) const
{
  if (this->IsPlain())
  {
    return BlendRestVolumes(shapeVolumes, weights);
  }
  Eigen::VectorXd volumes = this->PathBlend(shapeVolumes, weights, RigElement::Tets);
  std::vector<const Eigen::VectorXd*> inBetweens;
  for (const auto& target : this->InBetweens)
  {
    for (const EmbeddedInBetween& shape : target)
    {
      inBetweens.push_back(&shape.TetVolumes);
    }
  }
  // As BlendRestVolumes: clamped where the tet is valid in every shape, 0 (no rest volume to
  // keep) where it is inverted in one.
  const Eigen::VectorXd smallest = Smallest(shapeVolumes, inBetweens);
  for (Eigen::Index t = 0; t < volumes.size(); ++t)
  {
    volumes[t] = smallest[t] > 0.0 ? std::max(volumes[t], 0.05 * smallest[t]) : 0.0;
  }
  return volumes;
}

Points RigWeights::Linear(
  const std::vector<Points>& shapes, const std::vector<double>& weights) const
{
  return this->PathBlend(shapes, weights, RigElement::Points);
}

} // namespace springblend
