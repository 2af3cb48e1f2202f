// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/network/ShellNetwork.h"

#include "springblend/geometry/Geometry.h"
#include "springblend/network/Tetrahedralize.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace springblend
{

namespace
{

/// The points of every layer: layer l at surface + Side x normal x depth x l / layers.
Points LayerPoints(const Points& surface, const Points& normals, const Eigen::VectorXd& depth,
  double side, int layers)
{
  const Eigen::Index n = surface.rows();
  Points points(n * (layers + 1), 3);
  for (int l = 0; l <= layers; ++l)
  {
    const double t = side * static_cast<double>(l) / layers;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      points.row(l * n + i) = surface.row(i) + t * depth[i] * normals.row(i);
    }
  }
  return points;
}

/// +1 when the surface encloses more along its normals than against them, else -1 (absolute
/// generalized winding numbers at a few surface points moved both ways).
double BackSide(const Points& surface, const Triangles& triangles, const Points& normals, double h)
{
  const Eigen::Index n = surface.rows();
  const Eigen::Index samples = std::min<Eigen::Index>(n, 64);
  double along = 0.0, against = 0.0;
  for (Eigen::Index s = 0; s < samples; ++s)
  {
    const Eigen::Index i = s * n / samples;
    const Eigen::Vector3d p = surface.row(i).transpose();
    const Eigen::Vector3d d = h * normals.row(i).transpose();
    along += std::abs(WindingNumber(surface, triangles, p + d));
    against += std::abs(WindingNumber(surface, triangles, p - d));
  }
  // |winding number|: near 1 inside an almost closed surface, near 0 outside, larger on the
  // concave side of an open one, whichever way the triangles turn.
  return along > against ? 1.0 : -1.0;
}

/// The three tets of a prism over corners sorted by id, as (corner, back) pairs: each side quad
/// is cut from its smaller-id front corner to the larger-id back corner, so neighbouring prisms
/// agree on their shared side faces.
constexpr int PrismSplit[3][4][2] = { { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 1 } },
  { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 2, 1 } }, { { 0, 0 }, { 0, 1 }, { 1, 1 }, { 2, 1 } } };

/// The tets of every prism of every layer, oriented positive on an ideal (flat, straight)
/// prism over the triangle.
Tetrahedra PrismTets(const Points& surface, const Triangles& triangles, double side, int layers)
{
  const int n = static_cast<int>(surface.rows());
  Tetrahedra tets(3 * triangles.rows() * layers, 4);
  Eigen::Index t = 0;
  for (int l = 0; l < layers; ++l)
  {
    for (Eigen::Index k = 0; k < triangles.rows(); ++k)
    {
      std::array<int, 3> v = { triangles(k, 0), triangles(k, 1), triangles(k, 2) };
      std::sort(v.begin(), v.end());
      const Eigen::Vector3d a = surface.row(v[0]), b = surface.row(v[1]), c = surface.row(v[2]);
      // Along the triangle's own normal (its corner order, not the sorted one).
      const Eigen::Vector3d p0 = surface.row(triangles(k, 0)), p1 = surface.row(triangles(k, 1)),
                            p2 = surface.row(triangles(k, 2));
      const Eigen::Vector3d up = side * (p1 - p0).cross(p2 - p0).normalized() * (b - a).norm();
      const Eigen::Vector3d ideal[2][3] = { { a, b, c }, { a + up, b + up, c + up } };
      for (const auto& split : PrismSplit)
      {
        Eigen::Vector3d x[4];
        int ids[4];
        for (int q = 0; q < 4; ++q)
        {
          x[q] = ideal[split[q][1]][split[q][0]];
          ids[q] = (l + split[q][1]) * n + v[split[q][0]];
        }
        if ((x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) < 0.0)
        {
          std::swap(ids[2], ids[3]);
        }
        tets.row(t++) << ids[0], ids[1], ids[2], ids[3];
      }
    }
  }
  return tets;
}

} // namespace

