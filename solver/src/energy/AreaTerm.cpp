// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the area term's energy, gradient and Hessian.
#include "springblend/energy/AreaTerm.h"

#include "energy/SumOnThreads.h"
#include "energy/TetrahedronDerivatives.h" // Cross

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace springblend
{

namespace
{

/// One triangle (a, b, c) at `points`: n = (b - a) x (c - a), its area |n| / 2 and the area's
/// gradient per corner, grad_a A = n^ x (c - b) / 2 and cyclically.
struct Triangle
{
  Triangle(const Points& points, const Triangles& triangles, Eigen::Index f)
  {
    for (int c = 0; c < 3; ++c)
    {
      Ids[c] = triangles(f, c);
      X[c] = points.row(Ids[c]).transpose();
    }
    Normal = (X[1] - X[0]).cross(X[2] - X[0]);
    Length = Normal.norm();
    Unit = Length > 0.0 ? Eigen::Vector3d(Normal / Length) : Eigen::Vector3d::Zero();
  }
  double Area() const { return 0.5 * Length; }
  std::array<Eigen::Vector3d, 3> Gradient() const
  {
    std::array<Eigen::Vector3d, 3> g;
    for (int c = 0; c < 3; ++c)
    {
      g[c] = 0.5 * Unit.cross(X[(c + 2) % 3] - X[(c + 1) % 3]);
    }
    return g;
  }
  /// d n / d x_c: n changes by J_c dx_c.
  std::array<Eigen::Matrix3d, 3> NormalJacobians() const
  {
    return { Cross(X[2] - X[1]), -Cross(X[2] - X[0]), Cross(X[1] - X[0]) };
  }
  std::array<int, 3> Ids;
  std::array<Eigen::Vector3d, 3> X;
  Eigen::Vector3d Normal, Unit;
  double Length = 0.0;
};

/// A triangle the blend shrinks below ShrinkKnee of its source area A_f,s has U_f scaled by
/// A*_f / (ShrinkKnee A_f,s), no lower than SmallestAreaShare (a triangle nearly gone in an
/// extrapolation would otherwise get a weight without bound).
constexpr double ShrinkKnee = 0.5;
constexpr double SmallestAreaShare = 0.01;
/// A triangle the blend grows beyond GrowthKnee times its source area has U_f = max(A_f,s,
/// SliverShare x the equilateral area): a growing sliver, far smaller than the equilateral
/// triangle on its mean edge, is then held to its rest area up to 1 / SliverShare times more
/// firmly, nearer the relative error the others are held to.
constexpr double GrowthKnee = 1.5;
constexpr double SliverShare = 0.5;

/// U_f of triangle `f` (corners `triangles`) at the source's `points`, for its rest area
/// `restArea` (the class's comment).
double Normalization(
  const Points& points, const Triangles& triangles, Eigen::Index f, double restArea)
{
  double edge = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    edge += (points.row(triangles(f, c)) - points.row(triangles(f, (c + 1) % 3))).norm() / 3.0;
  }
  const double equilateral = std::sqrt(3.0) / 4.0 * edge * edge;
  const double area = Triangle(points, triangles, f).Area();
  if (restArea > GrowthKnee * area)
  {
    return std::max(area, SliverShare * equilateral);
  }
  const double share =
    area > 0.0 ? std::clamp(restArea / (ShrinkKnee * area), SmallestAreaShare, 1.0) : 1.0;
  return share * equilateral;
}

} // namespace

AreaTerm::AreaTerm(
  const Triangles& triangles, Eigen::VectorXd restAreas, const Points& source, double stiffness)
  : Tris(triangles)
  , RestAreas(std::move(restAreas))
  , Stiffness(stiffness)
{
  Weights.resize(Tris.rows());
  for (Eigen::Index f = 0; f < Tris.rows(); ++f)
  {
    // A triangle without a positive rest area is left to the springs.
    const double normalization = Normalization(source, Tris, f, RestAreas[f]);
    Weights[f] = normalization > 0.0 && RestAreas[f] > 0.0 ? Stiffness / normalization : 0.0;
  }
}

double AreaTerm::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  return SumOnThreads(Tris.rows(), gradient,
    [&](Eigen::Index f, Eigen::VectorXd* g)
    {
      if (Weights[f] == 0.0)
      {
        return 0.0;
      }
      const Triangle triangle(points, Tris, f);
      const double excess = triangle.Area() - RestAreas[f];
      if (g)
      {
        const std::array<Eigen::Vector3d, 3> corners = triangle.Gradient();
        for (int c = 0; c < 3; ++c)
        {
          g->segment<3>(3 * triangle.Ids[c]) += Weights[f] * excess * corners[c];
        }
      }
      return 0.5 * Weights[f] * excess * excess;
    });
}

void AreaTerm::AddHessian(const Points& points, bool project, HessianSink& add) const
{
  for (Eigen::Index f = 0; f < Tris.rows(); ++f)
  {
    if (Weights[f] == 0.0)
    {
      continue;
    }
    const Triangle triangle(points, Tris, f);
    const std::array<Eigen::Vector3d, 3> g = triangle.Gradient();
    const double slope = Weights[f] * (triangle.Area() - RestAreas[f]);
    std::array<std::array<Eigen::Matrix3d, 3>, 3> blocks;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j <= i; ++j)
      {
        blocks[i][j].noalias() = Weights[f] * g[i] * g[j].transpose();
      }
    }
    if (!project && triangle.Length > 0.0)
    {
      // d^2 A = 1/2 (J^T (I - n^ n^T) J / |n| + the second derivative of n seen along n^).
      const std::array<Eigen::Matrix3d, 3> J = triangle.NormalJacobians();
      const Eigen::Matrix3d across =
        (Eigen::Matrix3d::Identity() - triangle.Unit * triangle.Unit.transpose()) / triangle.Length;
      const Eigen::Matrix3d turn = Cross(triangle.Unit);
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j <= i; ++j)
        {
          Eigen::Matrix3d second = J[i].transpose() * across * J[j];
          // The bilinear part n(x + dx) - n(x) - J dx = de1 x de2 (e1 = b - a, e2 = c - a)
          // seen along n^: blocks (b, a) and (c, b) are [n^]x, (c, a) is -[n^]x.
          if ((i == 1 && j == 0) || (i == 2 && j == 1))
          {
            second += turn;
          }
          else if (i == 2 && j == 0)
          {
            second -= turn;
          }
          blocks[i][j] += 0.5 * slope * second;
        }
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j <= i; ++j)
      {
        add.Add(triangle.Ids[i], triangle.Ids[j], blocks[i][j]);
      }
    }
  }
}

} // namespace springblend
