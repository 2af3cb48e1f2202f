// SPDX-License-Identifier: BSD-3-Clause
// Contact: the finger bending into a sphere and into a plane, a moving obstacle, release,
// and bad obstacles.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"

#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkSphere.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/geometry/Geometry.h"

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <limits>

using namespace springblend_test;

namespace
{

const std::string Folder = SPRINGBLEND_TEST_DATA "/finger/";

struct Scene
{
  vtkSmartPointer<vtkPolyData> Source, Target;
  double Diagonal = 0.0;
  Eigen::Vector3d Passing; ///< where the free blend's most-moved point is at Alpha 0.75
  Eigen::Vector3d Motion;  ///< its direction of motion there
  Eigen::Vector3d Chord;   ///< the direction from where it starts to where it is then
  vtkSmartPointer<vtkIdList> Anchors;
};

Eigen::Vector3d Point(vtkPolyData* data, vtkIdType i)
{
  double p[3];
  data->GetPoint(i, p);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

const Scene& Fingers()
{
  static Scene scene;
  if (scene.Source)
  {
    return scene;
  }
  scene.Source = ReadPly(Folder + "finger0.ply");
  scene.Target = ReadPly(Folder + "finger1.ply");
  scene.Diagonal = std::sqrt(scene.Source->GetLength2());
  // The root of the finger: the points that move least between the poses.
  scene.Anchors = vtkSmartPointer<vtkIdList>::New();
  std::vector<std::pair<double, vtkIdType>> movement;
  for (vtkIdType i = 0; i < scene.Source->GetNumberOfPoints(); ++i)
  {
    movement.emplace_back((Point(scene.Target, i) - Point(scene.Source, i)).norm(), i);
  }
  std::sort(movement.begin(), movement.end());
  for (int i = 0; i < 40; ++i)
  {
    scene.Anchors->InsertNextId(movement[i].second);
  }
  vtkNew<vtkSpringBlendFilter> free;
  free->SetSourceData(scene.Source);
  free->SetTargetData(scene.Target);
  free->SetAnchorPointIds(scene.Anchors);
  free->SetAlpha(0.75);
  free->Update();
  vtkPolyData* blend = free->GetSurfaceOutput();
  double most = 0.0;
  for (vtkIdType i = 0; i < blend->GetNumberOfPoints(); ++i)
  {
    const Eigen::Vector3d d = Point(blend, i) - Point(scene.Source, i);
    if (d.norm() > most)
    {
      most = d.norm();
      scene.Passing = Point(blend, i);
      scene.Chord = d.normalized();
      free->SetAlpha(0.7);
      free->Update();
      scene.Motion = (scene.Passing - Point(free->GetSurfaceOutput(), i)).normalized();
      free->SetAlpha(0.75);
      free->Update();
      blend = free->GetSurfaceOutput();
    }
  }
  return scene;
}

vtkSmartPointer<vtkPolyData> SphereSurface(const Eigen::Vector3d& center, double radius)
{
  Surface sphere = MakeSphere(3, radius);
  sphere.Points.rowwise() += center.transpose();
  return ToPolyData(sphere);
}

vtkSmartPointer<vtkSpringBlendFilter> MakeFilter(const Scene& scene, MessageObserver* messages)
{
  auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
  filter->SetSourceData(scene.Source);
  filter->SetTargetData(scene.Target);
  filter->SetAnchorPointIds(scene.Anchors);
  messages->Observe(filter);
  return filter;
}

/// The largest depth of a surface point inside the obstacle, measured independently.
double MaxDepth(vtkPolyData* surface, vtkImplicitFunction* obstacle)
{
  double deepest = 0.0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    deepest = std::max(deepest, -obstacle->FunctionValue(p));
  }
  return deepest;
}

double LargestDeviation(vtkPolyData* a, vtkPolyData* b)
{
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    largest = std::max(largest, (Point(a, i) - Point(b, i)).norm());
  }
  return largest;
}

vtkIdType ContactCount(vtkSpringBlendFilter* filter)
{
  vtkDataArray* contact = filter->GetSurfaceOutput()->GetPointData()->GetArray("Contact");
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < contact->GetNumberOfTuples(); ++i)
  {
    count += contact->GetTuple1(i) > 0 ? 1 : 0;
  }
  return count;
}

void ExpectPressedAgainst(vtkSpringBlendFilter* filter, vtkSpringBlendFilter* free,
  vtkImplicitFunction* measure, const Scene& scene, double alpha)
{
  filter->SetAlpha(alpha);
  filter->Update();
  free->SetAlpha(alpha);
  free->Update();
  vtkPolyData* surface = filter->GetSurfaceOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 0);
  EXPECT_LE(MaxDepth(surface, measure), 1e-3 * scene.Diagonal) << "alpha " << alpha;
  EXPECT_LE(Field(surface, "MaxPenetration"), 1e-3) << "alpha " << alpha;
  EXPECT_GT(MaxDepth(free->GetSurfaceOutput(), measure), 1e-3 * scene.Diagonal)
    << "the free blend does not reach the obstacle at alpha " << alpha;
  EXPECT_GT(LargestDeviation(surface, free->GetSurfaceOutput()), 0.01 * scene.Diagonal);
  EXPECT_GT(ContactCount(filter), 0) << "alpha " << alpha;
  EXPECT_LT(std::abs(Field(surface, "VolumeError")), 0.02) << "alpha " << alpha;
  EXPECT_EQ(Field(surface, "Converged"), 1.0)
    << "alpha " << alpha << ": " << Field(surface, "Iterations") << " iterations, residual "
    << Field(surface, "Residual") << ", penetration " << Field(surface, "MaxPenetration");
}

} // namespace

