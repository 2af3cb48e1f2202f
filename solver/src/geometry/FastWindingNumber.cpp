// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the fast winding number's tree, moments and traversal.
#include "geometry/FastWindingNumber.h"

#include "geometry/BoundingVolumeHierarchy.h"
#include "springblend/geometry/Geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace springblend
{

namespace
{

/// The solid angle of a whole sphere: a winding number is a solid angle over it.
constexpr double FourPi = 4.0 * M_PI;
/// At() gives each thread at least this many queries.
constexpr Eigen::Index ParallelQueries = 2000;

/// The solid angle of triangle (a, b, c) seen from the origin (van Oosterom and Strackee).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

/// The far-field expansion of a node's triangles about Center.
struct Expansion
{
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  double Radius = 0.0;                              ///< of the ball about Center
  Eigen::Vector3d Dipole = Eigen::Vector3d::Zero(); ///< sum of a_t n_t
  Eigen::Matrix3d Moment = Eigen::Matrix3d::Zero(); ///< sum of a_t (c_t - Center) n_t^T
  /// Second moments: Quadrupole[i] = sum of n_t,i times the integral over triangle t of
  /// (x - Center)(x - Center)^T (n_t the unit normal).
  Eigen::Matrix3d Quadrupole[3] = { Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
    Eigen::Matrix3d::Zero() };
};

} // namespace

struct FastWindingNumber::Internals
{
  Points Surface;
  Triangles Faces;
  double Accuracy;
  std::unique_ptr<BoundingVolumeHierarchy> Tree;
  std::vector<Expansion> Expansions; ///< per node

  double Exact(int f, const Eigen::Vector3d& q) const
  {
    return SolidAngle(Surface.row(Faces(f, 0)).transpose() - q,
      Surface.row(Faces(f, 1)).transpose() - q, Surface.row(Faces(f, 2)).transpose() - q);
  }
};

FastWindingNumber::FastWindingNumber(
  const Points& surface, const Triangles& triangles, double accuracy)
  : Impl(new Internals{ surface, triangles, std::max(accuracy, 1.0), nullptr, {} })
{
  const Eigen::Index count = triangles.rows();
  std::vector<Box> boxes(count);
  std::vector<Eigen::Vector3d> centroids(count), areaNormals(count);
  std::vector<double> areas(count);
  for (Eigen::Index f = 0; f < count; ++f)
  {
    const Eigen::Vector3d a = surface.row(triangles(f, 0)).transpose();
    const Eigen::Vector3d b = surface.row(triangles(f, 1)).transpose();
    const Eigen::Vector3d c = surface.row(triangles(f, 2)).transpose();
    for (const Eigen::Vector3d* p : { &a, &b, &c })
    {
      boxes[f].Grow(*p);
    }
    centroids[f] = (a + b + c) / 3.0;
    areaNormals[f] = 0.5 * (b - a).cross(c - a);
    areas[f] = areaNormals[f].norm();
  }
  Impl->Tree.reset(new BoundingVolumeHierarchy(boxes));
  const std::vector<BoundingVolumeHierarchy::Node>& nodes = Impl->Tree->Nodes();
  const std::vector<int>& order = Impl->Tree->Order();
  Impl->Expansions.resize(nodes.size());
  // Every node's triangles are a contiguous range of the tree's order: each node sums its own
  // (n log n in all).
  for (size_t n = 0; n < nodes.size(); ++n)
  {
    const BoundingVolumeHierarchy::Node& node = nodes[n];
    Expansion& e = Impl->Expansions[n];
    double area = 0.0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (int i = node.Begin; i < node.End; ++i)
    {
      area += areas[order[i]];
      weighted += areas[order[i]] * centroids[order[i]];
    }
    e.Center = area > 0.0 ? Eigen::Vector3d(weighted / area)
                          : Eigen::Vector3d(0.5 * (node.Bounds.Min + node.Bounds.Max));
    for (int i = node.Begin; i < node.End; ++i)
    {
      const int f = order[i];
      e.Dipole += areaNormals[f];
      e.Moment += (centroids[f] - e.Center) * areaNormals[f].transpose();
      // The integral of d d^T over a triangle with corners e_c (from the centre): its area
      // / 12 times (sum of e_c e_c^T + (sum of e_c)(sum of e_c)^T).
      Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::Vector3d corner = surface.row(triangles(f, c)).transpose() - e.Center;
        e.Radius = std::max(e.Radius, corner.norm());
        second += corner * corner.transpose();
        sum += corner;
      }
      second = (areas[f] / 12.0) * (second + sum * sum.transpose());
      if (areas[f] > 0.0)
      {
        for (int i = 0; i < 3; ++i)
        {
          e.Quadrupole[i] += (areaNormals[f][i] / areas[f]) * second;
        }
      }
    }
  }
}

