/**
 * @class   vtkHexTransfer
 * @brief   The hex mesh of the user's own solid: the polycube's hex mesh carried into the model.
 *
 * vtkLayoutTransfer's volume twin. Inputs: port 0 the hex mesh (vtkHexGrid's first output: BlockId per cell,
 * SurfaceFaceId and InputPolycubePoint per point); port 1 the model (the polycube's connectivity, other
 * positions); port 2 the input polycube surface (vtkPolycubeExtract's second output). Each boundary point of
 * the hex mesh is placed on the model as vtkLayoutTransfer places the quad layout's points (the same points
 * land at the same places); with Padding, a layer of hexahedra is added between the boundary and the rest
 * (each of its hexahedra has one face on the surface); with SlideBoundary the boundary quads are evened out on
 * the model (RelaxRounds); the inner points are solved for in the model (harmonic,
 * then untangled and shaped by the foldover-free energy against their polycube shapes), the poorest hexahedra's
 * neighbourhood is shaped again with them weighing more (ReshapePasses), then their points are moved one at a
 * time where the worst around them is better (ImproveSweeps), and every point where the mean around it is
 * larger, the worst kept (SmoothSweeps; polycube::CarryHexMeshToModel). A hexahedron that stays inverted is an
 * error naming it.
 *
 * Output port 0: vtkUnstructuredGrid of VTK_HEXAHEDRON cells on the model; cell data BlockId, BlockColor (the
 * polycube's blocks; a padding hexahedron takes the block of the hexahedron it covers), ScaledJacobian,
 * PaddingLayer; field data the input's (NumberOfBlocks, ...) with NumberOfHexahedra recounted,
 * MinScaledJacobian, MeanScaledJacobian, InvertedHexahedra (0), the same three after the harmonic extension
 * (Harmonic...), after the untangling (Untangled...), after the reshaping (Reshaped...) and after the worst's
 * improvement (Improved...; min and mean), PaddingHexahedra,
 * SlidingPoints, UntangleRounds, RelaxRounds, RelaxLeastCornerBefore and RelaxLeastCornerAfter (the boundary
 * quads' smallest corner det J, relative to its target, before and after they are evened out), ReshapePasses,
 * ImproveSweeps, ImproveMoves, SmoothSweeps, SmoothMoves, ModelVolume, HexMeshVolume, ModelUnlocatedPoints and
 * ModelLocationDistance.
 */
#ifndef vtkHexTransfer_h
#define vtkHexTransfer_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkHexTransfer : public vtkPolycubeAlgorithm
{
public:
  static vtkHexTransfer* New();
  vtkTypeMacro(vtkHexTransfer, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The model (port 1) and the input polycube surface (port 2), beside SetInputConnection for the hex mesh.
  void SetModelConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPolycubeSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

  ///@{
  /// The padding layer: one layer of hexahedra between the boundary and the inside, so no hexahedron has two
  /// faces on the surface (where the model is smooth across a polycube edge such a hexahedron is flattened).
  /// Default on.
  vtkSetMacro(Padding, bool);
  vtkGetMacro(Padding, bool);
  vtkBooleanMacro(Padding, bool);
  ///@}

  ///@{
  /// Boundary points slide on the model while the boundary is evened out and the inside untangled (a move in
  /// the tangent plane, walked on the surface: polycube::SurfaceSliding); those on a polycube edge that runs
  /// along a sharp feature of the model (edges turning by more than polycube::kFeatureAngleDegrees) walk
  /// along it, and those at its corners stay where the surface layout puts them. Off: every boundary point
  /// stays where the surface map puts it. Default on.
  vtkSetMacro(SlideBoundary, bool);
  vtkGetMacro(SlideBoundary, bool);
  vtkBooleanMacro(SlideBoundary, bool);
  ///@}

  ///@{
  /// Rounds of the foldover-free untangling at most (each up to 60 quasi-Newton steps); it stops earlier
  /// once nothing is folded and the energy no longer falls. While something is still folded and the most
  /// folded corner keeps improving, rounds go on past it, up to four times as many. Default 100.
  vtkSetMacro(UntangleRounds, int);
  vtkGetMacro(UntangleRounds, int);
  static double GetUntangleRoundsMinValue();
  static double GetUntangleRoundsMaxValue();
  ///@}

  ///@{
  /// With SlideBoundary: rounds at most of evening out the boundary quads on the model before the inside is
  /// solved for (the 2D foldover-free energy of the quads' corners against their polycube shapes, only the
  /// boundary moving: polycube::RelaxBoundaryOnModel); where the surface map is distorted they arrive as
  /// slivers or folded. 0 skips it. Default 100.
  vtkSetMacro(RelaxRounds, int);
  vtkGetMacro(RelaxRounds, int);
  static double GetRelaxRoundsMinValue();
  static double GetRelaxRoundsMaxValue();
  ///@}

  ///@{
  /// Passes at most of reshaping the neighbourhood of the hexahedra whose scaled Jacobian is below 0.5 after the
  /// untangling: the untangling's energy again, over the hexahedra within three rings of them, theirs weighing
  /// more each pass; a pass is kept only when the worst rises and nothing inverts
  /// (polycube::ReshapeAroundWorstHexahedra). 0 skips it. Default 5.
  vtkSetMacro(ReshapePasses, int);
  vtkGetMacro(ReshapePasses, int);
  static double GetReshapePassesMinValue();
  static double GetReshapePassesMaxValue();
  ///@}

  ///@{
  /// Sweeps at most of improving the worst hexahedra after the reshaping: each point of a hexahedron whose
  /// scaled Jacobian is below 0.5 moves (inside, on the model's surface, or along the feature it follows)
  /// where the smallest scaled Jacobian around it is larger, never smaller (polycube::ImproveWorstHexahedra).
  /// 0 skips it. Default 20.
  vtkSetMacro(ImproveSweeps, int);
  vtkGetMacro(ImproveSweeps, int);
  static double GetImproveSweepsMinValue();
  static double GetImproveSweepsMaxValue();
  ///@}

  ///@{
  /// Sweeps at most of raising the mean scaled Jacobian after that: every point moves as above, where its
  /// hexahedra's mean is larger and their smallest no smaller (up to 0.5); it stops once a sweep raises the mean
  /// by less than 5e-4 (polycube::RaiseMeanScaledJacobian). 0 skips it. Default 20.
  vtkSetMacro(SmoothSweeps, int);
  vtkGetMacro(SmoothSweeps, int);
  static double GetSmoothSweepsMinValue();
  static double GetSmoothSweepsMaxValue();
  ///@}

protected:
  vtkHexTransfer();
  ~vtkHexTransfer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  bool Padding = true;
  bool SlideBoundary = true;
  int UntangleRounds;
  int RelaxRounds;
  int ReshapePasses;
  int ImproveSweeps;
  int SmoothSweeps;

private:
  vtkHexTransfer(const vtkHexTransfer&) = delete;
  void operator=(const vtkHexTransfer&) = delete;
};

#endif
