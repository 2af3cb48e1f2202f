// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the interpolated deformation gradients (GradientBlend.h).
#include "blend/GradientBlend.h"

#include "linalg/SparseCholesky.h"
#include "springblend/geometry/Geometry.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>

namespace springblend
{

namespace
{

/// The pull of every point toward the linear blend, relative to the Laplacian's mean diagonal:
/// weak enough to leave the shape to the gradients, strong enough for a well-conditioned
/// factorization in double precision.
constexpr double LinearPull = 1e-8;

Eigen::Matrix3d EdgeMatrix(const Points& points, const Tetrahedra& tets, Eigen::Index t)
{
  Eigen::Matrix3d edges;
  for (int c = 0; c < 3; ++c)
  {
    edges.col(c) = (points.row(tets(t, c + 1)) - points.row(tets(t, 0))).transpose();
  }
  return edges;
}

/// The gradient of the map from a tet's corners to its edge matrix times `inverse`: the 4 x 3
/// matrix G with X G = E(X) inverse for the 3 x 4 matrix X of the corners.
Eigen::Matrix<double, 4, 3> CornerGradient(const Eigen::Matrix3d& inverse)
{
  Eigen::Matrix<double, 4, 3> g;
  g.row(0) = -inverse.colwise().sum();
  g.bottomRows(3) = inverse;
  return g;
}

/// The tets that share a face with each tet (-1 where none: a face on the surface).
std::vector<std::array<int, 4>> FaceNeighbours(const Tetrahedra& tets)
{
  std::vector<std::array<int, 4>> neighbours(tets.rows(), { -1, -1, -1, -1 });
  std::vector<int> filled(tets.rows(), 0);
  for (const SharedTetFace& face : SharedTetFaces(tets))
  {
    const int a = face.Tets[0];
    const int b = face.Tets[1];
    neighbours[a][filled[a]++] = b;
    neighbours[b][filled[b]++] = a;
  }
  return neighbours;
}

/// The rotations' logarithms made continuous across the tets' faces: a rotation by the angle
/// theta about the axis a is also one by theta + 2 pi m about it, and each tet takes the one
/// nearest to its neighbour's, tet by tet outward from the least rotated (a limb that turns
/// by nearly half a turn has tets on either side of the angle pi, whose principal logarithms
/// point opposite ways and would interpolate to opposite rotations).
void MakeContinuous(
  const std::vector<std::array<int, 4>>& neighbours, Eigen::Matrix<double, 9, Eigen::Dynamic>& g)
{
  const Eigen::Index count = g.cols();
  std::vector<int> order(count);
  std::vector<double> angles(count);
  for (Eigen::Index t = 0; t < count; ++t)
  {
    order[t] = static_cast<int>(t);
    angles[t] = g.col(t).head<3>().norm();
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return angles[a] < angles[b]; });
  std::vector<bool> placed(count, false);
  std::vector<int> front;
  for (int seed : order)
  {
    if (placed[seed])
    {
      continue;
    }
    placed[seed] = true;
    front.assign(1, seed);
    for (size_t i = 0; i < front.size(); ++i)
    {
      const Eigen::Vector3d reference = g.col(front[i]).head<3>();
      for (int n : neighbours[front[i]])
      {
        if (n < 0 || placed[n])
        {
          continue;
        }
        placed[n] = true;
        front.push_back(n);
        const Eigen::Vector3d log = g.col(n).head<3>();
        const double angle = log.norm();
        if (angle == 0.0)
        {
          continue;
        }
        const Eigen::Vector3d turn = (2.0 * M_PI / angle) * log;
        Eigen::Vector3d best = log;
        for (int m = -2; m <= 2; ++m)
        {
          const Eigen::Vector3d candidate = log + m * turn;
          if ((candidate - reference).squaredNorm() < (best - reference).squaredNorm())
          {
            best = candidate;
          }
        }
        g.col(n).head<3>() = best;
      }
    }
  }
}

} // namespace

