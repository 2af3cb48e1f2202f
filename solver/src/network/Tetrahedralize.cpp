// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/network/Tetrahedralize.h"

#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"
#include "springblend/network/ShellNetwork.h"

#include "geometry/FastWindingNumber.h"

#ifndef TETLIBRARY // FindTetGen may define it already
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace springblend
{

namespace
{

/// The point list of `in`: the surface points, then `extra` points.
void SetPoints(
  tetgenio& in, const Points& surface, const std::vector<Eigen::RowVector3d>& extra = {})
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.rows() + extra.size());
  in.pointlist = new REAL[3 * in.numberofpoints];
  std::copy(surface.data(), surface.data() + surface.size(), in.pointlist);
  for (size_t i = 0; i < extra.size(); ++i)
  {
    std::copy(extra[i].data(), extra[i].data() + 3, in.pointlist + surface.size() + 3 * i);
  }
}

/// Triangles of a surface closer than this fraction of its diagonal where they are not joined
/// touch (Tetrahedralize's screen, SeparateSelfIntersections).
constexpr double SelfIntersectionTolerance = 1e-6;

/// The fallback's winding numbers decide inside (> 0.5) and buried (> 1): an error of about
/// 5e-3 (FastWindingNumber's accuracy 2) decides them as the exact sum does, at a fraction of
/// the cost of accuracy 3 (bench/README.md).
constexpr double WindingAccuracy = 2.0;

/// tetrahedralize() with `switches`; the int TetGen throws becomes Error(`failure`).
void RunTetGen(std::string switches, tetgenio& in, tetgenio& out, const std::string& failure)
{
  try
  {
    tetrahedralize(&switches[0], &in, &out);
  }
  catch (int code)
  {
    throw Error(failure + " (error " + std::to_string(code) + ")");
  }
  catch (...)
  {
    throw Error(failure);
  }
}

} // namespace

TetMesh Tetrahedralize(
  const Points& surface, const Triangles& triangles, const TetrahedralizeOptions& options)
{
  if (options.RadiusEdgeRatio < 1.0)
  {
    throw Error("the TetGen radius-edge ratio must be at least 1.0, got " +
      std::to_string(options.RadiusEdgeRatio));
  }
  tetgenio in;
  SetPoints(in, surface);
  in.numberoffacets = static_cast<int>(triangles.rows());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c)
    {
      facet.polygonlist[0].vertexlist[c] = triangles(f, c);
    }
  }

  // TetGen 1.5 reports failure by throwing an int, but only after freeing its mesh, which its
  // destructor then frees again: any failure inside tetrahedralize() crashes the process. So a
  // self-intersecting surface is refused before the constrained mode can crash on it. The
  // screen (a fast box tree) decides the clear cases: crossings are refused, and a surface with
  // no pair closer than 1e-6 of its diagonal where it is not joined is clean. Only a surface
  // with near contacts (touching, folded, degenerate triangles) goes to TetGen's detection mode
  // (-d), which never fails but is slow: it takes longer than the tetrahedralization itself
  // (bench/README.md).
  const double tolerance = SelfIntersectionTolerance * BoundingBoxDiagonal(surface);
  const SelfIntersectionScreen screen = ScreenSelfIntersections(surface, triangles, tolerance);
  if (!screen.Crossing.empty())
  {
    throw SelfIntersectionError(screen.CrossingTriangles, screen.Crossing);
  }
  if (screen.NearPairs > 0)
  {
    tetgenio detected;
    RunTetGen("pdQ", in, detected, "TetGen could not read the surface");
    if (detected.numberoftrifaces > 0)
    {
      throw SelfIntersectionError(detected.numberoftrifaces);
    }
  }

  // p: piecewise linear complex; q: quality bound; Y: no Steiner points on the surface (its
  // points stay first, in input order); Q: quiet.
  std::ostringstream switches;
  switches.precision(6);
  switches << "pq" << options.RadiusEdgeRatio;
  if (options.MaxVolumeFraction > 0.0)
  {
    const double volume = std::abs(SignedVolume(surface, triangles));
    switches << "a" << std::scientific << options.MaxVolumeFraction * volume;
  }
  switches << "YQ";
  tetgenio out;
  RunTetGen(switches.str(), in, out, "TetGen could not tetrahedralize the surface");
  // Where the surface touches itself, TetGen may merge the points that meet: say so.
  const std::string touching = screen.NearPairs == 0
    ? std::string()
    : " (the surface touches itself: " + std::to_string(screen.NearPairs) +
      " pairs of triangles, or triangles without area, within " +
      std::to_string(SelfIntersectionTolerance) + " of its diagonal)";
  if (out.numberofpoints < in.numberofpoints || out.numberoftetrahedra == 0)
  {
    throw Error("TetGen produced no tetrahedra for the surface" + touching);
  }

  TetMesh mesh;
  mesh.Coordinates.resize(out.numberofpoints, 3);
  std::copy(out.pointlist, out.pointlist + 3 * out.numberofpoints, mesh.Coordinates.data());
  for (int p = 0; p < in.numberofpoints; ++p)
  {
    if ((mesh.Coordinates.row(p) - surface.row(p)).norm() > 0.0)
    {
      throw Error("TetGen moved or reordered surface point " + std::to_string(p) + touching);
    }
  }
  mesh.Tets.resize(out.numberoftetrahedra, 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      mesh.Tets(t, c) = out.tetrahedronlist[t * out.numberofcorners + c];
    }
  }
  const Eigen::VectorXd volumes = TetrahedronVolumes(mesh.Coordinates, mesh.Tets);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    if (volumes[t] < 0.0)
    {
      std::swap(mesh.Tets(t, 2), mesh.Tets(t, 3));
    }
  }
  return mesh;
}

