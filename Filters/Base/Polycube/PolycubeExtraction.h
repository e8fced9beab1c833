// Turns a dense closed surface whose cells are (nearly) axis-aligned into its polycube structure
// (the thesis's loadPolyCube, section 5.1, plus the validation a real input needs).
#pragma once

#include "Polycube/Polycube.h"
#include "Common/ParameterRange.h"
#include "Mesh/SurfaceMesh.h"

#include <string>
#include <vector>

namespace polycube
{

struct ExtractionOptions
{
  double angleToleranceDegrees = 5.0;  // max angle between a cell normal and its axis
  double mergeTolerance = 1e-6;        // point merging, relative to the bounding-box diagonal
  double planarityTolerance = 1e-3;    // max distance of a face's point from its plane, relative to diagonal
};

// The accepted ranges (ExtractPolycube checks them).
namespace ExtractionRange
{
constexpr ParameterRange angleToleranceDegrees{ 0.0, 45.0, false, false };
constexpr ParameterRange mergeTolerance{ 0.0, 0.1 };
constexpr ParameterRange planarityTolerance{ 0.0, 0.1 };
}

struct ExtractionResult
{
  SurfaceMesh surface;         // cleaned and outward-oriented input
  CleanReport clean;           // what the cleaning changed
  bool flippedOrientation = false;
  std::vector<int> cellFace;   // per surface cell: its polycube face
  std::vector<int> pointCorner; // per surface point: its corner id, or -1
  Polycube polycube;
  double maxSnapDistance = 0.0; // largest move of a corner onto its faces' planes (world units)
  std::vector<std::string> warnings;
};

// Whether every cell's normal (Newell's) is within `angleToleranceDegrees` of an axis: the surface can be a
// polycube as it is (PolycubeExtract decides), or it is an ordinary mesh (a polycube map makes one of it).
// Cells without area do not count.
bool IsAxisAligned(const SurfaceMesh& surface, double angleToleranceDegrees);

// Throws InputError naming what is wrong and where when the input is not a valid polycube.
ExtractionResult ExtractPolycube(const SurfaceMesh& input, const ExtractionOptions& options);

} // namespace polycube
