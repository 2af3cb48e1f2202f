// SPDX-License-Identifier: BSD-3-Clause
#include "network/Neighbourhood.h"

#include "springblend/geometry/Geometry.h"

#include <algorithm>

namespace springblend
{

Neighbourhood::Neighbourhood(const SpringNetwork& network, const std::vector<bool>& fixed)
{
  std::vector<int> local(network.NumberOfPoints, -1);
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    if (!fixed[network.Ends(s, 0)] || !fixed[network.Ends(s, 1)])
    {
      this->Springs.push_back(s);
      local[network.Ends(s, 0)] = local[network.Ends(s, 1)] = 0;
    }
  }
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    const auto corners = network.Tets.row(t);
    if (!fixed[corners[0]] || !fixed[corners[1]] || !fixed[corners[2]] || !fixed[corners[3]])
    {
      this->Tets.push_back(t);
      for (int c = 0; c < 4; ++c)
      {
        local[corners[c]] = 0;
      }
    }
  }
  SpringNetwork& part = this->Network;
  for (int p = 0; p < network.NumberOfPoints; ++p)
  {
    if (local[p] == 0)
    {
      local[p] = static_cast<int>(this->NetworkPoints.size());
      this->NetworkPoints.push_back(p);
      this->Fixed.push_back(fixed[p]);
      part.NumberOfSurfacePoints += p < network.NumberOfSurfacePoints ? 1 : 0;
    }
  }
  part.NumberOfPoints = static_cast<int>(this->NetworkPoints.size());
  part.Ends.resize(static_cast<Eigen::Index>(this->Springs.size()), 2);
  part.Stiffness.resize(part.Ends.rows());
  part.Types.reserve(this->Springs.size());
  for (Eigen::Index i = 0; i < part.Ends.rows(); ++i)
  {
    const Eigen::Index s = this->Springs[static_cast<size_t>(i)];
    part.Ends(i, 0) = local[network.Ends(s, 0)];
    part.Ends(i, 1) = local[network.Ends(s, 1)];
    part.Types.push_back(network.Types[static_cast<size_t>(s)]);
    part.Stiffness[i] = network.Stiffness[s];
  }
  part.Tets.resize(static_cast<Eigen::Index>(this->Tets.size()), 4);
  for (Eigen::Index i = 0; i < part.Tets.rows(); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      part.Tets(i, c) = local[network.Tets(this->Tets[static_cast<size_t>(i)], c)];
    }
  }
}

Points Neighbourhood::PointsOf(const Points& points) const
{
  Points part(static_cast<Eigen::Index>(this->NetworkPoints.size()), 3);
  for (size_t i = 0; i < this->NetworkPoints.size(); ++i)
  {
    part.row(static_cast<Eigen::Index>(i)) = points.row(this->NetworkPoints[i]);
  }
  return part;
}

void Neighbourhood::ScatterFree(const Points& part, Points& points) const
{
  for (size_t i = 0; i < this->NetworkPoints.size(); ++i)
  {
    if (!this->Fixed[i])
    {
      points.row(this->NetworkPoints[i]) = part.row(static_cast<Eigen::Index>(i));
    }
  }
}

EquilibriumOptions Neighbourhood::OptionsFor(EquilibriumOptions options,
  const SpringNetwork& network, const Points& points, const Eigen::VectorXd& restLengths,
  const Points& partPoints, const Eigen::VectorXd& partRestLengths, double termStiffness) const
{
  if (this->Springs.empty())
  {
    return options;
  }
  const auto force = [termStiffness](const SpringNetwork& springs, const Eigen::VectorXd& rest)
  { return std::max(springs.Stiffness.maxCoeff(), termStiffness) * rest.mean(); };
  options.Tolerance *=
    BoundingBoxDiagonal(points) / std::max(BoundingBoxDiagonal(partPoints), 1e-300);
  options.GradientTolerance *=
    force(network, restLengths) / std::max(force(this->Network, partRestLengths), 1e-300);
  return options;
}

} // namespace springblend