namespace
{

/// Whether a point comes within `radius` of any of `points`: a hash of cells as large as the
/// radius, so a query looks at 27 cells (not at every point).
class NearPointQuery
{
public:
  NearPointQuery(const Points& points, double radius)
    : Radius(radius)
  {
    for (Eigen::Index p = 0; p < points.rows(); ++p)
    {
      Cells[Key(points.row(p))].push_back(points.row(p));
    }
  }
  bool Near(const Eigen::RowVector3d& q) const
  {
    const std::array<long, 3> center = Cell(q);
    for (long dx = -1; dx <= 1; ++dx)
    {
      for (long dy = -1; dy <= 1; ++dy)
      {
        for (long dz = -1; dz <= 1; ++dz)
        {
          const auto found = Cells.find(Pack({ center[0] + dx, center[1] + dy, center[2] + dz }));
          if (found == Cells.end())
          {
            continue;
          }
          for (const Eigen::RowVector3d& p : found->second)
          {
            if ((p - q).squaredNorm() < Radius * Radius)
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

private:
  std::array<long, 3> Cell(const Eigen::RowVector3d& q) const
  {
    return { static_cast<long>(std::floor(q.x() / Radius)),
      static_cast<long>(std::floor(q.y() / Radius)),
      static_cast<long>(std::floor(q.z() / Radius)) };
  }
  static unsigned long long Pack(const std::array<long, 3>& cell)
  {
    const auto bits = [](long v) { return static_cast<unsigned long long>(v) & 0x1fffffULL; };
    return bits(cell[0]) | (bits(cell[1]) << 21) | (bits(cell[2]) << 42);
  }
  unsigned long long Key(const Eigen::RowVector3d& q) const { return Pack(Cell(q)); }
  double Radius;
  std::unordered_map<unsigned long long, std::vector<Eigen::RowVector3d>> Cells;
};

/// Interior points: a grid at about twice the surface's mean edge length, inside by winding
/// number and not too close to a surface point (no slivers against the surface).
std::vector<Eigen::RowVector3d> GridInteriorPoints(
  const Points& surface, const Triangles& triangles, const FastWindingNumber& winding)
{
  double edge = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    edge += (surface.row(triangles(f, 0)) - surface.row(triangles(f, 1))).norm();
  }
  edge /= std::max<Eigen::Index>(triangles.rows(), 1);
  const Eigen::RowVector3d lower = surface.colwise().minCoeff();
  const Eigen::RowVector3d upper = surface.colwise().maxCoeff();
  double spacing = 2.0 * edge;
  const Eigen::RowVector3d extent = upper - lower;
  while ((extent / spacing).array().floor().prod() > 4.0 * surface.rows())
  {
    spacing *= 1.25;
  }
  const NearPointQuery near(surface, 0.5 * spacing);
  std::vector<Eigen::RowVector3d> candidates;
  for (double x = lower.x() + 0.5 * spacing; x < upper.x(); x += spacing)
  {
    for (double y = lower.y() + 0.5 * spacing; y < upper.y(); y += spacing)
    {
      for (double z = lower.z() + 0.5 * spacing; z < upper.z(); z += spacing)
      {
        const Eigen::RowVector3d p(x, y, z);
        if (!near.Near(p))
        {
          candidates.push_back(p);
        }
      }
    }
  }
  Points queries(static_cast<Eigen::Index>(candidates.size()), 3);
  for (size_t i = 0; i < candidates.size(); ++i)
  {
    queries.row(static_cast<Eigen::Index>(i)) = candidates[i];
  }
  const Eigen::VectorXd inside = winding.At(queries);
  std::vector<Eigen::RowVector3d> interior;
  for (size_t i = 0; i < candidates.size(); ++i)
  {
    if (inside[static_cast<Eigen::Index>(i)] > 0.5)
    {
      interior.push_back(candidates[i]);
    }
  }
  return interior;
}

/// The Delaunay tetrahedralization of the surface points followed by `interior` (TetGen
/// without constraints: it does not fail on a self-intersecting surface). Fills the points
/// (same order) and the tets.
void Delaunay(const Points& surface, const std::vector<Eigen::RowVector3d>& interior,
  Points& coordinates, std::vector<std::array<int, 4>>& tets)
{
  tetgenio in;
  SetPoints(in, surface, interior);
  tetgenio out;
  RunTetGen("Q", in, out, "TetGen could not tetrahedralize the surface points");
  if (out.numberofpoints != in.numberofpoints)
  {
    throw Error("TetGen merged duplicate surface points; remove them first");
  }
  coordinates.resize(out.numberofpoints, 3);
  std::copy(out.pointlist, out.pointlist + 3 * out.numberofpoints, coordinates.data());
  tets.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      tets[t][c] = out.tetrahedronlist[t * out.numberofcorners + c];
    }
  }
}

/// The tets of `kept` over the points they use: the first `surfaceCount` points keep their
/// ids, the interior points no kept tet uses are dropped; every tet positively oriented.
TetMesh Compact(
  const Points& coordinates, Eigen::Index surfaceCount, const std::vector<std::array<int, 4>>& kept)
{
  std::vector<int> renumber(coordinates.rows(), -1);
  for (Eigen::Index p = 0; p < surfaceCount; ++p)
  {
    renumber[p] = static_cast<int>(p);
  }
  int next = static_cast<int>(surfaceCount);
  for (const auto& tet : kept)
  {
    for (int v : tet)
    {
      if (renumber[v] < 0)
      {
        renumber[v] = next++;
      }
    }
  }
  TetMesh mesh;
  mesh.Coordinates.resize(next, 3);
  for (Eigen::Index p = 0; p < coordinates.rows(); ++p)
  {
    if (renumber[p] >= 0)
    {
      mesh.Coordinates.row(renumber[p]) = coordinates.row(p);
    }
  }
  mesh.Tets.resize(static_cast<Eigen::Index>(kept.size()), 4);
  for (size_t t = 0; t < kept.size(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      mesh.Tets(static_cast<Eigen::Index>(t), c) = renumber[kept[t][c]];
    }
  }
  const Eigen::VectorXd volumes = TetrahedronVolumes(mesh.Coordinates, mesh.Tets);
  for (Eigen::Index t = 0; t < mesh.Tets.rows(); ++t)
  {
    if (volumes[t] < 0.0)
    {
      std::swap(mesh.Tets(t, 2), mesh.Tets(t, 3));
    }
  }
  return mesh;
}

/// The connected component of every point (triangles sharing a point are connected).
std::vector<int> SurfaceComponents(Eigen::Index pointCount, const Triangles& triangles)
{
  std::vector<int> parent(pointCount);
  for (Eigen::Index p = 0; p < pointCount; ++p)
  {
    parent[p] = static_cast<int>(p);
  }
  auto root = [&](int p)
  {
    while (parent[p] != p)
    {
      p = parent[p] = parent[parent[p]];
    }
    return p;
  };
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 1; c < 3; ++c)
    {
      parent[root(triangles(f, c))] = root(triangles(f, 0));
    }
  }
  std::vector<int> labels(pointCount);
  for (Eigen::Index p = 0; p < pointCount; ++p)
  {
    labels[p] = root(static_cast<int>(p));
  }
  return labels;
}

/// The surface points buried inside another part of the surface. The winding number at a
/// surface point is the solid-angle share of the inside seen from it (0..1) plus 1 for every
/// other part of the surface that encloses it: more than 1 is buried. The points of a component
/// buried as a whole (a part inside another) are left out: nothing else would hold them.
std::vector<bool> BuriedPoints(const Points& surface, const Triangles& triangles,
  const std::vector<int>& components, const FastWindingNumber& winding)
{
  std::vector<bool> used(surface.rows(), false);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      used[triangles(f, c)] = true;
    }
  }
  std::vector<bool> buried(surface.rows(), false);
  std::vector<bool> showing(surface.rows(), false); // per component: has points not buried
  const Eigen::VectorXd layers = winding.At(surface);
  for (Eigen::Index p = 0; p < surface.rows(); ++p)
  {
    if (used[p])
    {
      buried[p] = layers[p] > 1.0;
      showing[components[p]] = showing[components[p]] || !buried[p];
    }
  }
  for (Eigen::Index p = 0; p < surface.rows(); ++p)
  {
    buried[p] = buried[p] && showing[components[p]];
  }
  return buried;
}

} // namespace

