// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the limited-memory BFGS direction (Nocedal's two-loop recursion) with a
// given initial inverse Hessian.
#pragma once

#include <Eigen/Core>

#include <deque>
#include <functional>

namespace springblend
{

class LimitedMemoryBfgs
{
public:
  /// Keeps at most `pairs` (s, y) pairs; `initial` applies the initial inverse Hessian H0.
  LimitedMemoryBfgs(int pairs, std::function<Eigen::VectorXd(const Eigen::VectorXd&)> initial);

  /// -H g: the quasi-Newton descent direction for gradient g.
  Eigen::VectorXd Direction(const Eigen::VectorXd& g) const;
  /// Adds the pair of a step s and its gradient change y (skipped unless s.y > 0).
  void Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y);
  void Clear() { this->History.clear(); }
  bool Empty() const { return this->History.empty(); }

private:
  struct Pair
  {
    Eigen::VectorXd S, Y;
    double Rho;
  };
  int Pairs;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> Initial;
  std::deque<Pair> History;
};

} // namespace springblend
