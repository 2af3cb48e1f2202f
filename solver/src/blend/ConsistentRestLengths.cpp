// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: rest lengths that carry the blended volumes and areas.
#include "blend/ConsistentRestLengths.h"

#include "springblend/geometry/Geometry.h" // SharedTetFaces, SharedTriangleEdges

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace springblend
{

namespace
{

/// The corner pairs of a tet's six edges.
constexpr int TetEdgeCorners[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

/// The volume of a tet whose six edges (in TetEdgeCorners' order) have `lengths`, by the
/// Cayley-Menger determinant in closed form (Piero della Francesca's: 144 V^2 = the sum over
/// the three pairs of opposite edges p, q of p^2 q^2 (the other four squared, less p^2 and q^2),
/// less the product of the squares of each face's three edges); 0 where no tet has them.
double VolumeFromLengths(const std::array<double, 6>& lengths)
{
  std::array<double, 6> d; // 01, 02, 03, 12, 13, 23, squared
  for (int e = 0; e < 6; ++e)
  {
    d[e] = lengths[e] * lengths[e];
  }
  const double all = d[0] + d[1] + d[2] + d[3] + d[4] + d[5];
  const double opposite = d[3] * d[2] * (all - 2.0 * (d[3] + d[2])) +
    d[4] * d[1] * (all - 2.0 * (d[4] + d[1])) + d[5] * d[0] * (all - 2.0 * (d[5] + d[0]));
  const double faces =
    d[3] * d[4] * d[5] + d[0] * d[1] * d[3] + d[0] * d[2] * d[4] + d[1] * d[2] * d[5];
  const double volume144 = opposite - faces;
  return volume144 > 0.0 ? std::sqrt(volume144 / 144.0) : 0.0;
}

/// The springs of each type by their end points: per point, the springs to points of larger
/// index, sorted by that point (a lookup searches one point's few springs, not all of them).
class SpringsByEnds
{
public:
  explicit SpringsByEnds(const SpringNetwork& network)
  {
    for (int type = 0; type < 2; ++type)
    {
      std::vector<int>& start = this->Start[type];
      std::vector<std::pair<int, int>>& ends = this->Ends[type];
      start.assign(static_cast<size_t>(network.NumberOfPoints) + 1, 0);
      for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
      {
        if (TypeIndex(network.Types[s]) == type)
        {
          ++start[std::min(network.Ends(s, 0), network.Ends(s, 1)) + 1];
        }
      }
      for (int p = 0; p < network.NumberOfPoints; ++p)
      {
        start[p + 1] += start[p];
      }
      ends.resize(static_cast<size_t>(start.back()));
      std::vector<int> next(start.begin(), start.end() - 1);
      for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
      {
        if (TypeIndex(network.Types[s]) == type)
        {
          const int a = network.Ends(s, 0), b = network.Ends(s, 1);
          ends[next[std::min(a, b)]++] = { std::max(a, b), static_cast<int>(s) };
        }
      }
      for (int p = 0; p < network.NumberOfPoints; ++p)
      {
        std::sort(ends.begin() + start[p], ends.begin() + start[p + 1]);
      }
    }
  }

  /// The spring of `type` between points a and b (the first by index if several), -1 if none.
  int Find(SpringType type, int a, int b) const
  {
    const int t = TypeIndex(type), low = std::min(a, b), high = std::max(a, b);
    const auto begin = this->Ends[t].begin() + this->Start[t][low];
    const auto end = this->Ends[t].begin() + this->Start[t][low + 1];
    const auto it = std::lower_bound(begin, end, std::make_pair(high, -1));
    return it != end && it->first == high ? it->second : -1;
  }

private:
  static int TypeIndex(SpringType type) { return type == SpringType::Structure ? 0 : 1; }
  std::vector<int> Start[2];
  std::vector<std::pair<int, int>> Ends[2]; ///< (the other end, the spring)
};

} // namespace

ConsistentRestLengths::ConsistentRestLengths(const SpringNetwork& network)
{
  const SpringsByEnds springs(network);
  const auto find = [&](SpringType type, int a, int b) { return springs.Find(type, a, b); };
  const Tetrahedra& tets = network.Tets;
  TetEdges.resize(tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    for (int e = 0; e < 6; ++e)
    {
      TetEdges[t][e] =
        find(SpringType::Structure, tets(t, TetEdgeCorners[e][0]), tets(t, TetEdgeCorners[e][1]));
    }
  }
  for (const SharedTetFace& face : SharedTetFaces(tets))
  {
    const int s = find(SpringType::Bending, tets(face.Tets[0], face.Opposite[0]),
      tets(face.Tets[1], face.Opposite[1]));
    if (s >= 0)
    {
      TetBending.push_back({ s, face.Tets[0], face.Tets[1] });
    }
  }
  const Triangles& triangles = network.SurfaceTriangles;
  TriangleEdges.resize(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      TriangleEdges[f][c] =
        find(SpringType::Structure, triangles(f, (c + 1) % 3), triangles(f, (c + 2) % 3));
    }
  }
  for (const SharedTriangleEdge& edge : SharedTriangleEdges(triangles))
  {
    const int s = find(SpringType::Bending, triangles(edge.Triangles[0], edge.Opposite[0]),
      triangles(edge.Triangles[1], edge.Opposite[1]));
    if (s >= 0)
    {
      TriangleBending.push_back({ s, edge.Triangles[0], edge.Triangles[1] });
    }
  }
}

void ConsistentRestLengths::Apply(
  const Eigen::VectorXd& volumes, const Eigen::VectorXd& areas, Eigen::VectorXd& restLengths) const
{
  const auto length = [&](int s) { return s >= 0 ? restLengths[s] : 0.0; };
  const double none = std::numeric_limits<double>::quiet_NaN();
  // The logarithm of each triangle's and each tet's factor (NaN: none), in parallel.
  const long triangles = areas.size() > 0 ? static_cast<long>(TriangleEdges.size()) : 0;
  std::vector<double> triangleFactors(triangles, none);
#pragma omp parallel for schedule(static)
  for (long f = 0; f < triangles; ++f)
  {
    const std::array<int, 3>& e = TriangleEdges[f];
    const double area = TriangleAreaFromLengths(length(e[0]), length(e[1]), length(e[2]));
    if (area > 0.0 && areas[f] > 0.0)
    {
      triangleFactors[f] = 0.5 * std::log(areas[f] / area);
    }
  }
  const long tets = volumes.size() > 0 ? static_cast<long>(TetEdges.size()) : 0;
  std::vector<double> tetFactors(tets, none);
#pragma omp parallel for schedule(static)
  for (long t = 0; t < tets; ++t)
  {
    std::array<double, 6> lengths;
    for (int k = 0; k < 6; ++k)
    {
      lengths[k] = length(TetEdges[t][k]);
    }
    const double volume =
      *std::min_element(lengths.begin(), lengths.end()) > 0.0 ? VolumeFromLengths(lengths) : 0.0;
    if (volume > 0.0 && volumes[t] > 0.0)
    {
      tetFactors[t] = std::log(volumes[t] / volume) / 3.0;
    }
  }
  // Per spring the sums of those logarithms and their counts: the triangles' (a surface edge
  // and the bending spring across it take theirs), then the tets'.
  const Eigen::Index count = restLengths.size();
  Eigen::VectorXd surfaceLog = Eigen::VectorXd::Zero(count), surfaceUses = surfaceLog;
  Eigen::VectorXd tetLog = surfaceLog, tetUses = surfaceLog;
  const auto add = [](Eigen::VectorXd& logs, Eigen::VectorXd& uses, int s, double factor)
  {
    if (s >= 0 && !std::isnan(factor))
    {
      logs[s] += factor;
      uses[s] += 1.0;
    }
  };
  if (triangles > 0)
  {
    for (long f = 0; f < triangles; ++f)
    {
      for (int s : TriangleEdges[f])
      {
        add(surfaceLog, surfaceUses, s, triangleFactors[f]);
      }
    }
    for (const std::array<int, 3>& bending : TriangleBending)
    {
      add(surfaceLog, surfaceUses, bending[0],
        0.5 * (triangleFactors[bending[1]] + triangleFactors[bending[2]]));
    }
  }
  if (tets > 0)
  {
    for (long t = 0; t < tets; ++t)
    {
      for (int s : TetEdges[t])
      {
        add(tetLog, tetUses, s, tetFactors[t]);
      }
    }
    for (const std::array<int, 3>& bending : TetBending)
    {
      add(tetLog, tetUses, bending[0], 0.5 * (tetFactors[bending[1]] + tetFactors[bending[2]]));
    }
  }
  for (Eigen::Index s = 0; s < count; ++s)
  {
    if (surfaceUses[s] > 0.0)
    {
      restLengths[s] *= std::exp(surfaceLog[s] / surfaceUses[s]);
    }
    else if (tetUses[s] > 0.0)
    {
      restLengths[s] *= std::exp(tetLog[s] / tetUses[s]);
    }
  }
}

} // namespace springblend