Points SmoothedVertexNormals(const Points& surface, const Triangles& triangles, int rounds)
{
  Points normals = Points::Zero(surface.rows(), 3);
  for (Eigen::Index k = 0; k < triangles.rows(); ++k)
  {
    const Eigen::Vector3d a = surface.row(triangles(k, 0)), b = surface.row(triangles(k, 1)),
                          c = surface.row(triangles(k, 2));
    const Eigen::RowVector3d area = (b - a).cross(c - a).transpose();
    for (int corner = 0; corner < 3; ++corner)
    {
      normals.row(triangles(k, corner)) += area;
    }
  }
  const Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> edges =
    rounds > 0 ? UniqueEdges(triangles) : Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>();
  for (int round = 0; round <= rounds; ++round)
  {
    for (Eigen::Index i = 0; i < normals.rows(); ++i)
    {
      const double length = normals.row(i).norm();
      if (length > 0.0)
      {
        normals.row(i) /= length;
      }
    }
    if (round == rounds)
    {
      break;
    }
    Points sum = normals;
    for (Eigen::Index e = 0; e < edges.rows(); ++e)
    {
      sum.row(edges(e, 0)) += normals.row(edges(e, 1));
      sum.row(edges(e, 1)) += normals.row(edges(e, 0));
    }
    normals = std::move(sum);
  }
  return normals;
}

namespace
{

/// A shape's raw and smoothed vertex normals, which the back's directions mix.
struct ShapeNormals
{
  ShapeNormals(const Points& surface, const Triangles& triangles, int rounds)
    : Raw(SmoothedVertexNormals(surface, triangles, 0))
    , Smoothed(SmoothedVertexNormals(surface, triangles, rounds))
  {
  }
  Points Raw, Smoothed;
};

/// All shell points of a shape whose surface points are `surface` and normals `normals`: per
/// point, the back's direction is the smoothed normal mixed with the raw one by the shell's
/// Smoothing (1: smoothed only), unit length.
Points ShellPoints(const Shell& shell, const Points& surface, const ShapeNormals& normals)
{
  Points directions = normals.Smoothed;
  for (Eigen::Index i = 0; i < directions.rows(); ++i)
  {
    directions.row(i) =
      shell.Smoothing[i] * directions.row(i) + (1.0 - shell.Smoothing[i]) * normals.Raw.row(i);
    directions.row(i).normalize();
  }
  return LayerPoints(surface, directions, shell.Depth, shell.Side, shell.Layers);
}

/// Per tet of the shell points `x` of one shape (surface `surface`): 1 where it is flat
/// (below 5 % of its share of the ideal prism volume), 2 where it is not positive, else 0.
std::vector<int> FlatTets(
  const Shell& shell, const Points& x, const Points& surface, const Triangles& triangles)
{
  const Eigen::VectorXd volumes = TetrahedronVolumes(x, shell.Tets);
  std::vector<int> flat(shell.Tets.rows(), 0);
  for (Eigen::Index t = 0; t < shell.Tets.rows(); ++t)
  {
    const Eigen::Index k = (t / 3) % triangles.rows();
    const Eigen::Vector3d a = surface.row(triangles(k, 0)), b = surface.row(triangles(k, 1)),
                          c = surface.row(triangles(k, 2));
    const double depth =
      (shell.Depth[triangles(k, 0)] + shell.Depth[triangles(k, 1)] + shell.Depth[triangles(k, 2)]) /
      3.0;
    const double ideal = (b - a).cross(c - a).norm() * depth / (6.0 * shell.Layers);
    flat[t] = volumes[t] <= 0.0 ? 2 : volumes[t] < 0.05 * ideal ? 1 : 0;
  }
  return flat;
}

/// Drops the tets marked in `drop` from the shell.
void DropTets(Shell& shell, const std::vector<bool>& drop)
{
  Tetrahedra kept(shell.Tets.rows() - std::count(drop.begin(), drop.end(), true), 4);
  for (Eigen::Index t = 0, next = 0; t < shell.Tets.rows(); ++t)
  {
    if (!drop[t])
    {
      kept.row(next++) = shell.Tets.row(t);
    }
  }
  shell.Tets = std::move(kept);
}

/// Where the back folds in any shape (a crease or a fold narrower than the thickness, where
/// the smoothed normal leaves the surface's side), thin it and turn it towards the raw normal
/// there; returns the tets still flat in some shape.
std::vector<int> ThinWhereFlat(Shell& shell, const std::vector<Points>& shapes,
  const Triangles& triangles, std::vector<bool>& thinned)
{
  const Eigen::Index n = shapes[0].rows();
  std::vector<ShapeNormals> normals; // the same in every round: only depth and mix change
  for (const Points& shape : shapes)
  {
    normals.emplace_back(shape, triangles, shell.NormalSmoothing);
  }
  for (int round = 0;; ++round)
  {
    std::vector<int> flat(shell.Tets.rows(), 0);
    for (size_t k = 0; k < shapes.size(); ++k)
    {
      const std::vector<int> f =
        FlatTets(shell, ShellPoints(shell, shapes[k], normals[k]), shapes[k], triangles);
      for (size_t t = 0; t < f.size(); ++t)
      {
        flat[t] = std::max(flat[t], f[t]);
      }
    }
    if (round == 10 || std::count(flat.begin(), flat.end(), 0) == static_cast<long>(flat.size()))
    {
      return flat;
    }
    std::vector<bool> thin(n, false);
    for (size_t t = 0; t < flat.size(); ++t)
    {
      for (int c = 0; flat[t] > 0 && c < 4; ++c)
      {
        thin[shell.Tets(static_cast<Eigen::Index>(t), c) % n] = true;
      }
    }
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (thin[i])
      {
        shell.Depth[i] *= 0.7;
        shell.Smoothing[i] *= 0.5;
        thinned[i] = true;
      }
    }
  }
}

} // namespace

