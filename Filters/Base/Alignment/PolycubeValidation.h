// Is an optimised polycube still valid? Its surface is rebuilt from the structure (each face triangulated,
// PolycubeSurface), which must be closed and manifold; re-extracted, it must have the reference's corners,
// edges, faces and genus (which includes the exact self-intersection test); and TetGen must tetrahedralize
// its interior with a tetrahedra volume equal to the surface's enclosed volume.
#pragma once

#include "Polycube/Polycube.h"
#include "Mesh/SurfaceMesh.h"
#include "Polycube/PolycubeSurface.h"

#include <string>

namespace polycube
{

struct ValidationResult
{
  bool valid = false;
  std::string failedCheck; // which check failed, and how; empty when valid
  double surfaceVolume = 0.0;
  double tetrahedraVolume = 0.0;
  long tetrahedra = 0;
};

ValidationResult ValidatePolycube(const Polycube& candidate, const Polycube& reference, bool useTetGen = true);

} // namespace polycube
