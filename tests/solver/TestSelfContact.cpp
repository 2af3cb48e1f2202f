// SPDX-License-Identifier: BSD-3-Clause
// Self-contact: the barrier's gradient and Hessian against finite differences in every case of
// closest features, the step bound that stops a point before it passes through a triangle,
// the self-intersection count, and blends of a bar folded onto itself that stay
// intersection-free while blends that do not touch themselves are unchanged.
#include "TestShapes.h"

#include "geometry/BoundingVolumeHierarchy.h"
#include "linalg/HessianAssembly.h"
#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/energy/SelfContact.h"
#include "springblend/equilibrium/EquilibriumSolver.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <map>
#include <omp.h>
#include <string>
#include <tuple>

using namespace springblend;

namespace
{

/// Collects a term's Hessian blocks into a dense matrix.
class DenseSink : public HessianSink
{
public:
  explicit DenseSink(int points)
    : H(Eigen::MatrixXd::Zero(3 * points, 3 * points))
  {
  }
  void Add(int i, int j, const Eigen::Matrix3d& block) override
  {
    H.block<3, 3>(3 * i, 3 * j) += block;
    if (i != j)
    {
      H.block<3, 3>(3 * j, 3 * i) += block.transpose();
    }
  }
  void AddTetBlocks(Eigen::Index, const std::array<Eigen::Matrix3d, 10>&) override {}
  Eigen::MatrixXd H;
};

/// Two triangles far apart at rest (so no pair is excluded by the rest distance): (0, 1, 2)
/// and (3, 4, 5).
struct TwoTriangles
{
  Triangles Faces;
  Points Rest;
  TwoTriangles()
    : Faces(2, 3)
    , Rest(6, 3)
  {
    Faces << 0, 1, 2, 3, 4, 5;
    Rest << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 10, 1, 0, 10, 0, 1, 10;
  }
};

Eigen::VectorXd Flatten(const Points& x)
{
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

Points Unflatten(const Eigen::VectorXd& v)
{
  return Eigen::Map<const Points>(v.data(), v.size() / 3, 3);
}

/// Checks the gradient and the exact Hessian of `term` at `x` against central differences.
void ExpectDerivativesMatch(const EnergyTerm& term, const Points& x, const std::string& what)
{
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(x.size());
  const double energy = term.Energy(x, &gradient);
  ASSERT_TRUE(std::isfinite(energy)) << what;
  ASSERT_GT(energy, 0.0) << what << ": no pair within the contact distance";
  DenseSink sink(static_cast<int>(x.rows()));
  term.AddHessian(x, false, sink);
  const double h = 1e-6;
  const Eigen::VectorXd v = Flatten(x);
  for (Eigen::Index k = 0; k < v.size(); ++k)
  {
    Eigen::VectorXd plus = v, minus = v;
    plus[k] += h;
    minus[k] -= h;
    Eigen::VectorXd gPlus = Eigen::VectorXd::Zero(v.size()), gMinus = gPlus;
    const double ePlus = term.Energy(Unflatten(plus), &gPlus);
    const double eMinus = term.Energy(Unflatten(minus), &gMinus);
    const double scale = gradient.cwiseAbs().maxCoeff();
    EXPECT_NEAR((ePlus - eMinus) / (2 * h), gradient[k], 1e-5 * scale) << what << " dof " << k;
    const Eigen::VectorXd column = (gPlus - gMinus) / (2 * h);
    const double hScale = sink.H.cwiseAbs().maxCoeff();
    EXPECT_LT((column - sink.H.col(k)).cwiseAbs().maxCoeff(), 1e-4 * hScale)
      << what << " Hessian column " << k;
  }
  EXPECT_LT((sink.H - sink.H.transpose()).cwiseAbs().maxCoeff(), 1e-9 * sink.H.norm()) << what;
  // The projection is positive semi-definite.
  DenseSink projected(static_cast<int>(x.rows()));
  term.AddHessian(x, true, projected);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(projected.H);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-9 * projected.H.norm()) << what;
}

} // namespace

TEST(SelfContact, GradientAndHessianMatchFiniteDifferencesInEveryCase)
{
  const TwoTriangles shape;
  const SelfContactBarrier barrier(shape.Faces, { shape.Rest }, 0.2, 3.0);
  const Points lower = shape.Rest.topRows(3);
  const std::map<std::string, Eigen::Matrix3d> uppers = {
    // Corner 3 above the inside of (0, 1, 2): point-plane (and edge pairs).
    { "point-plane",
      (Eigen::Matrix3d() << 0.2, 0.25, 0.08, 1.5, 0.3, 0.9, 0.4, 1.6, 1.0).finished() },
    // Corner 3 beside edge (0, 1): point-edge.
    { "point-edge",
      (Eigen::Matrix3d() << 0.5, -0.1, 0.05, 0.6, -1.5, 0.4, 1.4, -1.2, 0.9).finished() },
    // Corner 3 beyond corner 0: point-point.
    { "point-point",
      (Eigen::Matrix3d() << -0.07, -0.05, 0.06, -1.4, -0.3, 0.6, -0.2, -1.5, 0.7).finished() },
    // Edge (3, 4) crossing over edge (1, 2): edge-edge.
    { "edge-edge",
      (Eigen::Matrix3d() << 0.3, 0.3, 0.09, 1.1, 1.0, 0.12, 1.5, 1.9, 1.3).finished() },
    // Nearly parallel edges over edge (0, 1): the mollifier's range.
    { "parallel edges",
      (Eigen::Matrix3d() << 0.1, -0.05, 0.1, 0.9, -0.0502, 0.1003, 0.5, -1.0, 1.5).finished() },
  };
  for (const auto& [what, upper] : uppers)
  {
    Points x(6, 3);
    x.topRows(3) = lower;
    x.bottomRows(3) = upper;
    ExpectDerivativesMatch(barrier, x, what);
  }
}