TEST(Contact, FingerBendsIntoASphere)
{
  const Scene& scene = Fingers();
  const double radius = 0.08 * scene.Diagonal;
  const Eigen::Vector3d center = scene.Passing + 0.6 * radius * scene.Motion;
  auto sphere = SphereSurface(center, radius);
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  filter->AddObstacleData(sphere);
  vtkNew<MessageObserver> freeMessages;
  auto free = MakeFilter(scene, freeMessages);
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(sphere);
  for (double alpha : { 0.75, 1.0 })
  {
    ExpectPressedAgainst(filter, free, distance, scene, alpha);
  }
  // The points marked as held are on the sphere (within the tolerance).
  vtkPolyData* surface = filter->GetSurfaceOutput();
  vtkDataArray* contact = surface->GetPointData()->GetArray("Contact");
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    if (contact->GetTuple1(i) > 0)
    {
      EXPECT_LT(std::abs((Point(surface, i) - center).norm() - radius), 2e-3 * scene.Diagonal);
    }
  }
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(Contact, AFingerPressedByABlockingSphereKeepsItsVolumeAndItsTets)
{
  // The viewer's default obstacle: a sphere of 8 % of the diagonal beside the tip of the
  // largest motion, which blocks the finger's way (without the volume term it lost 7.6 % of
  // its volume at Alpha 0.75 and inverted 1,130 tets).
  const Scene& scene = Fingers();
  vtkIdType tip = 0;
  for (vtkIdType i = 0; i < scene.Source->GetNumberOfPoints(); ++i)
  {
    if ((Point(scene.Target, i) - Point(scene.Source, i)).norm() >
      (Point(scene.Target, tip) - Point(scene.Source, tip)).norm())
    {
      tip = i;
    }
  }
  const Eigen::Vector3d a = Point(scene.Source, tip), b = Point(scene.Target, tip);
  const double radius = 0.08 * scene.Diagonal;
  const Eigen::Vector3d center = 0.5 * (a + b) + 0.5 * radius * (b - a).normalized();
  vtkNew<vtkSphere> sphere;
  sphere->SetCenter(center.data());
  sphere->SetRadius(radius);
  vtkNew<MessageObserver> messages;
  vtkNew<vtkSpringBlendFilter> filter;
  filter->SetSourceData(scene.Source);
  filter->SetTargetData(scene.Target);
  filter->SetObstacleFunction(sphere);
  messages->Observe(filter);
  for (double alpha : { 0.75, 1.0 })
  {
    filter->SetAlpha(alpha);
    filter->Update();
    vtkPolyData* surface = filter->GetSurfaceOutput();
    ASSERT_GT(surface->GetNumberOfPoints(), 0) << messages->AllErrors();
    EXPECT_EQ(Field(surface, "Converged"), 1.0) << alpha;
    EXPECT_GT(Field(surface, "ContactPoints"), 0) << "the sphere does not block at " << alpha;
    EXPECT_LT(std::abs(Field(surface, "VolumeError")), 0.005) << alpha;
    EXPECT_LE(Field(surface, "MaxPenetration"), 1e-3) << alpha;
    double deepest = 0.0; // measured here, not by the filter's distance field
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      deepest = std::max(deepest, radius - (Point(surface, i) - center).norm());
    }
    EXPECT_LE(deepest, 1e-3 * scene.Diagonal) << alpha;
    EXPECT_EQ(Field(surface, "InvertedTets"), 0) << alpha;
    EXPECT_EQ(Field(surface, "EmbeddingInvertedTets"), 0) << alpha;
  }
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(Contact, FingerBendsIntoAPlaneGivenAsAnImplicitFunction)
{
  const Scene& scene = Fingers();
  // A table under the straight finger: its normal is the tip's travel without its component
  // along the finger's axis (the bent finger dips below, the straight one lies above).
  Eigen::MatrixXd centered(scene.Source->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < scene.Source->GetNumberOfPoints(); ++i)
  {
    centered.row(i) = Point(scene.Source, i).transpose();
  }
  centered.rowwise() -= centered.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(centered.transpose() * centered);
  const Eigen::Vector3d axis = principal.eigenvectors().col(2);
  const Eigen::Vector3d down = (scene.Chord - scene.Chord.dot(axis) * axis).normalized();
  double lowest = -std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < scene.Source->GetNumberOfPoints(); ++i)
  {
    lowest = std::max(lowest, down.dot(Point(scene.Source, i)));
  }
  // At Alpha 0.75 the free tip is 3 % of the diagonal below the table.
  const double level =
    std::max(lowest + 1e-3 * scene.Diagonal, down.dot(scene.Passing) - 0.03 * scene.Diagonal);
  const Eigen::Vector3d origin = scene.Passing + (level - down.dot(scene.Passing)) * down;
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(origin.data());
  const Eigen::Vector3d normal = -down; // negative (inside) below the table
  plane->SetNormal(normal.data());
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  filter->SetObstacleFunction(plane);
  vtkNew<MessageObserver> freeMessages;
  auto free = MakeFilter(scene, freeMessages);
  ExpectPressedAgainst(filter, free, plane, scene, 0.75);
  ExpectPressedAgainst(filter, free, plane, scene, 1.0);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(Contact, AMovingObstacleReRunsContactNotTheNetworkAndReleases)
{
  const Scene& scene = Fingers();
  const double radius = 0.08 * scene.Diagonal;
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  auto sphere = SphereSurface(scene.Passing + 0.6 * radius * scene.Motion, radius);
  filter->AddObstacleData(sphere);
  filter->SetAlpha(0.75);
  filter->Update();
  EXPECT_GT(ContactCount(filter), 0);
  // Sweep the obstacle away in steps: the penetration bound holds at every step.
  vtkNew<vtkImplicitPolyDataDistance> distance;
  for (int step = 1; step <= 3; ++step)
  {
    const Eigen::Vector3d center =
      scene.Passing + (0.6 * radius + step * 0.5 * radius) * scene.Motion;
    auto moved = SphereSurface(center, radius);
    sphere->GetPoints()->DeepCopy(moved->GetPoints());
    sphere->Modified();
    filter->Update();
    distance->SetInput(sphere);
    EXPECT_LE(MaxDepth(filter->GetSurfaceOutput(), distance), 1e-3 * scene.Diagonal) << step;
  }
  // Far away: nothing touches, the result is the free blend again.
  auto far = SphereSurface(scene.Passing + 10.0 * scene.Diagonal * scene.Motion, radius);
  sphere->GetPoints()->DeepCopy(far->GetPoints());
  sphere->Modified();
  filter->Update();
  EXPECT_EQ(ContactCount(filter), 0);
  vtkNew<MessageObserver> freeMessages;
  auto free = MakeFilter(scene, freeMessages);
  free->SetAlpha(0.75);
  free->Update();
  EXPECT_LT(
    LargestDeviation(filter->GetSurfaceOutput(), free->GetSurfaceOutput()), 1e-5 * scene.Diagonal);
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1) << "moving an obstacle rebuilt the network";
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(Contact, WithoutAnchorsTheLeastMovingPointsAreAnchoredWithAWarning)
{
  const Scene& scene = Fingers();
  vtkNew<MessageObserver> messages;
  vtkNew<vtkSpringBlendFilter> filter;
  messages->Observe(filter);
  filter->SetSourceData(scene.Source);
  filter->SetTargetData(scene.Target);
  const double radius = 0.08 * scene.Diagonal;
  filter->AddObstacleData(SphereSurface(scene.Passing + 0.6 * radius * scene.Motion, radius));
  filter->SetAlpha(1.0);
  filter->Update();
  EXPECT_TRUE(messages->HasWarning("anchoring the")) << messages->Warnings.size();
  EXPECT_LE(Field(filter->GetSurfaceOutput(), "MaxPenetration"), 1e-3);
  EXPECT_GT(ContactCount(filter), 0);
}

