// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: warm starts and the secant / quadratic predictor.
#include "blend/WarmStarts.h"

#include "springblend/geometry/Geometry.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace springblend
{

namespace
{

/// Solved blends kept as starting points besides the shapes: the oldest go beyond this (a long
/// sweep's memory stays bounded; the nearest blends are the recent ones).
constexpr size_t MaxSolvedBlends = 64;

/// How far the predictor across the recent blends extrapolates: the sum of its coefficients'
/// magnitudes, in units of their steps (the line's predictor goes up to 2 steps beyond; two
/// nearly parallel steps of a curved path need about 4, a quadratic extrapolation's).
constexpr double MaxAcrossSteps = 6.0;
/// The largest part of the weights' change the recent steps may miss (the predictor then
/// extrapolates the part they reach): on the 16-frame finger animation, whose variation channel
/// moves along a parabola, the third frame's step misses 3 % of its change and takes 5
/// iterations from the prediction instead of 15 from the last blend.
constexpr double MaxAcrossMiss = 0.25;

/// The line w = last + t (last - before) through two solved blends' weights.
struct WeightLine
{
  const std::vector<double>& Last;
  const std::vector<double>& Before;

  double SquaredLength() const
  {
    double dd = 0.0;
    for (size_t k = 0; k < Last.size(); ++k)
    {
      dd += (Last[k] - Before[k]) * (Last[k] - Before[k]);
    }
    return dd;
  }

  /// The parameter t of `w` along the line, and in `offLine` how far `w` is off it.
  double Along(const std::vector<double>& w, double& offLine) const
  {
    double t = 0.0;
    for (size_t k = 0; k < w.size(); ++k)
    {
      t += (Last[k] - Before[k]) * (w[k] - Last[k]);
    }
    t /= SquaredLength();
    offLine = 0.0;
    for (size_t k = 0; k < w.size(); ++k)
    {
      offLine = std::max(offLine, std::abs(w[k] - Last[k] - t * (Last[k] - Before[k])));
    }
    return t;
  }
};

/// `earlier` rigidly aligned to `last`: both are aligned to their own linear blends, and an
/// extrapolation through them would otherwise stretch a rotation.
Points AlignedTo(const Points& earlier, const Points& last)
{
  Points aligned = earlier;
  FitRigidTransform(aligned, last, aligned.rows()).Apply(aligned);
  return aligned;
}

} // namespace

double WeightDistance(const std::vector<double>& a, const std::vector<double>& b)
{
  double largest = 0.0;
  for (size_t k = 0; k < a.size(); ++k)
  {
    largest = std::max(largest, std::abs(a[k] - b[k]));
  }
  return largest;
}

std::array<double, 3> QuadraticWeights(double s, double t0, double t1, double t2)
{
  return { (s - t1) * (s - t2) / ((t0 - t1) * (t0 - t2)),
    (s - t0) * (s - t2) / ((t1 - t0) * (t1 - t2)), (s - t0) * (s - t1) / ((t2 - t0) * (t2 - t1)) };
}

double SegmentParameter(
  const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& w)
{
  const WeightLine line{ b, a }; // t = 0 at b, -1 at a
  if (!(line.SquaredLength() > 0.0))
  {
    return -1.0;
  }
  double offLine = 0.0;
  const double s = 1.0 + line.Along(w, offLine);
  return offLine <= 1e-9 && s > 0.0 && s < 1.0 ? s : -1.0;
}

void WarmStarts::Seed(const std::vector<Points>& shapes, const std::vector<bool>& usable)
{
  Solved.clear();
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    if (usable.empty() || usable[k])
    {
      std::vector<double> unit(shapes.size(), 0.0);
      unit[k] = 1.0;
      Solved.push_back({ unit, shapes[k] });
    }
  }
  ShapeCount = Solved.size();
}

const SolvedBlend& WarmStarts::Nearest(const std::vector<double>& weights) const
{
  return *std::min_element(Solved.begin(), Solved.end(),
    [&](const SolvedBlend& a, const SolvedBlend& b)
    { return WeightDistance(a.Weights, weights) < WeightDistance(b.Weights, weights); });
}