TEST(SelfContact, NothingWithinTheContactDistanceIsZeroAndNeighboursAreExcluded)
{
  const TwoTriangles shape;
  const SelfContactBarrier barrier(shape.Faces, { shape.Rest }, 0.2, 1.0);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(18);
  EXPECT_EQ(barrier.Energy(shape.Rest, &gradient), 0.0);
  EXPECT_EQ(gradient.norm(), 0.0);
  // A strip of triangles: its neighbours (within two rings) never touch each other, however
  // close they come.
  const springblend_test::Surface sphere = springblend_test::MakeSphere(2);
  const SelfContactBarrier own(sphere.Triangles, { sphere.Points }, 0.3, 1.0);
  EXPECT_TRUE(own.ActivePairs(sphere.Points).empty());
  EXPECT_EQ(own.Energy(sphere.Points, nullptr), 0.0);
  EXPECT_THROW(SelfContactBarrier(shape.Faces, { shape.Rest }, 0.0, 1.0), Error);
}

namespace
{
/// A flat n x n grid of unit spacing, two triangles per square.
springblend_test::Surface MakeFlatGrid(int n)
{
  springblend_test::Surface grid;
  grid.Points.resize(n * n, 3);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      grid.Points.row(i * n + j) << i, j, 0.0;
    }
  }
  grid.Triangles.resize(2 * (n - 1) * (n - 1), 3);
  int t = 0;
  for (int i = 0; i + 1 < n; ++i)
  {
    for (int j = 0; j + 1 < n; ++j)
    {
      const int a = i * n + j, b = a + n;
      grid.Triangles.row(t++) << a, b, b + 1;
      grid.Triangles.row(t++) << a, b + 1, a + 1;
    }
  }
  return grid;
}
} // namespace

TEST(SelfContact, PartsOfOneSheetWithinTheExcludedDistanceNeverTouchButAFoldDoes)
{
  // Triangles small against the contact distance (lips, eyelids): points three and more edges
  // apart on one flat sheet are closer than it. Squeezed in its plane, the sheet brings them
  // within their reach (half their rest distance); the distance exclusion leaves them out,
  // the ring exclusion alone does not.
  const springblend_test::Surface grid = MakeFlatGrid(12);
  const double dhat = 3.0;
  Points squeezed = grid.Points;
  squeezed.leftCols(2) *= 0.4;
  const SelfContactBarrier rings(grid.Triangles, { grid.Points }, dhat, 1.0, 2, 0.0);
  EXPECT_FALSE(rings.ActivePairs(squeezed).empty());
  const SelfContactBarrier excluded(grid.Triangles, { grid.Points }, dhat, 1.0, 2, 4.0 * dhat);
  EXPECT_TRUE(excluded.ActivePairs(squeezed).empty());
  EXPECT_EQ(excluded.Energy(squeezed, nullptr), 0.0);
  // Folded double (the half x > 5.5 turned over onto the other, 0.5 above it): parts far
  // apart along the sheet come within the contact distance and are held apart.
  Points folded = grid.Points;
  for (Eigen::Index p = 0; p < folded.rows(); ++p)
  {
    const double x = grid.Points(p, 0);
    if (x > 5.5)
    {
      const double turned = (x - 5.5) * 3.14159265358979 / 0.5; // the fold's two points
      folded(p, 0) = x > 6.0 ? 11.5 - x : 5.5 + 0.25 * std::sin(turned);
      folded(p, 2) = x > 6.0 ? 0.5 : 0.25 * (1.0 - std::cos(turned));
    }
  }
  const std::vector<SelfContactPair> held = excluded.ActivePairs(folded);
  ASSERT_FALSE(held.empty());
  for (const SelfContactPair& pair : held)
  {
    EXPECT_LT(pair.Distance, dhat);
  }
}

