// SPDX-License-Identifier: BSD-3-Clause
// Helpers for the vtkSpringBlendFilter tests: an observer that collects errors and warnings,
// with the shared VTK helpers of testing/ (shapes as vtkPolyData, PLY reading, field data).
#pragma once

#include "TestPolyData.h"

#include "vtkCommand.h"
#include "vtkObject.h"

#include <string>
#include <vector>

namespace springblend_test
{

/// Collects error and warning messages of the objects it observes.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string message = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? Errors : Warnings).push_back(message);
  }
  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool HasError(const std::string& text) const { return Contains(Errors, text); }
  bool HasWarning(const std::string& text) const { return Contains(Warnings, text); }
  std::string AllErrors() const
  {
    std::string all;
    for (const std::string& e : Errors)
    {
      all += e + "\n";
    }
    return all;
  }
  std::vector<std::string> Errors, Warnings;

  static bool Contains(const std::vector<std::string>& messages, const std::string& text)
  {
    for (const std::string& m : messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

} // namespace springblend_test
