// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringNetworkFilter and the network as a pipeline stage: a network written and read back
// blends exactly like the one built, a change of any network property gives a fresh filter's
// output whatever the history, and a bad network is refused in one line.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"
#include "vtkSpringNetworkFilter.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace springblend_test;

namespace
{

vtkSmartPointer<vtkPolyData> Finger(int k)
{
  return ReadPly(SPRINGBLEND_TEST_DATA "/finger/finger" + std::to_string(k) + ".ply");
}

std::string TempFile(const std::string& name)
{
  return ::testing::TempDir() + "springblend_" + name;
}

vtkSmartPointer<vtkUnstructuredGrid> BuildNetwork(vtkPolyData* source, vtkPolyData* target)
{
  vtkNew<vtkSpringNetworkFilter> network;
  network->SetSourceData(source);
  network->AddTargetData(target);
  network->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(network->GetOutput());
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> WrittenAndRead(
  vtkUnstructuredGrid* grid, const std::string& file)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  writer->Write();
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto read = vtkSmartPointer<vtkUnstructuredGrid>::New();
  read->DeepCopy(reader->GetOutput());
  return read;
}

double Diagonal(vtkPolyData* shape)
{
  return shape->GetLength();
}

} // namespace

TEST(SpringNetwork, IsTheNetworkWithEveryShapeAndItsQuality)
{
  const auto source = Finger(0), target = Finger(1);
  vtkNew<MessageObserver> messages;
  vtkNew<vtkSpringNetworkFilter> network;
  messages->Observe(network);
  network->SetSourceData(source);
  network->AddTargetData(target);
  network->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  vtkUnstructuredGrid* grid = network->GetOutput();
  ASSERT_TRUE(vtkSpringNetworkFilter::IsNetwork(grid));
  EXPECT_EQ(network->GetBuildCount(), 1);
  // The surface points first, in the source's order; interior points after them.
  ASSERT_GT(grid->GetNumberOfPoints(), source->GetNumberOfPoints());
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); i += 97)
  {
    double a[3], b[3];
    source->GetPoint(i, a);
    grid->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[2], b[2]);
  }
  // Target 1's points: its surface exactly, every tet positive in it (a closed finger).
  vtkDataArray* shape1 = grid->GetPointData()->GetArray("Shape1");
  ASSERT_NE(shape1, nullptr);
  double t[3];
  target->GetPoint(5, t);
  EXPECT_EQ(shape1->GetComponent(5, 1), t[1]);
  vtkDataArray* kinds = grid->GetCellData()->GetArray("NetworkCell");
  vtkDataArray* ratio = grid->GetCellData()->GetArray("VolumeRatio1");
  vtkDataArray* lengths = grid->GetCellData()->GetArray("RestLengthRatio1");
  ASSERT_TRUE(kinds && ratio && lengths);
  int counts[4] = { 0, 0, 0, 0 };
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int kind = static_cast<int>(kinds->GetComponent(c, 0));
    ASSERT_TRUE(kind >= 0 && kind <= 3);
    ++counts[kind];
    if (kind == 0)
    {
      EXPECT_GT(ratio->GetComponent(c, 0), 0.0) << "tet " << c;
    }
    if (kind == 1 || kind == 2)
    {
      EXPECT_GT(lengths->GetComponent(c, 0), 0.0);
      EXPECT_TRUE(std::isnan(ratio->GetComponent(c, 0)));
    }
  }
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], counts[0]); // more edges than tets
  EXPECT_GT(counts[2], 0);
  EXPECT_EQ(counts[3], source->GetNumberOfPolys());
  EXPECT_EQ(Field(grid, "SpringNetworkVersion"), 1.0);
  EXPECT_EQ(Field(grid, "BendingStiffness"), network->GetBendingStiffness());
  // A bad input: an error and an empty output.
  vtkNew<vtkSpringNetworkFilter> lonely;
  messages->Observe(lonely);
  lonely->SetSourceData(source);
  lonely->Update();
  EXPECT_TRUE(messages->HasError("no target shape")) << messages->AllErrors();
  EXPECT_EQ(lonely->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(SpringNetwork, AWrittenNetworkBlendsExactlyLikeTheShapes)
{
  const auto source = Finger(0), target = Finger(1);
  const double deviation = NetworkFileDeviation(
    { source, target }, { { 0.7, 0.3 }, { 0.5, 0.5 }, { 0.1, 0.9 } }, TempFile("finger.vtu"));
  std::cout << "finger: network file against shapes, largest difference " << deviation
            << " of the diagonal\n";
  EXPECT_LE(deviation, 1e-12);
}

TEST(SpringNetwork, ARigWithAnInBetweenBlendsExactlyFromItsFile)
{
  // Three shapes: a bar, bent a quarter turn, and its in-between bent an eighth, on the
  // network of the first two (the in-between is embedded as the network's targets were).
  const auto source = ToPolyData(MakeBar(10, 12, 4.0, 0.5, 0.0));
  const auto target = ToPolyData(MakeBar(10, 12, 4.0, 0.5, M_PI / 2));
  const auto half = ToPolyData(MakeBar(10, 12, 4.0, 0.5, M_PI / 4));
  const double deviation = NetworkFileDeviation({ source, target },
    { { 0.8, 0.2 }, { 0.5, 0.5 }, { 0.25, 0.75 } }, TempFile("rig.vtu"),
    [&](vtkSpringBlendFilter* filter) { filter->AddInBetweenData(1, 0.5, half); });
  EXPECT_LE(deviation, 1e-12);
}

TEST(SpringNetwork, AChangedNetworkPropertyGivesAFreshFiltersOutput)
{
  // An unconverged embedding first (MaxIterations 2), then the default: the output of a
  // fresh filter with the default, bit for bit (the embedding's properties are the network
  // stage's, so the change builds the network again).
  const auto source = Finger(0), target = Finger(1);
  vtkNew<vtkSpringBlendFilter> changed, fresh;
  for (vtkSpringBlendFilter* filter : { changed.Get(), fresh.Get() })
  {
    filter->SetSourceData(source);
    filter->SetTargetData(target);
    filter->SetAlpha(0.5);
  }
  const int defaultIterations = changed->GetMaxIterations();
  changed->SetMaxIterations(2);
  changed->Update();
  changed->SetMaxIterations(defaultIterations);
  changed->Update();
  fresh->Update();
  EXPECT_EQ(changed->GetNetworkBuildCount(), 2);
  EXPECT_EQ(MaxPointDistance(changed->GetSurfaceOutput(), fresh->GetSurfaceOutput()), 0.0);
}

TEST(SpringNetwork, TheSameInputsAndPropertiesGiveTheSameOutputWhateverTheHistory)
{
  // Three histories to Alpha 0.6 with bending 0.1: straight there; a sweep with a stiffer
  // bending first; a network read from a file with another Alpha first. Within 1e-9 of the
  // diagonal (warm starts differ: the tolerance is tight, and as tight as an energy in double
  // precision resolves: at 1e-11 the line searches of one history stopped with steps of 1e-17
  // and the residual at 4.5e-10, short of that tolerance; at 1e-10, since the embedding is
  // L-BFGS's, the straight one at 2.4e-10).
  const auto source = Finger(0), target = Finger(1);
  vtkNew<vtkSpringBlendFilter> straight, swept, saved;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  const std::string file = TempFile("history.vtu");
  vtkNew<vtkSpringNetworkFilter> network;
  network->SetSourceData(source);
  network->AddTargetData(target);
  network->SetTolerance(3e-10);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputConnection(network->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
  reader->SetFileName(file.c_str());
  for (vtkSpringBlendFilter* filter : { straight.Get(), swept.Get(), saved.Get() })
  {
    if (filter == saved.Get())
    {
      filter->SetInputConnection(0, reader->GetOutputPort());
    }
    else
    {
      filter->SetSourceData(source);
      filter->SetTargetData(target);
    }
    filter->SetTolerance(3e-10);
  }
  swept->SetBendingStiffness(0.3);
  for (double alpha : { 0.2, 0.9 })
  {
    swept->SetAlpha(alpha);
    swept->Update();
  }
  swept->SetBendingStiffness(straight->GetBendingStiffness());
  saved->SetAlpha(0.1);
  saved->Update();
  for (vtkSpringBlendFilter* filter : { straight.Get(), swept.Get(), saved.Get() })
  {
    filter->SetAlpha(0.6);
    filter->Update();
    ASSERT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
  }
  const double diagonal = Diagonal(source);
  std::cout << "histories apart: "
            << MaxPointDistance(straight->GetSurfaceOutput(), swept->GetSurfaceOutput()) / diagonal
            << ", "
            << MaxPointDistance(straight->GetSurfaceOutput(), saved->GetSurfaceOutput()) / diagonal
            << " of the diagonal\n";
  EXPECT_LT(
    MaxPointDistance(straight->GetSurfaceOutput(), swept->GetSurfaceOutput()), 1e-9 * diagonal);
  EXPECT_LT(
    MaxPointDistance(straight->GetSurfaceOutput(), saved->GetSurfaceOutput()), 1e-9 * diagonal);
}

// A bad network: one error naming the fault, empty outputs, no crash.
class BadNetwork : public ::testing::Test
{
protected:
  void SetUp() override { this->Good = BuildNetwork(Finger(0), Finger(1)); }
  void Expect(vtkDataObject* network, const std::string& message)
  {
    vtkNew<vtkSpringBlendFilter> filter;
    this->Messages->Observe(filter);
    filter->SetInputData(0, network);
    filter->Update();
    EXPECT_TRUE(this->Messages->HasError(message)) << "expected '" << message << "', got:\n"
                                                   << this->Messages->AllErrors();
    EXPECT_EQ(this->Messages->Errors.size(), 1u) << this->Messages->AllErrors();
    EXPECT_EQ(filter->GetSurfaceOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(filter->GetMeshOutput()->GetNumberOfPoints(), 0);
  }
  vtkSmartPointer<vtkUnstructuredGrid> Good;
  vtkNew<MessageObserver> Messages;
};

TEST_F(BadNetwork, ATruncatedFile)
{
  const std::string file = TempFile("truncated.vtu");
  WrittenAndRead(this->Good, file);
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<MessageObserver> readerMessages; // the reader's own complaint is the reader's
  readerMessages->Observe(reader);
  reader->Update();
  Expect(reader->GetOutput(), "not a spring network");
}

TEST_F(BadNetwork, AnotherFormatVersion)
{
  auto read = WrittenAndRead(this->Good, TempFile("version.vtu"));
  read->GetFieldData()->GetArray("SpringNetworkVersion")->SetComponent(0, 0, 2);
  Expect(read, "the network is format version 2; this SpringBlend reads version 1");
}

TEST_F(BadNetwork, AnEditedPointCount)
{
  auto read = WrittenAndRead(this->Good, TempFile("points.vtu"));
  read->GetPointData()->GetArray("Shape1")->SetNumberOfTuples(read->GetNumberOfPoints() - 1);
  Expect(read, "'Shape1' point data is missing or not one point per network point");
}

TEST_F(BadNetwork, AnUnstructuredGridThatIsNoNetwork)
{
  vtkNew<vtkUnstructuredGrid> grid;
  grid->DeepCopy(this->Good);
  grid->GetFieldData()->RemoveArray("SpringNetworkVersion");
  Expect(grid, "input 0 is an unstructured grid but not a spring network");
}

TEST_F(BadNetwork, TargetsBesideANetwork)
{
  vtkNew<vtkSpringBlendFilter> filter;
  this->Messages->Observe(filter);
  filter->SetInputData(0, this->Good);
  filter->AddTargetData(Finger(1));
  filter->Update();
  EXPECT_TRUE(this->Messages->HasError("disconnect the targets from input 1"))
    << this->Messages->AllErrors();
  EXPECT_EQ(filter->GetSurfaceOutput()->GetNumberOfPoints(), 0);
}

TEST(SpringNetwork, ANetworkCarriesItsTargetsWeightMaps)
{
  // A map on the target (1 on the half of the points that move most, 0 elsewhere): the blend
  // on the saved network with WeightMapArrayName equals the blend on the shapes with it.
  const auto source = Finger(0), target = Finger(1);
  vtkNew<vtkDoubleArray> paint;
  paint->SetName("paint");
  paint->SetNumberOfTuples(target->GetNumberOfPoints());
  for (vtkIdType i = 0; i < target->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    source->GetPoint(i, a);
    target->GetPoint(i, b);
    paint->SetValue(i, std::abs(b[1] - a[1]) > 0.1 ? 1.0 : 0.0);
  }
  target->GetPointData()->AddArray(paint);
  const double deviation = NetworkFileDeviation({ source, target }, { { 0.0, 1.0 }, { 0.5, 0.5 } },
    TempFile("painted.vtu"),
    [](vtkSpringBlendFilter* filter) { filter->SetWeightMapArrayName("paint"); });
  EXPECT_LE(deviation, 1e-12);
  // And the map changes the blend: at weight 1 the unpainted half keeps the source's shape.
  vtkNew<vtkSpringBlendFilter> painted, plain;
  for (vtkSpringBlendFilter* filter : { painted.Get(), plain.Get() })
  {
    filter->SetInputData(0, BuildNetwork(source, target));
    filter->SetAlpha(1.0);
  }
  painted->SetWeightMapArrayName("paint");
  painted->Update();
  plain->Update();
  EXPECT_GT(MaxPointDistance(painted->GetSurfaceOutput(), plain->GetSurfaceOutput()),
    1e-3 * Diagonal(source));
}