FastWindingNumber::~FastWindingNumber() = default;

double FastWindingNumber::operator()(const Eigen::Vector3d& q) const
{
  const Internals& impl = *Impl;
  const std::vector<BoundingVolumeHierarchy::Node>& nodes = impl.Tree->Nodes();
  if (nodes.empty())
  {
    return 0.0;
  }
  const std::vector<int>& order = impl.Tree->Order();
  double total = 0.0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const int n = stack[--top];
    const BoundingVolumeHierarchy::Node& node = nodes[n];
    const Expansion& e = impl.Expansions[n];
    const Eigen::Vector3d r = e.Center - q;
    const double distance = r.norm();
    if (distance > impl.Accuracy * e.Radius)
    {
      // The triangles' integrals of n . F(x), F(x) = (x - q) / |x - q|^3, with F expanded to
      // second order about the centre: F(r) . N + dF(r) : M + 1/2 d2F(r) : Q.
      const double inverse = 1.0 / distance;
      const double inverse3 = inverse * inverse * inverse;
      const Eigen::Vector3d u = r * inverse;
      const double first = inverse3 * r.dot(e.Dipole);
      const double second = inverse3 * (e.Moment.trace() - 3.0 * u.dot(e.Moment * u));
      // d_j d_k F_i = (15 u_i u_j u_k - 3 (delta_ij u_k + delta_ik u_j + delta_jk u_i)) / |r|^4.
      double cubic = 0.0;
      Eigen::Vector3d rows = Eigen::Vector3d::Zero(); // sum over i of row i of Q_i
      double traces = 0.0;                            // sum over i of u_i trace(Q_i)
      for (int i = 0; i < 3; ++i)
      {
        cubic += u[i] * u.dot(e.Quadrupole[i] * u);
        rows += e.Quadrupole[i].row(i).transpose();
        traces += u[i] * e.Quadrupole[i].trace();
      }
      const double third =
        0.5 * inverse3 * inverse * (15.0 * cubic - 3.0 * (2.0 * rows.dot(u) + traces));
      total += first + second + third;
    }
    else if (node.Left < 0)
    {
      for (int i = node.Begin; i < node.End; ++i)
      {
        total += impl.Exact(order[i], q);
      }
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
  return total / FourPi;
}

Eigen::VectorXd FastWindingNumber::At(const Points& points) const
{
  Eigen::VectorXd values(points.rows());
  const auto range = [&](Eigen::Index begin, Eigen::Index end)
  {
    for (Eigen::Index p = begin; p < end; ++p)
    {
      values[p] = (*this)(points.row(p).transpose());
    }
  };
  // The queries are independent: one contiguous share per OpenMP thread (the tree is read
  // only).
  const int threads = static_cast<int>(
    std::min<Eigen::Index>(omp_get_max_threads(), points.rows() / ParallelQueries + 1));
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t)
  {
    range(t * points.rows() / threads, (t + 1) * points.rows() / threads);
  }
  return values;
}

double WindingNumber(
  const Points& surface, const Triangles& triangles, const Eigen::Vector3d& point)
{
  double total = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    total += SolidAngle(surface.row(triangles(f, 0)).transpose() - point,
      surface.row(triangles(f, 1)).transpose() - point,
      surface.row(triangles(f, 2)).transpose() - point);
  }
  return total / FourPi;
}

} // namespace springblend