Points SeparateSelfIntersections(const Points& surface, const Triangles& triangles,
  const std::vector<std::pair<int, int>>& crossing, SeparationReport* report, int maxRounds)
{
  const double diagonal = BoundingBoxDiagonal(surface);
  const double tolerance = SelfIntersectionTolerance * diagonal;
  // Outward area-weighted normals at the points, the points' neighbours, the mean edge.
  const double outward = SignedVolume(surface, triangles) < 0.0 ? -1.0 : 1.0;
  const Points normals = outward * SmoothedVertexNormals(surface, triangles, 0);
  std::vector<std::vector<int>> neighbours(surface.rows());
  double edge = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbours[triangles(f, k)].push_back(triangles(f, (k + 1) % 3));
      neighbours[triangles(f, k)].push_back(triangles(f, (k + 2) % 3));
    }
    edge += (surface.row(triangles(f, 1)) - surface.row(triangles(f, 0))).norm();
  }
  edge /= std::max<Eigen::Index>(triangles.rows(), 1);
  Points separated = surface;
  std::vector<std::pair<int, int>> pairs = crossing;
  std::vector<char> moved(surface.rows(), 0);
  int round = 0;
  // Steps of 0.05, 0.075, ... mean edges: 0.05 x (1.5^8 - 1) / 0.5, about 2.5 edges in all.
  double step = 0.05 * edge;
  for (; round < maxRounds && !pairs.empty(); ++round, step *= 1.5)
  {
    std::vector<char> corner(surface.rows(), 0);
    for (const auto& pair : pairs)
    {
      for (int f : { pair.first, pair.second })
      {
        for (int k = 0; k < 3; ++k)
        {
          corner[triangles(f, k)] = 1;
        }
      }
    }
    std::vector<char> ring(surface.rows(), 0);
    for (Eigen::Index p = 0; p < surface.rows(); ++p)
    {
      if (corner[p])
      {
        for (int q : neighbours[p])
        {
          ring[q] = corner[q] ? 0 : 1;
        }
      }
    }
    // A fold of the surface onto itself (neighbouring triangles crossing) is undone by smoothing
    // the corners towards their neighbours' mean; parts pressed into each other are pushed
    // apart along the normals.
    const Points before = separated;
    for (Eigen::Index p = 0; p < surface.rows(); ++p)
    {
      if (corner[p] && !neighbours[p].empty())
      {
        Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
        for (int q : neighbours[p])
        {
          mean += before.row(q);
        }
        mean /= static_cast<double>(neighbours[p].size());
        separated.row(p) = 0.5 * (before.row(p) + mean);
        moved[p] = 1;
      }
    }
    for (Eigen::Index p = 0; p < surface.rows(); ++p)
    {
      const double push = corner[p] ? step : (ring[p] ? 0.5 * step : 0.0);
      if (push > 0.0)
      {
        separated.row(p) -= push * normals.row(p);
        moved[p] = 1;
      }
    }
    pairs = ScreenSelfIntersections(separated, triangles, tolerance).Crossing;
  }
  if (!pairs.empty())
  {
    std::vector<int> faces;
    for (const auto& pair : pairs)
    {
      faces.push_back(pair.first);
      faces.push_back(pair.second);
    }
    std::sort(faces.begin(), faces.end());
    throw SelfIntersectionError(
      static_cast<int>(std::unique(faces.begin(), faces.end()) - faces.begin()));
  }
  if (report)
  {
    report->Rounds = round;
    report->MovedPoints = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
    report->LargestMove = (separated - surface).rowwise().norm().maxCoeff() / diagonal;
  }
  return separated;
}

