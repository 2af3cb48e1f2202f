// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the inside of SpringBlender, shared by its units: the network build
// (NetworkBuild.cpp) and the blend (SpringBlender.cpp).
#pragma once

#include "springblend/blend/SpringBlender.h"

#include "blend/BlendProgress.h"
#include "blend/ConsistentRestLengths.h"
#include "blend/ContactContinuation.h"
#include "blend/GradientBlend.h"
#include "blend/RigWeights.h"
#include "blend/WarmStarts.h"
#include "geometry/Timing.h"
#include "network/ShapeValidation.h"

#include "springblend/blend/Blend.h"
#include "springblend/energy/AreaTerm.h"
#include "springblend/energy/SpringEnergy.h"
#include "springblend/energy/VolumeTerm.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"
#include "springblend/network/Embedding.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace springblend
{

/// Calls `progress`; throws Aborted when it asks to stop.
inline void ReportProgress(
  const ProgressCallback& progress, double fraction, const std::string& phase)
{
  if (progress && !progress(fraction, phase))
  {
    throw Aborted();
  }
}

struct SpringBlender::Internals
{
  SpringNetwork Network;
  std::vector<Points> Shapes;
  std::vector<Eigen::VectorXd> RestLengths;
  std::vector<Eigen::VectorXd> TetVolumes;
  std::vector<Eigen::VectorXd> SurfaceAreas; ///< per shape, the surface triangles' areas
  double VolumeStiffness = SpringBlender::DefaultVolumeStiffness;
  double AreaStiffness = SpringBlender::DefaultAreaStiffness;
  std::unique_ptr<EquilibriumSolver> Solver;
  WarmStarts Solved; ///< the shapes themselves first, then solved blends
  ContactContinuation Pressed;
  std::vector<int> Anchors;
  std::unique_ptr<Shell> ShellGeometry; ///< the shell of an open source, carried into every target
  RigWeights Rig;             ///< weight maps and in-betweens (SetWeightMaps, SetInBetweens)
  EmbeddingOptions Embedding; ///< how the targets were embedded, for the in-betweens
  SelfContactOptions SelfContact;
  std::unique_ptr<SelfContactBarrier> SelfBarrier; ///< made by the first blend that needs it
  WarmStarts SelfSolved;    ///< the shapes, then the blends solved with the self-contact barrier
  SurfaceCleaning Cleaning; ///< the weld and the points left out of the network (Build)
  /// The start of a blend far from every solved one (made by the first that needs it).
  mutable std::unique_ptr<GradientBlend> Gradients;
  /// The tets' and triangles' springs for RestLengthsAt (made by the first blend that needs it).
  mutable std::unique_ptr<ConsistentRestLengths> Consistent;
  /// RestLengthsAt's last answer where CarriesShapes, and what it was for: its weights and
  /// whether the volumes and the areas were carried (a blend asks twice).
  mutable std::vector<double> CarriedWeights;
  mutable std::pair<bool, bool> CarriedTerms;
  mutable BlendedRestLengths Carried;

  /// Points the network leaves to others: a welded point takes the place of the point it was
  /// welded to, a point no triangle uses the linear blend's.
  void PlaceLeftOutPoints(const std::vector<double>& weights, Points& coordinates) const
  {
    if (!Cleaning.Changes() || coordinates.rows() == 0)
    {
      return;
    }
    for (size_t p = 0; p < Cleaning.Representative.size(); ++p)
    {
      const int r = Cleaning.Representative[p];
      if (r < 0)
      {
        coordinates.row(p).setZero();
        for (size_t k = 0; k < Shapes.size(); ++k)
        {
          coordinates.row(p) += weights[k] * Shapes[k].row(p);
        }
      }
      else if (r != static_cast<int>(p))
      {
        coordinates.row(p) = coordinates.row(r);
      }
    }
  }

  void MakeSolver()
  {
    std::vector<bool> fixed;
    if (!Anchors.empty())
    {
      fixed.assign(Network.NumberOfPoints, false);
      for (int id : Anchors)
      {
        fixed[id] = true;
      }
    }
    Solver.reset(new EquilibriumSolver(Network, fixed));
    if (Network.IsVolumetric())
    {
      std::vector<Points> guarded = Shapes;
      for (Points& shape : Rig.InBetweenCoordinates())
      {
        guarded.push_back(std::move(shape));
      }
      Solver->SetInversionBarrier(guarded);
      // A surface network's blends each make a solver of their own (SpringBlender::Blend).
      Solver->Prepare();
    }
  }

  void SeedWarmStarts()
  {
    Solved.Seed(Shapes);
    SeedSelfContactStarts();
    Pressed.Forget();
  }

  /// The self-contact solves start from the shapes (where they cross themselves the barrier
  /// lets a blend cross too: each shape is free of crossings of its own).
  void SeedSelfContactStarts() { SelfSolved.Seed(Shapes); }

  /// The result's crossings of its own (SelfContactBarrier::CountOwnIntersections).
  int OwnSelfIntersections(const SelfContactBarrier& barrier, const Points& coordinates) const
  {
    return barrier.CountOwnIntersections(
      SelfIntersectingTrianglePairs(coordinates, Network.SurfaceTriangles));
  }

  /// The self-contact barrier of the network's surface (null with self-contact off): its
  /// distance relative to the source surface's diagonal, its stiffness relative to the force
  /// of a fully compressed average spring of the source.
  const SelfContactBarrier* SelfContactTerm()
  {
    if (!SelfContact.Enabled || Network.SurfaceTriangles.rows() == 0)
    {
      return nullptr;
    }
    if (!SelfBarrier)
    {
      const int surface = Network.NumberOfSurfacePoints;
      const double dhat = SelfContact.Distance * BoundingBoxDiagonal(Shapes[0].topRows(surface));
      const double force = Network.Stiffness.maxCoeff() * RestLengths[0].mean();
      std::vector<Points> shapes = Shapes; // the barrier is zero at each of them
      for (Points& shape : Rig.InBetweenCoordinates())
      {
        shapes.push_back(std::move(shape));
      }
      SelfBarrier.reset(new SelfContactBarrier(Network.SurfaceTriangles, shapes, dhat,
        SelfContact.Stiffness * force / dhat, SelfContact.ExcludedRings,
        SelfContact.ExcludedDistance * dhat));
    }
    return SelfBarrier.get();
  }
  /// From `from` (a blend free of crossings of its own) along the straight line toward the
  /// free equilibrium `free` as far as the surface goes without passing through itself (the
  /// barrier's WholeStepBound: the first contact on the whole way, which a line search's
  /// StepBound does not look for past its broad phase's budget) and without inverting a tet
  /// valid at `from`; then back toward `from` for as long as `energy` (the solve's, the
  /// barrier's included) decreases.
  static Points TowardTheFreeBlend(const SelfContactBarrier& barrier, const Tetrahedra& tets,
    const Points& from, const Points& free, const std::function<double(const Points&)>& energy);
  /// Returns whether it changed the coordinates (else the result's self-contact figures are
  /// filled).
  bool ResolveSelfContact(const std::vector<double>& weights, const EquilibriumOptions& options,
    const BlendProgress& progress, BlendedRestLengths& rest, BlendResult& result);

  Points LinearCoordinates(const std::vector<double>& weights) const
  {
    if (!Rig.IsPlain())
    {
      return Rig.Linear(Shapes, weights);
    }
    std::vector<const Points*> shapes;
    for (const Points& shape : Shapes)
    {
      shapes.push_back(&shape);
    }
    return LinearBlend(shapes, weights);
  }

  void HoldAnchors(const std::vector<double>& weights, Points& coordinates) const
  {
    if (Anchors.empty())
    {
      return;
    }
    const Points linear = LinearCoordinates(weights);
    for (int id : Anchors)
    {
      coordinates.row(id) = linear.row(id);
    }
  }

  void EmbedTargets(const std::vector<Points>& shapes, const Points& source, bool volumetric,
    const BuildOptions& options, const ProgressCallback& progress, BuildReport& report);
  void DropTetsTheTargetsInvert(const StiffnessOptions& stiffness, BuildReport& report);
  /// The rest lengths and tet volumes of every shape (RestLengths, TetVolumes), from Shapes.
  void MeasureShapes()
  {
    RestLengths.clear();
    TetVolumes.clear();
    SurfaceAreas.clear();
    Gradients.reset();
    Consistent.reset();
    CarriedWeights.clear();
    for (const Points& shape : Shapes)
    {
      RestLengths.push_back(Network.Lengths(shape));
      TetVolumes.push_back(TetrahedronVolumes(shape, Network.Tets));
      SurfaceAreas.push_back(TriangleAreas(shape, Network.SurfaceTriangles));
    }
  }
  /// The network as it stands (BuiltNetwork.cpp).
  BuiltNetwork Built() const;
  /// Build's network: everything but the solver and the warm starts (NetworkBuild.cpp).
  BuildReport BuildNetwork(const std::vector<Points>& shapes, const Triangles& triangles,
    const BuildOptions& options, const ProgressCallback& progress);
  /// The interpolated gradients at `weights` (GradientBlend) in `start`; false where there are
  /// none (a rig, a surface network) or they invert a tet (then `inverts`, where given, is set).
  bool GradientStart(const std::vector<double>& weights, const Points& linear, Points& start,
    bool* inverts = nullptr) const;
  /// The warm start of `starts` that a blend at `weights` farther than MaxWarmStartGap from all
  /// of them is reached from in substeps (SpringBlender.cpp).
  const SolvedBlend& FarStart(const WarmStarts& starts, const std::vector<double>& weights) const;
  /// The start of a blend and the substeps to it (SpringBlender.cpp); `rotationsInvert`, where
  /// given, says whether the interpolated gradients at `weights` were tried and invert a tet.
  int FirstBlendSubsteps(const std::vector<double>& weights, std::vector<double>& from,
    Points& coordinates, bool* rotationsInvert = nullptr) const;
  void SolveFreeBlend(const std::vector<double>& weights, const EquilibriumOptions& options,
    const BlendProgress& progress, BlendedRestLengths& rest, BlendResult& result);

  /// Whether the rest lengths at a set of weights carry the blended volumes and areas
  /// (ConsistentRestLengths): a closed surface's network with a plain rig. Not a shell's: its
  /// flat tets' volumes follow their lengths badly (the ICT face's sweep took twice the
  /// iterations for no better figure); not a rig's: its springs have no one set of weights.
  bool CarriesShapes() const
  {
    return Network.IsVolumetric() && !ShellGeometry && Rig.IsPlain() &&
      (VolumeStiffness > 0.0 || AreaStiffness > 0.0);
  }
  /// The rest lengths at `weights`: the rig's blend, carrying the blended volumes (where the
  /// volume term is on) and areas (where the area term is) where CarriesShapes.
  BlendedRestLengths RestLengthsAt(const std::vector<double>& weights) const
  {
    if (!CarriesShapes())
    {
      return Rig.RestLengths(RestLengths, weights);
    }
    const std::pair<bool, bool> terms(VolumeStiffness > 0.0, AreaStiffness > 0.0);
    if (CarriedWeights != weights || CarriedTerms != terms)
    {
      if (!Consistent)
      {
        Consistent.reset(new ConsistentRestLengths(Network));
      }
      Carried = Rig.RestLengths(RestLengths, weights);
      Consistent->Apply(terms.first ? Rig.RestVolumes(TetVolumes, weights) : Eigen::VectorXd(),
        terms.second ? BlendedAreas(weights) : Eigen::VectorXd(), Carried.RestLengths);
      CarriedWeights = weights;
      CarriedTerms = terms;
    }
    return Carried;
  }

  /// What the volume term keeps of k_V where the rest lengths carry the volumes
  /// (CarriesShapes): it has only the springs' remainder to pull, and at the full k_V it
  /// pulled the worst triangles out of shape (the finger's 4.2 % against 2.4 % at a fifth, for
  /// a volume error of 0.0014 against 0.0038 %; at a tenth and at none the cow's and the
  /// cactus's volume errors grew again; bench/README.md, twenty-first round).
  static constexpr double CarriedVolumeShare = 0.2;

  /// The volume term at `weights` (null without one): V*_t blended like the rest lengths, and
  /// kept positive the same way where the weights extrapolate.
  std::unique_ptr<VolumeTerm> MakeVolumeTerm(const std::vector<double>& weights) const
  {
    if (VolumeStiffness <= 0.0 || !Network.IsVolumetric())
    {
      return nullptr;
    }
    return std::unique_ptr<VolumeTerm>(
      new VolumeTerm(Network.Tets, Rig.RestVolumes(TetVolumes, weights), Shapes[0],
        (CarriesShapes() ? CarriedVolumeShare : 1.0) * VolumeStiffness));
  }

  /// A*_f = sum_k w_k A_f,k at `weights`, 0 (left out) below ExtrapolatedAreaFloor.
  Eigen::VectorXd BlendedAreas(const std::vector<double>& weights) const
  {
    Eigen::VectorXd restAreas = WeightedSum(SurfaceAreas, weights);
    for (Eigen::Index f = 0; f < restAreas.size(); ++f)
    {
      double smallest = SurfaceAreas[0][f];
      for (const Eigen::VectorXd& areas : SurfaceAreas)
      {
        smallest = std::min(smallest, areas[f]);
      }
      if (!(restAreas[f] >= ExtrapolatedAreaFloor * smallest) || !(smallest > 0.0))
      {
        restAreas[f] = 0.0;
      }
    }
    return restAreas;
  }

  /// The area term at `weights` (null without one): A*_f = BlendedAreas. A rig (weight maps,
  /// in-betweens) blends without it: its triangles have no one set of weights.
  std::unique_ptr<AreaTerm> MakeAreaTerm(const std::vector<double>& weights) const
  {
    if (AreaStiffness <= 0.0 || !Rig.IsPlain() || Network.SurfaceTriangles.rows() == 0)
    {
      return nullptr;
    }
    return std::unique_ptr<AreaTerm>(
      new AreaTerm(Network.SurfaceTriangles, BlendedAreas(weights), Shapes[0], AreaStiffness));
  }

  /// A triangle that extrapolating weights shrink below this fraction of its smallest area in
  /// the shapes has no area worth keeping and is left to the springs (as the metric leaves out
  /// A*_f <= 0). Pulled to a clamped area instead, the finger's inner knuckle at weight 1.6
  /// crossed itself where self-contact does not look (8 pairs between near neighbours); left
  /// out at 0.05 or 0.1 it does not, with the same blend at 1.3; at 0.25 or 0.5 the blend at
  /// 1.3 lost its area term on too many triangles (worst triangle 620 % against 92 %).
  static constexpr double ExtrapolatedAreaFloor = 0.1;

  /// The terms beside the springs that keep the shapes' volumes and areas at `weights`.
  struct ShapeTerms
  {
    std::unique_ptr<VolumeTerm> Volume;
    std::unique_ptr<AreaTerm> Area;
    /// Those there are, with `others` after them.
    std::vector<const EnergyTerm*> List(const std::vector<const EnergyTerm*>& others = {}) const
    {
      std::vector<const EnergyTerm*> terms;
      if (Volume)
      {
        terms.push_back(Volume.get());
      }
      if (Area)
      {
        terms.push_back(Area.get());
      }
      for (const EnergyTerm* term : others)
      {
        if (term)
        {
          terms.push_back(term);
        }
      }
      return terms;
    }
  };
  ShapeTerms MakeShapeTerms(const std::vector<double>& weights) const
  {
    return { MakeVolumeTerm(weights), MakeAreaTerm(weights) };
  }
  /// The energy a free solve starts at from `points`: the springs' at `restLengths` and the
  /// shape terms'. The predictions are compared with the warm start by it: the warm start is
  /// chosen by the spring energy alone (FirstBlendSubsteps; chosen by this energy, the shell
  /// face's sweep reached another minimum than its cold blend), and may be one the volume and
  /// area terms, far stiffer than the springs, pay for (the thickening bar's frame 5 of
  /// SpringBlender.ACurvedPathOfThreeWeightsIsPredictedAndLandsOnTheColdBlends; bench/README.md).
  static double StartEnergy(const SpringNetwork& network, const Eigen::VectorXd& restLengths,
    const ShapeTerms& terms, const Points& points)
  {
    double energy = SpringEnergy(network, restLengths, points);
    for (const EnergyTerm* term : terms.List())
    {
      energy += term->Energy(points, nullptr);
    }
    return energy;
  }

  /// One equilibrium solve at `weights` from `coordinates`, aligned to the linear blend and
  /// kept as a warm start.
  EquilibriumReport SolveAt(const std::vector<double>& weights, Points& coordinates,
    BlendedRestLengths& rest, const EquilibriumOptions& options, const IterationCallback& callback,
    const SelfContactBarrier* selfContact = nullptr)
  {
    rest = RestLengthsAt(weights);
    const ShapeTerms shapeTerms = MakeShapeTerms(weights);
    if (!selfContact)
    {
      // (A prediction may pass the surface through itself: the self-contact solves start
      // where they are.)
      Solved.Predict(weights, coordinates,
        [&](const Points& points)
        { return StartEnergy(Network, rest.RestLengths, shapeTerms, points); });
    }
    HoldAnchors(weights, coordinates);
    EquilibriumReport report = Solver->Solve(
      rest.RestLengths, coordinates, options, callback, shapeTerms.List({ selfContact }));
    if (Anchors.empty())
    {
      // The energy is blind to rigid motion: align to the linear blend so it never drifts.
      const Points linear = LinearCoordinates(weights);
      FitRigidTransform(coordinates, linear, Network.NumberOfSurfacePoints).Apply(coordinates);
    }
    if (!selfContact)
    {
      Solved.Add(weights, coordinates);
    }
    else if (OwnSelfIntersections(*selfContact, coordinates) == 0)
    {
      SelfSolved.Add(weights, coordinates);
    }
    return report;
  }
};

} // namespace springblend