TEST(SelfContact, TheStepBoundStopsAPointBeforeItPassesThroughATriangle)
{
  const TwoTriangles shape;
  const SelfContactBarrier barrier(shape.Faces, { shape.Rest }, 0.05, 1.0);
  Points from = shape.Rest;
  from.bottomRows(3).col(2).setConstant(0.5); // the upper triangle flat at z = 0.5
  from.row(3) << 0.2, 0.2, 0.5;
  Points to = from;
  to.row(3) << 0.2, 0.2, -0.5; // corner 3 would pass through (0, 1, 2)
  const double t = barrier.StepBound(from, to);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.5); // the plane is at t = 0.5
  const Points at = from + t * (to - from);
  EXPECT_GT(at(3, 2), 0.0);
  // A move that keeps away is not bounded.
  Points away = from;
  away.row(3) << 0.2, 0.2, 2.0;
  EXPECT_EQ(barrier.StepBound(from, away), 1.0);
  // Edges that would cross: edge (3, 4) swept down through edge (1, 2).
  Points edgesFrom = shape.Rest;
  edgesFrom.bottomRows(3) << 0.3, 0.3, 0.5, 1.1, 1.0, 0.5, 1.5, 1.9, 1.0;
  Points edgesTo = edgesFrom;
  edgesTo.bottomRows(3).col(2).array() -= 1.0;
  const double te = barrier.StepBound(edgesFrom, edgesTo);
  EXPECT_LT(te, 0.5);
  EXPECT_EQ(CountSelfIntersections(edgesFrom + te * (edgesTo - edgesFrom), shape.Faces), 0);
}

namespace
{
/// Two square sheets of n x n points, side 1, one at z = 0 and one at z = `gap`: 2 (n-1)^2
/// triangles each, far apart at rest (z = 10) so that no pair's reach is shortened.
struct TwoSheets
{
  Triangles Faces;
  Points Rest, Near;
  TwoSheets(int n, double gap)
  {
    Rest.resize(2 * n * n, 3);
    Faces.resize(4 * (n - 1) * (n - 1), 3);
    int t = 0;
    for (int sheet = 0; sheet < 2; ++sheet)
    {
      const int first = sheet * n * n;
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          Rest.row(first + i * n + j) << double(i) / (n - 1), double(j) / (n - 1), 10.0 * sheet;
        }
      }
      for (int i = 0; i + 1 < n; ++i)
      {
        for (int j = 0; j + 1 < n; ++j)
        {
          const int a = first + i * n + j, b = a + n;
          Faces.row(t++) << a, b, b + 1;
          Faces.row(t++) << a, b + 1, a + 1;
        }
      }
    }
    Near = Rest;
    Near.bottomRows(n * n).col(2).setConstant(gap);
  }
};
} // namespace

/// The pairs kept from one evaluation serve the next ones while the surface moves less than
/// half the contact distance: energies, gradients and the active pairs are those of a barrier
/// that searches afresh, after small moves (kept pairs) and after large ones (a new search).
TEST(SelfContact, KeptPairsGiveWhatAFreshSearchGives)
{
  // 12 x 12 points a sheet: the kept pairs searched on one thread; 60 x 60 (13,924 triangles):
  // on two. Either way the same pairs as a one-off search on one thread.
  for (const int n : { 12, 60 })
  {
    const double dhat = 0.55 / (n - 1);
    const TwoSheets sheets(n, 0.6 * dhat);
    const SelfContactBarrier kept(sheets.Faces, { sheets.Rest }, dhat, 1.0);
    Eigen::VectorXd g0 = Eigen::VectorXd::Zero(3 * sheets.Rest.rows());
    EXPECT_GT(kept.Energy(sheets.Near, &g0), 0.0);
    std::srand(7);
    for (const double scale : { 0.2 * dhat, 0.45 * dhat, 3.0 * dhat, 0.1 * dhat })
    {
      // Random moves of at most `scale` per coordinate (sqrt(3) scale per point).
      const Points moved = sheets.Near + scale * Points::Random(sheets.Rest.rows(), 3);
      const SelfContactBarrier fresh(sheets.Faces, { sheets.Rest }, dhat, 1.0);
      const SelfContactBarrier oneOff(sheets.Faces, { sheets.Rest }, dhat, 1.0);
      const size_t searched = oneOff.ActivePairs(moved).size(); // before it keeps any
      Eigen::VectorXd gk = Eigen::VectorXd::Zero(3 * moved.rows()), gf = gk;
      const double ek = kept.Energy(moved, &gk);
      const double ef = fresh.Energy(moved, &gf);
      EXPECT_NEAR(ek, ef, 1e-12 * std::max(1.0, std::abs(ef))) << n << " " << scale;
      EXPECT_LT((gk - gf).norm(), 1e-10 * std::max(1.0, gf.norm())) << n << " " << scale;
      EXPECT_EQ(kept.ActivePairs(moved).size(), searched) << n << " " << scale;
      EXPECT_EQ(fresh.ActivePairs(moved).size(), searched) << n << " " << scale;
      EXPECT_GT(searched, 0u) << n << " " << scale;
    }
  }
  // A point that crosses a triangle within the margin of the kept pairs is stopped before
  // it: a corner of the upper sheet 0.3 dhat above the lower one moved 0.45 dhat down.
  const double dhat = 0.05;
  const TwoSheets close(12, 0.3 * dhat);
  const SelfContactBarrier near(close.Faces, { close.Rest }, dhat, 1.0);
  EXPECT_GT(near.Energy(close.Near, nullptr), 0.0); // the pairs are kept at close.Near
  const int corner = static_cast<int>(close.Rest.rows()) - 12 * 6 - 6; // an inner point
  Points down = close.Near;
  down(corner, 2) -= 0.45 * dhat;
  const double t = near.StepBound(close.Near, down);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.3 / 0.45);
  EXPECT_EQ(CountSelfIntersections(close.Near + t * (down - close.Near), close.Faces), 0);
}

