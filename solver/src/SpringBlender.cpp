#include "springblend/SpringBlender.h"

#include "springblend/Blend.h"
#include "springblend/Embedding.h"
#include "springblend/Geometry.h"
#include "springblend/SpringEnergy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

namespace springblend
{

namespace
{

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// The largest change of any weight (for two shapes: the change of Alpha).
double Distance(const std::vector<double>& a, const std::vector<double>& b)
{
  double largest = 0.0;
  for (size_t k = 0; k < a.size(); ++k)
  {
    largest = std::max(largest, std::abs(a[k] - b[k]));
  }
  return largest;
}

std::string ShapeName(size_t k)
{
  return k == 0 ? std::string("the source") : "target " + std::to_string(k);
}

void ValidateShapes(const std::vector<Points>& shapes, const Triangles& triangles)
{
  if (shapes.size() < 2)
  {
    throw Error("a blend needs a source and at least one target shape");
  }
  const Eigen::Index count = shapes[0].rows();
  if (count == 0)
  {
    throw Error("the source has no points");
  }
  if (triangles.rows() == 0)
  {
    throw Error("the source has no triangles");
  }
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    if (shapes[k].rows() != count)
    {
      std::ostringstream message;
      message << ShapeName(k) << " has " << shapes[k].rows() << " points, the source has "
              << count;
      throw Error(message.str());
    }
    if (!shapes[k].allFinite())
    {
      throw Error(ShapeName(k) + " has non-finite point coordinates");
    }
  }
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= count)
  {
    throw Error("a triangle refers to a point that does not exist");
  }
  // Every point must belong to a triangle (a stray point has no spring to place it) and no two
  // source points may coincide (a duplicated vertex splits the surface along a seam).
  std::vector<char> used(count, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      used[triangles(f, c)] = 1;
    }
  }
  const long unused = std::count(used.begin(), used.end(), 0);
  if (unused > 0)
  {
    const long first = std::find(used.begin(), used.end(), 0) - used.begin();
    throw Error("the source has " + std::to_string(unused) +
      " points that no polygon uses (the first is point " + std::to_string(first) + ")");
  }
  {
    std::vector<Eigen::Index> order(count);
    std::iota(order.begin(), order.end(), 0);
    const Points& source = shapes[0];
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b)
      { return std::lexicographical_compare(source.row(a).data(), source.row(a).data() + 3,
          source.row(b).data(), source.row(b).data() + 3); });
    long duplicates = 0;
    Eigen::Index firstA = -1, firstB = -1;
    for (Eigen::Index i = 1; i < count; ++i)
    {
      if (source.row(order[i]) == source.row(order[i - 1]))
      {
        if (duplicates++ == 0)
        {
          firstA = std::min(order[i], order[i - 1]);
          firstB = std::max(order[i], order[i - 1]);
        }
      }
    }
    if (duplicates > 0)
    {
      throw Error("the source has " + std::to_string(duplicates) + " duplicate points (points " +
        std::to_string(firstA) + " and " + std::to_string(firstB) +
        " coincide): merge them, keeping the same merge in every shape");
    }
  }
  const double diagonal = BoundingBoxDiagonal(shapes[0]);
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    const Eigen::VectorXd areas = TriangleAreas(shapes[k], triangles);
    for (Eigen::Index f = 0; f < areas.size(); ++f)
    {
      if (!(areas[f] > 1e-14 * diagonal * diagonal))
      {
        std::ostringstream message;
        message << ShapeName(k) << " has a degenerate (zero-area) triangle: cell " << f;
        throw Error(message.str());
      }
    }
  }
}

struct SolvedBlend
{
  std::vector<double> Weights;
  Points Coordinates;
};

constexpr double MaxWarmStartGap = 0.25; ///< largest weight change solved in one go
constexpr size_t MaxSolvedBlends = 64;

} // namespace

