// SPDX-License-Identifier: BSD-3-Clause
// The assembled Hessian of the equilibrium's energy against finite differences of its
// gradient: structure and bending springs, fixed points and the contact term; the projected
// Hessian is positive semi-definite; the CG and the rigid-motion units do what they say.
#include "TestShapes.h"

// The solver's private units (solver/src) are tested directly.
#include "energy/InversionBarrier.h"
#include "energy/TetrahedronDerivatives.h"
#include "geometry/RigidMotion.h"
#include "linalg/ConjugateGradient.h"
#include "linalg/HessianAssembly.h"

#include "springblend/energy/AreaTerm.h"
#include "springblend/energy/Contact.h"
#include "springblend/energy/SpringEnergy.h"
#include "springblend/energy/VolumeTerm.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/network/Tetrahedralize.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

using namespace springblend;

namespace
{

/// A plane obstacle (no curvature: the contact term's Gauss-Newton block is its exact Hessian).
class PlaneObstacle : public ObstacleField
{
public:
  PlaneObstacle(const Eigen::Vector3d& point, const Eigen::Vector3d& normal)
    : Point(point)
    , Normal(normal.normalized())
  {
  }
  double SignedDistance(const Eigen::Vector3d& x, Eigen::Vector3d& gradient) const override
  {
    gradient = Normal;
    return (x - Point).dot(Normal);
  }

private:
  Eigen::Vector3d Point, Normal;
};

using springblend_test::Ball;
using springblend_test::Perturbed;

Ball MakeBall()
{
  return springblend_test::MakeBall(1, { 1.0, 0.3 });
}

/// The gradient of springs plus contact, restricted to the free points.
Eigen::VectorXd FreeGradient(const SpringNetwork& network, const Eigen::VectorXd& rest,
  const Points& x, const std::vector<const EnergyTerm*>& terms, const DegreesOfFreedom& dofs)
{
  Eigen::VectorXd g;
  SpringEnergy(network, rest, x, &g);
  for (const EnergyTerm* term : terms)
  {
    term->Energy(x, &g);
  }
  return dofs.Restrict(g);
}

/// Central differences of the free gradient, column by column.
Eigen::MatrixXd FiniteDifferenceHessian(const SpringNetwork& network, const Eigen::VectorXd& rest,
  const Points& x, const std::vector<const EnergyTerm*>& terms, const DegreesOfFreedom& dofs,
  double h)
{
  const int n = 3 * dofs.FreePoints;
  Eigen::MatrixXd H(n, n);
  for (int column = 0; column < n; ++column)
  {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[column] = h;
    Points plus = x, minus = x;
    dofs.AddStep(plus, x, e, 1.0);
    dofs.AddStep(minus, x, e, -1.0);
    H.col(column) = (FreeGradient(network, rest, plus, terms, dofs) -
                      FreeGradient(network, rest, minus, terms, dofs)) /
      (2.0 * h);
  }
  return H;
}

Eigen::MatrixXd Assembled(HessianAssembly& assembly, const Eigen::VectorXd& rest, const Points& x,
  bool project, const std::vector<const EnergyTerm*>& terms)
{
  assembly.Assemble(rest, x, project, 0.0, terms);
  const Eigen::MatrixXd lower = Eigen::MatrixXd(assembly.Lower());
  return lower.selfadjointView<Eigen::Lower>();
}

/// The exact Hessian of the springs (at the ball's rest lengths) and `term` at `x`, checked
/// against central differences of the gradient (step `h`) to `tolerance` of its largest entry;
/// returns its difference from the springs' alone (the term's part, for the caller to see
/// that the term is there).
Eigen::MatrixXd CheckedTermHessian(
  const Ball& ball, const Points& x, const EnergyTerm& term, double h, double tolerance)
{
  const Eigen::VectorXd rest = ball.Network.Lengths(ball.Rest);
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::MatrixXd withTerm = Assembled(assembly, rest, x, false, { &term });
  const Eigen::MatrixXd reference =
    FiniteDifferenceHessian(ball.Network, rest, x, { &term }, dofs, h);
  EXPECT_LT((withTerm - reference).lpNorm<Eigen::Infinity>(),
    tolerance * reference.lpNorm<Eigen::Infinity>());
  return withTerm - Assembled(assembly, rest, x, false, {});
}

/// The checks of a shape term (the volume or area term) at `x`, away from its rest: its exact
/// Hessian matches finite differences of its gradient and is there (not zero beside the
/// springs'); its projection is the Gauss-Newton part, positive semi-definite; `atRest` (the
/// same term at the ball's own rest measures) vanishes at the rest shape; the term is blind to
/// rigid motion.
void ExpectAShapeTermsHessian(
  const Ball& ball, const Points& x, const EnergyTerm& term, const EnergyTerm& atRest)
{
  EXPECT_GT(CheckedTermHessian(ball, x, term, 1e-6, 1e-6).lpNorm<Eigen::Infinity>(),
    0.1); // the term is there
  const Eigen::VectorXd rest = ball.Network.Lengths(ball.Rest);
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::MatrixXd projectedTerm =
    Assembled(assembly, rest, x, true, { &term }) - Assembled(assembly, rest, x, true, {});
  EXPECT_GT(
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(projectedTerm).eigenvalues().minCoeff(), -1e-9);
  EXPECT_EQ(atRest.Energy(ball.Rest, nullptr), 0.0);
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Points rotated = (x * rotation.transpose()).rowwise() + Eigen::RowVector3d(1.0, -2.0, 0.5);
  EXPECT_NEAR(
    term.Energy(rotated, nullptr), term.Energy(x, nullptr), 1e-12 * term.Energy(x, nullptr));
}

} // namespace

