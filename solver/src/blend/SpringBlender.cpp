// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the blend (see SpringBlender.h); the network build is NetworkBuild.cpp.
// Validation, warm starts and the contact continuation are units of their own.
#include "blend/SpringBlenderInternals.h"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>

#include <omp.h>

namespace springblend
{

bool SpringBlender::Internals::GradientStart(
  const std::vector<double>& weights, const Points& linear, Points& start, bool* inverts) const
{
  if (!Rig.IsPlain() || !Network.IsVolumetric())
  {
    return false;
  }
  if (!Gradients)
  {
    Gradients.reset(new GradientBlend(Network.Tets, Shapes));
  }
  start = Gradients->At(weights, linear);
  if (start.rows() != linear.rows())
  {
    return false;
  }
  const bool inverted =
    CountInvertedTetrahedra(TetrahedronVolumes(start, Network.Tets), TetVolumes[0]) > 0;
  if (inverts)
  {
    *inverts = inverted;
  }
  return !inverted;
}

namespace
{
/// The substeps from `from` to `weights` (of at most MaxWarmStartGap each).
int SubstepsBetween(const std::vector<double>& from, const std::vector<double>& weights)
{
  return std::max(
    1, static_cast<int>(std::ceil(WeightDistance(from, weights) / MaxWarmStartGap - 1e-9)));
}

/// The weights of substep `step` (1 ... `substeps`) from `from` to `weights`: the last is
/// `weights` exactly.
std::vector<double> SubstepWeights(
  const std::vector<double>& from, const std::vector<double>& weights, int step, int substeps)
{
  std::vector<double> w(weights.size());
  const double t = static_cast<double>(step) / substeps;
  for (size_t k = 0; k < w.size(); ++k)
  {
    w[k] = step == substeps ? weights[k] : (1.0 - t) * from[k] + t * weights[k];
  }
  return w;
}
}

/// Of the warm starts at most MaxWarmStartGap farther than the nearest, the one whose first
/// substep starts nearest to its rest lengths: the least spring energy at them per squared
/// weight step. The nearest by weight can be the far harder way: the centaur above 0.5 from
/// its target went into a minimum with crossings its self-contact took minutes to undo, from
/// its source it did not (bench/README.md, twenty-third round).
const SolvedBlend& SpringBlender::Internals::FarStart(
  const WarmStarts& starts, const std::vector<double>& weights) const
{
  const SolvedBlend& nearest = starts.Nearest(weights);
  const double distance = WeightDistance(nearest.Weights, weights);
  if (distance <= MaxWarmStartGap + 1e-9)
  {
    return nearest;
  }
  const SolvedBlend* best = &nearest;
  double lowest = std::numeric_limits<double>::infinity();
  for (const SolvedBlend* start : starts.Within(weights, distance + MaxWarmStartGap, 8))
  {
    const std::vector<double> first =
      SubstepWeights(start->Weights, weights, 1, SubstepsBetween(start->Weights, weights));
    const double step = WeightDistance(start->Weights, first);
    const double energy =
      SpringEnergy(Network, RestLengthsAt(first).RestLengths, start->Coordinates) / (step * step);
    if (energy < lowest)
    {
      lowest = energy;
      best = start;
    }
  }
  return *best;
}

/// The start of a blend: the nearest solved blend, reached in substeps of at most
/// MaxWarmStartGap from its weights `from`; or, far from every solved blend, the interpolated
/// deformation gradients (GradientBlend) or the linear blend of the shapes when its spring
/// energy is lower (surfaces that mostly stretch, like faces; a
/// rotating volume collapses under the linear blend and starts from the nearest solved blend).
/// Within the gap, of the two nearest solved blends and their offsets from their linear blends
/// carried onto this one (where parts move far between nearby weights, lips that part, that
/// starts much closer), and, between two solved blends at most two gaps apart, their offsets
/// interpolated: the start of least spring energy.
int SpringBlender::Internals::FirstBlendSubsteps(const std::vector<double>& weights,
  std::vector<double>& from, Points& coordinates, bool* rotationsInvert) const
{
  const SolvedBlend& nearest = FarStart(Solved, weights);
  from = nearest.Weights;
  coordinates = nearest.Coordinates;
  const int substeps = SubstepsBetween(from, weights);
  const Eigen::VectorXd target = RestLengthsAt(weights).RestLengths;
  Points linear = LinearCoordinates(weights);
  if (substeps == 1)
  {
    // Two, not one: halfway between a solved blend and a shape (the jaw at 5/6 between 2/3
    // and the open jaw), the shape's offset is the linear blend's, and the blend's can be
    // far closer (jawOpen at 5/6 in a sweep: fewer iterations and factorizations; bench/README.md).
    double lowest = std::numeric_limits<double>::infinity();
    const auto consider = [&](const Points& start, const std::vector<double>& weightsOfStart)
    {
      const double energy = SpringEnergy(Network, target, start);
      if (energy < lowest)
      {
        lowest = energy;
        from = weightsOfStart;
        coordinates = start;
      }
    };
    for (const SolvedBlend* near : Solved.Within(weights, MaxWarmStartGap + 1e-9, 2))
    {
      consider(near->Coordinates, near->Weights);
      consider(linear + (near->Coordinates - LinearCoordinates(near->Weights)), near->Weights);
    }
    // Between two (the jaw at 5/6 between 2/3 and the open jaw), their offsets interpolated
    // start closer than either (jawOpen at 5/6 in a sweep: far fewer iterations); with a third
    // on their line, quadratically (the jaw at 2/3 between 1/2 and the open jaw, 1/3 beside:
    // fewer too; bench/README.md).
    const SolvedBlend* a = nullptr;
    const SolvedBlend* b = nullptr;
    double s = 0.0;
    const double span = 2.0 * MaxWarmStartGap + 1e-9;
    if (Solved.Bracket(weights, span, a, b, s))
    {
      const Points offsetA = a->Coordinates - LinearCoordinates(a->Weights);
      const Points offsetB = b->Coordinates - LinearCoordinates(b->Weights);
      consider(linear + (1.0 - s) * offsetA + s * offsetB, weights);
      double t = 0.0;
      if (const SolvedBlend* c = Solved.NextOnLine(*a, *b, span, t))
      {
        // Through the three, at parameters 0 (a), 1 (b) and t (c).
        const std::array<double, 3> l = QuadraticWeights(s, 0.0, 1.0, t);
        consider(linear + l[0] * offsetA + l[1] * offsetB +
            l[2] * (c->Coordinates - LinearCoordinates(c->Weights)),
          weights);
      }
    }
    return 1;
  }
  // Far from every solved blend: the interpolated gradients, where they invert no tet, start
  // far closer than either where parts rotate (the finger and the cow: bench/README.md), in
  // one step.
  const double linearEnergy = SpringEnergy(Network, target, linear);
  const double nearestEnergy = SpringEnergy(Network, target, coordinates);
  Points blended;
  if (GradientStart(weights, linear, blended, rotationsInvert))
  {
    const double energy = SpringEnergy(Network, target, blended);
    if (energy < linearEnergy && energy < nearestEnergy)
    {
      coordinates = std::move(blended);
      from = weights;
      return 1;
    }
  }
  if (linearEnergy < nearestEnergy)
  {
    coordinates = std::move(linear);
    from = weights;
    return 1;
  }
  return substeps;
}

/// The equilibrium without obstacles at `weights`, in substeps from the warm start.
void SpringBlender::Internals::SolveFreeBlend(const std::vector<double>& weights,
  const EquilibriumOptions& options, const BlendProgress& progress, BlendedRestLengths& rest,
  BlendResult& result)
{
  std::vector<double> from;
  bool rotationsInvert = false;
  const int substeps = FirstBlendSubsteps(weights, from, result.Coordinates, &rotationsInvert);
  for (int step = 1; step <= substeps; ++step)
  {
    const std::vector<double> w = SubstepWeights(from, weights, step, substeps);
    const IterationCallback callback =
      progress.Solve(0, step - 1, substeps, "solving the equilibrium");
    // A step after one that inverted a tet starts with the inversion barrier (without it, it
    // inverts one too: the centaur's two steps); so does the first where the blended rotations
    // themselves invert a tet (the centaur's legs: its first step inverted one, and was solved
    // again with the barrier; bench/README.md).
    EquilibriumOptions stepOptions = options;
    stepOptions.Tuning.InversionBarrierFromStart |=
      (result.Report.BarrierSolves > 0 && step > 1) || (rotationsInvert && step == 1);
    result.Report = SolveAt(w, result.Coordinates, rest, stepOptions, callback);
    AddToTotals(result);
    if (result.Report.Aborted)
    {
      break;
    }
  }
}

namespace
{
/// The conjugate gradients' relative residual in the self-contact (barrier) solves.
constexpr double BarrierKrylovTolerance = 0.1;
/// The start toward the free blend is halved at most this often where it would invert a tet
/// (then the self-contact solve starts where it was: 1/256 of the way gains nothing).
constexpr int MaxStartHalvings = 8;
/// From the furthest start, the way back toward `from` is tried at these fractions of it, for
/// as long as the energy decreases: at the first contact a pair nearly touches, and a start a
/// little before it is far lower, with fewer Newton iterations from it (the centaur's last
/// substep: bench/README.md).
constexpr std::array<double, 5> StartBackoffs = { 0.95, 0.9, 0.8, 0.6, 0.4 };
}

Points SpringBlender::Internals::TowardTheFreeBlend(const SelfContactBarrier& barrier,
  const Tetrahedra& tets, const Points& from, const Points& free,
  const std::function<double(const Points&)>& energy)
{
  const Eigen::VectorXd before = TetrahedronVolumes(from, tets);
  const auto keepsTets = [&](const Points& start)
  {
    const Eigen::VectorXd after = TetrahedronVolumes(start, tets);
    return ((before.array() > 0.0) <= (after.array() > 0.0)).all();
  };
  double t = barrier.WholeStepBound(from, free);
  for (int halving = 0; halving < MaxStartHalvings && t > 0.0; ++halving, t *= 0.5)
  {
    Points start = from + t * (free - from);
    if (!keepsTets(start))
    {
      continue;
    }
    double lowest = energy(start);
    for (const double fraction : StartBackoffs)
    {
      Points nearer = from + fraction * t * (free - from);
      const double e = keepsTets(nearer) ? energy(nearer) : std::numeric_limits<double>::infinity();
      if (!(e < lowest))
      {
        break;
      }
      lowest = e;
      start.swap(nearer);
    }
    return start;
  }
  return from;
}

/// Self-contact after the free solve (docs/method.md, section 7): nothing to do where the free
/// equilibrium comes nowhere near itself; else the barrier solve, from the free equilibrium
/// where it has no crossing of its own (only where the shapes themselves cross), from the
/// nearest such blend (or shape) in substeps otherwise.
bool SpringBlender::Internals::ResolveSelfContact(const std::vector<double>& weights,
  const EquilibriumOptions& options, const BlendProgress& progress, BlendedRestLengths& rest,
  BlendResult& result)
{
  const SelfContactBarrier* barrier = SelfContactTerm();
  // On two OpenMP threads the crossings are counted on one while the other finds the pairs
  // in reach: two searches of their own, each about half of the check (ICT face:
  // bench/README.md). On more, one after the other, each on all of them (a large surface's;
  // SelfIntersection.cpp, SelfContact.cpp); on one (an MPI rank's share), one after the other.
  std::vector<std::pair<int, int>> crossing;
  std::vector<SelfContactPair> active;
  const auto cross = [&]
  { crossing = SelfIntersectingTrianglePairs(result.Coordinates, Network.SurfaceTriangles); };
  const auto reach = [&] { active = barrier->ActivePairs(result.Coordinates); };
  if (omp_get_max_threads() == 2)
  {
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      cross();
#pragma omp section
      reach();
    }
  }
  else
  {
    cross();
    reach();
  }
  double smallest = barrier->Distance();
  for (const SelfContactPair& pair : active)
  {
    smallest = std::min(smallest, pair.Distance);
  }
  result.FreeSelfIntersections = static_cast<int>(crossing.size());
  result.FreeOwnSelfIntersections = barrier->CountOwnIntersections(crossing);
  if (active.empty() && result.FreeOwnSelfIntersections == 0)
  {
    SelfSolved.Add(weights, result.Coordinates); // touches nothing: also a self-contact blend
    result.SelfContact.assign(result.Coordinates.rows(), 0);
    return false;
  }
  std::vector<double> from = weights;
  Points coordinates = result.Coordinates;
  if (result.FreeOwnSelfIntersections > 0 || !(smallest > 0.0))
  {
    const SolvedBlend& nearest = FarStart(SelfSolved, weights);
    from = nearest.Weights;
    coordinates = nearest.Coordinates;
  }
  const int substeps = SubstepsBetween(from, weights);
  // Newton's steps see the barrier's curvature (its Hessian), L-BFGS only what its pairs
  // learnt, and the barrier is stiff near contact: the self-contact solves are Newton's, as the
  // pressing ones are.
  EquilibriumOptions barrierOptions = options;
  barrierOptions.Method = EquilibriumMethod::TruncatedNewton;
  // The pairs' blocks are outside the kept factor, so each costs conjugate gradients an
  // iteration or two; to 1e-2 of the gradient they often ran to their limit, which also
  // refactors. To 1e-1 the Newton iterations are the same or fewer and cheaper, the results
  // the same (the ICT face and the finger, cold: bench/README.md).
  barrierOptions.Tuning.KrylovTolerance =
    std::max(options.Tuning.KrylovTolerance, BarrierKrylovTolerance);
  // Where the free solve at these weights inverted a tet, so do these without the inversion
  // barrier, the substeps' too: they start with it (the centaur: half the iterations, and its
  // first substep is not solved twice; bench/README.md).
  const bool freeNeededTheBarrier = result.Report.BarrierSolves > 0;
  for (int step = 1; step <= substeps; ++step)
  {
    const std::vector<double> w = SubstepWeights(from, weights, step, substeps);
    barrierOptions.Tuning.InversionBarrierFromStart =
      options.Tuning.InversionBarrierFromStart || freeNeededTheBarrier;
    // Toward the free equilibrium at these weights (the free solve's, or its substep's): most
    // of the surface is nearer to it than to the last step's (the centaur: bench/README.md),
    // as far as the energy of the solve there (the barrier's included) decreases.
    const auto toward = [&](const Points& free)
    {
      const Eigen::VectorXd restLengths = RestLengthsAt(w).RestLengths;
      const ShapeTerms terms = MakeShapeTerms(w);
      coordinates = TowardTheFreeBlend(*barrier, Network.Tets, coordinates, free,
        [&](const Points& points) {
          return StartEnergy(Network, restLengths, terms, points) +
            barrier->Energy(points, nullptr);
        });
    };
    if (step == substeps)
    {
      if (from != weights) // (else the solve starts at it)
      {
        toward(result.Coordinates);
      }
    }
    else if (const SolvedBlend& free = Solved.Nearest(w); WeightDistance(free.Weights, w) < 1e-12)
    {
      toward(free.Coordinates);
    }
    result.Report = SolveAt(w, coordinates, rest, barrierOptions,
      progress.Solve(1, step - 1, substeps, "resolving self-contact"), barrier);
    result.Report.Path = "self-contact by " + result.Report.Path;
    AddToTotals(result);
    ++result.SelfContactSolves;
    if (result.Report.Aborted)
    {
      break;
    }
  }
  result.Coordinates = std::move(coordinates);
  return true;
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

namespace
{

/// Sets a term's stiffness `current` to `stiffness` (Error for a negative or non-finite one);
/// returns whether it changed.
bool SetTermStiffness(double& current, double stiffness, const char* term)
{
  if (!(stiffness >= 0.0) || !std::isfinite(stiffness))
  {
    throw Error(std::string("the ") + term + " stiffness must be a finite number >= 0, got " +
      std::to_string(stiffness));
  }
  const bool changed = stiffness != current;
  current = stiffness;
  return changed;
}

} // namespace

void SpringBlender::SetVolumeStiffness(double stiffness)
{
  if (SetTermStiffness(this->Impl->VolumeStiffness, stiffness, "volume"))
  {
    this->Impl->SeedWarmStarts();
  }
}

void SpringBlender::SetSelfContact(const SelfContactOptions& options)
{
  if (!(options.Distance > 0.0) || !std::isfinite(options.Distance))
  {
    throw Error("the self-contact distance must be a finite fraction of the diagonal > 0, got " +
      std::to_string(options.Distance));
  }
  if (!(options.Stiffness > 0.0) || !std::isfinite(options.Stiffness))
  {
    throw Error("the self-contact stiffness must be a finite number > 0, got " +
      std::to_string(options.Stiffness));
  }
  if (options.ExcludedRings < 1)
  {
    throw Error("the self-contact exclusion needs at least one ring, got " +
      std::to_string(options.ExcludedRings));
  }
  if (!(options.ExcludedDistance >= 0.0) || !std::isfinite(options.ExcludedDistance))
  {
    throw Error("the self-contact excluded distance must be a finite number >= 0, got " +
      std::to_string(options.ExcludedDistance));
  }
  SelfContactOptions& current = this->Impl->SelfContact;
  if (options.Enabled != current.Enabled || options.Distance != current.Distance ||
    options.Stiffness != current.Stiffness || options.ExcludedRings != current.ExcludedRings ||
    options.ExcludedDistance != current.ExcludedDistance)
  {
    current = options;
    this->Impl->SelfBarrier.reset();
    this->Impl->SeedSelfContactStarts();
    this->Impl->Pressed.Forget();
  }
}

const SelfContactOptions& SpringBlender::SelfContact() const
{
  return this->Impl->SelfContact;
}

double SpringBlender::VolumeStiffness() const
{
  return this->Impl->VolumeStiffness;
}

void SpringBlender::SetAreaStiffness(double stiffness)
{
  if (SetTermStiffness(this->Impl->AreaStiffness, stiffness, "area"))
  {
    this->Impl->SeedWarmStarts();
  }
}

double SpringBlender::AreaStiffness() const
{
  return this->Impl->AreaStiffness;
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
      EmbeddedInBetween carried;
      carried.Position = shape.Position;
      carried.Coordinates =
        CarryShell(*impl.ShellGeometry, shape.Surface, impl.Network.SurfaceTriangles);
      carried.RestLengths = impl.Network.Lengths(carried.Coordinates);
      carried.TetVolumes = TetrahedronVolumes(carried.Coordinates, impl.Network.Tets);
      embedded.push_back(std::move(carried));
      continue;
    }
    embedded.push_back(EmbedInBetween(impl.Network, impl.Shapes[0], shape.Position, shape.Surface,
      impl.Embedding, inverted.back()));
  }
  impl.Rig.SetInBetweens(target, std::move(embedded));
  impl.MakeSolver();        // the inversion barrier guards the in-betweens too
  impl.SelfBarrier.reset(); // and the self-contact barrier is zero at them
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
  // The phases: the free solve, self-contact (where it is on) and pressing (with obstacles).
  const SelfContactBarrier* selfContact = impl.SelfContactTerm();
  const BlendProgress blendProgress(progress, 1 + (selfContact ? 1 : 0) + (pressing ? 1 : 0));
  // Pressing against obstacles near the last pressed equilibrium (a dragged obstacle) starts
  // from that one: the free blend is not needed first.
  const bool resumeContact = pressing &&
    impl.Pressed.CanResume(weights, *contact, impl.Solved, impl.Network.NumberOfSurfacePoints);
  if (resumeContact)
  {
    std::vector<double> from; // the nearest free blend: FreeCoordinates
    impl.FirstBlendSubsteps(weights, from, result.Coordinates);
    rest = impl.RestLengthsAt(weights);
    result.Report.Converged = true;
  }
  else
  {
    impl.SolveFreeBlend(weights, options, blendProgress, rest, result);
  }
  // Where self-contact leaves the free blend as it is, its check already gave the figures.
  bool checked = false;
  if (selfContact && !resumeContact && !result.Report.Aborted)
  {
    checked = !impl.ResolveSelfContact(weights, options, blendProgress, rest, result);
  }
  result.LinearCoordinates = impl.LinearCoordinates(weights);
  if (pressing && !result.Report.Aborted)
  {
    const Internals::ShapeTerms shapeTerms = impl.MakeShapeTerms(weights);
    const std::vector<const EnergyTerm*> others = shapeTerms.List({ selfContact });
    impl.Pressed.Press(*impl.Solver, impl.Network, weights, resumeContact, rest.RestLengths, others,
      *contact, options,
      blendProgress.Solve(selfContact ? 2 : 1, 0, 1, "pressing against the obstacles"), result);
    checked = checked && result.ContactRounds == 0;
  }
  if (checked)
  {
    result.SelfIntersections = result.FreeSelfIntersections;
    result.OwnSelfIntersections = result.FreeOwnSelfIntersections;
  }
  else
  {
    const std::vector<SelfContactPair> active =
      selfContact ? selfContact->ActivePairs(result.Coordinates) : std::vector<SelfContactPair>();
    result.SelfContact =
      SelfContactBarrier::HeldPoints(active, static_cast<int>(result.Coordinates.rows()));
    result.SelfContactPairs = static_cast<int>(active.size());
    const std::vector<std::pair<int, int>> crossing =
      SelfIntersectingTrianglePairs(result.Coordinates, impl.Network.SurfaceTriangles);
    result.SelfIntersections = static_cast<int>(crossing.size());
    result.OwnSelfIntersections =
      selfContact ? selfContact->CountOwnIntersections(crossing) : result.SelfIntersections;
  }
  if (result.SelfIntersections > 0)
  {
    const int shared = result.SelfIntersections - result.OwnSelfIntersections;
    result.Warnings.push_back("the blended surface intersects itself: " +
      std::to_string(result.SelfIntersections) + " triangle pairs" +
      (selfContact ? (shared > 0 ? ", " + std::to_string(shared) +
                           " of them where the shapes themselves intersect"
                                 : std::string())
                   : " (self-contact is off)"));
  }
  impl.PlaceLeftOutPoints(weights, result.Coordinates);
  impl.PlaceLeftOutPoints(weights, result.FreeCoordinates);
  result.RestLengths = std::move(rest.RestLengths);
  result.ClampedRestLengths = rest.Clamped;
  result.Seconds = SecondsSince(start);
  return result;
}

} // namespace springblend
