// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's window: the GLFW window and context, the observers through which VTK
// makes the context current and swaps the buffers, and the input callbacks.
#include "GlfwWindow.h"

#include "Viewer.h"

#include "vtkCallbackCommand.h"

#include <GLFW/glfw3.h>

#include <iostream>

namespace springblend_viewer
{

bool GlfwWindow::Open(int width, int height, bool verticalSync)
{
  if (!glfwInit())
  {
    std::cerr << "springblend-viewer: GLFW could not start (is there an X display?)\n";
    return false;
  }
  this->Started = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  this->Window = glfwCreateWindow(width, height, "SpringBlend", nullptr, nullptr);
  if (!this->Window)
  {
    std::cerr << "springblend-viewer: no OpenGL 3.2 core window could be made\n";
    this->Close();
    return false;
  }
  glfwSetWindowUserPointer(this->Window, this);
  glfwMakeContextCurrent(this->Window);
  glfwSwapInterval(verticalSync ? 1 : 0);
  this->ConnectContext();
  return true;
}

void GlfwWindow::ConnectContext()
{
  int framebufferWidth, framebufferHeight;
  glfwGetFramebufferSize(this->Window, &framebufferWidth, &framebufferHeight);
  vtkGenericOpenGLRenderWindow* window = this->RenderWindow;
  window->SetOwnContext(false);
  window->SetSize(framebufferWidth, framebufferHeight);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  vtkNew<vtkCallbackCommand> makeCurrent, isCurrent, frame;
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { glfwMakeContextCurrent(static_cast<GLFWwindow*>(client)); });
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void* data)
    { *static_cast<bool*>(data) = glfwGetCurrentContext() == static_cast<GLFWwindow*>(client); });
  frame->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { glfwSwapBuffers(static_cast<GLFWwindow*>(client)); });
  for (vtkCallbackCommand* command : { makeCurrent.Get(), isCurrent.Get(), frame.Get() })
  {
    command->SetClientData(this->Window);
  }
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);
  window->AddObserver(vtkCommand::WindowFrameEvent, frame);
  window->OpenGLInitContext();
}

void GlfwWindow::Close()
{
  if (this->Window)
  {
    this->RenderWindow->Finalize();
    glfwDestroyWindow(this->Window);
    this->Window = nullptr;
  }
  if (this->Started)
  {
    glfwTerminate();
    this->Started = false;
  }
}

void GlfwWindow::ConnectInput(Viewer& viewer)
{
  this->Input = &viewer;
  glfwSetKeyCallback(this->Window, OnKey);
  glfwSetScrollCallback(this->Window, OnScroll);
  glfwSetMouseButtonCallback(this->Window, OnButton);
  glfwSetCursorPosCallback(this->Window, OnCursor);
  glfwSetFramebufferSizeCallback(this->Window, OnResize);
}

void GlfwWindow::PollEvents()
{
  glfwPollEvents();
}

void GlfwWindow::RunUntilClosed()
{
  while (!glfwWindowShouldClose(this->Window))
  {
    this->Input->Render();
    glfwWaitEventsTimeout(0.1);
  }
}

void GlfwWindow::Wake()
{
  glfwPostEmptyEvent();
}

GlfwWindow& GlfwWindow::Of(GLFWwindow* window)
{
  return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
}

void GlfwWindow::OnKey(GLFWwindow* window, int key, int, int action, int)
{
  if (action == GLFW_RELEASE)
  {
    return;
  }
  Viewer& viewer = *Of(window).Input;
  if (key == GLFW_KEY_ESCAPE)
  {
    glfwSetWindowShouldClose(window, GLFW_TRUE);
  }
  else if (key == GLFW_KEY_RIGHT || key == GLFW_KEY_LEFT)
  {
    viewer.SetAlpha(viewer.GetAlpha() + (key == GLFW_KEY_RIGHT ? 0.05 : -0.05));
  }
  else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9)
  {
    viewer.SelectTarget(key - GLFW_KEY_0);
  }
  else if (key == GLFW_KEY_C)
  {
    viewer.ToggleColoring();
  }
  else if (key == GLFW_KEY_L)
  {
    viewer.ToggleLinear();
  }
  else if (key == GLFW_KEY_S)
  {
    viewer.SaveNumberedScreenshot();
  }
}

void GlfwWindow::OnScroll(GLFWwindow* window, double, double dy)
{
  Viewer& viewer = *Of(window).Input;
  viewer.SetAlpha(viewer.GetAlpha() + 0.02 * dy);
}

void GlfwWindow::OnButton(GLFWwindow* window, int button, int action, int mods)
{
  GlfwWindow& self = Of(window);
  glfwGetCursorPos(window, &self.LastX, &self.LastY);
  const bool pressed = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT ||
    (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT)))
  {
    self.Dragging = pressed;
  }
  else if (button == GLFW_MOUSE_BUTTON_LEFT)
  {
    self.Orbiting = pressed;
  }
}

void GlfwWindow::OnCursor(GLFWwindow* window, double x, double y)
{
  GlfwWindow& self = Of(window);
  const double dx = x - self.LastX, dy = y - self.LastY;
  self.LastX = x;
  self.LastY = y;
  if (self.Orbiting)
  {
    self.Input->Orbit(dx, dy);
  }
  else if (self.Dragging)
  {
    self.Input->DragObstacle(dx, dy);
  }
}

void GlfwWindow::OnResize(GLFWwindow* window, int width, int height)
{
  Of(window).RenderWindow->SetSize(width, height);
}

} // namespace springblend_viewer
