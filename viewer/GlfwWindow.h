// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's window: a GLFW window with an OpenGL 3.2 core context that VTK renders
// into through vtkGenericOpenGLRenderWindow, and the keys and the mouse passed to the Viewer.
#ifndef GlfwWindow_h
#define GlfwWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkNew.h"

struct GLFWwindow;

namespace springblend_viewer
{

class Viewer;

/// The GLFW window and its VTK render window. The input callbacks find this object (and so
/// the viewer) through the window's user pointer. Not copyable (it owns the window).
class GlfwWindow
{
public:
  ~GlfwWindow() { this->Close(); }

  /// Start GLFW and open a `width` x `height` window, with vertical sync or not. False (after
  /// a message) when there is no display or no OpenGL 3.2 core context.
  bool Open(int width, int height, bool verticalSync);
  /// Release VTK's OpenGL resources while the context still exists, then the window and GLFW.
  void Close();

  vtkGenericOpenGLRenderWindow* GetRenderWindow() { return this->RenderWindow; }

  /// Pass the keys, the wheel, the mouse and resizes to `viewer` (see SpringBlendViewer.cxx).
  void ConnectInput(Viewer& viewer);

  /// Handle the events that are waiting.
  void PollEvents();
  /// Until the window is closed (Esc), draw a frame and wait for an event or a tenth of a
  /// second.
  void RunUntilClosed();
  /// Wake the event loop; safe on any thread (the worker calls it when a frame is ready).
  static void Wake();

private:
  void ConnectContext();
  static GlfwWindow& Of(GLFWwindow* window);
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void OnScroll(GLFWwindow* window, double dx, double dy);
  static void OnButton(GLFWwindow* window, int button, int action, int mods);
  static void OnCursor(GLFWwindow* window, double x, double y);
  static void OnResize(GLFWwindow* window, int width, int height);

  GLFWwindow* Window = nullptr;
  bool Started = false; ///< whether glfwInit succeeded (and glfwTerminate is due)
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  Viewer* Input = nullptr; ///< where the events go
  double LastX = 0, LastY = 0;
  bool Orbiting = false, Dragging = false;
};

} // namespace springblend_viewer

#endif
