// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's --drag-benchmark: the synchronous and the threaded drag, timed.
#include "DragBenchmark.h"

#include "GlfwWindow.h"
#include "Viewer.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace springblend_viewer
{
namespace
{

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Frame `f` of the drag: 10 frames one way, 10 back.
void Drag(Viewer& viewer, int f)
{
  const bool forth = f % 20 < 10;
  if (viewer.HasSphereObstacle())
  {
    viewer.DragObstacle(forth ? 4.0 : -4.0, 0.0);
  }
  else
  {
    viewer.SetAlpha(viewer.GetAlpha() + (forth ? 0.01 : -0.01));
  }
}

/// Every frame waits for its solve.
bool SynchronousDrag(Viewer& viewer, GlfwWindow& window, int frames)
{
  const auto start = Clock::now();
  double solve = 0.0, iterations = 0.0, factorizations = 0.0;
  for (int f = 0; f < frames; ++f)
  {
    Drag(viewer, f);
    std::unique_ptr<Frame> frame = viewer.SolveNow();
    if (!frame)
    {
      return false;
    }
    solve += frame->SolveMilliseconds;
    iterations += frame->Iterations;
    factorizations += frame->Factorizations;
    viewer.Show(std::move(frame));
    viewer.Render();
    window.PollEvents();
  }
  const double seconds = SecondsSince(start);
  std::printf("synchronous: %d frames in %.2f s: %.1f frames per second (%.1f ms per solve, "
              "%.1f Newton iterations and %.2f factorizations per solve)\n",
    frames, seconds, frames / seconds, solve / frames, iterations / frames,
    factorizations / frames);
  return true;
}

/// As the viewer runs: the mouse moves the obstacle every frame, the newest position is
/// solved while the window keeps drawing.
void ThreadedDrag(Viewer& viewer, GlfwWindow& window, int frames)
{
  viewer.StartWorker(nullptr);
  const int shownBefore = viewer.GetFramesShown();
  double age = 0.0;
  const auto start = Clock::now();
  for (int f = 0; f < frames; ++f)
  {
    Drag(viewer, f);
    const int shown = viewer.GetFramesShown();
    viewer.Render();
    if (viewer.GetFramesShown() > shown)
    {
      age += SecondsSince(viewer.GetShown()->Requested);
    }
    window.PollEvents();
    // At most 60 frames per second, as with vertical sync.
    const double frameEnd = (f + 1) / 60.0;
    const double now = SecondsSince(start);
    if (now < frameEnd)
    {
      std::this_thread::sleep_for(std::chrono::duration<double>(frameEnd - now));
    }
  }
  const double seconds = SecondsSince(start);
  const int shown = viewer.GetFramesShown() - shownBefore;
  std::printf("threaded: %d frames in %.2f s: %.1f frames per second, %d solved blends shown "
              "(%.1f per second, %.0f ms after their request on average)\n",
    frames, seconds, frames / seconds, shown, shown / seconds, shown ? 1000 * age / shown : 0.0);
  viewer.StopWorker();
}

} // namespace

int RunDragBenchmark(Viewer& viewer, GlfwWindow& window, int frames)
{
  viewer.Render();
  if (!SynchronousDrag(viewer, window, frames))
  {
    return 1;
  }
  ThreadedDrag(viewer, window, frames);
  return 0;
}

} // namespace springblend_viewer
