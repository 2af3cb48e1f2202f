// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: L-BFGS's two-loop recursion.
#include "QuasiNewton.h"

#include <vector>

namespace springblend
{

LimitedMemoryBfgs::LimitedMemoryBfgs(
  int pairs, std::function<Eigen::VectorXd(const Eigen::VectorXd&)> initial)
  : Pairs(pairs)
  , Initial(std::move(initial))
{
}

Eigen::VectorXd LimitedMemoryBfgs::Direction(const Eigen::VectorXd& g) const
{
  Eigen::VectorXd q = -g;
  std::vector<double> alpha(History.size());
  for (size_t i = History.size(); i-- > 0;)
  {
    alpha[i] = History[i].Rho * History[i].S.dot(q);
    q -= alpha[i] * History[i].Y;
  }
  Eigen::VectorXd r = Initial(q);
  for (size_t i = 0; i < History.size(); ++i)
  {
    const double beta = History[i].Rho * History[i].Y.dot(r);
    r += (alpha[i] - beta) * History[i].S;
  }
  return r;
}

void LimitedMemoryBfgs::Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y)
{
  const double sy = s.dot(y);
  if (!(sy > 1e-12 * s.norm() * y.norm()))
  {
    return; // not a curvature pair the update can keep positive definite
  }
  if (static_cast<int>(History.size()) == Pairs)
  {
    History.pop_front();
  }
  History.push_back({ s, y, 1.0 / sy });
}

} // namespace springblend