struct SpringBlender::Internals
{
  SpringNetwork Network;
  std::vector<Points> Shapes;
  std::vector<Eigen::VectorXd> RestLengths;
  std::unique_ptr<EquilibriumSolver> Solver;
  std::deque<SolvedBlend> Solved; ///< the shapes themselves first, then solved blends
  std::vector<int> Anchors;
  /// The last pressed equilibrium: the warm start of the next contact solve nearby (a dragged
  /// obstacle, a nudged slider), with the penalty stiffness it ended with.
  struct
  {
    bool Valid = false;
    std::vector<double> Weights;
    Points Coordinates;
    double Stiffness = 0.0;
    Eigen::VectorXd Depth; ///< per surface point
  } LastContact;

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

  void SeedWarmStarts()
  {
    Solved.clear();
    LastContact.Valid = false;
    for (size_t k = 0; k < Shapes.size(); ++k)
    {
      std::vector<double> unit(Shapes.size(), 0.0);
      unit[k] = 1.0;
      Solved.push_back({ unit, Shapes[k] });
    }
  }

  const SolvedBlend& Nearest(const std::vector<double>& weights) const
  {
    return *std::min_element(Solved.begin(), Solved.end(),
      [&](const SolvedBlend& a, const SolvedBlend& b)
      { return Distance(a.Weights, weights) < Distance(b.Weights, weights); });
  }

  Points LinearCoordinates(const std::vector<double>& weights) const
  {
    std::vector<const Points*> shapes;
    for (const Points& shape : Shapes)
    {
      shapes.push_back(&shape);
    }
    return LinearBlend(shapes, weights);
  }

  /// Predictor along a sweep: when `weights` continue the line through the last two solved
  /// blends, extrapolate their equilibria (linearly, and quadratically with a third one on the
  /// line); the prediction with the least energy is used where it has less than the plain
  /// warm start.
  void Predict(const std::vector<double>& weights, const Eigen::VectorXd& rest, Points& start) const
  {
    if (Solved.size() < Shapes.size() + 2)
    {
      return; // fewer than two solved blends
    }
    const SolvedBlend& last = Solved.back();
    const SolvedBlend& before = Solved[Solved.size() - 2];
    if (Distance(last.Weights, weights) > 0.0 &&
      !(last.Coordinates.rows() == start.rows() && (last.Coordinates - start).isZero(0.0)))
    {
      return; // the warm start is not the last solved blend
    }
    // The line through the last two solved blends: d = last - before.
    double dd = 0.0;
    for (size_t k = 0; k < weights.size(); ++k)
    {
      dd += (last.Weights[k] - before.Weights[k]) * (last.Weights[k] - before.Weights[k]);
    }
    if (dd == 0.0)
    {
      return;
    }
    // The parameter t of `w` along the line (w ~ last + t d) and how far `w` is off it.
    auto alongLine = [&](const std::vector<double>& w, double& offLine)
    {
      double t = 0.0;
      for (size_t k = 0; k < w.size(); ++k)
      {
        t += (last.Weights[k] - before.Weights[k]) * (w[k] - last.Weights[k]);
      }
      t /= dd;
      offLine = 0.0;
      for (size_t k = 0; k < w.size(); ++k)
      {
        const double d1 = last.Weights[k] - before.Weights[k];
        offLine = std::max(offLine, std::abs(w[k] - last.Weights[k] - t * d1));
      }
      return t;
    };
    double offLine = 0.0;
    const double s = alongLine(weights, offLine);
    if (!(s > 0.0 && s <= 2.0) || offLine > 1e-9)
    {
      return;
    }
    // Both are aligned to their own linear blends: remove the rigid motion between them first,
    // or the extrapolation would stretch a rotation.
    Points previous = before.Coordinates;
    FitRigidTransform(previous, last.Coordinates, previous.rows()).Apply(previous);
    std::vector<Points> candidates;
    candidates.push_back(last.Coordinates + s * (last.Coordinates - previous));
    // With a third solved blend on the same line: quadratic extrapolation (Lagrange through
    // the three, at parameters t0, -1, 0 in units of the last step).
    if (Solved.size() >= Shapes.size() + 3)
    {
      const SolvedBlend& first = Solved[Solved.size() - 3];
      double off = 0.0;
      const double t0 = alongLine(first.Weights, off);
      if (off <= 1e-9 && t0 < -1.0 - 1e-9 && t0 >= -4.0)
      {
        Points earliest = first.Coordinates;
        FitRigidTransform(earliest, last.Coordinates, earliest.rows()).Apply(earliest);
        const double t1 = -1.0, t2 = 0.0;
        const double l0 = (s - t1) * (s - t2) / ((t0 - t1) * (t0 - t2));
        const double l1 = (s - t0) * (s - t2) / ((t1 - t0) * (t1 - t2));
        const double l2 = (s - t0) * (s - t1) / ((t2 - t0) * (t2 - t1));
        candidates.push_back(l0 * earliest + l1 * previous + l2 * last.Coordinates);
      }
    }
    double best = SpringEnergy(Network, rest, start);
    for (Points& candidate : candidates)
    {
      const double energy = SpringEnergy(Network, rest, candidate);
      if (energy < best)
      {
        best = energy;
        start = std::move(candidate);
      }
    }
  }