TEST(Hessian, SpringsMatchFiniteDifferencesOfTheGradient)
{
  const Ball ball = MakeBall();
  // Rest lengths that are not the current ones: stretched and compressed springs alike, so
  // the exact Hessian is indefinite somewhere and every term of the block is exercised.
  const Points x = Perturbed(ball.Rest, 0.08, 7);
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.08, 8));
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::MatrixXd exact = Assembled(assembly, rest, x, false, {});
  const Eigen::MatrixXd reference = FiniteDifferenceHessian(ball.Network, rest, x, {}, dofs, 1e-6);
  EXPECT_LT(
    (exact - reference).lpNorm<Eigen::Infinity>(), 1e-6 * reference.lpNorm<Eigen::Infinity>());
  EXPECT_LT((exact - exact.transpose()).lpNorm<Eigen::Infinity>(), 1e-12);
  // Bending springs take part: the same with bending stiffness 0 differs.
  SpringNetwork structureOnly = ball.Network;
  for (Eigen::Index s = 0; s < structureOnly.NumberOfSprings(); ++s)
  {
    structureOnly.Stiffness[s] *= structureOnly.Types[s] == SpringType::Bending ? 0.0 : 1.0;
  }
  HessianAssembly structureAssembly(structureOnly, dofs);
  EXPECT_GT((Assembled(structureAssembly, rest, x, false, {}) - exact).norm(), 1e-3);
}

TEST(Hessian, FixedPointsDropTheirRowsAndTheRestMatchesFiniteDifferences)
{
  const Ball ball = MakeBall();
  std::vector<bool> fixed(ball.Network.NumberOfPoints, false);
  for (int p = 0; p < ball.Network.NumberOfPoints; p += 3)
  {
    fixed[p] = true;
  }
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, fixed);
  ASSERT_LT(dofs.FreePoints, ball.Network.NumberOfPoints);
  const Points x = Perturbed(ball.Rest, 0.05, 3);
  const Eigen::VectorXd rest = ball.Network.Lengths(ball.Rest);
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::MatrixXd exact = Assembled(assembly, rest, x, false, {});
  ASSERT_EQ(exact.rows(), 3 * dofs.FreePoints);
  const Eigen::MatrixXd reference = FiniteDifferenceHessian(ball.Network, rest, x, {}, dofs, 1e-6);
  EXPECT_LT(
    (exact - reference).lpNorm<Eigen::Infinity>(), 1e-6 * reference.lpNorm<Eigen::Infinity>());
}

TEST(Hessian, ContactTermMatchesFiniteDifferencesOfItsGradient)
{
  const Ball ball = MakeBall();
  const Points x = Perturbed(ball.Rest, 0.02, 5);
  // A plane through the ball's middle: about half the surface points are inside, some in the
  // cubic part of the penalty and some in the quadratic part.
  const PlaneObstacle plane(Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d(0.2, 0.1, -1.0));
  ContactPenalty contact;
  contact.Obstacles = { &plane };
  contact.Stiffness = 50.0;
  contact.Smoothing = 0.2;
  contact.NumberOfPoints = ball.Network.NumberOfSurfacePoints;
  const Eigen::VectorXd depth = contact.Penetrations(x);
  ASSERT_GT((depth.array() > contact.Smoothing).count(), 0);
  ASSERT_GT(((depth.array() > 0.0) && (depth.array() < contact.Smoothing)).count(), 0);
  EXPECT_GT(CheckedTermHessian(ball, x, contact, 1e-7, 1e-5).lpNorm<Eigen::Infinity>(),
    1.0); // the term is there
}

