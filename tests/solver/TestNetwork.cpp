// SPDX-License-Identifier: BSD-3-Clause
// The spring network: structure springs on tet edges, bending springs across interior faces
// and surface edges; topology analysis.
#include "TestShapes.h"

#include "springblend/Geometry.h"
#include "springblend/SpringNetwork.h"
#include "springblend/Tetrahedralize.h"

#include <gtest/gtest.h>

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