TEST(SelfContact, TheSearchesOnAnyNumberOfThreadsFindWhatOneThreadFinds)
{
  // Two 60 x 60 sheets (13,924 triangles: the searches run on the process's threads), the
  // upper one 0.6 dhat above the lower, moved at random by up to 3 dhat: pairs in reach and
  // crossing triangles. On 1 to 4 OpenMP threads (more than this machine may have): the same
  // pairs, the crossings in the same order, and the pairs in the same order on any number
  // above one.
  const int n = 60;
  const double dhat = 0.55 / (n - 1);
  const TwoSheets sheets(n, 0.6 * dhat);
  std::srand(11);
  const Points moved = sheets.Near + 3.0 * dhat * Points::Random(sheets.Rest.rows(), 3);
  const int machine = omp_get_max_threads();
  const auto keyed = [](std::vector<SelfContactPair> pairs)
  {
    std::vector<std::tuple<bool, int, int>> keys;
    for (const SelfContactPair& pair : pairs)
    {
      keys.emplace_back(pair.EdgeEdge, pair.First, pair.Second);
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  std::vector<std::pair<int, int>> crossing;
  std::vector<std::tuple<bool, int, int>> active;
  std::vector<SelfContactPair> onSeveral;
  for (int threads = 1; threads <= 4; ++threads)
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    omp_set_num_threads(threads);
    const SelfContactBarrier barrier(sheets.Faces, { sheets.Rest }, dhat, 1.0);
    const std::vector<SelfContactPair> pairs = barrier.ActivePairs(moved);
    const std::vector<std::pair<int, int>> crossings =
      SelfIntersectingTrianglePairs(moved, sheets.Faces);
    if (threads == 1)
    {
      crossing = crossings;
      active = keyed(pairs);
      EXPECT_GT(crossing.size(), 0u);
      EXPECT_GT(active.size(), 0u);
      continue;
    }
    EXPECT_EQ(crossings, crossing);
    EXPECT_EQ(keyed(pairs), active);
    if (threads == 2)
    {
      onSeveral = pairs;
    }
    ASSERT_EQ(pairs.size(), onSeveral.size());
    for (size_t k = 0; k < pairs.size(); ++k)
    {
      EXPECT_EQ(pairs[k].First, onSeveral[k].First);
      EXPECT_EQ(pairs[k].Second, onSeveral[k].Second);
      EXPECT_EQ(pairs[k].EdgeEdge, onSeveral[k].EdgeEdge);
      EXPECT_EQ(pairs[k].Distance, onSeveral[k].Distance);
    }
  }
  omp_set_num_threads(machine);
}

TEST(BoundingVolumeHierarchy, OnAnyNumberOfThreadsEveryOverlappingPairIsVisitedOnce)
{
  // 3,000 random boxes: the pairs visited on 1 to 6 threads are those of the one-thread walk,
  // each once, each on a thread of the team.
  std::srand(5);
  std::vector<Box> boxes(3000);
  for (Box& box : boxes)
  {
    const Eigen::Vector3d corner = Eigen::Vector3d::Random();
    box.Grow(corner);
    box.Grow(Eigen::Vector3d(corner + 0.1 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones())));
  }
  const BoundingVolumeHierarchy tree(boxes);
  std::map<std::pair<int, int>, int> serial;
  tree.ForEachOverlappingPair([&](int i, int j) { ++serial[{ std::min(i, j), std::max(i, j) }]; });
  ASSERT_GT(serial.size(), 1000u);
  for (const auto& [pair, count] : serial)
  {
    ASSERT_EQ(count, 1);
  }
  for (int threads = 1; threads <= 6; ++threads)
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    std::vector<std::map<std::pair<int, int>, int>> seen(static_cast<size_t>(threads));
    bool inTeam = true;
    tree.ForEachOverlappingPairOnThreads(threads,
      [&](int thread, int i, int j)
      {
        if (thread < 0 || thread >= threads)
        {
          inTeam = false; // (read after the walk)
          return;
        }
        ++seen[thread][{ std::min(i, j), std::max(i, j) }];
      });
    EXPECT_TRUE(inTeam);
    std::map<std::pair<int, int>, int> all;
    for (const auto& part : seen)
    {
      for (const auto& [pair, count] : part)
      {
        all[pair] += count;
      }
    }
    EXPECT_EQ(all, serial);
  }
}

