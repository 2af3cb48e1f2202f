// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpringBlendOutputWindow.h"

#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

vtkStandardNewMacro(vtkSpringBlendOutputWindow);

namespace
{

bool StartsWith(const std::string& text, const std::string& prefix)
{
  return text.compare(0, prefix.size(), prefix) == 0;
}

/// The message of VTK's "ERROR: In file, line N\nvtkClass (0x...): message\n\n" as one line.
std::string MessageOnly(const std::string& text)
{
  std::istringstream lines(text);
  std::string line, message;
  bool first = true;
  while (std::getline(lines, line))
  {
    // "ERROR: In file, line N", "Warning: In ...", "Generic Warning: In ..."
    if (first && line.find(": In ") != std::string::npos &&
      line.find(", line ") != std::string::npos)
    {
      first = false;
      continue;
    }
    first = false;
    // "vtkClass (0x1234): " before the message.
    const size_t open = line.find(" (0x");
    const size_t close = line.find("): ");
    if (message.empty() && StartsWith(line, "vtk") && open != std::string::npos &&
      close != std::string::npos && open < close && line.find(' ') == open)
    {
      line = line.substr(close + 3);
    }
    const size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos)
    {
      continue;
    }
    const size_t end = line.find_last_not_of(" \t\r");
    message += (message.empty() ? "" : " ") + line.substr(begin, end - begin + 1);
  }
  return message;
}

/// Whether `text` continues with a word character at `position` (so "target 1" does not match
/// the start of "target 12").
bool WordGoesOn(const std::string& text, size_t position)
{
  return position < text.size() &&
    (std::isalnum(static_cast<unsigned char>(text[position])) || text[position] == '_');
}

} // namespace

vtkSpringBlendOutputWindow* vtkSpringBlendOutputWindow::Install(const char* program)
{
  vtkSpringBlendOutputWindow* window = vtkSpringBlendOutputWindow::New();
  window->SetProgramName(program);
  vtkOutputWindow::SetInstance(window);
  window->Delete(); // the instance holds it
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return window;
}

void vtkSpringBlendOutputWindow::AddInputName(const char* name, const char* file)
{
  if (name && file)
  {
    this->InputNames.emplace_back(name, file);
    // Longest names first: "the source surface" before "the source".
    std::stable_sort(this->InputNames.begin(), this->InputNames.end(),
      [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  }
}

void vtkSpringBlendOutputWindow::RemoveAllInputNames()
{
  this->InputNames.clear();
}

std::string vtkSpringBlendOutputWindow::Clean(const char* text) const
{
  std::string message = MessageOnly(text ? text : "");
  if (message.find("returned failure for request") != std::string::npos)
  {
    return std::string();
  }
  std::string lead;
  for (const auto& [name, file] : this->InputNames)
  {
    if (lead.empty() && StartsWith(message, name + " "))
    {
      lead = file;
      message = message.substr(name.size() + 1);
    }
  }
  for (const auto& [name, file] : this->InputNames)
  {
    for (size_t at = message.find(name); at != std::string::npos; at = message.find(name, at))
    {
      if (WordGoesOn(message, at + name.size()) || (at > 0 && WordGoesOn(message, at - 1)))
      {
        at += name.size();
        continue;
      }
      // The source keeps its role in the sentence: "the source a.ply".
      const std::string replacement = StartsWith(name, "the source") ? name + " " + file : file;
      message.replace(at, name.size(), replacement);
      at += replacement.size();
    }
  }
  return lead.empty() ? message : lead + ": " + message;
}

void vtkSpringBlendOutputWindow::Report(const char* text, bool error)
{
  const std::string line = this->Clean(text);
  if (line.empty())
  {
    return;
  }
  std::lock_guard<std::recursive_mutex> guard(this->Lock);
  if (error)
  {
    this->LastError = line;
  }
  else if (!this->WarningsShown.insert(line).second)
  {
    return; // said once already
  }
  if (error ? this->PrintErrors : this->PrintWarnings)
  {
    std::cerr << this->ProgramName << (error ? ": error: " : ": warning: ") << line << std::endl;
  }
  this->InvokeEvent(
    error ? vtkCommand::ErrorEvent : vtkCommand::WarningEvent, const_cast<char*>(line.c_str()));
}

void vtkSpringBlendOutputWindow::DisplayText(const char*) {}

void vtkSpringBlendOutputWindow::DisplayErrorText(const char* text)
{
  this->Report(text, true);
}

void vtkSpringBlendOutputWindow::DisplayWarningText(const char* text)
{
  this->Report(text, false);
}

void vtkSpringBlendOutputWindow::DisplayGenericWarningText(const char* text)
{
  this->Report(text, false);
}

void vtkSpringBlendOutputWindow::DisplayDebugText(const char*) {}

void vtkSpringBlendOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProgramName: " << this->ProgramName << "\n";
  os << indent << "PrintErrors: " << this->PrintErrors << "\n";
  os << indent << "PrintWarnings: " << this->PrintWarnings << "\n";
}
