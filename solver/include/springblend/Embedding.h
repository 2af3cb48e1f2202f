// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: embedding the source's interior points in a target shape.
//
// The target surface is held and the interior points find the equilibrium of the source's
// springs (source rest lengths), starting from a harmonic extension of the surface
// displacement. The harmonic map alone inverts tets under large rotations; the equilibrium,
// with its bending springs across every interior face, undoes most of that.
#pragma once

#include "springblend/EquilibriumSolver.h"
#include "springblend/SpringNetwork.h"

namespace springblend
{

struct EmbeddingResult
{
  Points Coordinates;           ///< all points: the target surface, then the embedded interior
  int InvertedTets = 0;         ///< tets whose orientation flipped against the source
  int HarmonicInvertedTets = 0; ///< the same for the harmonic starting guess
  EquilibriumReport Report;
};

/// `source` holds all network points of the source; `targetSurface` the target's
/// NumberOfSurfacePoints surface points in the same order.
EmbeddingResult EmbedInterior(const SpringNetwork& network, const Points& source,
  const Points& targetSurface, const EquilibriumOptions& options = {});

} // namespace springblend