/// A long step that sweeps a whole sheet sideways through the other (the swept boxes of its
/// triangles all overlap each other) is bounded before it crosses, without a search over
/// every pair of the sheet (the step is halved until the overlaps fit a linear budget).
TEST(SelfContact, ALongSweepOfAWholePartIsBoundedBeforeItCrosses)
{
  const double dhat = 0.01;
  const TwoSheets sheets(40, 0.5);
  const SelfContactBarrier barrier(sheets.Faces, { sheets.Rest }, dhat, 1.0);
  Points to = sheets.Near;
  to.bottomRows(40 * 40).col(0).array() += 3.0; // 3 sheet widths sideways ...
  to.bottomRows(40 * 40).col(2).array() -= 1.0; // ... and down through z = 0 at t = 0.5
  const double t = barrier.StepBound(sheets.Near, to);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.5);
  EXPECT_EQ(CountSelfIntersections(sheets.Near + t * (to - sheets.Near), sheets.Faces), 0);
  // Where the move is short the bound is not cut: straight down by a tenth of the gap.
  Points down = sheets.Near;
  down.bottomRows(40 * 40).col(2).array() -= 0.05;
  EXPECT_EQ(barrier.StepBound(sheets.Near, down), 1.0);
}

/// The start of a self-contact solve toward the free blend is bounded by the first contact on
/// the whole way (WholeStepBound), where StepBound, for a line search, stops at the first
/// piece of a long move that fits the budget: the centaur's legs, moving far between two
/// weights, started the solve a quarter of the way to where nothing touched.
TEST(SelfContact, TheWholeOfALongMoveIsBoundedByItsFirstContact)
{
  const double dhat = 0.01;
  const TwoSheets sheets(40, 0.5);
  const SelfContactBarrier barrier(sheets.Faces, { sheets.Rest }, dhat, 1.0);
  // 3 sheet widths sideways and 1 down: past the lower sheet before it reaches its plane.
  Points past = sheets.Near;
  past.bottomRows(40 * 40).col(0).array() += 3.0;
  past.bottomRows(40 * 40).col(2).array() -= 1.0;
  EXPECT_LT(barrier.StepBound(sheets.Near, past), 0.5) << "cut by the budget";
  EXPECT_EQ(barrier.WholeStepBound(sheets.Near, past), 1.0) << "nothing touches on the way";
  // From 1.5 widths to the left: face to face with the lower sheet at t = 0.5.
  Points from = sheets.Near;
  from.bottomRows(40 * 40).col(0).array() -= 1.5;
  Points onto = from;
  onto.bottomRows(40 * 40).col(0).array() += 3.0;
  onto.bottomRows(40 * 40).col(2).array() -= 1.0;
  const double step = barrier.StepBound(from, onto);
  const double whole = barrier.WholeStepBound(from, onto);
  EXPECT_GE(whole, step);
  EXPECT_GT(whole, 0.25) << "past the budget's first piece";
  EXPECT_LT(whole, 0.5) << "before the contact";
  const Points at = from + whole * (onto - from);
  EXPECT_TRUE(std::isfinite(barrier.Energy(at, nullptr))) << "no pair touches there";
  EXPECT_EQ(CountSelfIntersections(at, sheets.Faces), 0);
  // A short move: the same as StepBound.
  Points down = sheets.Near;
  down.bottomRows(40 * 40).col(2).array() -= 0.3;
  EXPECT_EQ(barrier.WholeStepBound(sheets.Near, down), barrier.StepBound(sheets.Near, down));
}

TEST(SelfIntersection, CountsCrossingTrianglesAndNotNeighbours)
{
  TwoTriangles shape;
  EXPECT_EQ(CountSelfIntersections(shape.Rest, shape.Faces), 0);
  Points x = shape.Rest;
  x.bottomRows(3) << 0.2, 0.2, -0.5, 0.3, 0.2, 0.5, 0.2, 0.3, 0.5; // pierces (0, 1, 2)
  EXPECT_EQ(CountSelfIntersections(x, shape.Faces), 1);
  const auto pairs = SelfIntersectingTrianglePairs(x, shape.Faces);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(0, 1));
  // A closed sphere: none; one that shares a corner and folds through: one.
  const springblend_test::Surface sphere = springblend_test::MakeSphere(2);
  EXPECT_EQ(CountSelfIntersections(sphere.Points, sphere.Triangles), 0);
  Triangles shared(2, 3);
  shared << 0, 1, 2, 0, 3, 4;
  Points fan(5, 3);
  fan << 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.7, -1, 0.5, 0.7, 1; // edge (3, 4) crosses (0, 1, 2)
  EXPECT_EQ(CountSelfIntersections(fan, shared), 1);
  fan.row(4) << 0.5, 0.7, -0.5;
  EXPECT_EQ(CountSelfIntersections(fan, shared), 0);
}

