// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/energy/SpringNetwork.h"

#include "springblend/geometry/Geometry.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_set>
#include <utility>

namespace springblend
{

namespace
{

using Pair = std::pair<int, int>;

Pair Ordered(int a, int b)
{
  return a < b ? Pair(a, b) : Pair(b, a);
}

std::uint64_t Key(const Pair& p)
{
  return (static_cast<std::uint64_t>(p.first) << 32) | static_cast<std::uint32_t>(p.second);
}

void SortUnique(std::vector<Pair>& pairs)
{
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

/// A half-edge record of a triangle: its edge (ordered), the opposite corner, its direction.
struct EdgeUse
{
  Pair Edge;
  int Opposite;
  bool Forward; // traversed from Edge.first to Edge.second
  bool operator<(const EdgeUse& other) const { return Edge < other.Edge; }
};

std::vector<EdgeUse> EdgeUses(const Triangles& surface)
{
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<size_t>(surface.rows()));
  for (Eigen::Index f = 0; f < surface.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = surface(f, c);
      const int b = surface(f, (c + 1) % 3);
      uses.push_back({ Ordered(a, b), surface(f, (c + 2) % 3), a < b });
    }
  }
  std::sort(uses.begin(), uses.end());
  return uses;
}

/// Bending springs across surface edges: the opposite corners of the two triangles of every
/// manifold edge.
std::vector<Pair> SurfaceBendingPairs(const Triangles& surface)
{
  std::vector<Pair> pairs;
  for (const SharedTriangleEdge& edge : SharedTriangleEdges(surface))
  {
    const int a = surface(edge.Triangles[0], edge.Opposite[0]);
    const int b = surface(edge.Triangles[1], edge.Opposite[1]);
    if (a != b)
    {
      pairs.push_back(Ordered(a, b));
    }
  }
  return pairs;
}

SpringNetwork Assemble(int numberOfPoints, int numberOfSurfacePoints, const Triangles& surface,
  const Tetrahedra& tets, std::vector<Pair> structure, std::vector<Pair> bending,
  const StiffnessOptions& stiffness)
{
  SortUnique(structure);
  SortUnique(bending);
  std::unordered_set<std::uint64_t> structureKeys;
  structureKeys.reserve(structure.size() * 2);
  for (const Pair& p : structure)
  {
    structureKeys.insert(Key(p));
  }
  // A bending pair that is also a structure edge adds nothing a structure spring lacks.
  bending.erase(
    std::remove_if(bending.begin(), bending.end(),
      [&](const Pair& p) { return p.first == p.second || structureKeys.count(Key(p)) > 0; }),
    bending.end());
  if (stiffness.Bending <= 0.0)
  {
    bending.clear();
  }

  SpringNetwork network;
  network.NumberOfPoints = numberOfPoints;
  network.NumberOfSurfacePoints = numberOfSurfacePoints;
  network.SurfaceTriangles = surface;
  network.Tets = tets;
  const Eigen::Index count = static_cast<Eigen::Index>(structure.size() + bending.size());
  network.Ends.resize(count, 2);
  network.Types.resize(count);
  network.Stiffness.resize(count);
  Eigen::Index s = 0;
  for (const Pair& p : structure)
  {
    network.Ends.row(s) << p.first, p.second;
    network.Types[s] = SpringType::Structure;
    network.Stiffness[s++] = stiffness.Structure;
  }
  for (const Pair& p : bending)
  {
    network.Ends.row(s) << p.first, p.second;
    network.Types[s] = SpringType::Bending;
    network.Stiffness[s++] = stiffness.Bending;
  }
  return network;
}

std::vector<Pair> TriangleEdges(const Triangles& surface)
{
  std::vector<Pair> edges;
  edges.reserve(3 * static_cast<size_t>(surface.rows()));
  for (Eigen::Index f = 0; f < surface.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges.push_back(Ordered(surface(f, c), surface(f, (c + 1) % 3)));
    }
  }
  return edges;
}

} // namespace

Eigen::VectorXd SpringNetwork::Lengths(const Points& points) const
{
  Eigen::VectorXd lengths(this->Ends.rows());
  for (Eigen::Index s = 0; s < this->Ends.rows(); ++s)
  {
    lengths[s] = (points.row(this->Ends(s, 0)) - points.row(this->Ends(s, 1))).norm();
  }
  return lengths;
}

SpringNetwork BuildVolumetricNetwork(int numberOfPoints, int numberOfSurfacePoints,
  const Tetrahedra& tets, const Triangles& surface, const StiffnessOptions& stiffness)
{
  std::vector<Pair> structure;
  structure.reserve(6 * static_cast<size_t>(tets.rows()));
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        structure.push_back(Ordered(tets(t, a), tets(t, b)));
      }
    }
  }
  // A bending spring across every interior face, between the corners opposite it.
  std::vector<Pair> bending;
  for (const SharedTetFace& face : SharedTetFaces(tets))
  {
    bending.push_back(
      Ordered(tets(face.Tets[0], face.Opposite[0]), tets(face.Tets[1], face.Opposite[1])));
  }
  // Every surface edge is a structure spring, even where the tets do not carry it (the
  // robust fallbacks that keep tets by winding number may miss some).
  const std::vector<Pair> surfaceEdges = TriangleEdges(surface);
  structure.insert(structure.end(), surfaceEdges.begin(), surfaceEdges.end());
  const std::vector<Pair> surfaceBending = SurfaceBendingPairs(surface);
  bending.insert(bending.end(), surfaceBending.begin(), surfaceBending.end());
  return Assemble(numberOfPoints, numberOfSurfacePoints, surface, tets, std::move(structure),
    std::move(bending), stiffness);
}

SpringNetwork BuildSurfaceNetwork(
  int numberOfPoints, const Triangles& surface, const StiffnessOptions& stiffness)
{
  return Assemble(numberOfPoints, numberOfPoints, surface, Tetrahedra(), TriangleEdges(surface),
    SurfaceBendingPairs(surface), stiffness);
}

SurfaceTopology AnalyzeTopology(const Triangles& surface)
{
  const std::vector<EdgeUse> uses = EdgeUses(surface);
  SurfaceTopology topology;
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].Edge == uses[i].Edge)
    {
      ++j;
    }
    const size_t count = j - i;
    if (count == 1)
    {
      ++topology.BoundaryEdges;
    }
    else if (count > 2)
    {
      ++topology.NonManifoldEdges;
    }
    else if (uses[i].Forward == uses[i + 1].Forward)
    {
      ++topology.InconsistentEdges;
    }
    i = j;
  }
  return topology;
}

std::string SurfaceTopology::Describe() const
{
  if (BoundaryEdges > 0 || NonManifoldEdges > 0)
  {
    std::string text = "is not a closed surface (" + std::to_string(BoundaryEdges) +
      " boundary edges, " + std::to_string(NonManifoldEdges) + " non-manifold edges";
    if (InconsistentEdges > 0)
    {
      text += ", " + std::to_string(InconsistentEdges) + " inconsistently oriented edges";
    }
    return text + ")";
  }
  if (InconsistentEdges > 0)
  {
    return "is closed but inconsistently oriented (" + std::to_string(InconsistentEdges) +
      " edges whose two triangles traverse them the same way)";
  }
  return "is a closed manifold surface";
}

} // namespace springblend