GradientBlend::GradientBlend(const Tetrahedra& tets, const std::vector<Points>& shapes)
  : Tets(tets)
  , Laplacian(new SparseCholesky(SparseCholesky::Precision::Double))
  , NumberOfPoints(shapes.at(0).rows())
{
  const Points& source = shapes[0];
  const Eigen::Index count = Tets.rows();
  Volumes.resize(count);
  Inverses.resize(count);
  for (Eigen::Index t = 0; t < count; ++t)
  {
    const Eigen::Matrix3d edges = EdgeMatrix(source, Tets, t);
    const double determinant = edges.determinant();
    Volumes[t] = std::abs(determinant) / 6.0;
    Inverses[t] = determinant != 0.0 ? Eigen::Matrix3d(edges.inverse()) : Eigen::Matrix3d::Zero();
  }
  const std::vector<std::array<int, 4>> neighbours = FaceNeighbours(Tets);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    Eigen::Matrix<double, 9, Eigen::Dynamic> gradients(9, count);
#pragma omp parallel for schedule(static)
    for (Eigen::Index t = 0; t < count; ++t)
    {
      const Eigen::Matrix3d f = EdgeMatrix(shapes[k], Tets, t) * Inverses[t];
      Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(
        f, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d u = svd.matrixU();
      if ((u * svd.matrixV().transpose()).determinant() < 0.0)
      {
        // An inverted tet: the nearest rotation, with a stretch that reflects along its least
        // direction.
        u.col(2) *= -1.0;
      }
      const Eigen::Matrix3d rotation = u * svd.matrixV().transpose();
      const Eigen::Matrix3d product = rotation.transpose() * f;
      const Eigen::Matrix3d stretch = 0.5 * (product + product.transpose());
      const Eigen::AngleAxisd angleAxis(rotation);
      gradients.col(t).head<3>() = angleAxis.angle() * angleAxis.axis();
      gradients.col(t).tail<6>() << stretch(0, 0), stretch(0, 1), stretch(0, 2), stretch(1, 1),
        stretch(1, 2), stretch(2, 2);
    }
    MakeContinuous(neighbours, gradients);
    Gradients.push_back(std::move(gradients));
  }
  // L = sum_t V_t G_t G_t^T, plus a weak pull of every point to the linear blend: the
  // gradients do not see where each connected part of the network lies (nor a point that no
  // tet holds), the pull places it there and changes nothing else.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(count) * 10 + NumberOfPoints);
  double trace = 0.0;
  for (Eigen::Index t = 0; t < count; ++t)
  {
    const Eigen::Matrix<double, 4, 3> g = CornerGradient(Inverses[t]);
    const Eigen::Matrix4d block = Volumes[t] * g * g.transpose();
    trace += block.trace();
    for (int a = 0; a < 4; ++a)
    {
      for (int b = 0; b < 4; ++b)
      {
        if (Tets(t, a) >= Tets(t, b))
        {
          triplets.emplace_back(Tets(t, a), Tets(t, b), block(a, b));
        }
      }
    }
  }
  Pull = LinearPull * (trace > 0.0 ? trace / NumberOfPoints : 1.0);
  for (Eigen::Index p = 0; p < NumberOfPoints; ++p)
  {
    triplets.emplace_back(p, p, Pull);
  }
  SparseCholesky::Matrix lower(NumberOfPoints, NumberOfPoints);
  lower.setFromTriplets(triplets.begin(), triplets.end());
  Laplacian->AnalyzePattern(lower);
  if (!Laplacian->Factorize(lower))
  {
    Laplacian.reset(); // (positive definite by the pull, unless a shape is not finite)
  }
}

GradientBlend::~GradientBlend() = default;

Points GradientBlend::At(const std::vector<double>& weights, const Points& linear) const
{
  if (!Laplacian)
  {
    return Points();
  }
  const Eigen::Index count = Tets.rows();
  Eigen::MatrixXd rhs = Pull * linear;
  std::vector<Eigen::Matrix<double, 3, 4>> contributions(count);
#pragma omp parallel for schedule(static)
  for (Eigen::Index t = 0; t < count; ++t)
  {
    Eigen::Matrix<double, 9, 1> blended = Eigen::Matrix<double, 9, 1>::Zero();
    blended.tail<6>() << weights[0], 0.0, 0.0, weights[0], 0.0, weights[0];
    for (size_t k = 1; k < weights.size(); ++k)
    {
      blended += weights[k] * Gradients[k - 1].col(t);
    }
    const Eigen::Vector3d log = blended.head<3>();
    const double angle = log.norm();
    const Eigen::Matrix3d rotation = angle > 0.0
      ? Eigen::AngleAxisd(angle, log / angle).toRotationMatrix()
      : Eigen::Matrix3d::Identity();
    Eigen::Matrix3d stretch;
    stretch << blended[3], blended[4], blended[5], blended[4], blended[6], blended[7], blended[5],
      blended[7], blended[8];
    // The corners' share of sum_t V_t F_t G_t^T.
    contributions[t] = Volumes[t] * (rotation * stretch) * CornerGradient(Inverses[t]).transpose();
  }
  for (Eigen::Index t = 0; t < count; ++t)
  {
    for (int a = 0; a < 4; ++a)
    {
      rhs.row(Tets(t, a)) += contributions[t].col(a).transpose();
    }
  }
  Points points = Laplacian->Solve(rhs);
  FitRigidTransform(points, linear, NumberOfPoints).Apply(points);
  return points;
}

} // namespace springblend
