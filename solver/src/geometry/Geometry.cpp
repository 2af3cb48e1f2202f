// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/geometry/Geometry.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace springblend
{

double BoundingBoxDiagonal(const Points& points)
{
  if (points.rows() == 0)
  {
    return 0.0;
  }
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

namespace
{

/// The N corners of cell `i` of `cells` (#cells by N point ids) as the columns of a matrix.
template <int N, typename Cells>
Eigen::Matrix<double, 3, N> Corners(const Points& points, const Cells& cells, Eigen::Index i)
{
  Eigen::Matrix<double, 3, N> corners;
  for (int c = 0; c < N; ++c)
  {
    corners.col(c) = points.row(cells(i, c)).transpose();
  }
  return corners;
}

} // namespace

double SignedVolume(const Points& points, const Triangles& triangles)
{
  double volume = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const Eigen::Matrix3d v = Corners<3>(points, triangles, f);
    volume += v.col(0).dot(v.col(1).cross(v.col(2)));
  }
  return volume / 6.0;
}

Eigen::VectorXd TriangleAreas(const Points& points, const Triangles& triangles)
{
  Eigen::VectorXd areas(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const Eigen::Matrix3d v = Corners<3>(points, triangles, f);
    areas[f] = 0.5 * (v.col(1) - v.col(0)).cross(v.col(2) - v.col(0)).norm();
  }
  return areas;
}

double SurfaceArea(const Points& points, const Triangles& triangles)
{
  return TriangleAreas(points, triangles).sum();
}

Eigen::VectorXd TetrahedronVolumes(const Points& points, const Tetrahedra& tets)
{
  Eigen::VectorXd volumes(tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    const Eigen::Matrix<double, 3, 4> v = Corners<4>(points, tets, t);
    volumes[t] = (v.col(1) - v.col(0)).dot((v.col(2) - v.col(0)).cross(v.col(3) - v.col(0))) / 6.0;
  }
  return volumes;
}

std::vector<bool> InvertedTetrahedra(
  const Eigen::VectorXd& volumes, const Eigen::VectorXd& reference)
{
  std::vector<bool> inverted(volumes.size());
  for (Eigen::Index t = 0; t < volumes.size(); ++t)
  {
    inverted[t] = volumes[t] * reference[t] <= 0.0;
  }
  return inverted;
}

int CountInvertedTetrahedra(const Eigen::VectorXd& volumes, const Eigen::VectorXd& reference)
{
  const std::vector<bool> inverted = InvertedTetrahedra(volumes, reference);
  return static_cast<int>(std::count(inverted.begin(), inverted.end(), true));
}

Eigen::VectorXd TetrahedronVolumeErrors(
  const Eigen::VectorXd& volumes, const Eigen::VectorXd& restVolumes)
{
  return (volumes.array() / restVolumes.array() - 1.0).matrix();
}

Eigen::VectorXd SpringStrains(const Eigen::VectorXd& lengths, const Eigen::VectorXd& restLengths)
{
  return ((lengths - restLengths).array() / restLengths.array()).matrix();
}

Eigen::VectorXd LargestAbsoluteAtPoints(
  const Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>& edges,
  const Eigen::VectorXd& values, Eigen::Index pointCount)
{
  Eigen::VectorXd largest = Eigen::VectorXd::Zero(pointCount);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
  {
    for (int end = 0; end < 2; ++end)
    {
      largest[edges(e, end)] = std::max(largest[edges(e, end)], std::abs(values[e]));
    }
  }
  return largest;
}

Eigen::VectorXd WeightedSum(
  const std::vector<Eigen::VectorXd>& values, const std::vector<double>& w)
{
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(values.empty() ? 0 : values[0].size());
  for (size_t k = 0; k < values.size(); ++k)
  {
    sum += w[k] * values[k];
  }
  return sum;
}

Points LinearBlend(const std::vector<const Points*>& shapes, const std::vector<double>& weights)
{
  Points blend = Points::Zero(shapes.empty() ? 0 : shapes[0]->rows(), 3);
  for (size_t k = 0; k < shapes.size(); ++k)
  {
    blend += weights[k] * (*shapes[k]);
  }
  return blend;
}

Eigen::VectorXd TriangleAreaDistortion(const Points& surface, const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights)
{
  std::vector<Eigen::VectorXd> referenceAreas;
  for (const Points* reference : references)
  {
    referenceAreas.push_back(TriangleAreas(*reference, triangles));
  }
  const Eigen::VectorXd target = WeightedSum(referenceAreas, weights);
  const Eigen::VectorXd areas = TriangleAreas(surface, triangles);
  Eigen::VectorXd distortion(areas.size());
  for (Eigen::Index f = 0; f < areas.size(); ++f)
  {
    // Extrapolating weights can make a reference area zero or negative: no distortion then.
    distortion[f] = target[f] > 0.0 ? std::abs(areas[f] / target[f] - 1.0)
                                    : std::numeric_limits<double>::quiet_NaN();
  }
  return distortion;
}

void FiniteMeanAndMax(const Eigen::VectorXd& values, double& mean, double& max, int& leftOut)
{
  double sum = 0.0;
  int count = 0;
  mean = max = 0.0;
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    if (std::isfinite(values[i]))
    {
      sum += values[i];
      max = count == 0 ? values[i] : std::max(max, values[i]);
      ++count;
    }
  }
  mean = count > 0 ? sum / count : 0.0;
  leftOut = static_cast<int>(values.size()) - count;
}

