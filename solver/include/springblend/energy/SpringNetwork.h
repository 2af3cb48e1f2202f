// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the mass-spring network of Ma et al. over a tet mesh or a surface.
//
// Structure springs sit on every tet edge (every surface edge for a surface network). Bending
// springs join the two opposite vertices across every interior tet face and across every
// surface edge (Choi and Ko 2002). Points 0..NumberOfSurfacePoints-1 are the surface points in
// input order; interior points follow.
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace springblend
{

enum class SpringType : int
{
  Structure = 0,
  Bending = 1,
};

/// Stiffness per spring type (uniform by default, as in the paper).
struct StiffnessOptions
{
  double Structure = 1.0; ///< stiffness of structure springs, > 0
  double Bending = 0.1;   ///< stiffness of bending springs, >= 0 (0 drops them)
};

struct SpringNetwork
{
  int NumberOfPoints = 0;        ///< surface + interior points
  int NumberOfSurfacePoints = 0; ///< the first points are the surface's, in input order
  Triangles SurfaceTriangles;    ///< #F by 3, over the first NumberOfSurfacePoints points
  Tetrahedra Tets;               ///< #T by 4; empty for a surface network
  /// #S by 2 spring end points.
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> Ends;
  std::vector<SpringType> Types; ///< #S
  Eigen::VectorXd Stiffness;     ///< #S

  Eigen::Index NumberOfSprings() const { return Ends.rows(); }
  bool IsVolumetric() const { return Tets.rows() > 0; }

  /// #S spring lengths in the given configuration (#NumberOfPoints by 3).
  Eigen::VectorXd Lengths(const Points& points) const;
};

/// Network over a tet mesh whose first `surface.maxCoeff()+1` points carry `surface`.
SpringNetwork BuildVolumetricNetwork(int numberOfPoints, int numberOfSurfacePoints,
  const Tetrahedra& tets, const Triangles& surface, const StiffnessOptions& stiffness);

/// Network over a triangle surface only (structure springs on edges, bending across edges).
SpringNetwork BuildSurfaceNetwork(
  int numberOfPoints, const Triangles& surface, const StiffnessOptions& stiffness);

/// Topology facts a caller needs to choose the network and to report faults.
struct SurfaceTopology
{
  long BoundaryEdges = 0;     ///< edges with one triangle
  long NonManifoldEdges = 0;  ///< edges with more than two triangles
  long InconsistentEdges = 0; ///< edges whose two triangles traverse them the same way
  bool IsClosedManifold() const
  {
    return BoundaryEdges == 0 && NonManifoldEdges == 0 && InconsistentEdges == 0;
  }
  /// What the surface is, to follow its name in a message: "is not a closed surface (3
  /// boundary edges, 0 non-manifold edges)", "is closed but inconsistently oriented (...)",
  /// or "is a closed manifold surface". The one wording of this fault everywhere.
  std::string Describe() const;
};
SurfaceTopology AnalyzeTopology(const Triangles& surface);

} // namespace springblend
