// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the spring Laplacian and its three-right-hand-side solves.
#include "linalg/SpringLaplacian.h"

#include <Eigen/SparseCore>

#include <vector>

namespace springblend
{

SpringLaplacian::SpringLaplacian(
  const SpringNetwork& network, const DegreesOfFreedom& dofs, double shift)
  : FreePoints(dofs.FreePoints)
{
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(3 * static_cast<size_t>(network.NumberOfSprings()) + dofs.FreePoints);
  for (int p = 0; p < dofs.FreePoints; ++p)
  {
    triplets.emplace_back(p, p, shift);
  }
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    const int a = dofs.FreeIndex[network.Ends(s, 0)];
    const int b = dofs.FreeIndex[network.Ends(s, 1)];
    const double k = network.Stiffness[s];
    if (a >= 0)
    {
      triplets.emplace_back(a, a, k);
    }
    if (b >= 0)
    {
      triplets.emplace_back(b, b, k);
    }
    if (a >= 0 && b >= 0)
    {
      triplets.emplace_back(std::max(a, b), std::min(a, b), -k);
    }
  }
  SparseCholesky::Matrix lower(dofs.FreePoints, dofs.FreePoints);
  lower.setFromTriplets(triplets.begin(), triplets.end());
  lower.makeCompressed();
  Factor.AnalyzePattern(lower);
  if (!Factor.Factorize(lower))
  {
    throw Error("the spring Laplacian is not positive definite (a free point without springs?)");
  }
}

Eigen::VectorXd SpringLaplacian::Solve(const Eigen::VectorXd& r) const
{
  // The three coordinates as the columns of one right-hand side: one pass over the factor for
  // all three (the factor's entries are read from memory once, not three times).
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  const Eigen::MatrixXd columns = Eigen::Map<const Rows>(r.data(), FreePoints, 3);
  Eigen::VectorXd z(r.size());
  Eigen::Map<Rows>(z.data(), FreePoints, 3) = Factor.Solve(columns);
  return z;
}

} // namespace springblend
