// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the network build and the blend (see SpringBlender.h). Validation,
// warm starts and the contact continuation are units of their own.
#include "springblend/SpringBlender.h"

#include "ContactContinuation.h"
#include "RigWeights.h"
#include "ShapeValidation.h"
#include "Timing.h"
#include "WarmStarts.h"

#include "springblend/Blend.h"
#include "springblend/Embedding.h"
#include "springblend/Geometry.h"
#include "springblend/SpringEnergy.h"
#include "springblend/VolumeTerm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace springblend
{

namespace
{

/// Whether the network is volumetric (report.Shell: a shell, for Shell and for Auto on an open,
/// manifold, consistently oriented surface), with a warning where Auto falls back to a surface
/// network; throws where Volumetric was asked for a surface that cannot have one.
bool ChooseVolumetric(NetworkMode mode, const Triangles& triangles, BuildReport& report)
{
  const SurfaceTopology topology = AnalyzeTopology(triangles);
  report.Shell = mode == NetworkMode::Shell ||
    (mode == NetworkMode::Auto && topology.BoundaryEdges > 0 && topology.NonManifoldEdges == 0 &&
      topology.InconsistentEdges == 0);
  if (report.Shell)
  {
    return true;
  }
  if (mode == NetworkMode::Auto && !topology.IsClosedManifold())
  {
    report.Warnings.push_back("the source surface " + topology.Describe() +
      ": using a surface network without interior points");
    return false;
  }
  if (mode == NetworkMode::Volumetric && !topology.IsClosedManifold())
  {
    throw Error("a volumetric network needs a closed manifold source surface; the source " +
      topology.Describe());
  }
  return mode != NetworkMode::Surface;
}

/// The source's tet mesh: TetGen's constrained tetrahedralization, or the winding-number
/// fallback (with a warning) where the surface intersects itself.
TetMesh TetrahedralizeSource(const Points& source, const Triangles& triangles,
  const BuildOptions& options, BuildReport& report)
{
  try
  {
    return Tetrahedralize(source, triangles, options.Tetrahedralization);
  }
  catch (const SelfIntersectionError& error)
  {
    TetMesh mesh = TetrahedralizeByWindingNumber(source, triangles);
    std::ostringstream message;
    message << "the source surface intersects itself (" << error.Faces
            << " triangles cross others), which TetGen's constrained mode refuses: using the "
               "Delaunay tetrahedralization of the surface and interior points, keeping the "
            << mesh.Tets.rows() << " tets inside by winding number";
    report.Warnings.push_back(message.str());
    report.Fallback = true;
    return mesh;
  }
}

void Report(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw Aborted();
  }
}

} // namespace

struct SpringBlender::Internals
{
  SpringNetwork Network;
  std::vector<Points> Shapes;
  std::vector<Eigen::VectorXd> RestLengths;
  std::vector<Eigen::VectorXd> TetVolumes;
  double VolumeStiffness = SpringBlender::DefaultVolumeStiffness;
  std::unique_ptr<EquilibriumSolver> Solver;
  WarmStarts Solved; ///< the shapes themselves first, then solved blends
  ContactContinuation Pressed;
  std::vector<int> Anchors;
  std::unique_ptr<Shell> ShellGeometry; ///< the shell of an open source, carried into every target
  RigWeights Rig;             ///< weight maps and in-betweens (SetWeightMaps, SetInBetweens)
  EmbeddingOptions Embedding; ///< how the targets were embedded, for the in-betweens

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
    }
  }

  void SeedWarmStarts()
  {
    Solved.Seed(Shapes);
    Pressed.Forget();
  }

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
  void DropTetsTheSurfacesInvert(const StiffnessOptions& stiffness, BuildReport& report);
  int FirstBlendSubsteps(
    const std::vector<double>& weights, std::vector<double>& from, Points& coordinates) const;
  void SolveFreeBlend(const std::vector<double>& weights, const EquilibriumOptions& options,
    const ProgressCallback& progress, BlendedRestLengths& rest, BlendResult& result);

  /// The volume term at `weights` (null without one): V*_t blended like the rest lengths, and
  /// kept positive the same way where the weights extrapolate.
  std::unique_ptr<VolumeTerm> MakeVolumeTerm(const std::vector<double>& weights) const
  {
    if (VolumeStiffness <= 0.0 || !Network.IsVolumetric())
    {
      return nullptr;
    }
    return std::unique_ptr<VolumeTerm>(new VolumeTerm(
      Network.Tets, Rig.RestVolumes(TetVolumes, weights), Shapes[0], VolumeStiffness));
  }

  /// One equilibrium solve at `weights` from `coordinates`, aligned to the linear blend and
  /// kept as a warm start.
  EquilibriumReport SolveAt(const std::vector<double>& weights, Points& coordinates,
    BlendedRestLengths& rest, const EquilibriumOptions& options, const IterationCallback& callback)
  {
    rest = Rig.RestLengths(RestLengths, weights);
    Solved.Predict(Network, weights, rest.RestLengths, coordinates);
    HoldAnchors(weights, coordinates);
    const std::unique_ptr<VolumeTerm> volume = MakeVolumeTerm(weights);
    std::vector<const EnergyTerm*> terms;
    if (volume)
    {
      terms.push_back(volume.get());
    }
    EquilibriumReport report =
      Solver->Solve(rest.RestLengths, coordinates, options, callback, terms);
    if (Anchors.empty())
    {
      // The energy is blind to rigid motion: align to the linear blend so it never drifts.
      const Points linear = LinearCoordinates(weights);
      FitRigidTransform(coordinates, linear, Network.NumberOfSurfacePoints).Apply(coordinates);
    }
    Solved.Add(weights, coordinates);
    return report;
  }
};

