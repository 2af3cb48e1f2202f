// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringBlendFilter with an animation-channel table on input 4: the frames as time steps,
// the weights of the row at the requested time, and the errors of bad tables.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"

#include "springblend/geometry/Geometry.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTableAlgorithm.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace springblend_test;

namespace
{

/// A table source that counts its executions, as a reader would produce the table: the
/// filter must bring it up to date itself before it can advertise the frames.
class TableSource : public vtkTableAlgorithm
{
public:
  static TableSource* New();
  vtkTypeMacro(TableSource, vtkTableAlgorithm);
  void SetTable(vtkTable* table)
  {
    this->Table = table;
    this->Modified();
  }
  int Executions = 0;

protected:
  TableSource() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->Executions;
    vtkTable::GetData(out, 0)->ShallowCopy(this->Table);
    return 1;
  }
  vtkSmartPointer<vtkTable> Table;
};
vtkStandardNewMacro(TableSource);

struct Shapes
{
  vtkSmartPointer<vtkPolyData> Source, Bent, HalfBent;
};

const Shapes& Bars()
{
  static const Shapes bars = { ToPolyData(MakeBar(10, 12, 4.0, 0.5, 0.0)),
    ToPolyData(MakeBar(10, 12, 4.0, 0.5, M_PI / 2)),
    ToPolyData(MakeBar(10, 12, 4.0, 0.5, -M_PI / 4)) };
  return bars;
}

/// A numeric column (integers where `integers`, as a CSV reader makes of whole numbers).
vtkSmartPointer<vtkAbstractArray> Numbers(
  const char* name, const std::vector<double>& values, bool integers = false)
{
  vtkSmartPointer<vtkDataArray> column;
  if (integers)
  {
    column = vtkSmartPointer<vtkIntArray>::New();
  }
  else
  {
    column = vtkSmartPointer<vtkDoubleArray>::New();
  }
  column->SetName(name);
  for (double v : values)
  {
    column->InsertNextTuple1(v);
  }
  return column;
}

/// A text column, as a CSV reader makes of a column with a value that is not a number.
vtkSmartPointer<vtkAbstractArray> Texts(const char* name, const std::vector<std::string>& values)
{
  auto column = vtkSmartPointer<vtkStringArray>::New();
  column->SetName(name);
  for (const std::string& v : values)
  {
    column->InsertNextValue(v);
  }
  return column;
}

vtkSmartPointer<vtkTable> MakeTable(const std::vector<vtkSmartPointer<vtkAbstractArray>>& columns)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const auto& column : columns)
  {
    table->AddColumn(column);
  }
  return table;
}

/// frame 1, 2, 4 with two targets' weights.
vtkSmartPointer<vtkTable> ThreeFrames()
{
  return MakeTable({ Numbers("frame", { 1, 2, 4 }, true), Numbers("bend", { 0.0, 0.5, 1.0 }),
    Numbers("twist", { 0.0, 0.25, -0.25 }) });
}

vtkSmartPointer<vtkSpringBlendFilter> MakeFilter(MessageObserver* messages)
{
  auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
  filter->SetSourceData(Bars().Source);
  filter->AddTargetData(Bars().Bent);
  filter->AddTargetData(Bars().HalfBent);
  messages->Observe(filter);
  return filter;
}

std::vector<double> TimeSteps(vtkSpringBlendFilter* filter)
{
  filter->UpdateInformation();
  vtkInformation* info = filter->GetOutputInformation(2);
  if (!info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    return {};
  }
  const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(
    times, times + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
}

/// The surface of a fresh filter blended at `weights` (source first).
vtkSmartPointer<vtkPolyData> BlendAt(const std::vector<double>& weights)
{
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(messages);
  filter->SetWeights(weights);
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(filter->GetSurfaceOutput());
  return surface;
}

double LargestDistance(vtkPolyData* a, vtkPolyData* b)
{
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints() && i < b->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return largest;
}

std::vector<double> FieldValues(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  std::vector<double> values;
  for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
  {
    values.push_back(array->GetComponent(
      i / array->GetNumberOfComponents(), static_cast<int>(i % array->GetNumberOfComponents())));
  }
  return values;
}

bool OutputsEmpty(vtkSpringBlendFilter* filter)
{
  return filter->GetMeshOutput()->GetNumberOfPoints() == 0 &&
    filter->GetSpringsOutput()->GetNumberOfCells() == 0 &&
    filter->GetSurfaceOutput()->GetNumberOfPoints() == 0;
}

} // namespace

