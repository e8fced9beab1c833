/**
 * @class   vtkPolycubeMeditWriter
 * @brief   Writes a hexahedral vtkUnstructuredGrid as a MEDIT .mesh file (HexaLab and most hex tools read it).
 *
 * `Vertices` and `Hexahedra`; each hexahedron's reference is its ReferenceArray value + 1 (default array
 * "BlockId", so the reference is the block id + 1), or 1 without the array. Every cell must be a
 * VTK_HEXAHEDRON (an error names the first that is not).
 */
#ifndef vtkPolycubeMeditWriter_h
#define vtkPolycubeMeditWriter_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkWriter.h"

#include <string>

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeMeditWriter : public vtkWriter
{
public:
  static vtkPolycubeMeditWriter* New();
  vtkTypeMacro(vtkPolycubeMeditWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Integer cell array giving each hexahedron's reference (value + 1); default "BlockId"; empty for none.
  vtkSetStdStringFromCharMacro(ReferenceArray);
  vtkGetCharFromStdStringMacro(ReferenceArray);
  ///@}

protected:
  vtkPolycubeMeditWriter() = default;
  ~vtkPolycubeMeditWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  std::string ReferenceArray = "BlockId";

private:
  vtkPolycubeMeditWriter(const vtkPolycubeMeditWriter&) = delete;
  void operator=(const vtkPolycubeMeditWriter&) = delete;
};

#endif
