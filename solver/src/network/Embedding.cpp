// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/network/Embedding.h"

#include "linalg/SparseCholesky.h"
#include "network/Neighbourhood.h"
#include "springblend/energy/VolumeTerm.h"
#include "springblend/geometry/Geometry.h"

#include <Eigen/Sparse>

#include <algorithm>

namespace springblend
{

namespace
{

/// An untangling round that fixes fewer than this fraction of its tets ends the rounds: the
/// rest lie where the target's own surface folds, and stiffer rounds fix few more (the
/// centaur: 261, 233, 226, then 223 tets over three rounds; bench/README.md).
constexpr double UntanglingLeastProgress = 0.25;

/// Interior positions: source positions plus the harmonic extension (uniform graph Laplacian
/// over the structure springs) of the surface displacement.
Points HarmonicGuess(
  const SpringNetwork& network, const Points& source, const Points& targetSurface)
{
  const int surfaceCount = network.NumberOfSurfacePoints;
  const int interiorCount = network.NumberOfPoints - surfaceCount;
  Points guess(network.NumberOfPoints, 3);
  guess.topRows(surfaceCount) = targetSurface;
  if (interiorCount == 0)
  {
    return guess;
  }
  const Points displacement = targetSurface - source.topRows(surfaceCount);
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(interiorCount, 3);
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    if (network.Types[s] != SpringType::Structure)
    {
      continue;
    }
    const int ends[2] = { network.Ends(s, 0), network.Ends(s, 1) };
    for (int e = 0; e < 2; ++e)
    {
      const int a = ends[e];
      const int b = ends[1 - e];
      if (a < surfaceCount)
      {
        continue;
      }
      triplets.emplace_back(a - surfaceCount, a - surfaceCount, 1.0);
      if (b < surfaceCount)
      {
        rhs.row(a - surfaceCount) += displacement.row(b);
      }
      else if (b < a)
      {
        triplets.emplace_back(a - surfaceCount, b - surfaceCount, -1.0); // the lower triangle
      }
    }
  }
  SparseCholesky::Matrix laplacian(interiorCount, interiorCount);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  SparseCholesky solver;
  solver.AnalyzePattern(laplacian);
  if (!solver.Factorize(laplacian))
  {
    throw Error("the interior of the network is not connected to its surface");
  }
  const Eigen::MatrixXd interiorDisplacement = solver.Solve(rhs);
  guess.bottomRows(interiorCount) = source.bottomRows(interiorCount) + interiorDisplacement;
  return guess;
}

/// Fixed-point flags that free only the interior points within `rings` tet rings of the
/// flagged tets' corners.
std::vector<bool> NearbyInteriorFixed(
  const SpringNetwork& network, const std::vector<bool>& tets, int rings)
{
  std::vector<std::vector<Eigen::Index>> tetsAt(network.NumberOfPoints);
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      tetsAt[network.Tets(t, c)].push_back(t);
    }
  }
  std::vector<bool> near(network.NumberOfPoints, false);
  std::vector<int> front;
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    for (int c = 0; c < 4 && tets[t]; ++c)
    {
      if (!near[network.Tets(t, c)])
      {
        near[network.Tets(t, c)] = true;
        front.push_back(network.Tets(t, c));
      }
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (int p : front)
    {
      for (Eigen::Index t : tetsAt[p])
      {
        for (int c = 0; c < 4; ++c)
        {
          if (!near[network.Tets(t, c)])
          {
            near[network.Tets(t, c)] = true;
            next.push_back(network.Tets(t, c));
          }
        }
      }
    }
    front.swap(next);
  }
  std::vector<bool> fixed(network.NumberOfPoints, true);
  for (int p = network.NumberOfSurfacePoints; p < network.NumberOfPoints; ++p)
  {
    fixed[p] = !near[p];
  }
  return fixed;
}

