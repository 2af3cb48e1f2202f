// SPDX-License-Identifier: BSD-3-Clause
// The spring network: structure springs on tet edges, bending springs across interior faces
// and surface edges; topology analysis.
#include "TestShapes.h"

#include "springblend/energy/SpringNetwork.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"
#include "springblend/network/Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace springblend;

namespace
{

long Count(const SpringNetwork& network, SpringType type)
{
  return std::count(network.Types.begin(), network.Types.end(), type);
}

} // namespace

TEST(SpringNetwork, TwoTetsShareOneFaceAndOneBendingSpring)
{
  // Two tets (0,1,2,3) and (1,2,3,4) glued on face (1,2,3): 9 distinct edges, one bending
  // spring between the opposite corners 0 and 4.
  Tetrahedra tets(2, 4);
  tets << 0, 1, 2, 3, 1, 2, 3, 4;
  const SpringNetwork network = BuildVolumetricNetwork(5, 0, tets, Triangles(), {});
  EXPECT_EQ(Count(network, SpringType::Structure), 9);
  ASSERT_EQ(Count(network, SpringType::Bending), 1);
  const Eigen::Index b = network.NumberOfSprings() - 1;
  EXPECT_EQ(std::set<int>({ network.Ends(b, 0), network.Ends(b, 1) }), std::set<int>({ 0, 4 }));
}

TEST(SharedTetFaces, EveryInteriorFaceOnceInTheOrderOfItsCornersWithItsOppositeCorners)
{
  // A 3 x 3 x 3 grid of cubes, six tets each (the Kuhn split along the main diagonal), the
  // tets and each one's corners shuffled: every face two tets share, found by comparing every
  // pair of tets.
  const int n = 3;
  const auto point = [](int x, int y, int z) { return x + (n + 1) * (y + (n + 1) * z); };
  std::vector<std::array<int, 4>> list;
  const std::array<std::array<int, 3>, 6> orders = { { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 },
    { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } } };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (const std::array<int, 3>& order : orders)
        {
          std::array<int, 3> at = { x, y, z };
          std::array<int, 4> tet;
          tet[0] = point(at[0], at[1], at[2]);
          for (int k = 0; k < 3; ++k)
          {
            ++at[order[k]];
            tet[k + 1] = point(at[0], at[1], at[2]);
          }
          list.push_back(tet);
        }
  std::mt19937 random(7);
  std::shuffle(list.begin(), list.end(), random);
  for (std::array<int, 4>& tet : list)
  {
    std::shuffle(tet.begin(), tet.end(), random); // (the corners' order too)
  }
  Tetrahedra tets(static_cast<Eigen::Index>(list.size()), 4);
  for (size_t t = 0; t < list.size(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      tets(static_cast<Eigen::Index>(t), c) = list[t][c];
    }
  }
  using Face = std::array<int, 3>;
  const auto faceOf = [&](int t, int opposite)
  {
    Face face;
    for (int c = 0, k = 0; c < 4; ++c)
    {
      if (c != opposite)
      {
        face[k++] = tets(t, c);
      }
    }
    std::sort(face.begin(), face.end());
    return face;
  };
  std::map<Face, std::set<std::pair<int, int>>> expected; // face -> its (tet, opposite) uses
  for (int a = 0; a < tets.rows(); ++a)
  {
    for (int b = a + 1; b < tets.rows(); ++b)
    {
      for (int i = 0; i < 4; ++i)
      {
        for (int j = 0; j < 4; ++j)
        {
          if (faceOf(a, i) == faceOf(b, j))
          {
            expected[faceOf(a, i)] = { { a, i }, { b, j } };
          }
        }
      }
    }
  }
  const std::vector<SharedTetFace> shared = SharedTetFaces(tets);
  ASSERT_EQ(shared.size(), expected.size());
  auto want = expected.begin();
  for (const SharedTetFace& face : shared)
  {
    ASSERT_EQ(faceOf(face.Tets[0], face.Opposite[0]), want->first) << "not in corner order";
    EXPECT_EQ(faceOf(face.Tets[1], face.Opposite[1]), want->first);
    const std::set<std::pair<int, int>> uses = { { face.Tets[0], face.Opposite[0] },
      { face.Tets[1], face.Opposite[1] } };
    EXPECT_EQ(uses, want->second);
    ++want;
  }
}

