// The hex mesh of the model's own solid (issue 26): the polycube's hex mesh carried into the model. Its boundary
// points are placed on the model's surface by the surface map (as the quad layout's are, Layout/LayoutTransfer),
// an optional padding layer is added (Volume/HexPadding), the boundary quads are evened out on the model
// (Volume/BoundaryRelax), and the inner points are solved for in the model:
// harmonic, then untangled and shaped by the foldover-free energy against their polycube shapes
// (Volume/HexUntangle), then the neighbourhood of the worst hexahedra reshaped with them weighing more and
// the worst improved point by point, then the mean raised point by point (Volume/WorstHexahedra). Blocks (the
// references) come along. A hexahedron
// still inverted at the end is an InputError naming it: never a silent result.
#pragma once

#include "Common/ParameterRange.h"
#include "Mesh/HexahedralMesh.h"
#include "Mesh/SurfaceMesh.h"
#include "Volume/HexQuality.h"


#include <functional>
#include <string>
#include <vector>

namespace polycube
{

constexpr int kDefaultUntangleRounds = 100;
constexpr int kDefaultRelaxRounds = 100;
constexpr int kDefaultReshapePasses = 5;
constexpr int kDefaultImproveSweeps = 20;
constexpr int kDefaultSmoothSweeps = 20;
namespace HexOnModelRange
{
constexpr ParameterRange untangleRounds{ 0, 10000 };
constexpr ParameterRange relaxRounds{ 0, 10000 };
constexpr ParameterRange reshapePasses{ 0, 1000 };
constexpr ParameterRange improveSweeps{ 0, 10000 };
constexpr ParameterRange smoothSweeps{ 0, 10000 };
}

struct HexOnModelOptions
{
  bool padding = true;
  // Boundary points slide on the model while the boundary is evened out and the inside untangled; those on
  // the model's sharp features slide along them, those at the features' corners stay where the surface map
  // puts them (Volume/ModelSurface, Volume/SurfaceSliding).
  bool slideBoundary = true;
  int untangleRounds = kDefaultUntangleRounds;
  // With slideBoundary: the most rounds of evening out the boundary quads on the model first
  // (Volume/BoundaryRelax); 0 skips it.
  int relaxRounds = kDefaultRelaxRounds;
  // The most passes of reshaping the poor hexahedra's neighbourhood after the untangling
  // (Volume/WorstHexahedra); 0 skips it.
  int reshapePasses = kDefaultReshapePasses;
  // The most sweeps of moving the poor hexahedra's points after the reshaping (Volume/WorstHexahedra); 0
  // skips it.
  int improveSweeps = kDefaultImproveSweeps;
  // The most sweeps of moving every point for the mean scaled Jacobian, the worst kept, after that
  // (Volume/WorstHexahedra), when nothing is inverted; 0 skips it.
  int smoothSweeps = kDefaultSmoothSweeps;
};

struct HexOnModel
{
  HexahedralMesh mesh;         // in the model; references as given (padding hexahedra: their neighbour's)
  HexQuality harmonic;         // the quality after the harmonic extension (before untangling)
  HexQuality untangled;        // after untangling (before the worst hexahedra are reshaped)
  HexQuality reshaped;         // after reshaping around the worst (before they are improved point by point)
  HexQuality improved;         // after improving the worst point by point (before the mean is raised)
  HexQuality quality;          // at the end
  int paddingHexahedra = 0;
  int slidingPoints = 0;       // boundary points that slid on the model (the others are at feature corners)
  int untangleRounds = 0;
  int relaxRounds = 0;          // rounds of evening out the boundary quads (Volume/BoundaryRelax)
  double relaxLeastBefore = 0;  // their smallest corner det J (relative to its target) before and after
  double relaxLeastAfter = 0;
  int reshapePasses = 0;       // passes reshaping around the worst hexahedra kept (Volume/WorstHexahedra)
  int improveSweeps = 0;       // sweeps improving the worst hexahedra (Volume/WorstHexahedra)
  int improveMoves = 0;        // their points' moves kept
  int smoothSweeps = 0;        // sweeps raising the mean (Volume/WorstHexahedra)
  int smoothMoves = 0;         // their moves kept
  double modelVolume = 0;      // enclosed by the model's surface
  double hexVolume = 0;        // enclosed by the hex mesh's boundary quads (each as two triangles)
};

// `polycubeSpace`: a hex mesh of a polycube's volume (its boundary on the polycube's faces); `boundaryOnModel`:
// per point of it, its place on the model (read for the boundary points only, which must be finite);
// `model`: the model's closed, outward oriented surface (its volume; the boundary slides on it).
// `progress(fraction, text)`: each round evening out the boundary (the first fifth of [0, 1]), each
// untangling round, each pass reshaping around the worst hexahedra, each sweep improving them and each sweep
// raising the mean (a tenth each, at the end), with the worst (the mean) so far.
HexOnModel CarryHexMeshToModel(const HexahedralMesh& polycubeSpace, const std::vector<Vec3>& boundaryOnModel,
  const SurfaceMesh& model, const HexOnModelOptions& options = {},
  const std::function<void(double, const std::string&)>& progress = nullptr);

// The volume a closed, outward oriented surface of triangles (or polygons, fanned) encloses.
double EnclosedVolume(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& polygons);

} // namespace polycube
