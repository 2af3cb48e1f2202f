// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: the animation-channel table of vtkSpringBlendFilter's input
// 4 (a vtkTable, for example ParaView's CSV reader's output): a `frame` column and one weight
// column per target, the same table that `springblend animate --channels` reads.
#ifndef vtkSpringBlendChannels_h
#define vtkSpringBlendChannels_h

#include <cstddef>
#include <vector>

class vtkTable;

namespace springblend_vtk
{

/// The rows of a channels table.
struct Channels
{
  std::vector<double> Frames;               ///< #rows frames, strictly increasing
  std::vector<std::vector<double>> Weights; ///< #rows lists of the targets' weights, in order
};

/// The frame column of `table`: the column named `frame` (in any case, surrounding blanks
/// ignored), its values finite and strictly increasing. This is the only check of a channels
/// table: ParaView's, pvpython's and `springblend animate`'s (which reads its file with the
/// same CSV reader and hands it to the filter). Throws springblend::Error naming the
/// column and the row at fault (rows counted from 0 as in vtkTable and ParaView's spreadsheet,
/// with the CSV file's row, the header being row 1, beside it).
std::vector<double> ReadChannelFrames(vtkTable* table);

/// The frames and, per row, the weights of the targets: every column but `frame`, in table
/// order, one per target (targetCount of them). Numeric columns are taken as they are; string
/// columns (a CSV reader makes one of a column with a value that is not a number) are parsed
/// and the first value that is not a number is the error. Throws springblend::Error.
Channels ReadChannels(vtkTable* table, size_t targetCount);

/// The row that plays at `time`: the last row whose frame is at most the time (a frame holds
/// until the next one, as a file series holds its files; round-off of 1e-9 of the frame
/// spacing is forgiven), the first row before the first frame. `frames` must not be empty.
size_t ChannelRowAtTime(const std::vector<double>& frames, double time);

} // namespace springblend_vtk

#endif
