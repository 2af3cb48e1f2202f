// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOutputWindow
 * @brief   VTK's messages as one line each: `PROGRAM: error: FILE: what is wrong`
 *
 * The one message path of SpringBlend's tools (the `springblend` command, the viewer): an
 * output window that turns every VTK error into one line `PROGRAM: error: ...` and every
 * warning into `PROGRAM: warning: ...` on stderr, without VTK's log formatting (`ERR|`,
 * colour codes, "ERROR: In file, line" and the object's address), and drops the pipeline's
 * "returned failure for request" dump that follows an algorithm's own error. The filter's
 * names for its inputs ("the source", "target 1", "obstacle 1") are replaced by the file
 * names the user typed (AddInputName), and a message that starts with an input's name leads
 * with its file: `target 1 has 4 points, the source has 2046` from files a.ply and b.ply is
 * `b.ply: has 4 points, the source a.ply has 2046`.
 *
 * Install() makes it VTK's output window and turns vtkLogger's stderr output off. Every
 * message also fires ErrorEvent or WarningEvent with the cleaned line as call data (a
 * `const char*`), so a caller can collect them; SetPrintErrors / SetPrintWarnings off leave
 * the printing to that caller. A repeated warning is said (printed and fired) once. Messages
 * from several threads are said one at a time.
 */
#ifndef vtkSpringBlendOutputWindow_h
#define vtkSpringBlendOutputWindow_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkOutputWindow.h"

#include <mutex>   // for std::recursive_mutex
#include <set>     // for std::set
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class SPRINGBLENDIO_EXPORT vtkSpringBlendOutputWindow : public vtkOutputWindow
{
public:
  static vtkSpringBlendOutputWindow* New();
  vtkTypeMacro(vtkSpringBlendOutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A new window for `program` made VTK's output window, with vtkLogger's stderr off.
  static vtkSpringBlendOutputWindow* Install(const char* program);

  ///@{
  /// The name that starts every line (default "springblend").
  vtkSetStdStringFromCharMacro(ProgramName);
  vtkGetCharFromStdStringMacro(ProgramName);
  ///@}

  ///@{
  /// Whether errors and warnings are printed on stderr (default on); the events fire anyway.
  vtkSetMacro(PrintErrors, bool);
  vtkGetMacro(PrintErrors, bool);
  vtkBooleanMacro(PrintErrors, bool);
  vtkSetMacro(PrintWarnings, bool);
  vtkGetMacro(PrintWarnings, bool);
  vtkBooleanMacro(PrintWarnings, bool);
  ///@}

  ///@{
  /// Messages name the input called `name` ("the source", "target 1") by `file`.
  void AddInputName(const char* name, const char* file);
  void RemoveAllInputNames();
  ///@}

  /// `text` as one line: VTK's prefixes removed, the inputs named by their files. Empty for
  /// the pipeline's "returned failure" dump.
  std::string Clean(const char* text) const;

  /// The last error's cleaned line since ClearLastError (empty when none).
  const char* GetLastError() const { return this->LastError.c_str(); }
  void ClearLastError() { this->LastError.clear(); }

  void DisplayText(const char*) override;
  void DisplayErrorText(const char*) override;
  void DisplayWarningText(const char*) override;
  void DisplayGenericWarningText(const char*) override;
  void DisplayDebugText(const char*) override;

protected:
  vtkSpringBlendOutputWindow() = default;
  ~vtkSpringBlendOutputWindow() override = default;

  void Report(const char* text, bool error);

  std::string ProgramName = "springblend";
  bool PrintErrors = true;
  bool PrintWarnings = true;
  std::vector<std::pair<std::string, std::string>> InputNames;
  std::set<std::string> WarningsShown;
  std::string LastError;
  std::recursive_mutex Lock; ///< messages come from worker threads too (the viewer's solver)

private:
  vtkSpringBlendOutputWindow(const vtkSpringBlendOutputWindow&) = delete;
  void operator=(const vtkSpringBlendOutputWindow&) = delete;
};

#endif
