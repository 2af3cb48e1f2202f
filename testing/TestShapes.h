// SPDX-License-Identifier: BSD-3-Clause
// Shapes for the tests and the benchmark: generated ones (fast, exact) and a reader for the
// bundled ASCII PLY pair. VTK-free, like the solver (target springblend_testing).
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/SpringNetwork.h"

#include <string>

namespace springblend_test
{

struct Surface
{
  springblend::Points Points;
  springblend::Triangles Triangles;
};

/// Icosphere: subdivided icosahedron, outward-facing triangles.
Surface MakeSphere(int subdivisions, double radius = 1.0);

/// Closed capped cylinder along z (length `length`, radius `radius`), bent by `bendAngle`
/// radians in the x-z plane. Every bend angle gives the same points and triangles in the same
/// order, so bars with different angles correspond.
Surface MakeBar(int around, int along, double length, double radius, double bendAngle);

/// A synthetic open face: the front of an icosphere (z > -0.2) with two eye holes and a mouth
/// slit, so four boundary loops like a face scan's (rim, eyes, mouth). With `jawAngle` > 0 the
/// part below the mouth turns down about a hinge behind the face (x axis through (0, -0.1,
/// -0.6)), fading in over a band below the slit: a jaw opening. Every angle gives the same
/// points and triangles in the same order.
Surface MakeMask(int subdivisions, double jawAngle);

/// The volumetric network (TetGen) of an icosphere and its rest configuration.
struct Ball
{
  springblend::SpringNetwork Network;
  springblend::Points Rest; ///< a configuration where every spring is at rest
};
Ball MakeBall(int subdivisions, const springblend::StiffnessOptions& stiffness);

/// `points` with every coordinate moved by uniform noise in [-amount, amount] (seeded).
springblend::Points Perturbed(const springblend::Points& points, double amount, unsigned seed);

/// Vertices and triangles of an ASCII PLY file (the bundled finger pair).
Surface ReadAsciiPly(const std::string& path);

/// A rotation by `angle` about the unit `axis`, then a translation, applied to every row.
springblend::Points RigidlyMoved(const springblend::Points& points, double angle,
  const Eigen::Vector3d& axis, const Eigen::Vector3d& translation);

} // namespace springblend_test