TEST(Contact, AnObstacleThatSwallowsTheShapeIsAnError)
{
  const Scene& scene = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  double center[3];
  scene.Source->GetCenter(center);
  filter->AddObstacleData(
    SphereSurface(Eigen::Vector3d(center[0], center[1], center[2]), scene.Diagonal));
  filter->Update();
  EXPECT_TRUE(messages->HasError("obstacle 1 contains the whole source shape"))
    << messages->AllErrors();
  EXPECT_EQ(filter->GetMeshOutput()->GetNumberOfPoints(), 0);
}

TEST(Contact, AnOpenObstacleIsAnError)
{
  const Scene& scene = Fingers();
  Surface open = MakeSphere(2, 0.05 * scene.Diagonal);
  open.Triangles.conservativeResize(open.Triangles.rows() - 1, 3);
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  filter->AddObstacleData(ToPolyData(open));
  filter->Update();
  EXPECT_TRUE(messages->HasError("obstacle 1 is not a closed surface (3 boundary edges"))
    << messages->AllErrors();
  EXPECT_EQ(filter->GetSurfaceOutput()->GetNumberOfPoints(), 0);
}

TEST(Contact, AnchorIdsOutOfRangeAreAnError)
{
  const Scene& scene = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(scene, messages);
  vtkNew<vtkIdList> ids;
  ids->InsertNextId(1000000);
  filter->SetAnchorPointIds(ids);
  filter->Update();
  EXPECT_TRUE(messages->HasError("anchor point id 1000000 is not a point"))
    << messages->AllErrors();
}
