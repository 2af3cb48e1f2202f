// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer: the spring blend, live. A GLFW window (OpenGL 3.2 core) with VTK
// rendering into it through vtkGenericOpenGLRenderWindow; every change of Alpha or of the
// obstacle re-solves the blend (warm-started) and shows it.
//
//   springblend-viewer SOURCE TARGET... [--obstacle sphere|FILE] [--alpha A]
//                      [--screenshot OUT.png] [--size W H] [--drag-benchmark N]
//
// The shapes are PLY, OBJ, OFF, VTP or legacy VTK surfaces with the same points and cells.
// VTK's messages come as one line each, `springblend-viewer: error: FILE: ...`
// (vtkSpringBlendOutputWindow, the springblend tool's message path).
// --drag-benchmark N drags the obstacle (or Alpha) through N frames and prints the frame rate.
//
// Keys: Left/Right or the wheel change Alpha, 1..9 pick the target, drag (left) orbits, drag
// (right, or Shift+left) moves the obstacle in the view plane, c switches the colouring
// (strain / triangle area distortion), l shows the linear blend beside, s saves a screenshot,
// Esc quits.
//
// The units: ViewerOptions (the command line), SurfaceReading (the shape files), BlendWorker
// (the solver thread), ViewerScene (the VTK picture), Viewer (the state between them),
// GlfwWindow (the window and the input), DragBenchmark.
#include "DragBenchmark.h"
#include "GlfwWindow.h"
#include "Viewer.h"
#include "ViewerOptions.h"

#include "vtkSpringBlendOutputWindow.h"

using namespace springblend_viewer;

namespace
{

/// The window as the user sees it, or one screenshot: the solves run on the worker.
int RunWithWorker(Viewer& viewer, GlfwWindow& window, const std::string& screenshot)
{
  viewer.StartWorker(&GlfwWindow::Wake); // wake the event loop for a new frame
  int status = 0;
  if (!screenshot.empty())
  {
    status = viewer.Screenshot(screenshot) ? 0 : 1;
  }
  else
  {
    window.RunUntilClosed();
  }
  viewer.StopWorker();
  return status;
}

} // namespace

int main(int argc, char* argv[])
{
  ViewerOptions options;
  int exitCode = 0;
  if (!ParseViewerOptions(argc, argv, options, exitCode))
  {
    return exitCode;
  }
  vtkSpringBlendOutputWindow* messages = vtkSpringBlendOutputWindow::Install("springblend-viewer");
  messages->AddInputName("the source", options.Files[0].c_str());
  for (size_t k = 1; k < options.Files.size(); ++k)
  {
    messages->AddInputName(("target " + std::to_string(k)).c_str(), options.Files[k].c_str());
  }
  if (!options.Obstacle.empty() && options.Obstacle != "sphere")
  {
    messages->AddInputName("obstacle 1", options.Obstacle.c_str());
  }
  GlfwWindow window; // declared first: it outlives the viewer's renderer
  Viewer viewer;
  if (!viewer.Load(options))
  {
    return 1;
  }
  const bool interactive = options.Screenshot.empty() && options.DragBenchmarkFrames == 0;
  if (!window.Open(options.Width, options.Height, interactive))
  {
    return 1;
  }
  viewer.AttachTo(window.GetRenderWindow());
  // The first blend (network build included) before the window shows anything.
  if (!viewer.ShowFirstBlend())
  {
    return 1;
  }
  window.ConnectInput(viewer);
  const int status = options.DragBenchmarkFrames > 0
    ? RunDragBenchmark(viewer, window, options.DragBenchmarkFrames)
    : RunWithWorker(viewer, window, options.Screenshot);
  window.Close();
  return status;
}
