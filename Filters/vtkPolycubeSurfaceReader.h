/**
 * @class   vtkPolycubeSurfaceReader
 * @brief   Reads an OFF or OBJ polygon surface with the library's own parsers (by the file's extension).
 *
 * VTK 9.2 and ParaView 5.11 read OBJ, PLY, STL, VTP and VTK but not OFF; this reader fills that gap (the CGAL
 * demo meshes are OFF), and reads OBJ too so that a malformed OBJ file gets an error naming the file, the
 * line and what is wrong (VTK's OBJ reader reports binary garbage with a message that cannot be decoded, and
 * reads "nan" as a number). Plain "OFF" only (no COFF/NOFF/4OFF; a per-face colour after the vertex indices
 * is skipped); OBJ vertices and faces (texture and normal indices and other statements are skipped). A
 * non-finite coordinate is an error naming its vertex.
 */
#ifndef vtkPolycubeSurfaceReader_h
#define vtkPolycubeSurfaceReader_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeSurfaceReader* New();
  vtkTypeMacro(vtkPolycubeSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when the file starts like an OFF file (for ParaView's reader selection: the plugin registers this
  /// reader for .off; ParaView's own reader keeps .obj).
  int CanReadFile(const char* fileName);

protected:
  vtkPolycubeSurfaceReader();
  ~vtkPolycubeSurfaceReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkPolycubeSurfaceReader(const vtkPolycubeSurfaceReader&) = delete;
  void operator=(const vtkPolycubeSurfaceReader&) = delete;
};

#endif
