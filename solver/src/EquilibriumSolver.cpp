#include "springblend/EquilibriumSolver.h"

#include "springblend/Geometry.h"
#include "springblend/SpringEnergy.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace springblend
{

namespace
{
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
constexpr int NotStored = -1;

enum class KrylovStatus
{
  Converged,
  NegativeCurvature,
  NotConverged,
};

/// Adds the wall-clock time of its scope to a total.
class ScopedTimer
{
public:
  explicit ScopedTimer(double& total)
    : Total(total)
    , Start(std::chrono::steady_clock::now())
  {
  }
  ~ScopedTimer()
  {
    Total += std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& Total;
  std::chrono::steady_clock::time_point Start;
};
} // namespace

struct EquilibriumSolver::Internals
{
  const SpringNetwork& Network;
  std::vector<int> FreeIndex; ///< per point: its index among the free points, or -1
  int FreePoints = 0;
  /// Lower triangle of the free-DOF Hessian, pattern fixed at construction.
  SparseMatrix Hessian;
  /// Per spring, where its 21 lower-triangle entries go in Hessian's values: 6 for (i,i), 6 for
  /// (j,j), 9 for the off-diagonal block; NotStored where a point is fixed.
  std::vector<std::array<int, 21>> Slots;
  std::vector<int> DiagonalSlots; ///< per free DOF
  std::vector<std::array<int, 6>> PointSlots; ///< per free point, its diagonal block's entries
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> Factorization;
  double TriangularSeconds = 0.0; ///< time in SolveWithFactor, this solve
  int TriangularSolves = 0;
  bool HasFactor = false; ///< Factorization holds a positive definite Hessian of this network
  double FactorContactStiffness = 0.0; ///< ... with this contact stiffness (0: none)

  Internals(const SpringNetwork& network, const std::vector<bool>& fixed)
    : Network(network)
  {
    FreeIndex.assign(network.NumberOfPoints, -1);
    for (int p = 0; p < network.NumberOfPoints; ++p)
    {
      if (fixed.empty() || !fixed[p])
      {
        FreeIndex[p] = FreePoints++;
      }
    }
    BuildPattern();
    Factorization.cholmod().print = 0; // failures are expected (indefinite exact Hessians)
    Factorization.analyzePattern(Hessian);
  }

  /// Lower-triangle entries of a diagonal 3x3 block: (r, c) with r >= c.
  static constexpr int DiagonalEntries[6][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 1, 1 },
    { 2, 1 }, { 2, 2 } };

  void BuildPattern()
  {
    const int n = 3 * FreePoints;
    std::vector<Eigen::Triplet<double, int>> triplets;
    triplets.reserve(static_cast<size_t>(Network.NumberOfSprings()) * 21 + n);
    auto addBlockPattern = [&](int a, int b)
    {
      if (a == b)
      {
        for (const auto& e : DiagonalEntries)
        {
          triplets.emplace_back(3 * a + e[0], 3 * a + e[1], 0.0);
        }
      }
      else
      {
        const int row = std::max(a, b);
        const int col = std::min(a, b);
        for (int r = 0; r < 3; ++r)
        {
          for (int c = 0; c < 3; ++c)
          {
            triplets.emplace_back(3 * row + r, 3 * col + c, 0.0);
          }
        }
      }
    };
    for (int p = 0; p < FreePoints; ++p)
    {
      addBlockPattern(p, p); // every free point's block: contact adds to it
    }
    for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
    {
      const int a = FreeIndex[Network.Ends(s, 0)];
      const int b = FreeIndex[Network.Ends(s, 1)];
      if (a >= 0)
      {
        addBlockPattern(a, a);
      }
      if (b >= 0)
      {
        addBlockPattern(b, b);
      }
      if (a >= 0 && b >= 0)
      {
        addBlockPattern(a, b);
      }
    }
    Hessian.resize(n, n);
    Hessian.setFromTriplets(triplets.begin(), triplets.end());
    Hessian.makeCompressed();

    auto slot = [&](int row, int col) -> int
    {
      const int* begin = Hessian.innerIndexPtr() + Hessian.outerIndexPtr()[col];
      const int* end = Hessian.innerIndexPtr() + Hessian.outerIndexPtr()[col + 1];
      return static_cast<int>(std::lower_bound(begin, end, row) - Hessian.innerIndexPtr());
    };
    DiagonalSlots.resize(n);
    for (int d = 0; d < n; ++d)
    {
      DiagonalSlots[d] = slot(d, d);
    }
    PointSlots.resize(FreePoints);
    for (int p = 0; p < FreePoints; ++p)
    {
      for (int e = 0; e < 6; ++e)
      {
        PointSlots[p][e] = slot(3 * p + DiagonalEntries[e][0], 3 * p + DiagonalEntries[e][1]);
      }
    }
    Slots.resize(Network.NumberOfSprings());
    for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
    {
      std::array<int, 21>& slots = Slots[s];
      slots.fill(NotStored);
      const int a = FreeIndex[Network.Ends(s, 0)];
      const int b = FreeIndex[Network.Ends(s, 1)];
      for (int e = 0; e < 6; ++e)
      {
        const int r = DiagonalEntries[e][0];
        const int c = DiagonalEntries[e][1];
        if (a >= 0)
        {
          slots[e] = slot(3 * a + r, 3 * a + c);
        }
        if (b >= 0)
        {
          slots[6 + e] = slot(3 * b + r, 3 * b + c);
        }
      }
      if (a >= 0 && b >= 0)
      {
        const int row = std::max(a, b);
        const int col = std::min(a, b);
        for (int r = 0; r < 3; ++r)
        {
          for (int c = 0; c < 3; ++c)
          {
            slots[12 + 3 * r + c] = slot(3 * row + r, 3 * col + c);
          }
        }
      }
    }
  }

  void Assemble(const Eigen::VectorXd& rest, const Points& x, bool project, double shift,
    const ContactPenalty* contact)
  {
    double* values = Hessian.valuePtr();
    std::fill(values, values + Hessian.nonZeros(), 0.0);
    for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
    {
      const Eigen::Vector3d d = x.row(Network.Ends(s, 0)) - x.row(Network.Ends(s, 1));
      const Eigen::Matrix3d K = SpringHessianBlock(d, rest[s], Network.Stiffness[s], project);
      const std::array<int, 21>& slots = Slots[s];
      for (int e = 0; e < 6; ++e)
      {
        const double v = K(DiagonalEntries[e][0], DiagonalEntries[e][1]);
        if (slots[e] != NotStored)
        {
          values[slots[e]] += v;
        }
        if (slots[6 + e] != NotStored)
        {
          values[slots[6 + e]] += v;
        }
      }
      if (slots[12] != NotStored)
      {
        for (int e = 0; e < 9; ++e)
        {
          values[slots[12 + e]] -= K(e / 3, e % 3);
        }
      }
    }
    for (int slot : DiagonalSlots)
    {
      values[slot] += shift;
    }
    if (contact)
    {
      // Gauss-Newton block e''(d) n n^T of each penetrating point (the curvature of the
      // obstacle is left out, which keeps it positive semi-definite).
      for (int p = 0; p < contact->NumberOfPoints; ++p)
      {
        const int f = FreeIndex[p];
        if (f < 0)
        {
          continue;
        }
        for (const ObstacleField* obstacle : contact->Obstacles)
        {
          Eigen::Vector3d normal;
          const double phi = obstacle->SignedDistance(x.row(p).transpose(), normal);
          if (phi < 0.0)
          {
            const Eigen::Matrix3d block =
              contact->Curvature(-phi) * normal * normal.transpose();
            for (int e = 0; e < 6; ++e)
            {
              values[PointSlots[f][e]] += block(DiagonalEntries[e][0], DiagonalEntries[e][1]);
            }
          }
        }
      }
    }
  }

  Eigen::VectorXd SolveWithFactor(const Eigen::VectorXd& b)
  {
    ScopedTimer timer(TriangularSeconds);
    ++TriangularSolves;
    return Factorization.solve(b);
  }

  /// Solve Hessian x = -g approximately by conjugate gradients preconditioned with the kept
  /// factorization, to a residual of `tolerance` x |g| in at most `iterations`. On a direction
  /// of negative curvature, stops with the iterate so far (empty when there is none yet).
  KrylovStatus PreconditionedConjugateGradient(const Eigen::VectorXd& g, int iterations,
    double tolerance, Eigen::VectorXd& x, int& used)
  {
    const auto H = Hessian.selfadjointView<Eigen::Lower>();
    x = Eigen::VectorXd::Zero(g.size());
    Eigen::VectorXd r = -g;
    Eigen::VectorXd z = SolveWithFactor(r);
    Eigen::VectorXd p = z;
    Eigen::VectorXd Hp(g.size());
    double rz = r.dot(z);
    const double target = tolerance * g.norm();
    for (int k = 0; k < iterations; ++k)
    {
      ++used;
      Hp.noalias() = H * p;
      const double curvature = p.dot(Hp);
      if (!(curvature > 0.0))
      {
        if (k == 0)
        {
          x.resize(0);
        }
        return KrylovStatus::NegativeCurvature;
      }
      const double a = rz / curvature;
      x += a * p;
      r -= a * Hp;
      if (r.norm() <= target)
      {
        return KrylovStatus::Converged;
      }
      z = SolveWithFactor(r);
      const double rzNext = r.dot(z);
      p = z + (rzNext / rz) * p;
      rz = rzNext;
    }
    return KrylovStatus::NotConverged;
  }

  /// The free entries of a full 3#P vector.
  Eigen::VectorXd Restrict(const Eigen::VectorXd& full) const
  {
    Eigen::VectorXd free(3 * FreePoints);
    for (int p = 0; p < Network.NumberOfPoints; ++p)
    {
      if (FreeIndex[p] >= 0)
      {
        free.segment<3>(3 * FreeIndex[p]) = full.segment<3>(3 * p);
      }
    }
    return free;
  }

  /// Without fixed points the energy is blind to rigid motion; the linearized rotations are
  /// near-null directions of the Hessian along which a Newton step would swing far and leave
  /// the springs stretched (a linearized rotation is not a rotation). The gradient has no
  /// component along rigid motions, so removing them from the step keeps it a descent
  /// direction and changes nothing but the drift.
  void RemoveRigidMotion(const Points& x, Eigen::VectorXd& step) const
  {
    if (FreePoints != Network.NumberOfPoints || FreePoints < 3)
    {
      return;
    }
    const Eigen::RowVector3d center = x.colwise().mean();
    Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> projection = Eigen::Matrix<double, 6, 1>::Zero();
    auto modes = [&](Eigen::Index p)
    {
      const Eigen::Vector3d r = (x.row(p) - center).transpose();
      Eigen::Matrix<double, 3, 6> m;
      m.leftCols<3>().setIdentity();
      // Columns 3..5: e_k x r.
      m.col(3) << 0.0, -r.z(), r.y();
      m.col(4) << r.z(), 0.0, -r.x();
      m.col(5) << -r.y(), r.x(), 0.0;
      return m;
    };
    for (Eigen::Index p = 0; p < x.rows(); ++p)
    {
      const Eigen::Matrix<double, 3, 6> m = modes(p);
      gram.noalias() += m.transpose() * m;
      projection.noalias() += m.transpose() * step.segment<3>(3 * p);
    }
    const Eigen::Matrix<double, 6, 1> a = gram.completeOrthogonalDecomposition().solve(projection);
    for (Eigen::Index p = 0; p < x.rows(); ++p)
    {
      step.segment<3>(3 * p) -= modes(p) * a;
    }
  }

  void AddStep(Points& x, const Points& from, const Eigen::VectorXd& step, double t) const
  {
    for (int p = 0; p < Network.NumberOfPoints; ++p)
    {
      const int f = FreeIndex[p];
      if (f >= 0)
      {
        x.row(p) = from.row(p) + t * step.segment<3>(3 * f).transpose();
      }
    }
  }
};

EquilibriumSolver::EquilibriumSolver(const SpringNetwork& network, std::vector<bool> fixedPoints)
  : Impl(new Internals(network, fixedPoints))
{
}

EquilibriumSolver::~EquilibriumSolver() = default;

int EquilibriumSolver::NumberOfFreeDegreesOfFreedom() const
{
  return 3 * this->Impl->FreePoints;
}

EquilibriumReport EquilibriumSolver::Solve(const Eigen::VectorXd& restLengths, Points& points,
  const EquilibriumOptions& options, const IterationCallback& callback,
  const ContactPenalty* contact)
{
  Internals& impl = *this->Impl;
  const SpringNetwork& network = impl.Network;
  EquilibriumReport report;
  const double diagonal = std::max(BoundingBoxDiagonal(points), 1e-300);
  const double forceScale = std::max(
    network.Stiffness.maxCoeff() * (restLengths.size() ? restLengths.mean() : 1.0), 1e-300);
  const double shift = options.Regularization * network.Stiffness.mean();

  if (contact && (contact->Obstacles.empty() || contact->Stiffness <= 0.0))
  {
    contact = nullptr;
  }
  impl.TriangularSeconds = 0.0;
  impl.TriangularSolves = 0;
  auto totalEnergy = [&](const Points& x, Eigen::VectorXd* g)
  {
    ScopedTimer timer(report.Timings.Energy);
    double e = SpringEnergy(network, restLengths, x, g);
    if (contact)
    {
      e += contact->Energy(x, g);
    }
    return e;
  };
  Eigen::VectorXd gradient;
  double energy = totalEnergy(points, &gradient);
  report.InitialEnergy = energy;
  if (options.RecordEnergies)
  {
    report.Energies.push_back(energy);
  }
  if (impl.FreePoints == 0)
  {
    report.Converged = true;
    report.Energy = energy;
    return report;
  }

  Points trial = points;
  Eigen::VectorXd trialGradient;
  // A factorization kept from an earlier iteration or an earlier solve preconditions conjugate
  // gradients on the current Hessian: a Newton step for a few triangular solves. The Hessian
  // is refactored when that gets slow. A factorization is reused across solves only with the
  // same contact term (or none): the penalty changes the energy itself, not just the rest
  // lengths.
  const double contactStiffness = contact ? contact->Stiffness : 0.0;
  bool refactor = !(options.ReuseFactorization && impl.HasFactor &&
    impl.FactorContactStiffness == contactStiffness);
  bool exactFailed = false; // once indefinite here, try the exact Hessian again only near the end
  bool lastWasKrylov = false;
  for (int iteration = 0; iteration < options.MaxIterations; ++iteration)
  {
    const Eigen::VectorXd g = impl.Restrict(gradient);
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (report.Residual == 0.0)
    {
      report.Converged = true; // exactly at an equilibrium (a network at rest)
      break;
    }

    Eigen::VectorXd step;
    lastWasKrylov = false;
    if (!refactor && options.MaxKrylovIterations > 0)
    {
      // Truncated Newton: CG on the exact Hessian stops at a direction of negative curvature
      // (its iterate so far still descends); if that happens at once, CG on the projected
      // (always definite) Hessian.
      for (const bool project : { !options.KrylovExactHessian, true })
      {
        {
          ScopedTimer timer(report.Timings.Assembly);
          impl.Assemble(restLengths, points, project, shift, contact);
        }
        int used = 0;
        const KrylovStatus status = impl.PreconditionedConjugateGradient(
          g, options.MaxKrylovIterations, options.KrylovTolerance, step, used);
        report.KrylovIterations += used;
        if (status == KrylovStatus::NegativeCurvature && step.size() == 0 && !project)
        {
          continue;
        }
        if (status == KrylovStatus::NotConverged || step.size() == 0 || !step.allFinite() ||
          !(step.dot(g) < 0.0))
        {
          step.resize(0);
        }
        else if (used > options.RefactorKrylovIterations)
        {
          refactor = true; // this step is fine, but the factorization has grown stale
        }
        break;
      }
      if (step.size() > 0)
      {
        ++report.KrylovSteps;
        lastWasKrylov = true;
      }
      else
      {
        refactor = true;
      }
    }
    if (step.size() == 0)
    {
      // Newton direction by a new factorization: the exact Hessian where definite (when
      // asked for), the projected one otherwise.
      bool exact = options.Hessian == HessianMode::ExactWhereDefinite &&
        !(exactFailed && report.Residual > options.ExactHessianResidual);
      impl.HasFactor = false;
      for (int attempt = 0; attempt < 2; ++attempt)
      {
        {
          ScopedTimer timer(report.Timings.Assembly);
          impl.Assemble(restLengths, points, !exact, shift, contact);
        }
        {
          ScopedTimer timer(report.Timings.Factorization);
          impl.Factorization.factorize(impl.Hessian);
        }
        ++report.Factorizations;
        if (impl.Factorization.info() == Eigen::Success)
        {
          impl.HasFactor = true;
          impl.FactorContactStiffness = contactStiffness;
          step = impl.SolveWithFactor(-g);
          if (step.allFinite() && step.dot(g) < 0.0)
          {
            break;
          }
        }
        impl.HasFactor = false;
        step.resize(0);
        if (!exact)
        {
          break;
        }
        exact = false;
        exactFailed = true;
      }
      if (!exact)
      {
        ++report.ProjectedFallbacks;
      }
      refactor = !options.ReuseFactorization || !impl.HasFactor;
    }
    if (step.size() == 0)
    {
      break; // even the projected Hessian failed: nothing sound to do
    }
    if (!contact)
    {
      impl.RemoveRigidMotion(points, step); // an obstacle is not blind to rigid motion
    }
    double largestMove = 0.0;
    for (Eigen::Index p = 0; p < step.size() / 3; ++p)
    {
      largestMove = std::max(largestMove, step.segment<3>(3 * p).norm());
    }
    const bool small = largestMove / diagonal < options.Tolerance &&
      report.Residual < options.GradientTolerance;

    // Backtracking line search (Armijo); the energy never increases.
    const double slope = step.dot(g);
    double t = 1.0;
    bool accepted = false;
    double trialEnergy = energy;
    for (int halving = 0; halving < 40; ++halving, t *= 0.5)
    {
      impl.AddStep(trial, points, step, t);
      trialEnergy = totalEnergy(trial, &trialGradient);
      if (trialEnergy <= energy + 1e-4 * t * slope || (small && trialEnergy <= energy))
      {
        accepted = true;
        break;
      }
    }
    report.Iterations = iteration + 1;
    if (accepted)
    {
      points.swap(trial);
      trial = points;
      gradient.swap(trialGradient);
      energy = trialEnergy;
      report.Step = t * largestMove / diagonal;
    }
    else
    {
      report.Step = 0.0;
    }
    if (options.RecordEnergies)
    {
      report.Energies.push_back(energy);
    }
    if (small)
    {
      report.Converged = true;
      break;
    }
    if (!accepted)
    {
      if (lastWasKrylov)
      {
        refactor = true; // retry with a fresh factorization before giving up
        continue;
      }
      // No decrease along a Newton direction: at the precision of the energy, this is the
      // minimum if the gradient is small; otherwise the solve is stuck.
      report.Converged = report.Residual < options.GradientTolerance;
      break;
    }
    if (callback && !callback(report.Iterations, energy))
    {
      report.Aborted = true;
      break;
    }
  }
  report.Energy = energy;
  report.Timings.Triangular = impl.TriangularSeconds;
  report.Timings.TriangularSolves = impl.TriangularSolves;
  return report;
}

} // namespace springblend
