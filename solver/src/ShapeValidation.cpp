// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: validation of the shapes and weights of a blend.
#include "ShapeValidation.h"

#include "springblend/Geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace springblend
{

namespace
{

void ValidateCounts(const std::vector<Points>& shapes, const Triangles& triangles)
{
  if (shapes.size() < 2)
  {
    throw Error("a blend needs a source and at least one target shape");
  }
  const Eigen::Index count = shapes[0].rows();
  if (count == 0)
  {
    throw Error("the source has no points");
  }
  if (triangles.rows() == 0)
  {
    throw Error("the source has no triangles");
  }
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    if (shapes[k].rows() != count)
    {
      std::ostringstream message;
      message << ShapeName(k) << " has " << shapes[k].rows() << " points, the source has " << count;
      throw Error(message.str());
    }
    if (!shapes[k].allFinite())
    {
      throw Error(ShapeName(k) + " has non-finite point coordinates");
    }
  }
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= count)
  {
    throw Error("a triangle refers to a point that does not exist");
  }
}

/// Every point must belong to a triangle: a stray point has no spring to place it.
void ValidateNoStrayPoints(Eigen::Index count, const Triangles& triangles)
{
  std::vector<char> used(count, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      used[triangles(f, c)] = 1;
    }
  }
  const long unused = std::count(used.begin(), used.end(), 0);
  if (unused > 0)
  {
    const long first = std::find(used.begin(), used.end(), 0) - used.begin();
    throw Error("the source has " + std::to_string(unused) +
      " points that no polygon uses (the first is point " + std::to_string(first) + ")");
  }
}

/// No two source points may coincide: a duplicated vertex splits the surface along a seam.
void ValidateNoDuplicatePoints(const Points& source)
{
  std::vector<Eigen::Index> order(source.rows());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](Eigen::Index a, Eigen::Index b)
    {
      return std::lexicographical_compare(source.row(a).data(), source.row(a).data() + 3,
        source.row(b).data(), source.row(b).data() + 3);
    });
  long duplicates = 0;
  Eigen::Index firstA = -1, firstB = -1;
  for (size_t i = 1; i < order.size(); ++i)
  {
    if (source.row(order[i]) == source.row(order[i - 1]) && duplicates++ == 0)
    {
      firstA = std::min(order[i], order[i - 1]);
      firstB = std::max(order[i], order[i - 1]);
    }
  }
  if (duplicates > 0)
  {
    throw Error("the source has " + std::to_string(duplicates) + " duplicate points (points " +
      std::to_string(firstA) + " and " + std::to_string(firstB) +
      " coincide): merge them, keeping the same merge in every shape");
  }
}

void ValidateTriangleAreas(const std::vector<Points>& shapes, const Triangles& triangles)
{
  const double diagonal = BoundingBoxDiagonal(shapes[0]);
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    const Eigen::VectorXd areas = TriangleAreas(shapes[k], triangles);
    for (Eigen::Index f = 0; f < areas.size(); ++f)
    {
      if (!(areas[f] > 1e-14 * diagonal * diagonal))
      {
        std::ostringstream message;
        message << ShapeName(k) << " has a degenerate (zero-area) triangle: cell " << f;
        throw Error(message.str());
      }
    }
  }
}

} // namespace

std::string ShapeName(size_t shape)
{
  return shape == 0 ? std::string("the source") : "target " + std::to_string(shape);
}

void ValidateShapes(const std::vector<Points>& shapes, const Triangles& triangles)
{
  ValidateCounts(shapes, triangles);
  ValidateNoStrayPoints(shapes[0].rows(), triangles);
  ValidateNoDuplicatePoints(shapes[0]);
  ValidateTriangleAreas(shapes, triangles);
}

void ValidateWeights(const std::vector<double>& weights, size_t shapeCount)
{
  if (weights.size() != shapeCount)
  {
    std::ostringstream message;
    message << "expected " << shapeCount << " weights (one per shape, source first), got "
            << weights.size();
    throw Error(message.str());
  }
  for (double w : weights)
  {
    if (!std::isfinite(w))
    {
      throw Error("the weights must be finite numbers");
    }
  }
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (std::abs(sum - 1.0) > 1e-6)
  {
    std::ostringstream message;
    message << "the weights sum to " << sum << ", not 1";
    throw Error(message.str());
  }
}

} // namespace springblend
