/**
 * @class   vtkVoxelPolycube
 * @brief   Makes a polycube from any closed surface mesh by voxelization.
 *
 * For users without a polycube-map tool, and for the project's test data. The mesh is voxelized at
 * Resolution voxels along its longest side (a voxel is solid when its centre is inside), the largest
 * face-connected solid piece is kept, cavities are filled, voxels are added until the boundary has no
 * non-manifold edge or vertex, and the boundary is extracted (outward oriented, in the mesh's coordinates).
 * PlaneJitter > 0 then moves every face plane by an independent random offset of at most that many voxels
 * (planes that share a point move together) — the small misalignments real polycube maps have, which the
 * PolycubeLayout chain removes. The offsets depend only on RandomSeed: the output is deterministic.
 */
#ifndef vtkVoxelPolycube_h
#define vtkVoxelPolycube_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkVoxelPolycube : public vtkPolycubeAlgorithm
{
public:
  static vtkVoxelPolycube* New();
  vtkTypeMacro(vtkVoxelPolycube, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels along the longest side of the input's bounding box. Range [1, 1024]; default 12.
  vtkSetMacro(Resolution, int);
  vtkGetMacro(Resolution, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetResolutionMinValue();
  static double GetResolutionMaxValue();
  ///@}

  enum Lattices
  {
    Uniform = 0,
    Quantiles = 1
  };
  ///@{
  /// Uniform (0, default): cubes, Resolution along the longest side; Quantiles (1): Resolution intervals per
  /// axis with lines at quantiles of the mesh's vertex coordinates (planes on no uniform lattice; PlaneJitter
  /// is then a fraction of each plane's smaller neighbouring interval).
  vtkSetMacro(Lattice, int);
  vtkGetMacro(Lattice, int);
  ///@}

  ///@{
  /// Largest random offset of each face plane, in voxels. Range [0, 0.5); default 0 (exact voxels).
  vtkSetMacro(PlaneJitter, double);
  vtkGetMacro(PlaneJitter, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetPlaneJitterMinValue();
  static double GetPlaneJitterMaxValue();
  ///@}

  ///@{
  /// Seed of the plane offsets. Default 1.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Split each boundary square into two triangles (default on), as polycube-map outputs are triangle meshes.
  vtkSetMacro(Triangulate, bool);
  vtkGetMacro(Triangulate, bool);
  vtkBooleanMacro(Triangulate, bool);
  ///@}

protected:
  vtkVoxelPolycube();
  ~vtkVoxelPolycube() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::VoxelOptions (set in the constructor).
  int Resolution;
  int Lattice;
  double PlaneJitter;
  int RandomSeed;
  bool Triangulate;

private:
  vtkVoxelPolycube(const vtkVoxelPolycube&) = delete;
  void operator=(const vtkVoxelPolycube&) = delete;
};

#endif
