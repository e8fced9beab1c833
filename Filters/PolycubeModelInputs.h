// The two inputs the transfers to the model share (vtkLayoutTransfer, vtkHexTransfer): the model the polycube
// was made from (the polycube's connectivity, other positions) and the input polycube's dense surface
// (vtkPolycubeExtract's second output), read and checked once; then points on the input polycube, each with
// its face, are placed on the model. Private to the module (not wrapped).
#ifndef PolycubeModelInputs_h
#define PolycubeModelInputs_h

#include "Layout/LayoutTransfer.h"
#include "Mesh/SurfaceMesh.h"

#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkPolyData;

struct PolycubeModelInputs
{
  polycube::SurfaceMesh model;   // the model (port 1)
  polycube::SurfaceMesh dense;   // the input polycube's surface (port 2)
  std::vector<int> densePointOfInput, denseCellFace, faceAxis;

  // Throws polycube::InputError naming the missing array, or the first cell where the model's connectivity
  // is not the polycube's.
  void Read(vtkPolyData* modelData, vtkPolyData* surfaceData);
  // `onInput`: points on the input polycube (world), each on face `pointFace` (checked against the faces).
  polycube::ModelPlacement Place(const std::vector<polycube::Vec3>& onInput, const std::vector<int>& pointFace,
    const char* what) const;
};

namespace PolycubeVTK
{
// The array `name` of `arrays`; throws InputError naming `what` when it is missing (or, with `data`, empty).
vtkDataArray* RequiredArray(vtkPolyData* data, vtkFieldData* arrays, const char* name, const char* what);
// The first component of every tuple, as ints.
std::vector<int> IntValues(vtkDataArray* a);
}

#endif