Shell BuildShell(
  const std::vector<Points>& shapes, const Triangles& triangles, const ShellOptions& options)
{
  if (!(options.Thickness > 0.0) || !std::isfinite(options.Thickness))
  {
    throw Error(
      "the shell thickness must be a number > 0, got " + std::to_string(options.Thickness));
  }
  if (options.Layers < 1)
  {
    throw Error("the shell needs at least one layer, got " + std::to_string(options.Layers));
  }
  const Points& surface = shapes[0];
  Shell shell;
  shell.Layers = options.Layers;
  shell.NormalSmoothing = std::max(0, options.NormalSmoothing);
  const double h = options.Thickness * BoundingBoxDiagonal(surface);
  shell.Side = BackSide(
    surface, triangles, SmoothedVertexNormals(surface, triangles, shell.NormalSmoothing), h);
  shell.Tets = PrismTets(surface, triangles, shell.Side, shell.Layers);
  shell.Depth = Eigen::VectorXd::Constant(surface.rows(), h);
  shell.Smoothing = Eigen::VectorXd::Ones(surface.rows());
  std::vector<bool> thinned(surface.rows(), false);
  const std::vector<int> flat = ThinWhereFlat(shell, shapes, triangles, thinned);
  shell.ThinnedPoints = static_cast<int>(std::count(thinned.begin(), thinned.end(), true));
  // What no thinning makes positive in every shape (a triangle folded onto its neighbours)
  // is left out: its surface edges stay structure springs.
  std::vector<bool> drop(flat.size());
  std::transform(flat.begin(), flat.end(), drop.begin(), [](int f) { return f == 2; });
  shell.DroppedTets = static_cast<int>(std::count(drop.begin(), drop.end(), true));
  DropTets(shell, drop);
  shell.Coordinates = CarryShell(shell, surface, triangles);
  if (shell.DroppedTets > 0)
  {
    shell.Warning = "the shell behind the open source surface left out " +
      std::to_string(shell.DroppedTets) + " of " +
      std::to_string(shell.Tets.rows() + shell.DroppedTets) +
      " tets that would be inverted in a shape even where thinned (folded triangles)";
  }
  return shell;
}

SpringNetwork BuildShellNetwork(
  const Shell& shell, const Triangles& triangles, const StiffnessOptions& stiffness)
{
  return BuildVolumetricNetwork(static_cast<int>(shell.Coordinates.rows()),
    static_cast<int>(shell.Depth.size()), shell.Tets, triangles, stiffness);
}

Points CarryShell(const Shell& shell, const Points& surface, const Triangles& triangles)
{
  return ShellPoints(shell, surface, ShapeNormals(surface, triangles, shell.NormalSmoothing));
}

} // namespace springblend
