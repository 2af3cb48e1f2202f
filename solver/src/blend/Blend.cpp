// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/blend/Blend.h"

#include "springblend/Types.h"

#include <algorithm>
#include <string>

namespace springblend
{

BlendedRestLengths BlendRestLengths(const std::vector<Eigen::VectorXd>& shapeRestLengths,
  const std::vector<double>& weights, double minimumFraction)
{
  if (shapeRestLengths.size() != weights.size() || weights.empty())
  {
    throw Error("expected one weight per shape (" + std::to_string(shapeRestLengths.size()) +
      " shapes), got " + std::to_string(weights.size()));
  }
  BlendedRestLengths blend;
  const Eigen::Index count = shapeRestLengths[0].size();
  blend.RestLengths = Eigen::VectorXd::Zero(count);
  for (size_t k = 0; k < weights.size(); ++k)
  {
    blend.RestLengths += weights[k] * shapeRestLengths[k];
  }
  for (Eigen::Index s = 0; s < count; ++s)
  {
    double smallest = shapeRestLengths[0][s];
    for (const Eigen::VectorXd& r : shapeRestLengths)
    {
      smallest = std::min(smallest, r[s]);
    }
    const double floor = minimumFraction * smallest;
    if (blend.RestLengths[s] < floor)
    {
      blend.RestLengths[s] = floor;
      ++blend.Clamped;
    }
  }
  return blend;
}

Eigen::VectorXd BlendRestVolumes(const std::vector<Eigen::VectorXd>& shapeVolumes,
  const std::vector<double>& weights, double minimumFraction)
{
  BlendedRestLengths blend = BlendRestLengths(shapeVolumes, weights, minimumFraction);
  for (Eigen::Index t = 0; t < blend.RestLengths.size(); ++t)
  {
    bool valid = true;
    for (size_t k = 0; k < weights.size(); ++k)
    {
      valid = valid && shapeVolumes[k][t] > 0.0;
    }
    if (!valid)
    {
      blend.RestLengths[t] = 0.0;
    }
  }
  return blend.RestLengths;
}

std::vector<double> AlphaWeights(double alpha)
{
  return { 1.0 - alpha, alpha };
}

} // namespace springblend