Eigen::VectorXd InterpolatedLengthAreaDistortion(const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights)
{
  const Eigen::Index count = triangles.rows();
  Eigen::MatrixXd lengths = Eigen::MatrixXd::Zero(count, 3);
  Eigen::VectorXd target = Eigen::VectorXd::Zero(count);
  for (size_t k = 0; k < references.size(); ++k)
  {
    const Points& x = *references[k];
    target += weights[k] * TriangleAreas(x, triangles);
    for (Eigen::Index f = 0; f < count; ++f)
    {
      for (int e = 0; e < 3; ++e)
      {
        lengths(f, e) +=
          weights[k] * (x.row(triangles(f, (e + 1) % 3)) - x.row(triangles(f, e))).norm();
      }
    }
  }
  Eigen::VectorXd distortion(count);
  for (Eigen::Index f = 0; f < count; ++f)
  {
    const double area = TriangleAreaFromLengths(lengths(f, 0), lengths(f, 1), lengths(f, 2));
    distortion[f] =
      target[f] > 0.0 ? std::abs(area / target[f] - 1.0) : std::numeric_limits<double>::quiet_NaN();
  }
  return distortion;
}

DistortionMetrics ComputeDistortion(const Points& surface, const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights)
{
  DistortionMetrics metrics;
  double targetVolume = 0.0;
  double targetArea = 0.0;
  for (size_t k = 0; k < references.size(); ++k)
  {
    targetVolume += weights[k] * SignedVolume(*references[k], triangles);
    targetArea += weights[k] * SurfaceArea(*references[k], triangles);
  }
  metrics.VolumeError = SignedVolume(surface, triangles) / targetVolume - 1.0;
  metrics.AreaError = SurfaceArea(surface, triangles) / targetArea - 1.0;
  FiniteMeanAndMax(TriangleAreaDistortion(surface, triangles, references, weights),
    metrics.TriangleAreaDistortionMean, metrics.TriangleAreaDistortionMax,
    metrics.TrianglesLeftOut);
  return metrics;
}

std::vector<SharedTetFace> SharedTetFaces(const Tetrahedra& tets)
{
  // The faces by their smallest corner (a counting sort: no comparison sort of all 4 #tets of
  // them), then each corner's few faces by the other two.
  struct FaceUse
  {
    std::array<int, 2> Others; // the two larger corners, sorted
    int Tet;
    int Opposite;
  };
  if (tets.size() == 0)
  {
    return {};
  }
  if (tets.minCoeff() < 0)
  {
    throw Error("a tetrahedron names point " + std::to_string(tets.minCoeff()));
  }
  const int points = tets.maxCoeff() + 1; // (a valid index is below the int point count)
  std::vector<int> first(static_cast<size_t>(points) + 1, 0);
  const auto sortedFace = [&](Eigen::Index t, int a)
  {
    std::array<int, 3> corners;
    for (int b = 0, c = 0; b < 4; ++b)
    {
      if (b != a)
      {
        corners[c++] = tets(t, b);
      }
    }
    std::sort(corners.begin(), corners.end());
    return corners;
  };
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    for (int a = 0; a < 4; ++a)
    {
      ++first[sortedFace(t, a)[0] + 1];
    }
  }
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<FaceUse> faces(first.back());
  std::vector<int> filled(first.begin(), first.end() - 1);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    for (int a = 0; a < 4; ++a)
    {
      const std::array<int, 3> corners = sortedFace(t, a);
      faces[filled[corners[0]]++] = { { corners[1], corners[2] }, static_cast<int>(t), a };
    }
  }
  std::vector<SharedTetFace> shared;
  shared.reserve(faces.size() / 2);
  for (int p = 0; p < points; ++p)
  {
    const auto begin = faces.begin() + first[p], end = faces.begin() + first[p + 1];
    // Stable: of the tets sharing a face, the one listed first comes first.
    std::stable_sort(
      begin, end, [](const FaceUse& x, const FaceUse& y) { return x.Others < y.Others; });
    for (auto i = begin; i != end && i + 1 != end; ++i)
    {
      if (i->Others == (i + 1)->Others)
      {
        shared.push_back({ { i->Tet, (i + 1)->Tet }, { i->Opposite, (i + 1)->Opposite } });
        ++i;
      }
    }
  }
  return shared;
}

