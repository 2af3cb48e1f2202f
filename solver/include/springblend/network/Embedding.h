// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: embedding the source's interior points in a target shape.
//
// The target surface is held and the interior points find the equilibrium of the source's
// springs (source rest lengths) and of a stiff volume term (every tet pulled to its source
// volume, scaled by the change of the enclosed volume), starting from the harmonic extension
// of the surface displacement; the line search lets no valid tet invert. The harmonic map
// alone inverts tets under large rotations (a tet next to the surface flips when its surface
// corners sweep past its interior corner); the springs alone undo some of that, the volume
// term, which pulls a flipped tet back through zero volume, most of the rest (inverted tets
// on the finger and the cactus: bench/README.md).
#pragma once

#include "springblend/energy/SpringNetwork.h"
#include "springblend/equilibrium/EquilibriumSolver.h"

#include <vector>

namespace springblend
{

struct EmbeddingOptions
{
  /// Each substep's solve: L-BFGS on the kept factor, the blends' default. Where it stalls
  /// against the stiff volume term (EquilibriumOptions' stall guard) it hands over to
  /// truncated Newton, which sees that term's curvature in every step (bench/README.md).
  EquilibriumOptions Equilibrium;
  /// The surface reaches the target in this many steps along the straight line (1: at once,
  /// which was best on the finger and the cactus: the straight path of a bending surface folds
  /// its inner side and flips tets there in every small step).
  int Substeps = 1;
  double VolumeStiffness = 10.0; ///< k_V of the volume term (VolumeTerm.h)
  /// Rounds of untangling: where tets with an interior corner are left inverted, the volume
  /// term on them is made 10 times stiffer per round and the interior solved again; a round
  /// that fixes fewer than a quarter of its tets is the last (the rest lie where the target's
  /// surface folds).
  int UntanglingRounds = 3;
  /// Iterations of one untangling round at most (the budget that bounds it, counted in
  /// iterations, not seconds): a round that has not converged by then hands what it reached
  /// to the next, stiffer one, and what is still inverted after the last is reported.
  int UntanglingIterations = 30;
};

struct EmbeddingResult
{
  Points Coordinates;           ///< all points: the target surface, then the embedded interior
  int InvertedTets = 0;         ///< tets whose orientation flipped against the source
  int HarmonicInvertedTets = 0; ///< the same for the harmonic map in one step (for comparison)
  std::vector<bool> Inverted;   ///< per tet, whether it is inverted in the result
  EquilibriumReport Report;     ///< the last substep's solve
  int TotalIterations = 0;      ///< over the substeps
  int UntanglingRounds = 0;     ///< the untangling rounds it took
};

/// `source` holds all network points of the source (#P by 3); `targetSurface` the target's
/// NumberOfSurfacePoints surface points in the same order. Returns all #P points of the target.
/// `progress` is called after every iteration of every solve with the fraction of the
/// embedding done and its phase ("embedding", "untangling 3 tets"); where it returns false the
/// embedding stops and the result's Report says Aborted.
EmbeddingResult EmbedInterior(const SpringNetwork& network, const Points& source,
  const Points& targetSurface, const EmbeddingOptions& options = {},
  const ProgressCallback& progress = {});

} // namespace springblend
