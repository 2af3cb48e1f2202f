// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendSurfaceReader
 * @brief   read a corresponding surface, the reader chosen by the file's extension
 *
 * The one place that maps a file's extension (any case) to a reader that keeps the file's
 * vertex list as the points, in order: .ply (vtkPLYReader, one point per vertex, not per
 * textured corner), .obj (vtkSpringBlendOBJReader), .off (vtkSpringBlendOFFReader), .vtp
 * (vtkXMLPolyDataReader) and .vtk (vtkPolyDataReader). The command line, the Python package,
 * the viewer and the tests all read through it. STL (no vertex correspondence) and .vtu (a
 * volume grid) are refused with the reason; so is any other extension, naming the ones read.
 *
 * A refused or unreadable file gives an error naming the file, and an empty output.
 *
 * @sa vtkSpringBlendOBJReader vtkSpringBlendOFFReader
 */
#ifndef vtkSpringBlendSurfaceReader_h
#define vtkSpringBlendSurfaceReader_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class SPRINGBLENDIO_EXPORT vtkSpringBlendSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSpringBlendSurfaceReader* New();
  vtkTypeMacro(vtkSpringBlendSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The surface file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// The extensions read, in order: ".ply, .obj, .off, .vtp, .vtk".
  static std::string GetSupportedExtensions();
  /// Empty where the extension of `fileName` names a format read here; else one line,
  /// `FILE: why it is not read`.
  static std::string GetRefusal(const std::string& fileName);

protected:
  vtkSpringBlendSurfaceReader();
  ~vtkSpringBlendSurfaceReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkSpringBlendSurfaceReader(const vtkSpringBlendSurfaceReader&) = delete;
  void operator=(const vtkSpringBlendSurfaceReader&) = delete;
};

#endif