/// The interior points of every target (the source's network embedded), each shape's rest
/// lengths, and the inverted tets the embeddings leave.
void SpringBlender::Internals::EmbedTargets(const std::vector<Points>& shapes, const Points& source,
  bool volumetric, const BuildOptions& options, const ProgressCallback& progress,
  BuildReport& report)
{
  Shapes.push_back(source);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    Shapes.push_back(ShellGeometry ? CarryShell(*ShellGeometry, shapes[k], Network.SurfaceTriangles)
        : volumetric ? EmbedInterior(Network, source, shapes[k], options.Embedding).Coordinates
                     : shapes[k]);
    Report(progress, 0.2 + 0.8 * static_cast<double>(k) / (shapes.size() - 1));
  }
  if (volumetric)
  {
    DropTetsTheSurfacesInvert(options.Stiffness, report);
  }
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(source, Network.Tets);
  for (size_t k = 0; k < Shapes.size(); ++k)
  {
    RestLengths.push_back(Network.Lengths(Shapes[k]));
    TetVolumes.push_back(TetrahedronVolumes(Shapes[k], Network.Tets));
    report.InvertedTets.push_back(CountInvertedTetrahedra(TetVolumes.back(), sourceVolumes));
    if (report.InvertedTets.back() > 0)
    {
      std::ostringstream message;
      message << "embedding the interior in " << ShapeName(k) << " left "
              << report.InvertedTets.back() << " of " << Network.Tets.rows() << " tets inverted";
      report.Warnings.push_back(message.str());
    }
  }
}

/// Tets spanned by surface points alone that a target's surface inverts: the held target
/// surface decides them, and they span where the surface intersects itself (two fused parts
/// that move apart) or folds. Kept, they would make every blend towards that target pass them
/// through zero volume and drag the triangles around them along; the network is rebuilt
/// without them (the surface edges stay springs).
void SpringBlender::Internals::DropTetsTheSurfacesInvert(
  const StiffnessOptions& stiffness, BuildReport& report)
{
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(Shapes[0], Network.Tets);
  std::vector<bool> drop(Network.Tets.rows(), false);
  for (size_t k = 1; k < Shapes.size(); ++k)
  {
    const std::vector<bool> inverted =
      InvertedTetrahedra(TetrahedronVolumes(Shapes[k], Network.Tets), sourceVolumes);
    for (Eigen::Index t = 0; t < Network.Tets.rows(); ++t)
    {
      drop[t] =
        drop[t] || (inverted[t] && Network.Tets.row(t).maxCoeff() < Network.NumberOfSurfacePoints);
    }
  }
  const long dropped = std::count(drop.begin(), drop.end(), true);
  if (dropped == 0)
  {
    return;
  }
  Tetrahedra kept(Network.Tets.rows() - dropped, 4);
  for (Eigen::Index t = 0, next = 0; t < Network.Tets.rows(); ++t)
  {
    if (!drop[t])
    {
      kept.row(next++) = Network.Tets.row(t);
    }
  }
  Network = BuildVolumetricNetwork(Network.NumberOfPoints, Network.NumberOfSurfacePoints, kept,
    Network.SurfaceTriangles, stiffness);
  report.Warnings.push_back("dropped " + std::to_string(dropped) +
    " tets spanned by surface points alone that a target's surface inverts (where the surface "
    "intersects itself or folds)");
}