std::vector<SharedTriangleEdge> SharedTriangleEdges(const Triangles& triangles)
{
  struct EdgeUse
  {
    std::array<int, 2> Ends; // sorted
    int Triangle;
    int Opposite;
    bool operator<(const EdgeUse& other) const { return Ends < other.Ends; }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<size_t>(triangles.rows()));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles(f, (c + 1) % 3);
      const int b = triangles(f, (c + 2) % 3);
      uses.push_back({ { std::min(a, b), std::max(a, b) }, static_cast<int>(f), c });
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<SharedTriangleEdge> shared;
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].Ends == uses[i].Ends)
    {
      ++j;
    }
    if (j - i == 2)
    {
      shared.push_back(
        { { uses[i].Triangle, uses[i + 1].Triangle }, { uses[i].Opposite, uses[i + 1].Opposite } });
    }
    i = j;
  }
  return shared;
}

double TriangleAreaFromLengths(double a, double b, double c)
{
  // Sorted a >= b >= c, so that no factor loses its digits to cancellation.
  double l[3] = { a, b, c };
  std::sort(l, l + 3, std::greater<double>());
  a = l[0], b = l[1], c = l[2];
  const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0.0 ? 0.25 * std::sqrt(product) : 0.0;
}

Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> UniqueEdges(const Triangles& triangles)
{
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * static_cast<size_t>(triangles.rows()));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles(f, c);
      const int b = triangles(f, (c + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> result(edges.size(), 2);
  for (size_t e = 0; e < edges.size(); ++e)
  {
    result.row(static_cast<Eigen::Index>(e)) << edges[e].first, edges[e].second;
  }
  return result;
}

Eigen::VectorXd EdgeStrains(const Points& surface,
  const Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>& edges,
  const std::vector<const Points*>& references, const std::vector<double>& weights)
{
  Eigen::VectorXd strains(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
  {
    const int a = edges(e, 0);
    const int b = edges(e, 1);
    double target = 0.0;
    for (size_t k = 0; k < references.size(); ++k)
    {
      target += weights[k] * (references[k]->row(a) - references[k]->row(b)).norm();
    }
    strains[e] = (surface.row(a) - surface.row(b)).norm() / target - 1.0;
  }
  return strains;
}

void RigidTransform::Apply(Points& points) const
{
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    const Eigen::Vector3d p = points.row(i);
    points.row(i) = (R * p + t).transpose();
  }
}

RigidTransform FitRigidTransform(const Points& from, const Points& to, Eigen::Index count)
{
  RigidTransform transform;
  if (count <= 0)
  {
    return transform;
  }
  const Eigen::RowVector3d fromCenter = from.topRows(count).colwise().mean();
  const Eigen::RowVector3d toCenter = to.topRows(count).colwise().mean();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < count; ++i)
  {
    covariance += (to.row(i) - toCenter).transpose() * (from.row(i) - fromCenter);
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0)
  {
    d(2, 2) = -1.0; // a reflection is not a rigid motion
  }
  transform.R = svd.matrixU() * d * svd.matrixV().transpose();
  transform.t = toCenter.transpose() - transform.R * fromCenter.transpose();
  return transform;
}

double RigidDeviation(const Points& a, const Points& b, Eigen::Index count)
{
  Points aligned = a.topRows(count);
  FitRigidTransform(a, b, count).Apply(aligned);
  return (aligned - b.topRows(count)).rowwise().norm().maxCoeff();
}

} // namespace springblend
