#include "Volume/HexQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycube
{

namespace
{
// The determinant of the three vectors, each divided by its length; 0 when one has no length (as Verdict).
double NormalizedDeterminant(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double scale = std::sqrt(Dot(a, a) * Dot(b, b) * Dot(c, c));
  if (!(scale > std::numeric_limits<double>::min()))
    return 0.0;
  return Dot(a, Cross(b, c)) / scale;
}
} // namespace

double HexScaledJacobian(const std::array<Vec3, 8>& p)
{
  // The centre: the principal axes (the differences of opposite faces' point sums).
  const Vec3 xi = (p[1] + p[2] + p[5] + p[6]) - (p[0] + p[3] + p[4] + p[7]);
  const Vec3 eta = (p[2] + p[3] + p[6] + p[7]) - (p[0] + p[1] + p[4] + p[5]);
  const Vec3 zeta = (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
  double least = NormalizedDeterminant(xi, eta, zeta);
  for (int c = 0; c < 8; ++c)
  {
    const auto& n = kHexCornerNeighbours[c];
    least = std::min(least, NormalizedDeterminant(p[n[0]] - p[c], p[n[1]] - p[c], p[n[2]] - p[c]));
  }
  return least;
}

HexQuality MeasureHexQuality(const HexahedralMesh& mesh)
{
  HexQuality q;
  q.scaledJacobian.reserve(mesh.hexahedra.size());
  double sum = 0.0;
  q.minimum = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < mesh.hexahedra.size(); ++h)
  {
    std::array<Vec3, 8> corners;
    for (int c = 0; c < 8; ++c)
      corners[c] = mesh.points[mesh.hexahedra[h][c]];
    const double sj = HexScaledJacobian(corners);
    q.scaledJacobian.push_back(sj);
    sum += sj;
    q.inverted += !(sj > 0);
    if (sj < q.minimum)
    {
      q.minimum = sj;
      q.worstCell = static_cast<int>(h);
    }
  }
  if (mesh.hexahedra.empty())
    q.minimum = 0.0;
  else
    q.mean = sum / static_cast<double>(mesh.hexahedra.size());
  return q;
}

} // namespace polycube
