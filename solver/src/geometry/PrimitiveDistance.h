// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: squared distances between surface primitives (point-triangle,
// edge-edge) with their exact first and second derivatives, for the self-contact barrier.
//
// Each pair is classified in double precision by its closest features (point-plane,
// point-edge, point-point, edge-edge), and the squared distance of that case, a smooth
// function of the 12 coordinates, is evaluated on a scalar type: `double` for the value,
// Jet<false> for the value and the gradient, Jet<true> also for the Hessian (forward-mode
// automatic differentiation, as IPC's closed forms but without hand-written case Hessians).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace springblend
{
namespace distance
{

/// A value with its gradient (and, with `Second`, its Hessian) over 12 variables: the
/// coordinates of the pair's four points.
template <bool Second>
struct Jet
{
  using Vector = Eigen::Matrix<double, 12, 1>;
  using Matrix = Eigen::Matrix<double, 12, 12>;
  double v = 0.0;
  Vector g = Vector::Zero();
  Matrix h; ///< only with Second

  Jet() { Clear(); }
  Jet(double value)
    : v(value)
  {
    Clear();
  }
  static Jet Variable(double value, int index)
  {
    Jet x(value);
    x.g[index] = 1.0;
    return x;
  }
  void Clear()
  {
    g.setZero();
    if constexpr (Second)
    {
      h.setZero();
    }
  }
  /// f(this) for a function of value f0 = f(v), slope f1 and curvature f2.
  Jet Chain(double f0, double f1, double f2) const
  {
    Jet r;
    r.v = f0;
    r.g = f1 * g;
    if constexpr (Second)
    {
      r.h = f1 * h + f2 * g * g.transpose();
    }
    return r;
  }
};

template <bool S>
Jet<S> operator+(const Jet<S>& a, const Jet<S>& b)
{
  Jet<S> r = a;
  r.v += b.v;
  r.g += b.g;
  if constexpr (S)
  {
    r.h += b.h;
  }
  return r;
}

template <bool S>
Jet<S> operator-(const Jet<S>& a, const Jet<S>& b)
{
  Jet<S> r = a;
  r.v -= b.v;
  r.g -= b.g;
  if constexpr (S)
  {
    r.h -= b.h;
  }
  return r;
}

template <bool S>
Jet<S> operator*(const Jet<S>& a, const Jet<S>& b)
{
  Jet<S> r;
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  if constexpr (S)
  {
    const Eigen::Matrix<double, 12, 12> cross = a.g * b.g.transpose();
    r.h = a.h * b.v + b.h * a.v + cross + cross.transpose();
  }
  return r;
}

template <bool S>
Jet<S> operator*(double a, const Jet<S>& b)
{
  return b.Chain(a * b.v, a, 0.0);
}

template <bool S>
Jet<S> operator/(const Jet<S>& a, const Jet<S>& b)
{
  const double inverse = 1.0 / b.v;
  return a * b.Chain(inverse, -inverse * inverse, 2.0 * inverse * inverse * inverse);
}

template <bool S>
Jet<S> operator-(const Jet<S>& a, double b)
{
  Jet<S> r = a;
  r.v -= b;
  return r;
}

template <bool S>
Jet<S> sqrt(const Jet<S>& a)
{
  const double s = std::sqrt(a.v);
  return a.Chain(s, 0.5 / s, -0.25 / (s * a.v));
}

template <bool S>
Jet<S> log(const Jet<S>& a)
{
  return a.Chain(std::log(a.v), 1.0 / a.v, -1.0 / (a.v * a.v));
}

inline double Value(double x)
{
  return x;
}
template <bool S>
double Value(const Jet<S>& x)
{
  return x.v;
}

template <class T>
using Vec3 = std::array<T, 3>;

template <class T>
Vec3<T> Sub(const Vec3<T>& a, const Vec3<T>& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
template <class T>
T Dot(const Vec3<T>& a, const Vec3<T>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

/// The four points of a pair on scalar T (Jet: seeded as the 12 variables).
template <class T>
std::array<Vec3<T>, 4> Seed(const std::array<Eigen::Vector3d, 4>& x)
{
  std::array<Vec3<T>, 4> r;
  for (int p = 0; p < 4; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if constexpr (std::is_same_v<T, double>)
      {
        r[p][c] = x[p][c];
      }
      else
      {
        r[p][c] = T::Variable(x[p][c], 3 * p + c);
      }
    }
  }
  return r;
}

/// The closest features of a pair: which smooth formula its squared distance is.
struct Case
{
  enum Kind
  {
    PointPoint, ///< |x_a - x_b|^2
    PointEdge,  ///< x_a to the line through x_b, x_c
    PointPlane, ///< x_a to the plane through x_b, x_c, x_d
    EdgeEdge,   ///< the line through x_a, x_b to the line through x_c, x_d
  } Kind = PointPoint;
  std::array<int, 4> Ids = { 0, 1, 2, 3 }; ///< the pair's points (0..3) the formula takes
};

template <class T>
T SquaredDistance(const std::array<Vec3<T>, 4>& x, const Case& c)
{
  const auto& a = x[c.Ids[0]];
  const auto& b = x[c.Ids[1]];
  switch (c.Kind)
  {
    case Case::PointPoint:
    {
      const Vec3<T> d = Sub(a, b);
      return Dot(d, d);
    }
    case Case::PointEdge:
    {
      const Vec3<T> e = Sub(x[c.Ids[2]], b);
      const Vec3<T> n = Cross(Sub(a, b), e);
      return Dot(n, n) / Dot(e, e);
    }
    case Case::PointPlane:
    {
      const Vec3<T> n = Cross(Sub(x[c.Ids[2]], b), Sub(x[c.Ids[3]], b));
      const T h = Dot(Sub(a, b), n);
      return h * h / Dot(n, n);
    }
    case Case::EdgeEdge:
    default:
    {
      const Vec3<T> n = Cross(Sub(b, a), Sub(x[c.Ids[3]], x[c.Ids[2]]));
      const T h = Dot(Sub(a, x[c.Ids[2]]), n);
      return h * h / Dot(n, n);
    }
  }
}

/// The closest point of the segment (a, b) to p as a parameter in [0, 1].
inline double SegmentParameter(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d e = b - a;
  const double ee = e.squaredNorm();
  return ee > 0.0 ? std::clamp((p - a).dot(e) / ee, 0.0, 1.0) : 0.0;
}

/// Point 0 against the triangle of points 1, 2, 3.
inline Case ClassifyPointTriangle(const std::array<Eigen::Vector3d, 4>& x)
{
  const Eigen::Vector3d& p = x[0];
  const Eigen::Vector3d n = (x[2] - x[1]).cross(x[3] - x[1]);
  bool inside = n.squaredNorm() > 0.0;
  for (int e = 0; e < 3 && inside; ++e)
  {
    const Eigen::Vector3d& a = x[1 + e];
    const Eigen::Vector3d& b = x[1 + (e + 1) % 3];
    inside = (b - a).cross(p - a).dot(n) >= 0.0;
  }
  Case c;
  if (inside)
  {
    c.Kind = Case::PointPlane;
    c.Ids = { 0, 1, 2, 3 };
    return c;
  }
  double best = 1e300;
  for (int e = 0; e < 3; ++e)
  {
    const int ia = 1 + e, ib = 1 + (e + 1) % 3;
    const double t = SegmentParameter(p, x[ia], x[ib]);
    const double d = (p - (x[ia] + t * (x[ib] - x[ia]))).squaredNorm();
    if (d < best)
    {
      best = d;
      if (t <= 0.0 || t >= 1.0)
      {
        c.Kind = Case::PointPoint;
        c.Ids = { 0, t <= 0.0 ? ia : ib, 0, 0 };
      }
      else
      {
        c.Kind = Case::PointEdge;
        c.Ids = { 0, ia, ib, 0 };
      }
    }
  }
  return c;
}

/// The segment of points 0, 1 against the segment of points 2, 3 (Ericson's closest points
/// of two segments).
inline Case ClassifyEdgeEdge(const std::array<Eigen::Vector3d, 4>& x)
{
  const Eigen::Vector3d d1 = x[1] - x[0], d2 = x[3] - x[2], r = x[0] - x[2];
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2);
  const double denominator = a * e - b * b;
  double s =
    denominator > 1e-14 * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0)
  {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  }
  else if (t > 1.0)
  {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  const bool sEnd = s <= 0.0 || s >= 1.0;
  const bool tEnd = t <= 0.0 || t >= 1.0;
  Case result;
  const int sPoint = s <= 0.0 ? 0 : 1, tPoint = t <= 0.0 ? 2 : 3;
  if (!sEnd && !tEnd)
  {
    result.Kind = Case::EdgeEdge;
    result.Ids = { 0, 1, 2, 3 };
  }
  else if (sEnd && tEnd)
  {
    result.Kind = Case::PointPoint;
    result.Ids = { sPoint, tPoint, 0, 0 };
  }
  else if (sEnd)
  {
    result.Kind = Case::PointEdge;
    result.Ids = { sPoint, 2, 3, 0 };
  }
  else
  {
    result.Kind = Case::PointEdge;
    result.Ids = { tPoint, 0, 1, 0 };
  }
  return result;
}

/// IPC's mollifier of nearly parallel edges (Li et al. 2020): m(c) = (2 - c / eps) c / eps for
/// c = |(x_1 - x_0) x (x_3 - x_2)|^2 below eps, 1 beyond; it takes an edge-edge barrier
/// smoothly to zero where the edges turn parallel (where the edge-edge distance is not smooth).
template <class T>
T EdgeEdgeMollifier(const std::array<Vec3<T>, 4>& x, double eps)
{
  const Vec3<T> n = Cross(Sub(x[1], x[0]), Sub(x[3], x[2]));
  const T c = Dot(n, n);
  if (!(Value(c) < eps))
  {
    return T(1.0);
  }
  const T q = (1.0 / eps) * c;
  return q * (T(2.0) - q);
}

} // namespace distance
} // namespace springblend