TEST(Hessian, VolumeTermMatchesFiniteDifferencesOfItsGradient)
{
  const Ball ball = MakeBall();
  // Rest volumes 30 % larger than the current ones: the term's second-derivative part (the
  // volume excess times d^2 V) is large, so an error in it shows.
  const VolumeTerm volume(
    ball.Network.Tets, 1.3 * TetrahedronVolumes(ball.Rest, ball.Network.Tets), ball.Rest, 2.0);
  const VolumeTerm atRest(
    ball.Network.Tets, TetrahedronVolumes(ball.Rest, ball.Network.Tets), ball.Rest, 2.0);
  ExpectAShapeTermsHessian(ball, Perturbed(ball.Rest, 0.06, 21), volume, atRest);
}

TEST(Hessian, AreaTermMatchesFiniteDifferencesOfItsGradient)
{
  const Ball ball = MakeBall();
  const Triangles& surface = ball.Network.SurfaceTriangles;
  ASSERT_GT(surface.rows(), 0);
  // Rest areas 30 % larger than the current ones: the second-derivative part shows.
  const AreaTerm area(surface, 1.3 * TriangleAreas(ball.Rest, surface), ball.Rest, 2.0);
  const AreaTerm atRest(surface, TriangleAreas(ball.Rest, surface), ball.Rest, 2.0);
  ExpectAShapeTermsHessian(ball, Perturbed(ball.Rest, 0.06, 23), area, atRest);
}

TEST(Hessian, InversionBarrierMatchesFiniteDifferencesNearTheWall)
{
  const Ball ball = MakeBall();
  const Eigen::VectorXd sizes = RegularTetrahedronVolumes(ball.Network.Tets, ball.Rest);
  // Flatten one interior point's tets: move it most of the way onto the plane of one of its
  // tets' opposite faces, so that tet is inside the barrier's reach (but still valid).
  const Eigen::Index t = 0;
  const Tetrahedra& tets = ball.Network.Tets;
  Points x = ball.Rest;
  const Eigen::Vector3d a = x.row(tets(t, 1)), b = x.row(tets(t, 2)), c = x.row(tets(t, 3));
  const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d p = x.row(tets(t, 0));
  x.row(tets(t, 0)) = (p - 0.97 * (p - a).dot(normal) * normal).transpose();
  const InversionBarrier barrier(tets, std::vector<bool>(tets.rows(), true), sizes,
    Eigen::VectorXd::Constant(tets.rows(), InversionBarrier::MaximumReach), 3.0);
  const double s = TetrahedronVolumes(x, tets)[t] / sizes[t];
  ASSERT_GT(s, 0.0);
  ASSERT_LT(s, InversionBarrier::MaximumReach);
  ASSERT_GT(barrier.Energy(x, nullptr), 0.0);
  EXPECT_EQ(barrier.Energy(ball.Rest, nullptr), 0.0); // no tet of the rest shape is near the wall
  EXPECT_GT(CheckedTermHessian(ball, x, barrier, 1e-7, 1e-5).norm(), 1e-3);
  // Through the wall the energy is infinite: a line search never crosses it.
  Points crossed = x;
  crossed.row(tets(t, 0)) = (p - 1.2 * (p - a).dot(normal) * normal).transpose();
  EXPECT_TRUE(std::isinf(barrier.Energy(crossed, nullptr)));
}

TEST(Hessian, TheProjectedHessianIsPositiveSemiDefinite)
{
  const Ball ball = MakeBall();
  const Points x = Perturbed(ball.Rest, 0.08, 11);
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.08, 12));
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::VectorXd exact =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Assembled(assembly, rest, x, false, {}))
      .eigenvalues();
  const Eigen::VectorXd projected =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Assembled(assembly, rest, x, true, {}))
      .eigenvalues();
  EXPECT_LT(exact.minCoeff(), -1e-6);     // compressed springs make the exact one indefinite ...
  EXPECT_GT(projected.minCoeff(), -1e-9); // ... the projection never is
  const Eigen::VectorXd v = Eigen::VectorXd::Random(exact.size());
  EXPECT_LT(
    (assembly.Multiply(v) - Assembled(assembly, rest, x, true, {}) * v).norm(), 1e-9 * v.norm());
}