  /// Whether to press from the last pressed equilibrium (a dragged obstacle or slider). Not
  /// when the free blend already solved at these weights touches no obstacle: a pressed shape
  /// can have more than one equilibrium once released (a dent that stays), and a released
  /// obstacle must give the free blend back.
  bool CanResumeContact(const std::vector<double>& weights, const ContactOptions& contact) const
  {
    if (!LastContact.Valid || LastContact.Weights.size() != weights.size() ||
      Distance(LastContact.Weights, weights) > 0.5 * MaxWarmStartGap)
    {
      return false;
    }
    const SolvedBlend& nearest = Nearest(weights);
    if (Distance(nearest.Weights, weights) == 0.0)
    {
      ContactPenalty penalty;
      penalty.Obstacles = contact.Obstacles;
      penalty.NumberOfPoints = Network.NumberOfSurfacePoints;
      if (penalty.Penetrations(nearest.Coordinates).maxCoeff() <= 0.0)
      {
        return false;
      }
    }
    return true;
  }

  /// Press the free equilibrium in `result` against the obstacles (penalty continuation), or
  /// the last pressed one when `resumed` (CanResumeContact).
  void PressAgainstObstacles(const std::vector<double>& weights, bool resumed,
    const Eigen::VectorXd& rest, const ContactOptions& contact, const EquilibriumOptions& options,
    BlendResult& result);

  /// One equilibrium solve at `weights` from `start`, aligned to the linear blend and kept.
  EquilibriumReport SolveAt(const std::vector<double>& weights, Points& coordinates,
    BlendedRestLengths& rest, const EquilibriumOptions& options, const IterationCallback& callback)
  {
    rest = BlendRestLengths(RestLengths, weights);
    Predict(weights, rest.RestLengths, coordinates);
    HoldAnchors(weights, coordinates);
    EquilibriumReport report = Solver->Solve(rest.RestLengths, coordinates, options, callback);
    if (Anchors.empty())
    {
      // The energy is blind to rigid motion: align to the linear blend so it never drifts.
      const Points linear = LinearCoordinates(weights);
      FitRigidTransform(coordinates, linear, Network.NumberOfSurfacePoints).Apply(coordinates);
    }
    if (Solved.size() >= Shapes.size() + MaxSolvedBlends)
    {
      Solved.erase(Solved.begin() + static_cast<long>(Shapes.size()));
    }
    Solved.push_back({ weights, coordinates });
    return report;
  }
};