TetMesh TetrahedralizeByWindingNumber(
  const Points& surface, const Triangles& triangles, WindingNumberReport* report)
{
  auto start = std::chrono::steady_clock::now();
  double windingSeconds = 0.0;
  const FastWindingNumber winding(surface, triangles, WindingAccuracy);
  const std::vector<Eigen::RowVector3d> grid = GridInteriorPoints(surface, triangles, winding);
  windingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Points coordinates;
  std::vector<std::array<int, 4>> tets;
  Delaunay(surface, grid, coordinates, tets);
  start = std::chrono::steady_clock::now();
  // Keep the tets inside.
  Points centroids = Points::Zero(static_cast<Eigen::Index>(tets.size()), 3);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    for (int v : tets[t])
    {
      centroids.row(static_cast<Eigen::Index>(t)) += 0.25 * coordinates.row(v);
    }
  }
  const Eigen::VectorXd inside = winding.At(centroids);
  std::vector<std::array<int, 4>> kept;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    if (inside[static_cast<Eigen::Index>(t)] > 0.5)
    {
      kept.push_back(tets[t]);
    }
  }
  if (kept.empty())
  {
    throw Error("no tetrahedron of the surface points lies inside the surface");
  }

  // A buried surface point leaves the tets: an interior point at the same place takes its
  // place in them, so the tets still fill the union, and the buried sheet hangs on its own
  // surface springs instead of being tied to the volume around it (the other part's, which
  // moves with that part).
  const std::vector<int> components = SurfaceComponents(surface.rows(), triangles);
  const std::vector<bool> buried = BuriedPoints(surface, triangles, components, winding);
  windingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Eigen::Index delaunayCount = coordinates.rows();
  std::vector<int> copies(surface.rows(), -1);
  int copied = 0;
  for (Eigen::Index p = 0; p < surface.rows(); ++p)
  {
    if (buried[p])
    {
      copies[p] = static_cast<int>(delaunayCount) + copied++;
    }
  }
  coordinates.conservativeResize(delaunayCount + copied, 3);
  for (Eigen::Index p = 0; p < surface.rows(); ++p)
  {
    if (copies[p] >= 0)
    {
      coordinates.row(copies[p]) = surface.row(p);
    }
  }
  // No tet joins the surfaces of two components: such a tet spans the crease where two
  // overlapping parts meet and would drag each part's surface along with the other part.
  std::vector<std::array<int, 4>> separate;
  for (std::array<int, 4> tet : kept)
  {
    int component = -1;
    bool joins = false;
    for (int& v : tet)
    {
      if (v < surface.rows() && copies[v] >= 0)
      {
        v = copies[v];
      }
      if (v < surface.rows())
      {
        joins = joins || (component >= 0 && components[v] != component);
        component = components[v];
      }
    }
    if (!joins)
    {
      separate.push_back(tet);
    }
  }
  if (separate.empty())
  {
    throw Error("no tetrahedron of the surface points lies inside the surface");
  }
  if (report)
  {
    report->WindingSeconds = windingSeconds;
    report->BuriedPoints = copied;
    report->CreaseTets = static_cast<int>(kept.size() - separate.size());
  }
  return Compact(coordinates, surface.rows(), separate);
}

} // namespace springblend