/// The start of a blend: the nearest solved blend, reached in substeps of at most
/// MaxWarmStartGap from its weights `from`; or, far from every solved blend, the linear blend
/// of the shapes when its spring energy is lower (surfaces that mostly stretch, like faces; a
/// rotating volume collapses under the linear blend and starts from the nearest solved blend).
int SpringBlender::Internals::FirstBlendSubsteps(
  const std::vector<double>& weights, std::vector<double>& from, Points& coordinates) const
{
  const SolvedBlend& nearest = Solved.Nearest(weights);
  from = nearest.Weights;
  coordinates = nearest.Coordinates;
  const int substeps = std::max(
    1, static_cast<int>(std::ceil(WeightDistance(from, weights) / MaxWarmStartGap - 1e-9)));
  const Eigen::VectorXd target = Rig.RestLengths(RestLengths, weights).RestLengths;
  Points linear = LinearCoordinates(weights);
  if (substeps == 1)
  {
    // Or the nearest equilibrium's offset from its linear blend carried onto this one: where
    // parts move far between nearby weights (lips that part) it starts much closer.
    Points carried = linear + (coordinates - LinearCoordinates(from));
    if (SpringEnergy(Network, target, carried) < SpringEnergy(Network, target, coordinates))
    {
      coordinates = std::move(carried);
    }
    return 1;
  }
  if (SpringEnergy(Network, target, linear) < SpringEnergy(Network, target, coordinates))
  {
    coordinates = std::move(linear);
    from = weights;
    return 1;
  }
  return substeps;
}

/// The equilibrium without obstacles at `weights`, in substeps from the warm start.
void SpringBlender::Internals::SolveFreeBlend(const std::vector<double>& weights,
  const EquilibriumOptions& options, const ProgressCallback& progress, BlendedRestLengths& rest,
  BlendResult& result)
{
  std::vector<double> from;
  const int substeps = FirstBlendSubsteps(weights, from, result.Coordinates);
  for (int step = 1; step <= substeps; ++step)
  {
    std::vector<double> w(weights.size());
    const double t = static_cast<double>(step) / substeps;
    for (size_t k = 0; k < w.size(); ++k)
    {
      w[k] = step == substeps ? weights[k] : (1.0 - t) * from[k] + t * weights[k];
    }
    IterationCallback callback;
    if (progress)
    {
      callback = [&](int iteration, double)
      { return progress((step - 1 + std::min(1.0, iteration / 20.0)) / substeps); };
    }
    result.Report = SolveAt(w, result.Coordinates, rest, options, callback);
    result.TotalIterations += result.Report.Iterations;
    result.TotalFactorizations += result.Report.Factorizations;
    result.TotalTimings += result.Report.Timings;
    if (result.Report.Aborted)
    {
      break;
    }
  }
}

SpringBlender::SpringBlender()
  : Impl(new Internals)
{
}

SpringBlender::~SpringBlender() = default;

bool SpringBlender::IsBuilt() const
{
  return this->Impl->Solver != nullptr;
}

const SpringNetwork& SpringBlender::Network() const
{
  return this->Impl->Network;
}

const std::vector<Points>& SpringBlender::ShapeCoordinates() const
{
  return this->Impl->Shapes;
}

const std::vector<Eigen::VectorXd>& SpringBlender::ShapeRestLengths() const
{
  return this->Impl->RestLengths;
}

const std::vector<Eigen::VectorXd>& SpringBlender::ShapeTetVolumes() const
{
  return this->Impl->TetVolumes;
}