TEST(SpringNetwork, SurfaceNetworkOfAClosedSphere)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(2);
  const SpringNetwork network =
    BuildSurfaceNetwork(static_cast<int>(sphere.Points.rows()), sphere.Triangles, { 1.0, 0.5 });
  // Euler: E = 3F/2 edges; one bending spring per edge (none coincide with an edge on an
  // icosphere of this resolution).
  const long edges = 3 * sphere.Triangles.rows() / 2;
  EXPECT_EQ(Count(network, SpringType::Structure), edges);
  EXPECT_EQ(Count(network, SpringType::Bending), edges);
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    EXPECT_EQ(network.Stiffness[s], network.Types[s] == SpringType::Structure ? 1.0 : 0.5);
  }
}

TEST(SpringNetwork, ZeroBendingStiffnessDropsBendingSprings)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(1);
  const SpringNetwork network =
    BuildSurfaceNetwork(static_cast<int>(sphere.Points.rows()), sphere.Triangles, { 1.0, 0.0 });
  EXPECT_EQ(Count(network, SpringType::Bending), 0);
}

TEST(SpringNetwork, TopologyOfClosedAndOpenSurfaces)
{
  springblend_test::Surface sphere = springblend_test::MakeSphere(1);
  EXPECT_TRUE(AnalyzeTopology(sphere.Triangles).IsClosedManifold());
  const Triangles open = sphere.Triangles.topRows(sphere.Triangles.rows() - 1);
  const SurfaceTopology topology = AnalyzeTopology(open);
  EXPECT_EQ(topology.BoundaryEdges, 3);
  EXPECT_FALSE(topology.IsClosedManifold());
  Triangles flipped = sphere.Triangles;
  std::swap(flipped(0, 1), flipped(0, 2));
  EXPECT_EQ(AnalyzeTopology(flipped).InconsistentEdges, 3);
}

TEST(Tetrahedralize, KeepsSurfacePointsFirstAndAddsInteriorPoints)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(2);
  const TetMesh mesh = Tetrahedralize(sphere.Points, sphere.Triangles);
  ASSERT_GT(mesh.Coordinates.rows(), sphere.Points.rows()) << "TetGen added no interior points";
  EXPECT_EQ(mesh.Coordinates.topRows(sphere.Points.rows()), sphere.Points);
  const Eigen::VectorXd volumes = TetrahedronVolumes(mesh.Coordinates, mesh.Tets);
  EXPECT_GT(volumes.minCoeff(), 0.0) << "tets are not positively oriented";
  // The tets fill the sphere: their volumes add up to the enclosed volume.
  EXPECT_NEAR(volumes.sum(), SignedVolume(sphere.Points, sphere.Triangles), 1e-9);
  // Every surface edge is a tet edge: the network's surface springs are structure springs.
  const SpringNetwork network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
    static_cast<int>(sphere.Points.rows()), mesh.Tets, sphere.Triangles, {});
  EXPECT_GT(Count(network, SpringType::Bending), 0);
}

TEST(Tetrahedralize, RefusesASelfIntersectingSurfaceWithAnError)
{
  // Two spheres overlapping, merged into one triangle list: TetGen throws, we report.
  const springblend_test::Surface a = springblend_test::MakeSphere(1);
  springblend_test::Surface both;
  both.Points.resize(2 * a.Points.rows(), 3);
  both.Points << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(0.5, 0.1, 0.05));
  both.Triangles.resize(2 * a.Triangles.rows(), 3);
  both.Triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(a.Points.rows()));
  EXPECT_THROW(Tetrahedralize(both.Points, both.Triangles), SelfIntersectionError);
}

TEST(SelfIntersectionScreen, CleanSurfacesHaveNeitherCrossingsNorNearPairs)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(3);
  const springblend_test::Surface bar = springblend_test::MakeBar(16, 64, 8.0, 1.0, M_PI / 2);
  for (const auto* surface : { &sphere, &bar })
  {
    const SelfIntersectionScreen screen = ScreenSelfIntersections(
      surface->Points, surface->Triangles, 1e-6 * BoundingBoxDiagonal(surface->Points));
    EXPECT_TRUE(screen.Crossing.empty());
    EXPECT_EQ(screen.NearPairs, 0);
  }
}