void SpringBlender::Internals::PressAgainstObstacles(const std::vector<double>& weights, bool resumed,
  const Eigen::VectorXd& rest, const ContactOptions& contact, const EquilibriumOptions& options,
  BlendResult& result)
{
  const int surfaceCount = Network.NumberOfSurfacePoints;
  const double diagonal = BoundingBoxDiagonal(result.Coordinates.topRows(surfaceCount));
  result.FreeCoordinates = result.Coordinates;
  ContactPenalty penalty;
  penalty.Obstacles = contact.Obstacles;
  penalty.NumberOfPoints = surfaceCount;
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
  penalty.Stiffness = Network.Stiffness.maxCoeff() * rest.mean() /
    (penalty.Smoothing > 0.0 ? depth : depth * depth);
  if (resumed)
  {
    result.Coordinates = LastContact.Coordinates;
    penalty.Stiffness = LastContact.Stiffness;
    // Predictor for a moved obstacle: a point it now reaches deeper than it held the point
    // before is moved out along the normal to its depth of then.
    for (int p = 0; p < surfaceCount; ++p)
    {
      const double before = LastContact.Depth.size() == surfaceCount ? LastContact.Depth[p] : 0.0;
      for (const ObstacleField* obstacle : contact.Obstacles)
      {
        Eigen::Vector3d normal;
        const double phi = obstacle->SignedDistance(result.Coordinates.row(p).transpose(), normal);
        if (-phi > before)
        {
          result.Coordinates.row(p) += (-phi - before) * normal.transpose();
        }
      }
    }
    result.ContactDepth = penalty.Penetrations(result.Coordinates);
  }
  EquilibriumOptions pressOptions = options;
  pressOptions.Hessian = contact.Hessian;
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
    result.Report = Solver->Solve(rest, result.Coordinates, pressOptions, {}, &penalty);
    result.TotalIterations += result.Report.Iterations;
    result.TotalFactorizations += result.Report.Factorizations;
    result.TotalTimings += result.Report.Timings;
    result.ContactDepth = penalty.Penetrations(result.Coordinates);
    ++result.ContactRounds;
  }
  result.ContactStiffness = penalty.Stiffness;
  result.ContactForce = result.ContactDepth.unaryExpr([&](double d) { return penalty.Force(d); });
  LastContact.Valid = result.Report.Converged;
  LastContact.Weights = weights;
  LastContact.Coordinates = result.Coordinates;
  LastContact.Stiffness = penalty.Stiffness;
  LastContact.Depth = result.ContactDepth;
  result.MaxPenetration = result.ContactDepth.maxCoeff() / std::max(diagonal, 1e-300);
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
  const size_t count = std::min<size_t>(movement.size(),
    std::max<size_t>(4, static_cast<size_t>(std::ceil(fraction * surfaceCount))));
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
  ValidateShapes(shapes, triangles);

  BuildReport report;
  const SurfaceTopology topology = AnalyzeTopology(triangles);
  const int surfaceCount = static_cast<int>(shapes[0].rows());
  bool volumetric = options.Mode == NetworkMode::Volumetric;
  if (options.Mode == NetworkMode::Auto)
  {
    volumetric = topology.IsClosedManifold();
    if (!volumetric)
    {
      std::ostringstream message;
      message << "the source surface is not closed (" << topology.BoundaryEdges
              << " boundary edges, " << topology.NonManifoldEdges
              << " non-manifold edges): using a surface network without interior points";
      report.Warnings.push_back(message.str());
    }
  }
  if (volumetric && !topology.IsClosedManifold())
  {
    std::ostringstream message;
    message << "a volumetric network needs a closed manifold source surface, this one has "
            << topology.BoundaryEdges << " boundary edges, " << topology.NonManifoldEdges
            << " non-manifold edges and " << topology.InconsistentEdges
            << " inconsistently oriented edges";
    throw Error(message.str());
  }

  auto start = std::chrono::steady_clock::now();
  Points source;
  if (volumetric)
  {
    TetMesh mesh;
    try
    {
      mesh = Tetrahedralize(shapes[0], triangles, options.Tetrahedralization);
    }
    catch (const SelfIntersectionError& error)
    {
      mesh = TetrahedralizeByWindingNumber(shapes[0], triangles);
      std::ostringstream message;
      message << "the source surface intersects itself (" << error.Faces
              << " triangles cross others), which TetGen's constrained mode refuses: using the "
                 "Delaunay tetrahedralization of the surface and interior points, keeping the "
              << mesh.Tets.rows() << " tets inside by winding number";
      report.Warnings.push_back(message.str());
      report.Fallback = true;
    }
    impl.Network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
      surfaceCount, mesh.Tets, triangles, options.Stiffness);
    source = std::move(mesh.Coordinates);
  }
  else
  {
    impl.Network = BuildSurfaceNetwork(surfaceCount, triangles, options.Stiffness);
    source = shapes[0];
  }
  report.Volumetric = volumetric;
  report.TetrahedralizeSeconds = Seconds(start);
  if (progress && !progress(0.2))
  {
    throw Error("aborted");
  }

  start = std::chrono::steady_clock::now();
  impl.Shapes.push_back(source);
  report.InvertedTets.push_back(0);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    if (volumetric)
    {
      EmbeddingResult embedding =
        EmbedInterior(impl.Network, source, shapes[k], options.Embedding);
      report.InvertedTets.push_back(embedding.InvertedTets);
      if (embedding.InvertedTets > 0)
      {
        std::ostringstream message;
        message << "embedding the interior in " << ShapeName(k) << " left "
                << embedding.InvertedTets << " of " << impl.Network.Tets.rows()
                << " tets inverted";
        report.Warnings.push_back(message.str());
      }
      impl.Shapes.push_back(std::move(embedding.Coordinates));
    }
    else
    {
      report.InvertedTets.push_back(0);
      impl.Shapes.push_back(shapes[k]);
    }
    if (progress && !progress(0.2 + 0.8 * static_cast<double>(k) / (shapes.size() - 1)))
    {
      throw Error("aborted");
    }
  }
  report.EmbedSeconds = Seconds(start);
  for (const Points& shape : impl.Shapes)
  {
    impl.RestLengths.push_back(impl.Network.Lengths(shape));
  }
  impl.Anchors.clear();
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
  if (weights.size() != impl.Shapes.size())
  {
    std::ostringstream message;
    message << "expected " << impl.Shapes.size() << " weights (one per shape, source first), got "
            << weights.size();
    throw Error(message.str());
  }
  for (double w : weights)
  {
    if (!std::isfinite(w))
    {
      throw Error("the weights must be finite numbers");
    }
  }
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (std::abs(sum - 1.0) > 1e-6)
  {
    std::ostringstream message;
    message << "the weights sum to " << sum << ", not 1";
    throw Error(message.str());
  }

  const auto start = std::chrono::steady_clock::now();
  BlendResult result;
  const SolvedBlend& nearest = impl.Nearest(weights);
  std::vector<double> from = nearest.Weights;
  result.Coordinates = nearest.Coordinates;
  const double gap = Distance(from, weights);
  int substeps = std::max(1, static_cast<int>(std::ceil(gap / MaxWarmStartGap - 1e-9)));
  if (substeps > 1)
  {
    // Far from every solved blend: the linear blend of the shapes is the better start when
    // its spring energy is lower (surfaces that mostly stretch, like faces; a rotating
    // volume collapses under the linear blend and starts from the nearest solved blend).
    const Eigen::VectorXd target = BlendRestLengths(impl.RestLengths, weights).RestLengths;
    Points linear = impl.LinearCoordinates(weights);
    if (SpringEnergy(impl.Network, target, linear) <
      SpringEnergy(impl.Network, target, result.Coordinates))
    {
      result.Coordinates = std::move(linear);
      from = weights;
      substeps = 1;
    }
  }
  BlendedRestLengths rest;
  // Pressing against obstacles near the last pressed equilibrium (a dragged obstacle) starts
  // from that one: the free blend is not needed first.
  const bool resumeContact =
    contact && !contact->Obstacles.empty() && impl.CanResumeContact(weights, *contact);
  if (resumeContact)
  {
    rest = BlendRestLengths(impl.RestLengths, weights);
    result.Report.Converged = true;
  }
  for (int step = 1; step <= substeps && !resumeContact; ++step)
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
      {
        return progress((step - 1 + std::min(1.0, iteration / 20.0)) / substeps);
      };
    }
    result.Report = impl.SolveAt(w, result.Coordinates, rest, options, callback);
    result.TotalIterations += result.Report.Iterations;
    result.TotalFactorizations += result.Report.Factorizations;
    result.TotalTimings += result.Report.Timings;
    if (result.Report.Aborted)
    {
      break;
    }
  }
  result.LinearCoordinates = impl.LinearCoordinates(weights);
  if (contact && !contact->Obstacles.empty() && !result.Report.Aborted)
  {
    impl.PressAgainstObstacles(weights, resumeContact, rest.RestLengths, *contact, options, result);
  }
  result.RestLengths = std::move(rest.RestLengths);
  result.ClampedRestLengths = rest.Clamped;
  result.Seconds = Seconds(start);
  return result;
}

} // namespace springblend
