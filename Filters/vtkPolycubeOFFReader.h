/**
 * @class   vtkPolycubeOFFReader
 * @brief   Reads an OFF (Object File Format) polygon surface, as the CGAL demo meshes are stored.
 *
 * VTK 9.2 and ParaView 5.11 read OBJ, PLY, STL, VTP and VTK but not OFF; this reader fills the gap so every
 * input format a user brings reaches vtkPolycubeExtract. Plain "OFF" only (no COFF/NOFF/4OFF); a per-face
 * colour after the vertex indices is skipped. Malformed files fail with the file name and line.
 */
#ifndef vtkPolycubeOFFReader_h
#define vtkPolycubeOFFReader_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeOFFReader* New();
  vtkTypeMacro(vtkPolycubeOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when the file starts like an OFF file (for ParaView's reader selection).
  int CanReadFile(const char* fileName);

protected:
  vtkPolycubeOFFReader();
  ~vtkPolycubeOFFReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkPolycubeOFFReader(const vtkPolycubeOFFReader&) = delete;
  void operator=(const vtkPolycubeOFFReader&) = delete;
};

#endif
