// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOBJWriter
 * @brief   write a surface as OBJ with its points as the `v` list, in order
 *
 * The counterpart of vtkSpringBlendOBJReader: point i becomes the (i+1)-th `v` line and every
 * polygon an `f` line with 1-based indices, so a blend written back keeps the artist's vertex
 * count, order and faces. Vertex, line and strip cells are not written.
 *
 * With a TemplateFileName (the source shape's OBJ file), the template's text is written with
 * only the coordinates of its `v` lines replaced, in order, by the points: texture coordinates
 * (`vt`), normals (`vn`), face corners (`f v/vt/vn`), groups, materials, comments and anything
 * after a vertex's third coordinate (vertex colours) are kept byte for byte, so a textured
 * character comes back textured. The template must have one `v` line per point.
 */
#ifndef vtkSpringBlendOBJWriter_h
#define vtkSpringBlendOBJWriter_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class SPRINGBLENDIO_EXPORT vtkSpringBlendOBJWriter : public vtkWriter
{
public:
  static vtkSpringBlendOBJWriter* New();
  vtkTypeMacro(vtkSpringBlendOBJWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The OBJ file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The OBJ file whose text is copied with only its `v` coordinates replaced (empty, the
  /// default: write the `v` list and the faces alone).
  vtkSetStdStringFromCharMacro(TemplateFileName);
  vtkGetCharFromStdStringMacro(TemplateFileName);
  ///@}

protected:
  vtkSpringBlendOBJWriter() = default;
  ~vtkSpringBlendOBJWriter() override = default;
  void WriteData() override;
  /// The template's lines with the `v` coordinates replaced; false after an error.
  bool WriteFromTemplate(vtkPolyData* input, FILE* file);
  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  std::string TemplateFileName;

private:
  vtkSpringBlendOBJWriter(const vtkSpringBlendOBJWriter&) = delete;
  void operator=(const vtkSpringBlendOBJWriter&) = delete;
};

#endif
