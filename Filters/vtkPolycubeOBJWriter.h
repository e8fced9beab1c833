/**
 * @class   vtkPolycubeOBJWriter
 * @brief   Writes polygons as OBJ with one group ("g") per value of an integer cell array.
 *
 * VTK's vtkOBJWriter drops cell arrays, so a quad layout saved with it opens in Blender or MeshLab as one
 * undivided mesh. This writer keeps the layout: with the default GroupArray "PatchId" each patch becomes
 * the group "patch_<id>". Without the array (or with GroupArray empty) it writes one group-less mesh.
 */
#ifndef vtkPolycubeOBJWriter_h
#define vtkPolycubeOBJWriter_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkWriter.h"

#include <string>

class vtkPolyData;

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeOBJWriter : public vtkWriter
{
public:
  static vtkPolycubeOBJWriter* New();
  vtkTypeMacro(vtkPolycubeOBJWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Integer cell array whose values name the groups (default "PatchId"); empty for no groups.
  vtkSetStdStringFromCharMacro(GroupArray);
  vtkGetCharFromStdStringMacro(GroupArray);
  ///@}

  ///@{
  /// Prefix of the group names (default "patch_").
  vtkSetStdStringFromCharMacro(GroupPrefix);
  vtkGetCharFromStdStringMacro(GroupPrefix);
  ///@}

protected:
  vtkPolycubeOBJWriter() = default;
  ~vtkPolycubeOBJWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  std::string GroupArray = "PatchId";
  std::string GroupPrefix = "patch_";

private:
  vtkPolycubeOBJWriter(const vtkPolycubeOBJWriter&) = delete;
  void operator=(const vtkPolycubeOBJWriter&) = delete;
};

#endif