void SpringBlender::SetVolumeStiffness(double stiffness)
{
  if (!(stiffness >= 0.0) || !std::isfinite(stiffness))
  {
    throw Error(
      "the volume stiffness must be a finite number >= 0, got " + std::to_string(stiffness));
  }
  if (stiffness != this->Impl->VolumeStiffness)
  {
    this->Impl->VolumeStiffness = stiffness;
    this->Impl->SeedWarmStarts();
  }
}

double SpringBlender::VolumeStiffness() const
{
  return this->Impl->VolumeStiffness;
}

void SpringBlender::ClearWarmStarts()
{
  this->Impl->SeedWarmStarts();
}

void SpringBlender::SetAnchors(const std::vector<int>& pointIds)
{
  Internals& impl = *this->Impl;
  if (!impl.Solver)
  {
    throw Error("the blend network has not been built");
  }
  std::vector<int> ids = pointIds;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids)
  {
    if (id < 0 || id >= impl.Network.NumberOfPoints)
    {
      throw Error("anchor point id " + std::to_string(id) + " is not a point of the network (" +
        std::to_string(impl.Network.NumberOfPoints) + " points)");
    }
  }
  if (ids == impl.Anchors)
  {
    return;
  }
  impl.Anchors = ids;
  impl.MakeSolver();
  impl.SeedWarmStarts();
}

const std::vector<int>& SpringBlender::Anchors() const
{
  return this->Impl->Anchors;
}

void SpringBlender::SetWeightMaps(const std::vector<Eigen::VectorXd>& perTargetSurfaceScale)
{
  Internals& impl = *this->Impl;
  if (!impl.Solver)
  {
    throw Error("the blend network has not been built");
  }
  if (impl.Rig.SetWeightMaps(impl.Network, impl.Shapes[0], perTargetSurfaceScale))
  {
    impl.SeedWarmStarts();
  }
}

const std::vector<Eigen::VectorXd>& SpringBlender::WeightMaps() const
{
  return this->Impl->Rig.WeightMaps();
}

std::vector<int> SpringBlender::SetInBetweens(int target, const std::vector<InBetween>& inBetweens)
{
  Internals& impl = *this->Impl;
  if (!impl.Solver)
  {
    throw Error("the blend network has not been built");
  }
  std::vector<EmbeddedInBetween> embedded;
  std::vector<int> inverted;
  for (const InBetween& shape : inBetweens)
  {
    inverted.push_back(0);
    if (impl.ShellGeometry && shape.Surface.rows() == impl.Network.NumberOfSurfacePoints)
    {
      // A shell network carries its shell into an in-between as into a target.
      embedded.push_back({ shape.Position,
        CarryShell(*impl.ShellGeometry, shape.Surface, impl.Network.SurfaceTriangles) });
      embedded.back().RestLengths = impl.Network.Lengths(embedded.back().Coordinates);
      embedded.back().TetVolumes =
        TetrahedronVolumes(embedded.back().Coordinates, impl.Network.Tets);
      continue;
    }
    embedded.push_back(EmbedInBetween(impl.Network, impl.Shapes[0], shape.Position, shape.Surface,
      impl.Embedding, inverted.back()));
  }
  impl.Rig.SetInBetweens(target, std::move(embedded));
  impl.MakeSolver(); // the inversion barrier guards the in-betweens too
  impl.SeedWarmStarts();
  return inverted;
}

