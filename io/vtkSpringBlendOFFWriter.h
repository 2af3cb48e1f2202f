// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOFFWriter
 * @brief   write a surface as OFF with its points as the vertex list, in order
 *
 * The counterpart of vtkSpringBlendOFFReader: `OFF`, the counts, point i as the (i+1)-th
 * vertex line and every polygon as a face line `n i_0 ... i_{n-1}` (0-based). Vertex, line
 * and strip cells are not written.
 */
#ifndef vtkSpringBlendOFFWriter_h
#define vtkSpringBlendOFFWriter_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class SPRINGBLENDIO_EXPORT vtkSpringBlendOFFWriter : public vtkWriter
{
public:
  static vtkSpringBlendOFFWriter* New();
  vtkTypeMacro(vtkSpringBlendOFFWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The OFF file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkSpringBlendOFFWriter() = default;
  ~vtkSpringBlendOFFWriter() override = default;
  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;

private:
  vtkSpringBlendOFFWriter(const vtkSpringBlendOFFWriter&) = delete;
  void operator=(const vtkSpringBlendOFFWriter&) = delete;
};

#endif
