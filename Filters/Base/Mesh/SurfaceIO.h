// Plain OBJ and OFF surface reading/writing for the VTK-free core, its tests and the OFF reader filter.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <string>
#include <vector>

namespace polycube
{

// Throws InputError with the file name and line for unreadable or malformed files.
SurfaceMesh ReadOFF(const std::string& fileName);
SurfaceMesh ReadOBJ(const std::string& fileName);
SurfaceMesh ParseOFF(const std::string& text, const std::string& sourceName);
SurfaceMesh ParseOBJ(const std::string& text, const std::string& sourceName);
// Reads by extension (.off or .obj).
SurfaceMesh ReadSurface(const std::string& fileName);

// groups (optional): per polygon, a group id written as "g <prefix><id>" blocks.
void WriteOBJ(const std::string& fileName, const SurfaceMesh& mesh, const std::vector<int>* groups = nullptr,
  const std::string& groupPrefix = "patch_");

} // namespace polycube
