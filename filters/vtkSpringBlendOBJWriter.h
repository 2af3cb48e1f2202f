// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOBJWriter
 * @brief   write a surface as OBJ with its points as the `v` list, in order
 *
 * The counterpart of vtkSpringBlendOBJReader: point i becomes the (i+1)-th `v` line and every
 * polygon an `f` line with 1-based indices, so a blend written back keeps the artist's vertex
 * count, order and faces. Vertex, line and strip cells are not written.
 */
#ifndef vtkSpringBlendOBJWriter_h
#define vtkSpringBlendOBJWriter_h

#include "SpringBlendFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class SPRINGBLENDFILTERS_EXPORT vtkSpringBlendOBJWriter : public vtkWriter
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

protected:
  vtkSpringBlendOBJWriter() = default;
  ~vtkSpringBlendOBJWriter() override = default;
  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;

private:
  vtkSpringBlendOBJWriter(const vtkSpringBlendOBJWriter&) = delete;
  void operator=(const vtkSpringBlendOBJWriter&) = delete;
};

#endif
