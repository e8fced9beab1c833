#include "Candidates/CornerLUT.h"

#include "Polycube/PolycubeGeometry.h"

#include <cmath>
#include <stdexcept>

namespace polycube
{

namespace
{
// Bit 2: A is "+", bit 1: B, bit 0: C. true = internal.
constexpr bool kTables[5][8] = {
  { false, false, false, false, false, false, false, false }, // type 0: unused
  // case 1, table 4.1: internal only for "- - -"
  { true, false, false, false, false, false, false, false },
  // case 2, table 4.2: external only for "+ + +"
  { true, true, true, true, true, true, true, false },
  // case 3, table 4.3 (derived): internal for "- + -", "- - +", "- - -"
  { true, true, true, false, false, false, false, false },
  // case 4, table 4.4: internal for "+ - -", "- + +", "- + -", "- - +", "- - -"
  { true, true, true, true, true, false, false, false },
};

Vec3 Normal(const Polycube& pc, int face)
{
  Vec3 n{ 0, 0, 0 };
  n[LabelAxis(pc.faces[face].label)] = LabelSign(pc.faces[face].label);
  return n;
}
} // namespace

std::array<int, 3> CornerLUTFaces(const Polycube& pc, int corner)
{
  const PolycubeCorner& c = pc.corners[corner];
  if (c.faces.size() != 3 || c.edges.size() != 3)
    throw std::logic_error("CornerLUTFaces needs a corner with three faces and three edges");
  std::array<int, 3> abc{ c.faces[0], c.faces[1], c.faces[2] };
  if (c.type != CornerType::TwoConvexOneConcave && c.type != CornerType::OneConvexTwoConcave)
    return abc;
  // The singled-out edge: the concave one (case 3) or the convex one (case 4); A is the face not on it.
  const bool wantConvex = (c.type == CornerType::OneConvexTwoConcave);
  for (int e : c.edges)
  {
    const PolycubeEdge& edge = pc.edges[e];
    if (edge.convex != wantConvex)
      continue;
    for (int f : abc)
    {
      if (f != edge.faces[0] && f != edge.faces[1])
      {
        std::array<int, 3> ordered{ f, edge.faces[0], edge.faces[1] };
        return ordered;
      }
    }
  }
  throw std::logic_error("corner type does not match its edges");
}

bool LUTInternal(CornerType type, const std::array<bool, 3>& plus)
{
  const int index = (plus[0] ? 4 : 0) | (plus[1] ? 2 : 0) | (plus[2] ? 1 : 0);
  return kTables[static_cast<int>(type)][index];
}

bool DirectionInternalLocal(const Polycube& pc, int corner, const Vec3& d, double step)
{
  const Vec3& c = pc.corners[corner].position;
  const double length = Norm(d);
  const Vec3 unit = (1.0 / length) * d;
  std::array<int, 3> zero{ -1, -1, -1 };
  int nZero = 0;
  for (int a = 0; a < 3; ++a)
    if (d[a] == 0.0)
      zero[nZero++] = a;
  // Perturb the zero components both ways (a tenth of the step): inside when one such point is.
  for (int combination = 0; combination < (1 << nZero); ++combination)
  {
    Vec3 p = c + step * unit;
    for (int k = 0; k < nZero; ++k)
      p[zero[k]] += ((combination >> k) & 1 ? 0.1 : -0.1) * step;
    if (SolidContains(pc, p))
      return true;
  }
  return false;
}

bool DirectionInternal(const Polycube& pc, int corner, const Vec3& d, double step)
{
  const PolycubeCorner& c = pc.corners[corner];
  const bool general = d[0] != 0.0 && d[1] != 0.0 && d[2] != 0.0;
  if (general && c.type != CornerType::Other && c.faces.size() == 3 && c.edges.size() == 3)
  {
    const std::array<int, 3> abc = CornerLUTFaces(pc, corner);
    std::array<bool, 3> plus;
    for (int k = 0; k < 3; ++k)
      plus[k] = Dot(d, Normal(pc, abc[k])) > 0;
    return LUTInternal(c.type, plus);
  }
  return DirectionInternalLocal(pc, corner, d, step);
}

} // namespace polycube