std::vector<int> SpringBlender::LeastMovingPoints(double fraction) const
{
  const Internals& impl = *this->Impl;
  const int surfaceCount = impl.Network.NumberOfSurfacePoints;
  std::vector<std::pair<double, int>> movement;
  for (int p = 0; p < surfaceCount; ++p)
  {
    double largest = 0.0;
    for (const Points& shape : impl.Shapes)
    {
      largest = std::max(largest, (shape.row(p) - impl.Shapes[0].row(p)).norm());
    }
    movement.emplace_back(largest, p);
  }
  const size_t count = std::min<size_t>(
    movement.size(), std::max<size_t>(4, static_cast<size_t>(std::ceil(fraction * surfaceCount))));
  std::partial_sort(movement.begin(), movement.begin() + static_cast<long>(count), movement.end());
  std::vector<int> ids;
  for (size_t i = 0; i < count; ++i)
  {
    ids.push_back(movement[i].second);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

BuildReport SpringBlender::Build(const std::vector<Points>& shapes, const Triangles& triangles,
  const BuildOptions& options, const ProgressCallback& progress)
{
  Internals& impl = *this->Impl;
  impl.Solver.reset();
  impl.Shapes.clear();
  impl.RestLengths.clear();
  impl.TetVolumes.clear();
  impl.ShellGeometry.reset();
  ValidateShapes(shapes, triangles);

  BuildReport report;
  const int surfaceCount = static_cast<int>(shapes[0].rows());
  report.Volumetric = ChooseVolumetric(options.Mode, triangles, report);
  auto start = std::chrono::steady_clock::now();
  Points source;
  if (report.Shell)
  {
    impl.ShellGeometry.reset(new Shell(BuildShell(shapes, triangles, options.Shell)));
    impl.Network = BuildShellNetwork(*impl.ShellGeometry, triangles, options.Stiffness);
    report.ShellThinnedPoints = impl.ShellGeometry->ThinnedPoints;
    if (!impl.ShellGeometry->Warning.empty())
    {
      report.Warnings.push_back(impl.ShellGeometry->Warning);
    }
    source = impl.ShellGeometry->Coordinates;
  }
  else if (report.Volumetric)
  {
    TetMesh mesh = TetrahedralizeSource(shapes[0], triangles, options, report);
    impl.Network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()), surfaceCount,
      mesh.Tets, triangles, options.Stiffness);
    source = std::move(mesh.Coordinates);
  }
  else
  {
    impl.Network = BuildSurfaceNetwork(surfaceCount, triangles, options.Stiffness);
    source = shapes[0];
  }
  report.TetrahedralizeSeconds = SecondsSince(start);
  Report(progress, 0.2);

  start = std::chrono::steady_clock::now();
  impl.EmbedTargets(shapes, source, report.Volumetric, options, progress, report);
  report.EmbedSeconds = SecondsSince(start);
  impl.Anchors.clear();
  impl.Embedding = options.Embedding;
  impl.Rig.Clear(static_cast<int>(impl.Shapes.size()) - 1);
  impl.MakeSolver();
  impl.SeedWarmStarts();
  return report;
}

BlendResult SpringBlender::Blend(const std::vector<double>& weights,
  const EquilibriumOptions& options, const ProgressCallback& progress,
  const ContactOptions* contact)
{
  Internals& impl = *this->Impl;
  if (!impl.Solver)
  {
    throw Error("the blend network has not been built");
  }
  ValidateWeights(weights, impl.Shapes.size());

  const auto start = std::chrono::steady_clock::now();
  if (!impl.Network.IsVolumetric())
  {
    // A surface network has several equilibria: which one a warm start finds depends on the
    // history, so every blend is solved cold (from the shapes, with a fresh factorization).
    impl.MakeSolver();
    impl.SeedWarmStarts();
  }
  BlendResult result;
  BlendedRestLengths rest;
  const bool pressing = contact && !contact->Obstacles.empty();
  // Pressing against obstacles near the last pressed equilibrium (a dragged obstacle) starts
  // from that one: the free blend is not needed first.
  const bool resumeContact = pressing &&
    impl.Pressed.CanResume(weights, *contact, impl.Solved, impl.Network.NumberOfSurfacePoints);
  if (resumeContact)
  {
    std::vector<double> from; // the nearest free blend: FreeCoordinates
    impl.FirstBlendSubsteps(weights, from, result.Coordinates);
    rest = impl.Rig.RestLengths(impl.RestLengths, weights);
    result.Report.Converged = true;
  }
  else
  {
    impl.SolveFreeBlend(weights, options, progress, rest, result);
  }
  result.LinearCoordinates = impl.LinearCoordinates(weights);
  if (pressing && !result.Report.Aborted)
  {
    const std::unique_ptr<VolumeTerm> volume = impl.MakeVolumeTerm(weights);
    impl.Pressed.Press(*impl.Solver, impl.Network, weights, resumeContact, rest.RestLengths,
      volume.get(), *contact, options, result);
  }
  result.RestLengths = std::move(rest.RestLengths);
  result.ClampedRestLengths = rest.Clamped;
  result.Seconds = SecondsSince(start);
  return result;
}

} // namespace springblend
