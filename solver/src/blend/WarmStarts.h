// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the solved blends that start later solves, and the predictor along a
// sweep.
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

#include <array>
#include <deque>
#include <functional>
#include <vector>

namespace springblend
{

/// The largest change of any weight (for two shapes: the change of Alpha).
double WeightDistance(const std::vector<double>& a, const std::vector<double>& b);

/// Where `w` lies on the segment from `a` to `b` (w = a + s (b - a), 0 < s < 1): s; else -1.
double SegmentParameter(
  const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& w);

/// The quadratic through values at parameters t0, t1 and t2, evaluated at s, as the weights of
/// the three values (Lagrange's basis at s).
std::array<double, 3> QuadraticWeights(double s, double t0, double t1, double t2);

/// The largest weight change solved in one go: farther blends are reached in substeps.
constexpr double MaxWarmStartGap = 0.25;

struct SolvedBlend
{
  std::vector<double> Weights;
  Points Coordinates; ///< all network points, aligned to their linear blend
};

/// The shapes themselves (weight 1 on one shape each), then up to 64 solved blends, oldest
/// first.
class WarmStarts
{
public:
  /// Forget the solved blends; keep the shapes as the first warm starts (those flagged in
  /// `usable`, when given: the self-contact solves start only from shapes that do not
  /// intersect themselves).
  void Seed(const std::vector<Points>& shapes, const std::vector<bool>& usable = {});
  bool Empty() const { return Solved.empty(); }
  /// The solved blend (or shape) nearest to `weights` (WeightDistance).
  const SolvedBlend& Nearest(const std::vector<double>& weights) const;
  /// The solved blends (or shapes) within `distance` of `weights`, nearest first, at most
  /// `count`.
  std::vector<const SolvedBlend*> Within(
    const std::vector<double>& weights, double distance, size_t count) const;
  /// The two solved blends (or shapes) nearest to each other, at most `span` apart, with
  /// `weights` on the segment between them (s of SegmentParameter in `s`); false if none.
  bool Bracket(const std::vector<double>& weights, double span, const SolvedBlend*& a,
    const SolvedBlend*& b, double& s) const;
  /// The solved blend (or shape) on the line through `a` and `b`, outside the segment between
  /// them and nearest to it, at most `span` from the nearer end; its parameter along the line
  /// (a at 0, b at 1) in `t`. Null if none.
  const SolvedBlend* NextOnLine(
    const SolvedBlend& a, const SolvedBlend& b, double span, double& t) const;
  /// Keep a solved blend (the oldest solved one goes when there are 64).
  void Add(const std::vector<double>& weights, const Points& coordinates);

  /// Predictor along a sweep: when `weights` continue the line through the last two solved
  /// blends, extrapolate their equilibria (linearly, and quadratically with a third one on
  /// the line); off that line (an animation whose channels do not move in proportion), the
  /// linear extrapolation across the steps to the last few solved blends that reach
  /// `weights`, and the quadratic one along the curve through the last three (by the lengths
  /// of their steps). `start` becomes the prediction of least `energy` where that is less than
  /// its own, whichever warm start `start` is.
  void Predict(const std::vector<double>& weights, Points& start,
    const std::function<double(const Points&)>& energy) const;

private:
  std::vector<Points> Extrapolations(const std::vector<double>& weights) const;
  std::vector<Points> AcrossRecentBlends(const std::vector<double>& weights) const;
  bool AlongRecentCurve(const std::vector<double>& weights, Points& predicted) const;

  size_t ShapeCount = 0;
  std::deque<SolvedBlend> Solved;
};

} // namespace springblend