/// Where a shape crosses itself (lips modelled through each other at the corners of a mouth)
/// a blend may cross too, and only there: the upper sheet tilted through the lower one at the
/// corner (0, 0) in a shape; turned to pierce it at the opposite corner instead, it is stopped
/// before it does.
TEST(SelfContact, WhereAShapeCrossesItselfABlendMayCrossButNowhereElse)
{
  const int n = 12;
  const double dhat = 0.02;
  const TwoSheets sheets(n, 0.0);
  // The upper sheet's height: gap + slope (u - 0.3), u = x + y (crossing z = 0 at u = 0.2, at
  // the corner (0, 0)) or u = 2 - x - y (at the corner (1, 1)).
  auto tilted = [&](bool opposite)
  {
    Points x = sheets.Rest;
    for (Eigen::Index p = n * n; p < x.rows(); ++p)
    {
      x(p, 0) += 0.031; // off the lower sheet's grid (no crossing through an edge)
      x(p, 1) += 0.017;
      const double u = opposite ? 2.0 - x(p, 0) - x(p, 1) : x(p, 0) + x(p, 1);
      x(p, 2) = 0.05 + 0.5 * (u - 0.3);
    }
    return x;
  };
  const Points crossed = tilted(false), elsewhere = tilted(true);
  ASSERT_GT(CountSelfIntersections(crossed, sheets.Faces), 0);
  const SelfContactBarrier plain(sheets.Faces, { sheets.Rest }, dhat, 1.0);
  const SelfContactBarrier barrier(sheets.Faces, { sheets.Rest, crossed }, dhat, 1.0);
  EXPECT_EQ(plain.ShapeCrossingTriangles(), 0);
  EXPECT_GT(barrier.ShapeCrossingTriangles(), 0);
  EXPECT_LT(barrier.ShapeCrossingTriangles(), sheets.Faces.rows() / 4);
  // At the shape: its crossings are the shape's own, and the barrier is zero there.
  EXPECT_EQ(barrier.CountOwnIntersections(SelfIntersectingTrianglePairs(crossed, sheets.Faces)), 0);
  EXPECT_GT(plain.CountOwnIntersections(SelfIntersectingTrianglePairs(crossed, sheets.Faces)), 0);
  EXPECT_EQ(barrier.Energy(crossed, nullptr), 0.0);
  // The corner point (0, 0) of the upper sheet pushed deeper through: within the region,
  // nothing holds it.
  Points deeper = crossed;
  deeper(n * n, 2) -= 0.1;
  EXPECT_EQ(barrier.StepBound(crossed, deeper), 1.0);
  // Turned to pierce the lower sheet at the other corner: a crossing of the blend's own,
  // stopped before it happens.
  EXPECT_GT(
    barrier.CountOwnIntersections(SelfIntersectingTrianglePairs(elsewhere, sheets.Faces)), 0);
  const double t = barrier.StepBound(crossed, elsewhere);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1.0);
  const Points stopped = crossed + t * (elsewhere - crossed);
  EXPECT_EQ(barrier.CountOwnIntersections(SelfIntersectingTrianglePairs(stopped, sheets.Faces)), 0);
}

namespace
{
/// A bar and the same bar bent by 5 radians: extrapolated beyond 1.3 its ends pass through
/// each other (the ring closes) unless self-contact holds them.
struct RingPair
{
  springblend_test::Surface Straight, Bent;
  RingPair()
    : Straight(springblend_test::MakeBar(12, 24, 6.0, 0.5, 0.0))
    , Bent(springblend_test::MakeBar(12, 24, 6.0, 0.5, 5.0))
  {
  }
};
} // namespace

TEST(SelfContact, ABarBentIntoARingDoesNotPassThroughItself)
{
  const RingPair bars;
  SpringBlender free, held;
  free.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  held.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  SelfContactOptions off;
  off.Enabled = false;
  free.SetSelfContact(off);
  for (double alpha : { 0.5, 1.0, 1.4, 1.6, 2.0 })
  {
    const BlendResult a = free.Blend(AlphaWeights(alpha));
    const BlendResult b = held.Blend(AlphaWeights(alpha));
    ASSERT_TRUE(a.Report.Converged && b.Report.Converged) << alpha;
    const int before = CountSelfIntersections(a.Coordinates, bars.Straight.Triangles);
    const int after = CountSelfIntersections(b.Coordinates, bars.Straight.Triangles);
    EXPECT_EQ(a.SelfIntersections, before);
    EXPECT_EQ(b.SelfIntersections, after);
    EXPECT_EQ(after, 0) << alpha;
    if (alpha <= 1.0)
    {
      // Nowhere near itself: exactly the blend without self-contact.
      EXPECT_EQ(before, 0);
      EXPECT_EQ(b.SelfContactSolves, 0);
      EXPECT_EQ((a.Coordinates - b.Coordinates).cwiseAbs().maxCoeff(), 0.0) << alpha;
      EXPECT_EQ(std::count(b.SelfContact.begin(), b.SelfContact.end(), 1), 0);
    }
    else
    {
      EXPECT_GT(before, 0) << alpha << ": the ring no longer closes through itself";
      EXPECT_GT(b.SelfContactSolves, 0);
      EXPECT_GT(b.SelfContactPairs, 0);
      EXPECT_GT(std::count(b.SelfContact.begin(), b.SelfContact.end(), 1), 0);
      EXPECT_FALSE(a.Warnings.empty()); // the free blend says that it intersects itself
    }
  }
}

