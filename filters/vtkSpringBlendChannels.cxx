// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendChannels.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include "springblend/Types.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <locale>
#include <sstream>
#include <string>

namespace springblend_vtk
{

namespace
{

const char* const TableName = "the channels table (input 4)";

std::string Trimmed(const std::string& text)
{
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto first = std::find_if_not(text.begin(), text.end(), blank);
  const auto last = std::find_if_not(text.rbegin(), text.rend(), blank).base();
  return first < last ? std::string(first, last) : std::string();
}

std::string ColumnName(vtkTable* table, vtkIdType column)
{
  const char* name = table->GetColumnName(column);
  return name ? Trimmed(name) : std::string();
}

std::string ColumnLabel(vtkTable* table, vtkIdType column)
{
  const std::string name = ColumnName(table, column);
  return name.empty() ? "column " + std::to_string(column) + " (no name)" : "column '" + name + "'";
}

/// Rows as vtkTable and ParaView's spreadsheet count them, and as the CSV file does.
std::string RowLabel(vtkIdType row)
{
  return "row " + std::to_string(row) + " (CSV row " + std::to_string(row + 2) + ")";
}

std::string Format(double value)
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << value;
  return out.str();
}

/// The index of the `frame` column; throws naming the columns there are.
vtkIdType FrameColumn(vtkTable* table)
{
  const vtkIdType columns = table ? table->GetNumberOfColumns() : 0;
  if (columns == 0)
  {
    throw springblend::Error(std::string(TableName) +
      " has no columns: connect a table with a 'frame' column and one weight column per target "
      "(a CSV file read by ParaView's CSV reader, for example)");
  }
  std::string names;
  for (vtkIdType c = 0; c < columns; ++c)
  {
    std::string name = ColumnName(table, c);
    std::transform(name.begin(), name.end(), name.begin(),
      [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (name == "frame")
    {
      return c;
    }
    names += (c ? ", '" : "'") + ColumnName(table, c) + "'";
  }
  throw springblend::Error(
    std::string(TableName) + " has no 'frame' column (its columns: " + names + ")");
}

void CheckRows(vtkTable* table)
{
  if (table->GetNumberOfRows() == 0)
  {
    throw springblend::Error(std::string(TableName) + " has no rows after the header");
  }
}

/// The number in `column` at `row`; throws naming the row, the column and the value.
double Value(vtkTable* table, vtkIdType column, vtkIdType row)
{
  vtkAbstractArray* array = table->GetColumn(column);
  if (array->GetNumberOfComponents() != 1)
  {
    throw springblend::Error(std::string(TableName) + ": " + ColumnLabel(table, column) + " has " +
      std::to_string(array->GetNumberOfComponents()) + " components, not one value per row");
  }
  if (row >= array->GetNumberOfTuples())
  {
    // A CSV reader makes a column shorter than the table where a row has fewer values than
    // the header has columns.
    throw springblend::Error(std::string(TableName) + ": " + RowLabel(row) + ": " +
      ColumnLabel(table, column) + ": no value (the row has fewer values than the header)");
  }
  double value = NAN;
  std::string text;
  if (vtkDataArray* numbers = vtkDataArray::SafeDownCast(array))
  {
    value = numbers->GetComponent(row, 0);
    text = Format(value);
  }
  else
  {
    // Parsed in the C locale (a GUI may have set a locale with decimal commas), all of it.
    text = Trimmed(array->GetVariantValue(row).ToString());
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    in >> value;
    if (text.empty() || in.fail() || !(in >> std::ws).eof())
    {
      value = NAN;
    }
  }
  if (!std::isfinite(value))
  {
    throw springblend::Error(std::string(TableName) + ": " + RowLabel(row) + ": " +
      ColumnLabel(table, column) + ": '" + text + "' is not a number");
  }
  return value;
}

/// The frame of `row`, which must follow the frame before it.
double Frame(vtkTable* table, vtkIdType column, vtkIdType row, const std::vector<double>& frames)
{
  const double frame = Value(table, column, row);
  if (!frames.empty() && frame <= frames.back())
  {
    throw springblend::Error(std::string(TableName) + ": " + RowLabel(row) + ": frame " +
      Format(frame) + " does not follow frame " + Format(frames.back()) +
      " (frames must increase)");
  }
  return frame;
}

} // namespace

std::vector<double> ReadChannelFrames(vtkTable* table)
{
  const vtkIdType frameColumn = FrameColumn(table);
  CheckRows(table);
  std::vector<double> frames;
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    frames.push_back(Frame(table, frameColumn, row, frames));
  }
  return frames;
}

Channels ReadChannels(vtkTable* table, size_t targetCount)
{
  const vtkIdType frameColumn = FrameColumn(table);
  std::vector<vtkIdType> weightColumns;
  std::string names;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    if (c != frameColumn)
    {
      names += (weightColumns.empty() ? "'" : ", '") + ColumnName(table, c) + "'";
      weightColumns.push_back(c);
    }
  }
  if (weightColumns.size() != targetCount)
  {
    throw springblend::Error(std::string(TableName) + " has " +
      std::to_string(weightColumns.size()) + " weight column(s)" +
      (names.empty() ? "" : " (" + names + ")") + " for " + std::to_string(targetCount) +
      " target(s): one per target, in order, besides 'frame'");
  }
  CheckRows(table);
  Channels channels;
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    const double frame = Frame(table, frameColumn, row, channels.Frames);
    std::vector<double> weights;
    for (vtkIdType column : weightColumns)
    {
      weights.push_back(Value(table, column, row));
    }
    channels.Frames.push_back(frame);
    channels.Weights.push_back(weights);
  }
  return channels;
}

size_t ChannelRowAtTime(const std::vector<double>& frames, double time)
{
  const double spacing =
    frames.size() > 1 ? (frames.back() - frames.front()) / (frames.size() - 1) : 1.0;
  const double slack = 1e-9 * std::max(spacing, 1e-300);
  const auto after = std::upper_bound(frames.begin(), frames.end(), time + slack);
  return after == frames.begin() ? 0 : static_cast<size_t>(after - frames.begin()) - 1;
}

} // namespace springblend_vtk
