// SPDX-License-Identifier: BSD-3-Clause
// springblend_selfcontact_bench: what self-contact costs (issue 18). Prints, per shape pair
// given: a warm sweep of Alpha over [0, 1] with self-contact off and on (median step, the
// largest difference of the results), cold blends extrapolated to the given weights (triangle
// pairs that intersect, time and Newton iterations, off and on), and how the check of a free
// blend and the barrier's energy grow with the surface (icospheres). The free blends use the
// filter's default method (L-BFGS on the kept factor; --newton: truncated Newton); the
// barrier solves are always Newton's. Asserts nothing.
#include "TestShapes.h"

#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/energy/SelfContact.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace springblend;

namespace
{

/// The free blends' method: the filter's default (L-BFGS on the kept factor) unless --newton.
EquilibriumOptions Options;

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

std::unique_ptr<SpringBlender> MakeBlender(
  const springblend_test::Surface& a, const springblend_test::Surface& b, bool selfContact)
{
  auto blender = std::make_unique<SpringBlender>();
  blender->Build({ a.Points, b.Points }, a.Triangles);
  SelfContactOptions options;
  options.Enabled = selfContact;
  blender->SetSelfContact(options);
  return blender;
}

void Sweep(const springblend_test::Surface& a, const springblend_test::Surface& b, int steps,
  int repetitions)
{
  const double diagonal = BoundingBoxDiagonal(a.Points);
  std::vector<double> times[2];
  double largestDifference = 0.0;
  int pairs = 0;
  for (int repetition = 0; repetition < repetitions; ++repetition)
  {
    const auto off = MakeBlender(a, b, false);
    const auto on = MakeBlender(a, b, true);
    for (int step = 1; step <= steps; ++step)
    {
      const std::vector<double> weights = AlphaWeights(static_cast<double>(step) / steps);
      double start = Now();
      const BlendResult x = off->Blend(weights, Options);
      times[0].push_back(Now() - start);
      start = Now();
      const BlendResult y = on->Blend(weights, Options);
      times[1].push_back(Now() - start);
      largestDifference = std::max(
        largestDifference, (x.Coordinates - y.Coordinates).rowwise().norm().maxCoeff() / diagonal);
      pairs = std::max(pairs, y.SelfContactPairs);
    }
  }
  std::printf("  sweep 0..1 in %d steps (%d repetitions): median step %.1f ms off, %.1f ms on "
              "(%+.1f %%); largest difference %.2g of the diagonal; self-contact pairs %d\n",
    steps, repetitions, 1e3 * Median(times[0]), 1e3 * Median(times[1]),
    100.0 * (Median(times[1]) / Median(times[0]) - 1.0), largestDifference, pairs);
}

void Extrapolate(
  const springblend_test::Surface& a, const springblend_test::Surface& b, double alpha)
{
  for (bool selfContact : { false, true })
  {
    const auto blender = MakeBlender(a, b, selfContact);
    const double start = Now();
    const BlendResult result = blender->Blend(AlphaWeights(alpha), Options);
    const double seconds = Now() - start;
    std::printf("  alpha %.2f self-contact %-3s: %3d intersecting triangle pairs, %2d pairs "
                "held, %d barrier solves, %3d iterations, converged %d, %.2f s\n",
      alpha, selfContact ? "on" : "off", result.SelfIntersections, result.SelfContactPairs,
      result.SelfContactSolves, result.TotalIterations, result.Report.Converged ? 1 : 0, seconds);
  }
}

void Scaling()
{
  std::printf("cost of the check and of the barrier energy against the surface (icospheres, "
              "dhat = 0.002 diagonal; ms, and ns per triangle):\n");
  for (int subdivisions = 3; subdivisions <= 6; ++subdivisions)
  {
    const springblend_test::Surface sphere = springblend_test::MakeSphere(subdivisions);
    const double dhat = 0.002 * BoundingBoxDiagonal(sphere.Points);
    double start = Now();
    const SelfContactBarrier barrier(sphere.Triangles, { sphere.Points }, dhat, 1.0);
    const double build = Now() - start;
    const Points x = springblend_test::Perturbed(sphere.Points, 1e-3, 7);
    const int repetitions = 5;
    // Each evaluation a dhat further along x: the barrier searches its pairs anew every time
    // (it keeps them only while no point has moved dhat / 2).
    auto shifted = [&](double by)
    {
      Points y = x;
      y.col(0).array() += by;
      return y;
    };
    std::vector<Points> far, near;
    for (int r = 0; r < repetitions; ++r)
    {
      far.push_back(shifted((r + 1) * dhat));
      near.push_back(shifted(1e-3 * dhat * r));
    }
    start = Now();
    size_t active = 0;
    for (int r = 0; r < repetitions; ++r)
    {
      active = barrier.ActivePairs(far[r]).size();
    }
    const double check = (Now() - start) / repetitions;
    start = Now();
    int crossing = 0;
    for (int r = 0; r < repetitions; ++r)
    {
      crossing = CountSelfIntersections(x, sphere.Triangles);
    }
    const double count = (Now() - start) / repetitions;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(x.size());
    start = Now();
    for (int r = 0; r < repetitions; ++r)
    {
      barrier.Energy(far[r], &gradient);
    }
    const double energy = (Now() - start) / repetitions;
    barrier.Energy(near[0], &gradient);
    start = Now();
    for (int r = 0; r < repetitions; ++r)
    {
      barrier.Energy(near[r], &gradient);
    }
    const double kept = (Now() - start) / repetitions;
    const double f = static_cast<double>(sphere.Triangles.rows());
    std::printf("  %6ld triangles: barrier set-up %7.1f ms; pairs in reach %6.2f ms (%3.0f ns); "
                "intersection count %6.2f ms (%3.0f ns); energy and gradient %6.2f ms (%3.0f ns), "
                "from the kept pairs %6.3f ms; %zu pairs, %d crossings\n",
      static_cast<long>(sphere.Triangles.rows()), 1e3 * build, 1e3 * check, 1e9 * check / f,
      1e3 * count, 1e9 * count / f, 1e3 * energy, 1e9 * energy / f, 1e3 * kept, active, crossing);
  }
}

} // namespace