TEST(SelfContact, TheSelfContactSolveReportsItsPhaseAndStopsWhenAsked)
{
  const RingPair bars;
  SpringBlender blender;
  blender.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  std::vector<std::pair<double, std::string>> seen;
  const BlendResult whole = blender.Blend(AlphaWeights(1.6), {},
    [&](double f, const std::string& p)
    {
      seen.emplace_back(f, p);
      return true;
    });
  ASSERT_GT(whole.SelfContactSolves, 0);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().second, "solving the equilibrium");
  EXPECT_EQ(seen.back().second, "resolving self-contact");
  for (size_t i = 0; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i].first, i > 0 ? seen[i - 1].first : 0.0) << "backwards at call " << i;
    EXPECT_LE(seen[i].first, 1.0);
    if (seen[i].second == "solving the equilibrium")
    {
      EXPECT_LE(seen[i].first, 0.5); // the first of two phases
    }
    else
    {
      EXPECT_GE(seen[i].first, 0.5);
    }
  }

  // A stop asked in the self-contact solve ends it at once, reported aborted: no solve after
  // it (a substep that starts at its equilibrium, toward the free blend, sees no callback).
  blender.ClearWarmStarts();
  int selfContactCalls = 0;
  const BlendResult stopped = blender.Blend(AlphaWeights(1.6), {},
    [&](double, const std::string& phase)
    {
      selfContactCalls += phase == "resolving self-contact" ? 1 : 0;
      return phase != "resolving self-contact";
    });
  EXPECT_TRUE(stopped.Report.Aborted);
  EXPECT_FALSE(stopped.Report.Converged);
  EXPECT_EQ(selfContactCalls, 1);
  EXPECT_LE(stopped.SelfContactSolves, whole.SelfContactSolves);
  EXPECT_LT(stopped.TotalIterations, whole.TotalIterations);
}

TEST(SelfContact, TheLineSearchNeverLetsTheRingPassThroughBetweenIterates)
{
  const RingPair bars;
  SpringBlender blender;
  blender.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  const SpringNetwork& network = blender.Network();
  const std::vector<Points>& shapes = blender.ShapeCoordinates();
  // From the bent shape straight to the rest lengths of weight 2 (no substeps), under the
  // barrier alone: iterate k is the result of a fresh solve stopped after k iterations.
  const double alpha = 2.0;
  const Eigen::VectorXd& r0 = blender.ShapeRestLengths()[0];
  const Eigen::VectorXd& r1 = blender.ShapeRestLengths()[1];
  const Eigen::VectorXd rest = ((1 - alpha) * r0 + alpha * r1).cwiseMax(0.05 * r0.cwiseMin(r1));
  const double dhat = 0.002 * BoundingBoxDiagonal(shapes[0].topRows(network.NumberOfSurfacePoints));
  const SelfContactBarrier barrier(
    network.SurfaceTriangles, shapes, dhat, network.Stiffness.maxCoeff() * r0.mean() / dhat);
  for (int k = 1; k <= 12; ++k)
  {
    EquilibriumSolver solver(network);
    Points x = shapes[1];
    EquilibriumOptions options;
    options.MaxIterations = k;
    solver.Solve(rest, x, options, {}, { &barrier });
    EXPECT_EQ(CountSelfIntersections(x, network.SurfaceTriangles), 0) << "iterate " << k;
    EXPECT_TRUE(std::isfinite(barrier.Energy(x, nullptr))) << "iterate " << k;
  }
  {
    EquilibriumSolver solver(network);
    Points x = shapes[1];
    EquilibriumOptions options;
    options.MaxIterations = 1000;
    const EquilibriumReport report = solver.Solve(rest, x, options, {}, { &barrier });
    EXPECT_TRUE(report.Converged) << report.Iterations << " iterations";
    EXPECT_EQ(CountSelfIntersections(x, network.SurfaceTriangles), 0);
  }
  // Without the barrier the same solve passes through itself.
  EquilibriumSolver solver(network);
  Points x = shapes[1];
  solver.Solve(rest, x);
  EXPECT_GT(CountSelfIntersections(x, network.SurfaceTriangles), 0);
}

TEST(SelfContact, WrongOptionsAreRefusedWithTheirFault)
{
  const RingPair bars;
  SpringBlender blender;
  blender.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  SelfContactOptions options;
  options.Distance = 0.0;
  try
  {
    blender.SetSelfContact(options);
    FAIL() << "a zero contact distance was taken";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("self-contact distance"), std::string::npos);
  }
  options.Distance = std::nan("");
  EXPECT_THROW(blender.SetSelfContact(options), Error);
  options.Distance = 0.002;
  options.Stiffness = -1.0;
  EXPECT_THROW(blender.SetSelfContact(options), Error);
  options.Stiffness = 1.0;
  options.ExcludedRings = 0;
  EXPECT_THROW(blender.SetSelfContact(options), Error);
  options.ExcludedRings = 2;
  options.ExcludedDistance = -1.0;
  EXPECT_THROW(blender.SetSelfContact(options), Error);
  options.ExcludedDistance = std::nan("");
  EXPECT_THROW(blender.SetSelfContact(options), Error);
  EXPECT_TRUE(blender.SelfContact().Enabled); // unchanged by the refused options
}

