// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's --drag-benchmark: the frame rate of dragging the obstacle (or Alpha),
// solving every frame before drawing it, then with the solves on the worker thread.
#ifndef DragBenchmark_h
#define DragBenchmark_h

namespace springblend_viewer
{

class GlfwWindow;
class Viewer;

/// Drag the obstacle back and forth through the shape (or, without one, Alpha by 0.01 a
/// frame, a slider being dragged) through `frames` frames, first solving every frame before
/// drawing it, then with the solves on the worker thread as the viewer runs, and print the
/// frames drawn per second, the solved blends shown per second and how old a shown blend is.
/// The viewer shows its first blend and its worker is not running. Returns 0, or 1 when a
/// blend fails.
int RunDragBenchmark(Viewer& viewer, GlfwWindow& window, int frames);

} // namespace springblend_viewer

#endif