TEST(ConjugateGradient, SolvesADefiniteSystemAndStopsAtNegativeCurvature)
{
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(20, 20);
  A = A * A.transpose() + 20.0 * Eigen::MatrixXd::Identity(20, 20);
  const Eigen::VectorXd g = Eigen::VectorXd::Random(20);
  const Eigen::VectorXd diagonal = A.diagonal();
  const LinearOperator multiply = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd
  { return A * v; };
  const LinearOperator jacobi = [&](const Eigen::VectorXd& r) -> Eigen::VectorXd
  { return r.cwiseQuotient(diagonal); };
  Eigen::VectorXd x;
  const KrylovResult solved = PreconditionedConjugateGradient(multiply, jacobi, g, 100, 1e-10, x);
  EXPECT_EQ(solved.Status, KrylovStatus::Converged);
  EXPECT_LT((A * x + g).norm(), 1e-9 * g.norm());

  const Eigen::MatrixXd negative = -A;
  const LinearOperator indefinite = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd
  { return negative * v; };
  const KrylovResult stopped =
    PreconditionedConjugateGradient(indefinite, jacobi, g, 100, 1e-10, x);
  EXPECT_EQ(stopped.Status, KrylovStatus::NegativeCurvature);
  EXPECT_EQ(x.size(), 0); // no iterate before the first direction
}

TEST(RigidMotion, RemovesExactlyTheRigidPartOfAStep)
{
  const Ball ball = MakeBall();
  const Points& x = ball.Rest;
  const Eigen::Index n = x.rows();
  // A rigid step: a translation plus a linearized rotation about an arbitrary axis.
  const Eigen::Vector3d translation(0.3, -0.2, 0.1), axis(0.2, 0.7, -0.4);
  Eigen::VectorXd rigid(3 * n);
  for (Eigen::Index p = 0; p < n; ++p)
  {
    rigid.segment<3>(3 * p) = translation + axis.cross(x.row(p).transpose());
  }
  Eigen::VectorXd step = rigid;
  RemoveRigidMotion(x, step);
  EXPECT_LT(step.norm(), 1e-10 * rigid.norm());
  // A step with no rigid part stays as it is.
  Eigen::VectorXd deformation = Eigen::VectorXd::Random(3 * n);
  RemoveRigidMotion(x, deformation);
  Eigen::VectorXd again = deformation;
  RemoveRigidMotion(x, again);
  EXPECT_LT((again - deformation).norm(), 1e-10 * deformation.norm());
}

TEST(AreaTerm, ATriangleShrunkBelowHalfItsSourceAreaWeighsByItsShareOfThatHalf)
{
  // One equilateral triangle of area U; the energy at twice its size, for rest areas of 0.8 U
  // (the plain weight k / U), 0.1 U (U scaled by 0.1 / 0.5) and 1e-4 U (the floor, 0.01).
  Points source(3, 3);
  source << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, std::sqrt(3.0) / 2.0, 0.0;
  Triangles triangle(1, 3);
  triangle << 0, 1, 2;
  const double u = std::sqrt(3.0) / 4.0;
  const Points twice = 2.0 * source;
  const double k = 3.0;
  for (const auto& [share, scale] : std::vector<std::pair<double, double>>{
         { 0.8, 1.0 }, { 0.5, 1.0 }, { 0.1, 0.2 }, { 1e-4, 0.01 } })
  {
    const AreaTerm term(triangle, Eigen::VectorXd::Constant(1, share * u), source, k);
    const double excess = 4.0 * u - share * u;
    EXPECT_NEAR(term.Energy(twice, nullptr), 0.5 * k * excess * excess / (scale * u),
      1e-12 * excess * excess / u)
      << "rest area " << share << " U";
  }
}

TEST(AreaTerm, ASliverTheBlendGrowsBeyondHalfAgainItsSourceAreaIsHeldUpToTwiceAsFirmly)
{
  // A sliver (area 0.05, its equilateral triangle U about 0.2) and an equilateral triangle:
  // the energy at the source for rest areas of 1.2 and 2 times the source area. Below the knee
  // (1.2) both weigh k / U; above it (2) the sliver weighs k / max(A, U / 2) = 2 k / U, the
  // equilateral triangle k / U still (its own area is U).
  const double k = 3.0;
  Triangles triangle(1, 3);
  triangle << 0, 1, 2;
  for (const double height : { 0.1, std::sqrt(3.0) / 2.0 })
  {
    Points source(3, 3);
    source << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, height, 0.0;
    const double area = 0.5 * height;
    const double edge = (1.0 + 2.0 * std::hypot(0.5, height)) / 3.0;
    const double u = std::sqrt(3.0) / 4.0 * edge * edge;
    for (const double growth : { 1.2, 2.0 })
    {
      const AreaTerm term(triangle, Eigen::VectorXd::Constant(1, growth * area), source, k);
      const double excess = area - growth * area;
      const double normalization = growth > 1.5 ? std::max(area, 0.5 * u) : u;
      EXPECT_NEAR(term.Energy(source, nullptr), 0.5 * k * excess * excess / normalization,
        1e-12 * excess * excess / u)
        << "height " << height << ", rest area " << growth << " A";
    }
  }
}