namespace
{
/// An open strip (nx by ny points, length 6, width 1) rolled about the y axis by `angle`
/// radians: an open surface, so the blender gives it a shell network.
springblend_test::Surface MakeRolledStrip(int nx, int ny, double angle)
{
  springblend_test::Surface strip;
  strip.Points.resize(nx * ny, 3);
  const double length = 6.0;
  for (int i = 0; i < nx; ++i)
  {
    const double s = length * (static_cast<double>(i) / (nx - 1) - 0.5);
    for (int j = 0; j < ny; ++j)
    {
      const double y = static_cast<double>(j) / (ny - 1);
      if (angle == 0.0)
      {
        strip.Points.row(i * ny + j) << s, y, 0.0;
      }
      else
      {
        const double radius = length / angle, phi = s / radius;
        strip.Points.row(i * ny + j) << radius * std::sin(phi), y, radius * (1.0 - std::cos(phi));
      }
    }
  }
  strip.Triangles.resize(2 * (nx - 1) * (ny - 1), 3);
  int t = 0;
  for (int i = 0; i + 1 < nx; ++i)
  {
    for (int j = 0; j + 1 < ny; ++j)
    {
      const int a = i * ny + j, b = (i + 1) * ny + j;
      strip.Triangles.row(t++) << a, b, b + 1;
      strip.Triangles.row(t++) << a, b + 1, a + 1;
    }
  }
  return strip;
}
} // namespace

TEST(SelfContact, TheShellOfAnOpenStripRolledShutDoesNotPassThroughItself)
{
  const springblend_test::Surface flat = MakeRolledStrip(49, 7, 0.0);
  const springblend_test::Surface rolled = MakeRolledStrip(49, 7, 1.5 * M_PI);
  SpringBlender free, held;
  const BuildReport report = free.Build({ flat.Points, rolled.Points }, flat.Triangles);
  ASSERT_TRUE(report.Shell);
  held.Build({ flat.Points, rolled.Points }, flat.Triangles);
  SelfContactOptions off;
  off.Enabled = false;
  free.SetSelfContact(off);
  for (double alpha : { 1.0, 1.6 })
  {
    const BlendResult a = free.Blend(AlphaWeights(alpha));
    const BlendResult b = held.Blend(AlphaWeights(alpha));
    ASSERT_TRUE(a.Report.Converged && b.Report.Converged) << alpha;
    EXPECT_EQ(CountSelfIntersections(b.Coordinates, flat.Triangles), 0) << alpha;
    if (alpha == 1.0)
    {
      EXPECT_EQ((a.Coordinates - b.Coordinates).cwiseAbs().maxCoeff(), 0.0);
    }
    else
    {
      EXPECT_GT(CountSelfIntersections(a.Coordinates, flat.Triangles), 0)
        << "the strip no longer rolls through itself";
      EXPECT_GT(b.SelfContactPairs, 0);
    }
  }
}

TEST(SelfContact, OffPatternBlocksAreInTheProductsAndNotInTheFactoredPart)
{
  const RingPair bars;
  SpringBlender blender;
  blender.Build({ bars.Straight.Points, bars.Bent.Points }, bars.Straight.Triangles);
  const BlendResult held = blender.Blend(AlphaWeights(1.6));
  ASSERT_GT(held.SelfContactPairs, 0);
  const SpringNetwork& network = blender.Network();
  const double dhat =
    0.002 * BoundingBoxDiagonal(bars.Straight.Points.topRows(network.NumberOfSurfacePoints));
  const SelfContactBarrier barrier(
    network.SurfaceTriangles, blender.ShapeCoordinates(), dhat, 1.0 / dhat);
  const Points& x = held.Coordinates;
  const DegreesOfFreedom dofs(network.NumberOfPoints, {});
  HessianAssembly springs(network, dofs), both(network, dofs);
  springs.Assemble(held.RestLengths, x, true, 0.0, {});
  both.Assemble(held.RestLengths, x, true, 0.0, { &barrier });
  EXPECT_TRUE(springs.OffPattern().empty());
  EXPECT_FALSE(both.OffPattern().empty()) << "a point and a triangle's corners: no spring";
  DenseSink dense(network.NumberOfPoints);
  barrier.AddHessian(x, true, dense);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(3 * network.NumberOfPoints, -1.0, 2.0);
  const Eigen::VectorXd expected = springs.Multiply(v) + dense.H * v;
  EXPECT_LT(
    (both.Multiply(v) - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
  // The factored part: everything but the off-pattern blocks, still positive semi-definite.
  const Eigen::MatrixXd lower = Eigen::MatrixXd(both.Lower());
  const Eigen::MatrixXd factored =
    lower + lower.transpose() - Eigen::MatrixXd(lower.diagonal().asDiagonal());
  Eigen::MatrixXd offPattern = Eigen::MatrixXd::Zero(v.size(), v.size());
  for (const HessianAssembly::OffPatternBlock& block : both.OffPattern())
  {
    offPattern.block<3, 3>(3 * block.Row, 3 * block.Col) += block.Block;
    offPattern.block<3, 3>(3 * block.Col, 3 * block.Row) += block.Block.transpose();
  }
  const Eigen::MatrixXd springsDense = Eigen::MatrixXd(springs.Lower());
  const Eigen::MatrixXd springsFull =
    springsDense + springsDense.transpose() - Eigen::MatrixXd(springsDense.diagonal().asDiagonal());
  EXPECT_LT((factored + offPattern - springsFull - dense.H).cwiseAbs().maxCoeff(),
    1e-9 * dense.H.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(factored - springsFull);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-9 * dense.H.norm());
}
