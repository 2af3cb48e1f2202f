// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the checks a set of corresponding shapes must pass before a network is
// built on them, and of the weights of a blend. Each fault throws Error with a message that
// names the shape and the fix.
#pragma once

#include "springblend/Types.h"

#include <string>
#include <vector>

namespace springblend
{

/// "the source" for shape 0, "target k" for shape k.
std::string ShapeName(size_t shape);

/// How the network sees a surface as production tools write it: coincident points (a seam of
/// UV or normal splits) welded, triangles the weld collapses and points no triangle uses left
/// out. Decided on the source; every point still comes back (SpringBlender::Blend).
struct SurfaceCleaning
{
  /// Per input point, the point that stands for it in the network: itself, the first point of
  /// its group of coincident points, or -1 where no triangle of the network uses it.
  std::vector<int> Representative;
  Triangles NetworkTriangles; ///< on representatives, without the triangles the weld collapses
  int WeldedPoints = 0;       ///< points that stand for nobody (welded to an earlier one)
  int UnreferencedPoints = 0; ///< points no triangle uses
  int DroppedTriangles = 0;   ///< triangles with a repeated corner (after the weld)
  bool Changes() const { return WeldedPoints + UnreferencedPoints + DroppedTriangles > 0; }
  /// One line for the user, or empty where nothing changed.
  std::string Describe() const;
};

/// Points within `tolerance` x the source's bounding-box diagonal of each other are coincident.
constexpr double CoincidentPointTolerance = 1e-9;

/// The cleaning of `triangles` over `shapes` (ValidateShapes passed): coincident source points
/// are welded where they coincide in every shape; throws Error naming the points and the
/// shape where a target pulls them apart (a seam that opens is not a weld).
SurfaceCleaning CleanSurface(const std::vector<Points>& shapes, const Triangles& triangles);

/// `shapes` (#P by 3 each, source first) with one shared #F by 3 triangle list: at least two
/// shapes, the same point count, finite coordinates, valid triangle ids, no zero-area triangle
/// with three distinct corners in any shape (coincident points and points no triangle uses are
/// CleanSurface's).
void ValidateShapes(const std::vector<Points>& shapes, const Triangles& triangles);

/// One finite weight per shape (`shapeCount`, source first), summing to 1 (within 1e-6).
void ValidateWeights(const std::vector<double>& weights, size_t shapeCount);

} // namespace springblend
