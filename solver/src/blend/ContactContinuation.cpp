// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the contact penalty continuation.
#include "blend/ContactContinuation.h"

#include "springblend/geometry/Geometry.h"

#include <algorithm>

namespace springblend
{

namespace
{

ContactPenalty MakePenalty(const ContactOptions& contact, int surfacePoints)
{
  ContactPenalty penalty;
  penalty.Obstacles = contact.Obstacles;
  penalty.NumberOfPoints = surfacePoints;
  return penalty;
}

} // namespace

bool ContactContinuation::CanResume(const std::vector<double>& weights,
  const ContactOptions& contact, const WarmStarts& solved, int surfacePoints) const
{
  if (!Valid || Weights.size() != weights.size() ||
    WeightDistance(Weights, weights) > 0.5 * MaxWarmStartGap)
  {
    return false;
  }
  const SolvedBlend& nearest = solved.Nearest(weights);
  if (WeightDistance(nearest.Weights, weights) == 0.0)
  {
    const ContactPenalty penalty = MakePenalty(contact, surfacePoints);
    if (penalty.Penetrations(nearest.Coordinates).maxCoeff() <= 0.0)
    {
      return false;
    }
  }
  return true;
}

void ContactContinuation::Resume(
  const ContactOptions& contact, int surfacePoints, Points& coordinates) const
{
  coordinates = Coordinates;
  for (int p = 0; p < surfacePoints; ++p)
  {
    const double before = Depth.size() == surfacePoints ? Depth[p] : 0.0;
    for (const ObstacleField* obstacle : contact.Obstacles)
    {
      Eigen::Vector3d normal;
      const double phi = obstacle->SignedDistance(coordinates.row(p).transpose(), normal);
      if (-phi > before)
      {
        coordinates.row(p) += (-phi - before) * normal.transpose();
      }
    }
  }
}

void ContactContinuation::Press(EquilibriumSolver& solver, const SpringNetwork& network,
  const std::vector<double>& weights, bool resumed, const Eigen::VectorXd& restLengths,
  const std::vector<const EnergyTerm*>& others, const ContactOptions& contact,
  const EquilibriumOptions& options, const IterationCallback& callback, BlendResult& result)
{
  const int surfaceCount = network.NumberOfSurfacePoints;
  const double diagonal = BoundingBoxDiagonal(result.Coordinates.topRows(surfaceCount));
  result.FreeCoordinates = result.Coordinates;
  ContactPenalty penalty = MakePenalty(contact, surfaceCount);
  result.ContactDepth = penalty.Penetrations(result.Coordinates);
  if ((result.ContactDepth.array() > 0.0).all())
  {
    throw Error("the obstacles contain the whole shape: no surface point is outside them");
  }
  // Start soft (the force of a fully compressed average spring at the tolerance depth) and
  // stiffen tenfold until no point is deeper than the tolerance. Near the last pressed
  // equilibrium, start from it and its stiffness instead: dragging an obstacle or a slider
  // then costs a few iterations. The contact term is one-sided, so points the obstacle no
  // longer reaches are released from there as well.
  const double depth = std::max(contact.Tolerance * diagonal, 1e-300);
  penalty.Smoothing = contact.Smoothing * depth;
  penalty.Stiffness = network.Stiffness.maxCoeff() * restLengths.mean() /
    (penalty.Smoothing > 0.0 ? depth : depth * depth);
  if (resumed)
  {
    Resume(contact, surfaceCount, result.Coordinates);
    penalty.Stiffness = Stiffness;
    result.ContactDepth = penalty.Penetrations(result.Coordinates);
  }
  EquilibriumOptions pressOptions = options;
  pressOptions.Hessian = contact.Hessian;
  // Pressing compresses springs far from their rest: the exact Hessian's factorizations win
  // there by far (bench/README.md), so the contact solves are Newton's whatever the free
  // blends use.
  pressOptions.Method = EquilibriumMethod::TruncatedNewton;
  for (int round = 0; round < contact.MaxRounds; ++round)
  {
    if (round > 0 && result.ContactDepth.maxCoeff() <= contact.Tolerance * diagonal)
    {
      break;
    }
    if (round == 0 && !resumed && result.ContactDepth.maxCoeff() == 0.0)
    {
      break; // the free blend touches nothing
    }
    if (round > 0)
    {
      penalty.Stiffness *= 10.0;
    }
    std::vector<const EnergyTerm*> terms = { &penalty };
    terms.insert(terms.end(), others.begin(), others.end());
    result.Report = solver.Solve(restLengths, result.Coordinates, pressOptions, callback, terms);
    result.Report.Path = "pressing by " + result.Report.Path;
    AddToTotals(result);
    result.ContactDepth = penalty.Penetrations(result.Coordinates);
    ++result.ContactRounds;
    if (result.Report.Aborted)
    {
      break;
    }
  }
  result.ContactStiffness = penalty.Stiffness;
  result.ContactForce = result.ContactDepth.unaryExpr([&](double d) { return penalty.Force(d); });
  result.MaxPenetration = result.ContactDepth.maxCoeff() / std::max(diagonal, 1e-300);
  Valid = result.Report.Converged;
  Weights = weights;
  Coordinates = result.Coordinates;
  Stiffness = penalty.Stiffness;
  Depth = result.ContactDepth;
}

} // namespace springblend
