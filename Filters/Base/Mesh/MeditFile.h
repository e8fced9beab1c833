// Hexahedral meshes in the MEDIT format (.mesh, text), which HexaLab and most hex-meshing tools read:
// `Vertices` and `Hexahedra`, each element with an integer reference (here: its block id + 1).
#pragma once

#include "Mesh/HexahedralMesh.h"

#include <string>

namespace polycube
{

// Writes coordinates with 17 significant digits (they read back bit for bit). Throws InputError when the
// file cannot be written or a hexahedron names a point the mesh does not have.
void WriteMedit(const std::string& path, const HexahedralMesh& mesh);

// Reads `Vertices` and `Hexahedra` (other sections are skipped). Throws InputError naming the section and
// element where a file is malformed.
HexahedralMesh ReadMedit(const std::string& path);

} // namespace polycube
