#include "Polycube/PlaneRanks.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

PlaneRanks RankPlanes(const Polycube& pc)
{
  PlaneRanks r;
  for (int a = 0; a < 3; ++a)
  {
    std::vector<double>& planes = r.planes[a];
    planes.reserve(pc.corners.size());
    for (size_t i = 0; i < pc.corners.size(); ++i)
    {
      const double v = pc.corners[i].position[a];
      if (!std::isfinite(v))
        throw InputError(Message("corner ", i, " has the non-finite coordinate ", AxisName(a), " = ", v));
      planes.push_back(v);
    }
    std::sort(planes.begin(), planes.end());
    planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
  }
  r.corner.resize(pc.corners.size());
  for (size_t i = 0; i < pc.corners.size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      const auto& planes = r.planes[a];
      r.corner[i][a] = static_cast<int>(
        std::lower_bound(planes.begin(), planes.end(), pc.corners[i].position[a]) - planes.begin());
    }
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const PolycubeFace& face = pc.faces[f];
    if (face.loops.empty() || face.loops[0].empty())
      throw InputError(Message("face ", f, " has no boundary loop"));
    const int n = LabelAxis(face.label);
    const int plane = r.corner[face.loops[0][0]][n];
    for (const auto& loop : face.loops)
      for (size_t i = 0; i < loop.size(); ++i)
      {
        const auto& a = r.corner[loop[i]];
        const auto& b = r.corner[loop[(i + 1) % loop.size()]];
        if (a[n] != plane)
          throw InputError(Message("face ", f, ": corner ", loop[i], " is not on the face's plane (", AxisName(n),
            " = ", pc.corners[loop[i]].position[n], " instead of ", r.planes[n][plane], ")"));
        int differing = 0;
        for (int k = 0; k < 3; ++k)
          differing += a[k] != b[k] ? 1 : 0;
        if (differing != 1)
          throw InputError(Message("face ", f, ": the loop edge from corner ", loop[i], " to corner ",
            loop[(i + 1) % loop.size()], " is not axis-aligned"));
      }
  }
  return r;
}

Polycube RankedPolycube(const Polycube& pc, const PlaneRanks& ranks)
{
  Polycube out = pc;
  for (size_t i = 0; i < out.corners.size(); ++i)
    for (int a = 0; a < 3; ++a)
      out.corners[i].position[a] = ranks.corner[i][a];
  for (auto& f : out.faces)
    f.coordinate = out.corners[f.loops[0][0]].position[LabelAxis(f.label)];
  return out;
}

} // namespace polycube