/// Untangling (EmbedInterior): a tet left inverted with an interior corner (the held surface
/// does not decide it) is pulled back through zero volume by a stiffer volume term on it
/// alone, the barrier keeping every valid tet valid, until none is left, a round fixes fewer
/// than UntanglingLeastProgress of its tets, or the rounds run out. `stage(begin, width,
/// phase)` makes a round's progress callback. False where the callback stopped it.
template <class Stage>
bool Untangle(const SpringNetwork& network, const Points& source,
  const Eigen::VectorXd& sourceVolumes, const Eigen::VectorXd& restLengths,
  const EmbeddingOptions& options, const Stage& stage, EmbeddingResult& result)
{
  const int surfaceCount = network.NumberOfSurfacePoints;
  const double sourceVolume = sourceVolumes.sum();
  const double scale = TetrahedronVolumes(result.Coordinates, network.Tets).sum() / sourceVolume;
  double factor = 1.0;
  const int rounds = options.UntanglingRounds;
  std::vector<bool> untangle(network.Tets.rows(), false);
  const auto tangles = [&]()
  {
    int tangled = 0;
    for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
    {
      untangle[t] = result.Inverted[t] && network.Tets.row(t).maxCoeff() >= surfaceCount;
      tangled += untangle[t] ? 1 : 0;
    }
    return tangled;
  };
  for (int round = 0, tangled = tangles();
       round < rounds && tangled > 0 && options.VolumeStiffness > 0.0; ++round)
  {
    factor *= 10.0;
    // Only the interior points near the inverted tets move (a few tet rings), and the solve
    // sees only the springs and tets that touch them: the cost of a round follows the
    // tangles, not the network (the 64k bent bar has 137k points).
    const Neighbourhood part(network, NearbyInteriorFixed(network, untangle, 3));
    const Points partSource = part.PointsOf(source);
    VolumeTerm volume(part.Network.Tets, scale * Neighbourhood::Of(sourceVolumes, part.Tets),
      partSource, options.VolumeStiffness);
    volume.Stiffen(Neighbourhood::Of(untangle, part.Tets), factor);
    EquilibriumSolver local(part.Network, part.Fixed);
    local.SetInversionBarrier({ partSource });
    Points partPoints = part.PointsOf(result.Coordinates);
    const Eigen::VectorXd partRestLengths = Neighbourhood::Of(restLengths, part.Springs);
    // Truncated Newton whatever the blends use, as for the self-contact barrier: the stiffened
    // tets and the barrier make a stiff problem whose Hessian L-BFGS only learns from its pairs
    // (the 64k bent bar's first round, 3 tets: L-BFGS on the kept factor crawled in its line
    // searches where truncated Newton takes a few iterations; bench/README.md).
    EquilibriumOptions untangling = part.OptionsFor(options.Equilibrium, network,
      result.Coordinates, restLengths, partPoints, partRestLengths, options.VolumeStiffness);
    untangling.Method = EquilibriumMethod::TruncatedNewton;
    untangling.MaxIterations = std::min(untangling.MaxIterations, options.UntanglingIterations);
    result.Report = local.Solve(partRestLengths, partPoints, untangling,
      stage(0.8 + 0.2 * round / rounds, 0.2 / rounds,
        "untangling " + std::to_string(tangled) + (tangled == 1 ? " tet" : " tets")),
      { &volume });
    part.ScatterFree(partPoints, result.Coordinates);
    result.TotalIterations += result.Report.Iterations;
    if (result.Report.Aborted)
    {
      return false;
    }
    result.UntanglingRounds = round + 1;
    result.Inverted =
      InvertedTetrahedra(TetrahedronVolumes(result.Coordinates, network.Tets), sourceVolumes);
    const int left = tangles();
    if (left > (1.0 - UntanglingLeastProgress) * tangled)
    {
      break;
    }
    tangled = left;
  }
  return true;
}

} // namespace

EmbeddingResult EmbedInterior(const SpringNetwork& network, const Points& source,
  const Points& targetSurface, const EmbeddingOptions& options, const ProgressCallback& progress)
{
  EmbeddingResult result;
  const int surfaceCount = network.NumberOfSurfacePoints;
  if (network.NumberOfPoints == surfaceCount)
  {
    result.Coordinates = targetSurface;
    result.Report.Converged = true;
    return result;
  }
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(source, network.Tets);
  // The harmonic map in one step: its inverted tets for comparison, and the start of a single
  // step.
  const Points harmonic = HarmonicGuess(network, source, targetSurface);
  result.HarmonicInvertedTets =
    CountInvertedTetrahedra(TetrahedronVolumes(harmonic, network.Tets), sourceVolumes);
  std::vector<bool> fixed(network.NumberOfPoints, false);
  std::fill(fixed.begin(), fixed.begin() + surfaceCount, true);
  EquilibriumSolver solver(network, fixed);
  const Eigen::VectorXd restLengths = network.Lengths(source);
  const double sourceVolume = sourceVolumes.sum();
  // The surface reaches the target in Substeps steps, each from the last one's interior.
  result.Coordinates = source;
  const int substeps = std::max(1, options.Substeps);
  // The main solves take the first 80 % of the progress (a Newton solve takes about 10
  // iterations), the untangling rounds the rest.
  const int iterations = std::max(1, options.Equilibrium.MaxIterations);
  const auto stage = [&](double begin, double width, const std::string& phase)
  {
    IterationCallback callback;
    if (progress)
    {
      callback = [&progress, begin, width, phase, iterations](int iteration, double)
      {
        const double expected = std::min(10.0, static_cast<double>(iterations));
        return progress(begin + width * std::min(0.95, iteration / expected), phase);
      };
    }
    return callback;
  };
  for (int step = 1; step <= substeps; ++step)
  {
    const double t = static_cast<double>(step) / substeps;
    const Points surface = (1.0 - t) * source.topRows(surfaceCount) + t * targetSurface;
    result.Coordinates =
      substeps == 1 ? harmonic : HarmonicGuess(network, result.Coordinates, surface);
    // The tets keep the source's shape; their volumes follow the enclosed volume's change.
    const double scale = TetrahedronVolumes(result.Coordinates, network.Tets).sum() / sourceVolume;
    const VolumeTerm volume(network.Tets, scale * sourceVolumes, source, options.VolumeStiffness);
    std::vector<const EnergyTerm*> terms;
    if (options.VolumeStiffness > 0.0)
    {
      terms.push_back(&volume);
    }
    // No global redo with the inversion barrier where this solve inverts tets: the
    // untangling below fixes them locally, from here. On the 64k bent bar the redo from the
    // start crawled (line-search steps of 1e-3 against the barrier; bench/README.md).
    EquilibriumOptions unguarded = options.Equilibrium;
    unguarded.PreventInversion = false;
    result.Report = solver.Solve(restLengths, result.Coordinates, unguarded,
      stage(0.8 * (step - 1) / substeps, 0.8 / substeps, "embedding"), terms);
    result.TotalIterations += result.Report.Iterations;
    if (result.Report.Aborted)
    {
      return result;
    }
  }
  result.Inverted =
    InvertedTetrahedra(TetrahedronVolumes(result.Coordinates, network.Tets), sourceVolumes);
  if (!Untangle(network, source, sourceVolumes, restLengths, options, stage, result))
  {
    return result;
  }
  result.InvertedTets =
    static_cast<int>(std::count(result.Inverted.begin(), result.Inverted.end(), true));
  return result;
}

} // namespace springblend
