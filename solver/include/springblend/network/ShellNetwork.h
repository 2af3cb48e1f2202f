// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the volumetric shell behind an open surface (a face, a mask).
//
// An open surface has no inside to fill, and its surface-only network is floppy (many
// equilibria, Newton meeting negative curvature on most steps). The shell gives it a volume: the
// surface is offset behind itself along smoothed vertex normals by a thickness, and every
// triangle with its offset copy is a prism split into three tets. The splits follow the point
// ids (each side quad is cut from its smaller-id front corner to the larger-id back corner), so
// neighbouring prisms share their side faces and the tets form one conforming mesh; along the
// boundary loops the prisms' outer side faces are the band that closes the shell. The back is
// built for the source and carried into every shape by the same rule (that shape's smoothed
// normals, the source's per-point thickness), so every spring has a rest length in every shape
// and a rotating region (a jaw) carries its back with it. Points 0..n-1 stay the surface
// points in input order, the back layers follow (layer by layer, in surface order).
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace springblend
{

struct ShellOptions
{
  /// Thickness as a fraction of the source's bounding-box diagonal, > 0.
  double Thickness = 0.01;
  /// Layers of prisms through the thickness, >= 1.
  int Layers = 1;
  /// Rounds of neighbour averaging of the vertex normals (offsets along raw normals fold
  /// where the surface is noisy).
  int NormalSmoothing = 10;
};

struct Shell
{
  Points Coordinates;    ///< the source's shell: surface points first, then the back layers
  Tetrahedra Tets;       ///< #T by 4, positively oriented in the source
  Eigen::VectorXd Depth; ///< per surface point, the thickness used (absolute)
  double Side = -1.0;    ///< the back lies along Side x the triangles' normals
  int Layers = 1;
  int NormalSmoothing = 10;
  Eigen::VectorXd Smoothing; ///< per surface point, the share of the smoothed normal in its
                             ///< direction (the rest: the raw normal)
  int ThinnedPoints = 0;     ///< surface points whose thickness was reduced so no tet inverts
  int DroppedTets = 0;       ///< tets left out: not positive in some shape even where thinned
  std::string Warning;       ///< what the user should hear about the shell, or empty
};

/// The shell of an open surface: `shapes[0]` the source's surface points (#P by 3), the rest the
/// targets', over one `triangles` list (#F by 3). The back goes to the side where the source
/// encloses more (generalized winding number), so a face gets its volume behind it whichever
/// way its triangles turn. Where the back would make a tet flat or inverted in any shape (a
/// crease narrower than the thickness, a fold where the smoothed normal leaves the surface's
/// side) those points get a thinner back (x 0.7 per round) turned towards their raw normal (up
/// to ten rounds); tets still not positive in some shape are left out (DroppedTets, Warning).
/// Throws Error for a non-positive thickness or fewer than one layer.
Shell BuildShell(
  const std::vector<Points>& shapes, const Triangles& triangles, const ShellOptions& options);

/// The volumetric network over the shell's tets (SpringNetwork.h): structure springs on every
/// tet edge, bending springs across interior tet faces and surface edges.
SpringNetwork BuildShellNetwork(
  const Shell& shell, const Triangles& triangles, const StiffnessOptions& stiffness);

/// All shell points of a shape whose surface points are `surface`: the source's shell carried
/// along that shape's smoothed normals (same side, same per-point thickness).
Points CarryShell(const Shell& shell, const Points& surface, const Triangles& triangles);

/// Area-weighted vertex normals averaged over the 1-ring `rounds` times, unit length.
Points SmoothedVertexNormals(const Points& surface, const Triangles& triangles, int rounds);

} // namespace springblend
