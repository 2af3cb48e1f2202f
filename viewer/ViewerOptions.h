// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's command line: the options with their defaults, and a parser that
// checks every number (a value that is not a number, or out of its range, is an error).
#ifndef ViewerOptions_h
#define ViewerOptions_h

#include <string>
#include <vector>

namespace springblend_viewer
{

/// What the command line asks for.
struct ViewerOptions
{
  std::vector<std::string> Files; ///< the source, then the targets (PLY, VTP, legacy VTK, OBJ)
  std::string Obstacle;           ///< "sphere", a closed surface file, or empty: none
  std::string Screenshot;         ///< render one frame to this PNG and exit; empty: interactive
  double Alpha = 0.5;             ///< the first Alpha, in [-0.5, 1.5] as the keys allow
  int Width = 960;                ///< the window's size in screen coordinates
  int Height = 640;
  int DragBenchmarkFrames = 0; ///< > 0: run the drag benchmark through this many frames
};

/// Parse argv into `options`. Returns true when the viewer should run; false when it should
/// exit with `exitCode`, after a one-line error on stderr (1 for a bad value, 2 for an
/// unknown option, a missing value or too few files, which also print the usage).
bool ParseViewerOptions(int argc, char* argv[], ViewerOptions& options, int& exitCode);

} // namespace springblend_viewer

#endif
