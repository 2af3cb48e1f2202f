// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: validation of the shapes and weights of a blend.
#include "network/ShapeValidation.h"

#include "springblend/geometry/Geometry.h"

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

void ValidateTriangleAreas(const std::vector<Points>& shapes, const Triangles& triangles)
{
  const double diagonal = BoundingBoxDiagonal(shapes[0]);
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    const Eigen::VectorXd areas = TriangleAreas(shapes[k], triangles);
    for (Eigen::Index f = 0; f < areas.size(); ++f)
    {
      const double tolerance = CoincidentPointTolerance * diagonal;
      const auto coincide = [&](int a, int b) {
        return (shapes[0].row(triangles(f, a)) - shapes[0].row(triangles(f, b))).norm() <=
          tolerance;
      };
      if (coincide(0, 1) || coincide(1, 2) || coincide(0, 2))
      {
        continue; // collapsed by the weld (CleanSurface)
      }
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
  ValidateTriangleAreas(shapes, triangles);
}

std::string SurfaceCleaning::Describe() const
{
  if (!Changes())
  {
    return std::string();
  }
  std::ostringstream message;
  message << "for the network: ";
  const char* separator = "";
  if (WeldedPoints > 0)
  {
    message << "welded " << WeldedPoints << " coincident points to the points they coincide with";
    separator = ", ";
  }
  if (DroppedTriangles > 0)
  {
    message << separator << "left out " << DroppedTriangles << " triangles the weld collapses";
    separator = ", ";
  }
  if (UnreferencedPoints > 0)
  {
    message << separator << "left out " << UnreferencedPoints
            << " points no triangle uses (they follow the linear blend)";
  }
  message << "; every point is in the outputs";
  return message.str();
}

SurfaceCleaning CleanSurface(const std::vector<Points>& shapes, const Triangles& triangles)
{
  const Points& source = shapes[0];
  const Eigen::Index count = source.rows();
  SurfaceCleaning cleaning;
  cleaning.Representative.resize(count);
  std::iota(cleaning.Representative.begin(), cleaning.Representative.end(), 0);
  // Coincident points: the source's points sorted along x, each compared with those after it
  // within the tolerance along x.
  const double tolerance = CoincidentPointTolerance * BoundingBoxDiagonal(source);
  std::vector<Eigen::Index> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](Eigen::Index a, Eigen::Index b) { return source(a, 0) < source(b, 0); });
  for (size_t i = 0; i < order.size(); ++i)
  {
    for (size_t j = i + 1;
         j < order.size() && source(order[j], 0) - source(order[i], 0) <= tolerance; ++j)
    {
      const Eigen::Index a = std::min(order[i], order[j]), b = std::max(order[i], order[j]);
      if ((source.row(a) - source.row(b)).norm() > tolerance)
      {
        continue;
      }
      for (size_t k = 1; k < shapes.size(); ++k)
      {
        const double apart = (shapes[k].row(a) - shapes[k].row(b)).norm();
        if (apart > CoincidentPointTolerance * BoundingBoxDiagonal(shapes[k]))
        {
          std::ostringstream message;
          message << "points " << a << " and " << b << " coincide in the source but are " << apart
                  << " apart in " << ShapeName(k)
                  << ": a seam that opens cannot be welded; give them the same place in every "
                     "shape, or different places in the source";
          throw Error(message.str());
        }
      }
      int& rb = cleaning.Representative[b];
      const int ra = cleaning.Representative[a];
      rb = std::min(rb, ra);
    }
  }
  // Representatives of representatives (a chain of three coincident points).
  for (Eigen::Index p = 0; p < count; ++p)
  {
    int& r = cleaning.Representative[p];
    while (cleaning.Representative[r] != r)
    {
      r = cleaning.Representative[r];
    }
  }
  std::vector<char> used(count, 0);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const int a = cleaning.Representative[triangles(f, 0)];
    const int b = cleaning.Representative[triangles(f, 1)];
    const int c = cleaning.Representative[triangles(f, 2)];
    if (a == b || b == c || a == c)
    {
      ++cleaning.DroppedTriangles;
      continue;
    }
    kept.push_back(f);
    used[a] = used[b] = used[c] = 1;
  }
  if (kept.empty())
  {
    throw Error("the source has no triangle with three distinct corners");
  }
  cleaning.NetworkTriangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      cleaning.NetworkTriangles(static_cast<Eigen::Index>(i), c) =
        cleaning.Representative[triangles(kept[i], c)];
    }
  }
  for (Eigen::Index p = 0; p < count; ++p)
  {
    if (cleaning.Representative[p] != p)
    {
      ++cleaning.WeldedPoints;
    }
    else if (!used[p])
    {
      ++cleaning.UnreferencedPoints;
    }
  }
  for (Eigen::Index p = 0; p < count; ++p)
  {
    if (!used[cleaning.Representative[p]])
    {
      cleaning.Representative[p] = -1;
    }
  }
  return cleaning;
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
