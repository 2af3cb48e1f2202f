// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the TetGen adapter that fills a closed surface with tetrahedra.
#pragma once

#include "springblend/Types.h"
#include "springblend/geometry/Geometry.h"

#include <string>
#include <utility>
#include <vector>

namespace springblend
{

struct TetrahedralizeOptions
{
  /// TetGen's radius-edge quality bound (-q), >= 1.0; smaller makes more, rounder tets.
  double RadiusEdgeRatio = 1.414;
  /// Largest tet volume (-a) as a fraction of the enclosed volume; 0 means no bound.
  double MaxVolumeFraction = 0.0;
};

/// The surface intersects itself: TetGen's constrained mode cannot fill it.
class SelfIntersectionError : public Error
{
public:
  explicit SelfIntersectionError(int faces, std::vector<std::pair<int, int>> pairs = {})
    : Error("the surface intersects itself (" + std::to_string(faces) +
        " triangles cross others): TetGen cannot fill it")
    , Faces(faces)
    , Pairs(std::move(pairs))
  {
  }
  int Faces; ///< triangles that intersect others
  /// The crossing pairs where the crossing test found them (empty where only TetGen's
  /// detection did).
  std::vector<std::pair<int, int>> Pairs;
};

struct TetMesh
{
  Points Coordinates; ///< surface points first, in input order, then TetGen's interior points
  Tetrahedra Tets;    ///< positively oriented
};

/// Constrained quality tetrahedralization of a closed, manifold, non-self-intersecting
/// triangle surface with TetGen (-pqY: surface points kept, interior Steiner points added).
/// Throws SelfIntersectionError for a self-intersecting surface (found by TetGen's detection
/// mode first, because its constrained mode crashes on them) and Error when TetGen refuses
/// the surface otherwise.
TetMesh Tetrahedralize(
  const Points& surface, const Triangles& triangles, const TetrahedralizeOptions& options = {});

/// What SeparateSelfIntersections did.
struct SeparationReport
{
  int Rounds = 0;           ///< pushes until no triangle crossed another
  int MovedPoints = 0;      ///< surface points moved
  double LargestMove = 0.0; ///< the largest move / the surface's bounding-box diagonal
};

/// A copy of `surface` whose crossings are pulled apart locally, for TetGen's constrained mode:
/// the corners of the triangles that cross others (and, by half as much, their neighbours) are
/// pushed inwards along their normals in growing steps, each followed by the crossing test
/// again, until no triangle crosses another (a thumb pressed into a palm, an arm into a body:
/// each part is pushed into itself). `crossing` are the pairs the first screen found. Throws
/// SelfIntersectionError where the crossings remain after `maxRounds` pushes (deep overlaps,
/// parts stuck into each other: the winding-number route is theirs).
Points SeparateSelfIntersections(const Points& surface, const Triangles& triangles,
  const std::vector<std::pair<int, int>>& crossing, SeparationReport* report = nullptr,
  int maxRounds = 8);

/// What TetrahedralizeByWindingNumber did where parts of the surface overlap.
struct WindingNumberReport
{
  double WindingSeconds = 0.0; ///< the winding numbers (grid points, tet centroids, burial)
  int BuriedPoints = 0; ///< surface points inside another part, replaced in the tets by copies
  int CreaseTets = 0;   ///< tets left out because they joined two surface components
};

/// The robust route for surfaces TetGen's constrained mode refuses (self-intersecting ones):
/// the Delaunay tetrahedralization of the surface points plus a grid of interior points,
/// keeping the tets whose centroid lies inside by generalized winding number. Where parts of
/// the surface overlap, a surface point buried inside another part is replaced in the tets by
/// an interior point at the same place (the buried sheet hangs on its surface springs alone),
/// and no tet joins the surface points of two connected components (docs/method.md, 2). The
/// surface points stay first and in order; the interior points follow (grid points no kept tet
/// uses are dropped). The tets do not follow the surface exactly (the network still has every
/// surface edge as a structure spring).
TetMesh TetrahedralizeByWindingNumber(
  const Points& surface, const Triangles& triangles, WindingNumberReport* report = nullptr);

} // namespace springblend
