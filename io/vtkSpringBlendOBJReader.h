// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOBJReader
 * @brief   read an OBJ surface with its `v` list as the points, in file order
 *
 * Blendshapes need every shape's points in the same order. VTK's vtkOBJReader makes one point
 * per distinct v/vt/vn corner, so a mesh exported with texture coordinates or normals comes
 * in with more points than it has vertices and the correspondence with its poses is lost.
 * This reader keeps the `v` list: point i is the (i+1)-th `v` line. Faces (`f`) become
 * polygons in file order; corners may be `v`, `v/vt`, `v//vn` or `v/vt/vn`, and negative
 * indices count back from the last vertex read. Texture coordinates, normals, groups and
 * materials are ignored.
 *
 * A malformed file gives an error naming the file and the line, and an empty output.
 *
 * @sa vtkSpringBlendOBJWriter
 */
#ifndef vtkSpringBlendOBJReader_h
#define vtkSpringBlendOBJReader_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class SPRINGBLENDIO_EXPORT vtkSpringBlendOBJReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSpringBlendOBJReader* New();
  vtkTypeMacro(vtkSpringBlendOBJReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The OBJ file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// Whether the file looks like an OBJ file (for ParaView's reader choice).
  static int CanReadFile(const char* fileName);

protected:
  vtkSpringBlendOBJReader();
  ~vtkSpringBlendOBJReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkSpringBlendOBJReader(const vtkSpringBlendOBJReader&) = delete;
  void operator=(const vtkSpringBlendOBJReader&) = delete;
};

#endif