std::vector<const SolvedBlend*> WarmStarts::Within(
  const std::vector<double>& weights, double distance, size_t count) const
{
  std::vector<std::pair<double, const SolvedBlend*>> near;
  for (const SolvedBlend& blend : Solved)
  {
    const double d = WeightDistance(blend.Weights, weights);
    if (d <= distance)
    {
      near.push_back({ d, &blend });
    }
  }
  // Stable: of blends equally near, the one kept first (a shape before a solved blend).
  std::stable_sort(
    near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const SolvedBlend*> nearest;
  for (size_t k = 0; k < near.size() && k < count; ++k)
  {
    nearest.push_back(near[k].second);
  }
  return nearest;
}

bool WarmStarts::Bracket(const std::vector<double>& weights, double span, const SolvedBlend*& a,
  const SolvedBlend*& b, double& s) const
{
  double tightest = span;
  bool found = false;
  for (size_t i = 0; i < Solved.size(); ++i)
  {
    for (size_t j = i + 1; j < Solved.size(); ++j)
    {
      const double d = WeightDistance(Solved[i].Weights, Solved[j].Weights);
      if (d > tightest)
      {
        continue;
      }
      const double t = SegmentParameter(Solved[i].Weights, Solved[j].Weights, weights);
      if (t > 0.0 && (!found || d < tightest))
      {
        found = true;
        tightest = d;
        a = &Solved[i];
        b = &Solved[j];
        s = t;
      }
    }
  }
  return found;
}

const SolvedBlend* WarmStarts::NextOnLine(
  const SolvedBlend& a, const SolvedBlend& b, double span, double& t) const
{
  const WeightLine line{ b.Weights, a.Weights }; // 0 at b, -1 at a
  const double length = WeightDistance(a.Weights, b.Weights);
  const SolvedBlend* next = nullptr;
  double nearest = span;
  for (const SolvedBlend& c : Solved)
  {
    double offLine = 0.0;
    const double along = 1.0 + line.Along(c.Weights, offLine);
    const double beyond = along < 0.0 ? -along * length : (along - 1.0) * length;
    if (offLine <= 1e-9 && (along < -1e-9 || along > 1.0 + 1e-9) && beyond <= nearest)
    {
      nearest = beyond;
      next = &c;
      t = along;
    }
  }
  return next;
}

void WarmStarts::Add(const std::vector<double>& weights, const Points& coordinates)
{
  if (Solved.size() >= ShapeCount + MaxSolvedBlends)
  {
    Solved.erase(Solved.begin() + static_cast<long>(ShapeCount));
  }
  Solved.push_back({ weights, coordinates });
}

std::vector<Points> WarmStarts::Extrapolations(const std::vector<double>& weights) const
{
  const SolvedBlend& last = Solved.back();
  const SolvedBlend& before = Solved[Solved.size() - 2];
  const WeightLine line{ last.Weights, before.Weights };
  double offLine = 0.0;
  const double s = line.SquaredLength() > 0.0 ? line.Along(weights, offLine) : 0.0;
  if (offLine > 1e-9)
  {
    return AcrossRecentBlends(weights);
  }
  if (!(s > 0.0 && s <= 2.0))
  {
    return {};
  }
  const Points previous = AlignedTo(before.Coordinates, last.Coordinates);
  std::vector<Points> candidates;
  candidates.push_back(last.Coordinates + s * (last.Coordinates - previous));
  // With a third solved blend on the same line: quadratic extrapolation (Lagrange through the
  // three, at parameters t0, -1, 0 in units of the last step).
  if (Solved.size() >= ShapeCount + 3)
  {
    const SolvedBlend& first = Solved[Solved.size() - 3];
    double off = 0.0;
    const double t0 = line.Along(first.Weights, off);
    if (off <= 1e-9 && t0 < -1.0 - 1e-9 && t0 >= -4.0)
    {
      const Points earliest = AlignedTo(first.Coordinates, last.Coordinates);
      const std::array<double, 3> l = QuadraticWeights(s, t0, -1.0, 0.0);
      candidates.push_back(l[0] * earliest + l[1] * previous + l[2] * last.Coordinates);
    }
  }
  return candidates;
}

std::vector<Points> WarmStarts::AcrossRecentBlends(const std::vector<double>& weights) const
{
  // w - w_last as a combination of the steps from the last solved blend to the ones before
  // it, the fewest that reach it (one fewer than the weights: they sum to 1).
  const SolvedBlend& last = Solved.back();
  const size_t solved = Solved.size() - ShapeCount;
  const size_t used = std::min(solved - 1, weights.size() - 1);
  const Eigen::Index k = static_cast<Eigen::Index>(weights.size());
  Eigen::MatrixXd steps(k, static_cast<Eigen::Index>(used));
  Eigen::VectorXd wanted(k);
  for (Eigen::Index i = 0; i < k; ++i)
  {
    wanted(i) = weights[i] - last.Weights[i];
    for (size_t j = 0; j < used; ++j)
    {
      steps(i, static_cast<Eigen::Index>(j)) =
        Solved[Solved.size() - 2 - j].Weights[i] - last.Weights[i];
    }
  }
  // The least-squares combination: where the steps do not span the change (the second blend
  // of a curved path has one step behind it), the part of it they reach.
  std::vector<Points> candidates;
  Points predicted;
  if (AlongRecentCurve(weights, predicted))
  {
    candidates.push_back(std::move(predicted));
  }
  const Eigen::VectorXd c = steps.completeOrthogonalDecomposition().solve(wanted);
  if (!c.allFinite() ||
    (steps * c - wanted).lpNorm<Eigen::Infinity>() >
      MaxAcrossMiss * wanted.lpNorm<Eigen::Infinity>() ||
    c.lpNorm<1>() > MaxAcrossSteps)
  {
    return candidates; // far off the recent blends' span, or too far beyond them
  }
  predicted = last.Coordinates;
  for (size_t j = 0; j < used; ++j)
  {
    predicted += c(static_cast<Eigen::Index>(j)) *
      (AlignedTo(Solved[Solved.size() - 2 - j].Coordinates, last.Coordinates) - last.Coordinates);
  }
  candidates.push_back(std::move(predicted));
  return candidates;
}

bool WarmStarts::AlongRecentCurve(const std::vector<double>& weights, Points& predicted) const
{
  // The last three solved blends as points of a curve in the weights, parametrized by the
  // lengths of its steps (0 at the last); `weights` at the length of its own step beyond it,
  // where that step goes on ahead and the curve passes near `weights` there. Steps of a curved
  // path that are nearly parallel make the combination across them (AcrossRecentBlends)
  // large, beyond MaxAcrossSteps: the curve's coefficients stay those of a quadratic
  // extrapolation (-3, 1 for equal steps).
  if (Solved.size() < ShapeCount + 3)
  {
    return false;
  }
  const SolvedBlend& last = Solved.back();
  const SolvedBlend& before = Solved[Solved.size() - 2];
  const SolvedBlend& first = Solved[Solved.size() - 3];
  const WeightLine line{ last.Weights, before.Weights };
  const double back = std::sqrt(line.SquaredLength());
  const double earlier =
    back + std::sqrt(WeightLine{ before.Weights, first.Weights }.SquaredLength());
  const double s = std::sqrt(WeightLine{ weights, last.Weights }.SquaredLength());
  double offLine = 0.0;
  if (!(back > 0.0 && earlier > back && s > 0.0 && line.Along(weights, offLine) > 0.0))
  {
    return false;
  }
  const std::array<double, 3> l = QuadraticWeights(s, -earlier, -back, 0.0);
  double miss = 0.0;
  for (size_t k = 0; k < weights.size(); ++k)
  {
    const double on = l[0] * first.Weights[k] + l[1] * before.Weights[k] + l[2] * last.Weights[k];
    miss = std::max(miss, std::abs(on - weights[k]));
  }
  if (miss > MaxAcrossMiss * WeightDistance(weights, last.Weights) ||
    std::abs(l[0]) + std::abs(l[1]) > MaxAcrossSteps)
  {
    return false;
  }
  predicted = l[0] * AlignedTo(first.Coordinates, last.Coordinates) +
    l[1] * AlignedTo(before.Coordinates, last.Coordinates) + l[2] * last.Coordinates;
  return true;
}

void WarmStarts::Predict(const std::vector<double>& weights, Points& start,
  const std::function<double(const Points&)>& energyAt) const
{
  if (Solved.size() < ShapeCount + 2)
  {
    return; // fewer than two solved blends
  }
  std::vector<Points> candidates = Extrapolations(weights);
  if (candidates.empty())
  {
    return; // off every line and out of reach of the recent blends: nothing to compare
  }
  double best = energyAt(start);
  for (Points& candidate : candidates)
  {
    const double energy = energyAt(candidate);
    if (energy < best)
    {
      best = energy;
      start = std::move(candidate);
    }
  }
}

} // namespace springblend