TEST(SpringBlendChannels, TheFramesAreTheTimeSteps)
{
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(messages);
  filter->UseTimeAsAlphaOn(); // the table takes precedence
  vtkNew<TableSource> table;
  table->SetTable(ThreeFrames());
  filter->SetChannelsConnection(table->GetOutputPort());
  EXPECT_TRUE(filter->HasChannels());
  EXPECT_EQ(TimeSteps(filter), (std::vector<double>{ 1, 2, 4 }));
  EXPECT_EQ(table->Executions, 1) << "RequestInformation brings the table up to date";
  const double* range =
    filter->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range[0], 1.0);
  EXPECT_EQ(range[1], 4.0);

  // A changed table changes the time steps.
  table->SetTable(MakeTable(
    { Numbers("bend", { 0.5, 1 }), Numbers("Frame", { 10, 20.5 }), Numbers("twist", { 0, 0 }) }));
  EXPECT_EQ(TimeSteps(filter), (std::vector<double>{ 10, 20.5 }));

  // Without the table: UseTimeAsAlpha's steps again, and then none.
  filter->RemoveChannels();
  EXPECT_FALSE(filter->HasChannels());
  EXPECT_EQ(TimeSteps(filter).size(), 11u);
  filter->UseTimeAsAlphaOff();
  EXPECT_TRUE(TimeSteps(filter).empty());
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(SpringBlendChannels, EachTimeTakesTheWeightsOfItsRow)
{
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(messages);
  filter->SetWeights(std::vector<double>{ 0.2, 0.4, 0.4 }); // replaced by the table
  vtkNew<TableSource> table;
  table->SetTable(ThreeFrames());
  filter->SetChannelsConnection(table->GetOutputPort());
  const double diagonal = std::sqrt(Bars().Source->GetLength2());
  // The row at each time: the last frame at most the time; the first row before the first.
  const struct
  {
    double Time, Frame;
    std::vector<double> Weights;
  } cases[] = { { 1.0, 1.0, { 1.0, 0.0, 0.0 } }, { 2.0, 2.0, { 0.25, 0.5, 0.25 } },
    { 3.9, 2.0, { 0.25, 0.5, 0.25 } }, { 4.0, 4.0, { 0.25, 1.0, -0.25 } },
    { 9.0, 4.0, { 0.25, 1.0, -0.25 } }, { -5.0, 1.0, { 1.0, 0.0, 0.0 } } };
  for (const auto& c : cases)
  {
    filter->UpdateTimeStep(c.Time);
    ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
    vtkPolyData* surface = filter->GetSurfaceOutput();
    const std::vector<double> weights = FieldValues(surface, "Weights");
    ASSERT_EQ(weights.size(), 3u) << c.Time;
    for (size_t k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(weights[k], c.Weights[k], 1e-12) << c.Time;
    }
    EXPECT_NEAR(Field(surface, "Alpha"), 1.0 - c.Weights[0], 1e-12) << c.Time;
    for (int port = 0; port < 3; ++port)
    {
      EXPECT_EQ(
        filter->GetOutputDataObject(port)->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()),
        c.Frame)
        << c.Time << " port " << port;
    }
    // The blend at the row's weights, whatever the frames solved before.
    EXPECT_LT(LargestDistance(surface, BlendAt(c.Weights)), 1e-5 * diagonal) << c.Time;
  }
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1);

  // Disconnected, the Weights blend again, and the outputs carry no time.
  filter->RemoveChannels();
  filter->Update();
  EXPECT_NEAR(FieldValues(filter->GetSurfaceOutput(), "Weights")[1], 0.4, 1e-12);
  EXPECT_FALSE(filter->GetSurfaceOutput()->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()));
}

TEST(SpringBlendChannels, WithoutARequestedTimeTheFirstRowPlays)
{
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(messages);
  // SetChannelsData: a table without a producer of its own.
  filter->SetChannelsData(MakeTable({ Numbers("frame", { 3, 5 }), Texts("bend", { "0.5", " 1 " }),
    Numbers("twist", { 0.125, 0 }) }));
  filter->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  const std::vector<double> weights = FieldValues(filter->GetMeshOutput(), "Weights");
  ASSERT_EQ(weights.size(), 3u);
  EXPECT_NEAR(weights[1], 0.5, 1e-12) << "text columns that hold numbers are read";
  EXPECT_NEAR(weights[2], 0.125, 1e-12);
  filter->UpdateTimeStep(5.0);
  EXPECT_NEAR(FieldValues(filter->GetMeshOutput(), "Weights")[1], 1.0, 1e-12);
}

