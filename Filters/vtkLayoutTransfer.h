/**
 * @class   vtkLayoutTransfer
 * @brief   The quad layout on the user's own model: the quad mesh carried back through the polycube map.
 *
 * Polycube-map tools give the polycube as a surface with the model's connectivity: vertex i of the polycube
 * is vertex i of the model, deformed. Inputs: port 0 the quad mesh (vtkQuadGrid's first output: each point's
 * place on the input polycube, InputPolycubePoint, and each quad's FaceId); port 1 the model (the original
 * surface: the polycube's points and cells, at other positions); port 2 the input polycube surface
 * (vtkPolycubeExtract's second output: InputPointId, InputCellId, FaceId). Each quad-mesh point is located
 * in its triangle of the polycube surface, on its face, and placed on the model's triangle with the same
 * vertices at the same barycentric coordinates (polycube::PlaceOnModel).
 *
 * Output port 0: the quad mesh on the model (same cells and arrays: PatchId, PatchColor, Valence,
 * Singular, ...), field data NumberOfPatches and NumberOfSingularVertices recounted on it (they must equal
 * the quad mesh's), ModelUnlocatedPoints and ModelLocationDistance. Output port 1: the separatrices on the
 * model, as polylines (SeparatrixId), traced on the mapped quad mesh.
 *
 * Errors: the model must have the polycube's number of points and cells and the same points in every cell
 * (the message names the first cell that differs); inputs without the arrays above are named.
 */
#ifndef vtkLayoutTransfer_h
#define vtkLayoutTransfer_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkLayoutTransfer : public vtkPolycubeAlgorithm
{
public:
  static vtkLayoutTransfer* New();
  vtkTypeMacro(vtkLayoutTransfer, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The model (port 1) and the input polycube surface (port 2), beside SetInputConnection for the quad mesh.
  void SetModelConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPolycubeSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkLayoutTransfer();
  ~vtkLayoutTransfer() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

private:
  vtkLayoutTransfer(const vtkLayoutTransfer&) = delete;
  void operator=(const vtkLayoutTransfer&) = delete;
};

#endif
