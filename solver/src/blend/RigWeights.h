// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: an animator's rig on top of the weights, one per shape: painted weight
// maps (a per-point scale of a target's weight) and in-between shapes (a target's shapes at
// positions 0 < p < 1 of its weight). docs/method.md, section 4.
//
// Per element (spring, tet or point) and target k, the effective weight is u = w_k m_k, m_k the
// element's scale (1 without a map); the element's value follows the piecewise-linear path
// source -> in-betweens -> target in u, as a change from the source, and the changes of the
// targets add up: v = v_0 + sum_k (path_k(u_k) - v_0). Without maps and in-betweens this is
// sum_k w_k v_k, and the plain blends (Blend.h) are used as they are.
#pragma once

#include "springblend/Types.h"
#include "springblend/blend/Blend.h"
#include "springblend/energy/SpringNetwork.h"
#include "springblend/network/Embedding.h"

#include <Eigen/Core>

#include <vector>

namespace springblend
{

/// One in-between shape of a target, embedded like a target.
struct EmbeddedInBetween
{
  double Position = 0.5;       ///< 0 < Position < 1 of its target's weight
  Points Coordinates;          ///< all network points
  Eigen::VectorXd RestLengths; ///< #S
  Eigen::VectorXd TetVolumes;  ///< #T
};

/// What a blend interpolates: per spring, per tet or per point.
enum class RigElement
{
  Springs,
  Tets,
  Points
};

/// An in-between's surface embedded in the network like a target (EmbedInterior for a
/// volumetric network), with its rest lengths and tet volumes; `inverted` gets the tets the
/// embedding left inverted. Throws Error on a surface of the wrong size or non-finite values.
EmbeddedInBetween EmbedInBetween(const SpringNetwork& network, const Points& source,
  double position, const Points& surface, const EmbeddingOptions& options, int& inverted);

class RigWeights
{
public:
  /// No maps and no in-betweens: the plain blend.
  void Clear(int targetCount);
  bool IsPlain() const;

  /// Per target (source excluded), NumberOfSurfacePoints scales, or an empty vector for a
  /// target without a map (scale 1). An interior point takes the scale of the surface point
  /// nearest to it in `source` (docs/method.md, section 4). Throws Error on wrong sizes or
  /// non-finite values. Returns whether anything changed.
  bool SetWeightMaps(
    const SpringNetwork& network, const Points& source, const std::vector<Eigen::VectorXd>& scales);
  /// The in-betweens of target `target` (1-based, as the shapes), sorted by position here.
  /// Throws Error for positions not strictly inside (0, 1) or twice the same.
  void SetInBetweens(int target, std::vector<EmbeddedInBetween> inBetweens);
  /// The coordinates of all in-betweens (for the inversion barrier).
  std::vector<Points> InBetweenCoordinates() const;
  const std::vector<Eigen::VectorXd>& WeightMaps() const { return this->PointScales; }

  /// The blended rest lengths, clamped like BlendRestLengths (over all shapes and in-betweens).
  BlendedRestLengths RestLengths(
    const std::vector<Eigen::VectorXd>& shapeRestLengths, const std::vector<double>& weights) const;
  /// The blended tet volumes V*_t, kept positive like BlendRestVolumes.
  Eigen::VectorXd RestVolumes(
    const std::vector<Eigen::VectorXd>& shapeVolumes, const std::vector<double>& weights) const;
  /// The linear blend of all network points (per-point weights).
  Points Linear(const std::vector<Points>& shapes, const std::vector<double>& weights) const;

private:
  template <class Matrix>
  Matrix PathBlend(const std::vector<Matrix>& shapes, const std::vector<double>& weights,
    RigElement element) const;

  std::vector<Eigen::VectorXd> PointScales;  ///< per target, all network points (or empty)
  std::vector<Eigen::VectorXd> SpringScales; ///< per target, the mean of the two ends
  std::vector<Eigen::VectorXd> TetScales;    ///< per target, the mean of the four corners
  std::vector<std::vector<EmbeddedInBetween>> InBetweens; ///< per target, by position
  std::vector<int> NearestSurfacePoint;                   ///< per interior point, once per network
};

} // namespace springblend