int main(int argc, char** argv)
{
  int steps = 8, repetitions = 3;
  std::vector<double> extrapolations;
  std::vector<std::string> files;
  Options.Method = EquilibriumMethod::FactoredQuasiNewton;
  Options.MaxIterations = 1000;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--newton")
    {
      Options.Method = EquilibriumMethod::TruncatedNewton;
    }
    else if (arg == "--steps" && i + 1 < argc)
    {
      steps = std::atoi(argv[++i]);
    }
    else if (arg == "--repetitions" && i + 1 < argc)
    {
      repetitions = std::atoi(argv[++i]);
    }
    else if (arg == "--extrapolate" && i + 1 < argc)
    {
      extrapolations.push_back(std::atof(argv[++i]));
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.size() % 2 != 0)
  {
    std::fprintf(stderr,
      "usage: springblend_selfcontact_bench [--newton] [--steps N] [--repetitions R] "
      "[--extrapolate ALPHA]... SOURCE.ply TARGET.ply [SOURCE TARGET]...\n");
    return 1;
  }
  for (size_t p = 0; p < files.size(); p += 2)
  {
    const springblend_test::Surface a = springblend_test::ReadAsciiPly(files[p]);
    const springblend_test::Surface b = springblend_test::ReadAsciiPly(files[p + 1]);
    std::printf("%s -> %s (%ld points, %ld triangles)\n", files[p].c_str(), files[p + 1].c_str(),
      static_cast<long>(a.Points.rows()), static_cast<long>(a.Triangles.rows()));
    Sweep(a, b, steps, repetitions);
    for (double alpha : extrapolations)
    {
      Extrapolate(a, b, alpha);
    }
  }
  Scaling();
  return 0;
}