namespace
{

/// Two copies of `a`'s triangles over `points` (the first a.Points rows for the first copy).
Triangles TwoCopies(const springblend_test::Surface& a)
{
  Triangles triangles(2 * a.Triangles.rows(), 3);
  triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(a.Points.rows()));
  return triangles;
}

} // namespace

TEST(SelfIntersectionScreen, TellsCrossingsFromContactsAndTetGenDecidesTheContacts)
{
  const springblend_test::Surface a = springblend_test::MakeSphere(2);
  const Triangles triangles = TwoCopies(a);
  const double tolerance = 1e-6 * 4.0;
  // Overlapping: crossing pairs, counted by triangle.
  Points overlapping(2 * a.Points.rows(), 3);
  overlapping << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(0.5, 0.1, 0.05));
  const SelfIntersectionScreen crossing =
    ScreenSelfIntersections(overlapping, triangles, tolerance);
  EXPECT_FALSE(crossing.Crossing.empty());
  EXPECT_GE(crossing.CrossingTriangles, 3);
  EXPECT_LE(crossing.CrossingTriangles, 2 * static_cast<int>(crossing.Crossing.size()));
  // Touching at one point (the sphere is point-symmetric: its reflection through its largest-x
  // corner has a corner there): no crossing, but a contact the crossing test does not see.
  Eigen::Index largest = 0;
  a.Points.col(0).maxCoeff(&largest);
  Points touching(2 * a.Points.rows(), 3);
  touching << a.Points, ((-a.Points).rowwise() + 2.0 * a.Points.row(largest));
  const SelfIntersectionScreen contact = ScreenSelfIntersections(touching, triangles, tolerance);
  EXPECT_TRUE(contact.Crossing.empty());
  EXPECT_GT(contact.NearPairs, 0);
  // Apart by more than the tolerance: clean.
  Points apart = touching;
  apart.bottomRows(a.Points.rows()).col(0).array() += 1e-3;
  const SelfIntersectionScreen clean = ScreenSelfIntersections(apart, triangles, tolerance);
  EXPECT_TRUE(clean.Crossing.empty());
  EXPECT_EQ(clean.NearPairs, 0);
  // The contact goes to TetGen's detection as before the screen, and the call ends in an error
  // that says the surface touches itself, not a crash (TetGen merges the two touching corners);
  // the clean pair is tetrahedralized (two components, the screen alone deciding it).
  try
  {
    Tetrahedralize(touching, triangles);
    ADD_FAILURE() << "a surface that touches itself was tetrahedralized";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("the surface touches itself"), std::string::npos)
      << error.what();
  }
  const TetMesh two = Tetrahedralize(apart, triangles);
  EXPECT_NEAR(TetrahedronVolumes(two.Coordinates, two.Tets).sum(),
    2.0 * SignedVolume(a.Points, a.Triangles), 1e-9);
}

TEST(SelfIntersectionScreen, FoldedNeighboursAndDuplicatesAreNear)
{
  // Two triangles across the edge (0, 1), both on the side y > 0 of it in one plane: folded
  // onto each other. Their crossing test leaves neighbours out; the screen does not.
  Points points(4, 3);
  points << 0, 0, 0, 1, 0, 0, 0.3, 1, 0, 0.6, 0.8, 0;
  Triangles folded(2, 3);
  folded << 0, 1, 2, 1, 0, 3;
  EXPECT_TRUE(ScreenSelfIntersections(points, folded, 1e-9).Crossing.empty());
  EXPECT_EQ(ScreenSelfIntersections(points, folded, 1e-9).NearPairs, 1);
  // Unfolded (the second below the edge): clean.
  points(3, 1) = -0.8;
  EXPECT_EQ(ScreenSelfIntersections(points, folded, 1e-9).NearPairs, 0);
  // The same triangle twice, and a triangle without area.
  Triangles twice(2, 3);
  twice << 0, 1, 2, 2, 1, 0;
  EXPECT_EQ(ScreenSelfIntersections(points, twice, 1e-9).NearPairs, 1);
  points.row(2) = 0.5 * (points.row(0) + points.row(1));
  EXPECT_GE(ScreenSelfIntersections(points, folded.topRows(1), 1e-9).NearPairs, 1);
}