// Bad tables: one error naming the column and the row, empty outputs, no time steps where the
// frames are at fault, and no crash.
class BadChannels : public ::testing::Test
{
protected:
  void Expect(vtkTable* table, const std::string& message, bool timeSteps = false)
  {
    auto filter = MakeFilter(this->Messages);
    filter->SetWeights(std::vector<double>{ 0.5, 0.25, 0.25 });
    filter->Update(); // a good blend first: the error must also empty the outputs
    ASSERT_FALSE(OutputsEmpty(filter));
    vtkNew<TableSource> source;
    source->SetTable(table);
    filter->SetChannelsConnection(source->GetOutputPort());
    EXPECT_EQ(TimeSteps(filter).empty(), !timeSteps);
    filter->UpdateTimeStep(1.0);
    EXPECT_TRUE(this->Messages->HasError(message)) << "expected '" << message << "', got:\n"
                                                   << this->Messages->AllErrors();
    EXPECT_EQ(this->Messages->Errors.size(), 1u) << this->Messages->AllErrors();
    EXPECT_TRUE(OutputsEmpty(filter));
  }
  vtkNew<MessageObserver> Messages;
};

TEST_F(BadChannels, NoFrameColumn)
{
  Expect(
    MakeTable({ Numbers("time", { 1, 2 }), Numbers("bend", { 0, 1 }), Numbers("twist", { 0, 0 }) }),
    "the channels table (input 4) has no 'frame' column (its columns: 'time', 'bend', 'twist')");
}

TEST_F(BadChannels, NoColumnsAtAll)
{
  Expect(MakeTable({}), "the channels table (input 4) has no columns");
}

TEST_F(BadChannels, WeightColumnsDoNotMatchTheTargets)
{
  Expect(MakeTable({ Numbers("frame", { 1, 2 }), Numbers("bend", { 0, 1 }) }),
    "the channels table (input 4) has 1 weight column(s) ('bend') for 2 target(s)", true);
}

TEST_F(BadChannels, AValueThatIsNotANumber)
{
  Expect(MakeTable({ Numbers("frame", { 1, 2, 3 }), Numbers("bend", { 0, 0.5, 1 }),
           Texts("twist", { "0", "0.1", "abc" }) }),
    "the channels table (input 4): row 2 (CSV row 4): column 'twist': 'abc' is not a number", true);
}

TEST_F(BadChannels, AFrameThatIsNotANumber)
{
  Expect(MakeTable(
           { Texts("frame", { "1", "" }), Numbers("bend", { 0, 1 }), Numbers("twist", { 0, 0 }) }),
    "row 1 (CSV row 3): column 'frame': '' is not a number");
}

TEST_F(BadChannels, ANonFiniteWeight)
{
  Expect(MakeTable({ Numbers("frame", { 1 }), Numbers("bend", { NAN }), Numbers("twist", { 0 }) }),
    "row 0 (CSV row 2): column 'bend': 'nan' is not a number", true);
}

TEST_F(BadChannels, AShortRow)
{
  // vtkDelimitedTextReader's table where the last row has one value fewer than the header: its
  // last column is a row short (vtkTable::AddColumn would refuse it; the reader sets the row
  // data directly). Read past its end, this was undefined behaviour.
  vtkSmartPointer<vtkTable> table =
    MakeTable({ Numbers("frame", { 1, 2 }), Numbers("bend", { 0, 1 }) });
  table->GetRowData()->AddArray(Numbers("twist", { 0 }));
  Expect(table,
    "row 1 (CSV row 3): column 'twist': no value (the row has fewer values than the header)", true);
}

TEST_F(BadChannels, NoRows)
{
  Expect(MakeTable({ Numbers("frame", {}), Numbers("bend", {}), Numbers("twist", {}) }),
    "the channels table (input 4) has no rows after the header");
}

TEST_F(BadChannels, FramesThatDoNotIncrease)
{
  Expect(MakeTable({ Numbers("frame", { 1, 3, 3 }), Numbers("bend", { 0, 1, 1 }),
           Numbers("twist", { 0, 0, 0 }) }),
    "row 2 (CSV row 4): frame 3 does not follow frame 3 (frames must increase)");
}
