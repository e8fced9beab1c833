// A face polygon (with its holes) cut into rows of unit cells on integer corner indices (a lattice, or the
// planes' ranks): the one scanline every mesh and sweep over a face's cells uses.
#pragma once

#include "Common/Error.h"
#include "Polycube/Polycube.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace polycube
{

// For each row j (between w = j and j + 1) of face `face`, calls visit(j, u0, u1) for every span [u0, u1)
// of cells inside it, left to right: the loop edges along w that cross the row, paired even-odd. `corner`
// gives every corner's integer indices per axis (any array-like of three integers); u and w are the face's
// in-plane axes. Throws InputError when a row has an odd number of crossings (the face is not closed).
template <typename CornerIndices, typename Visit>
void ForEachFaceRow(const Polycube& polycube, int face, const CornerIndices& corner, int u, int w, Visit&& visit)
{
  struct Crossing
  {
    int64_t u, w0, w1;
  };
  std::vector<Crossing> crossings;
  int64_t wMin = INT64_MAX, wMax = INT64_MIN;
  for (const auto& loop : polycube.faces[static_cast<size_t>(face)].loops)
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const auto& a = corner[static_cast<size_t>(loop[i])];
      const auto& b = corner[static_cast<size_t>(loop[(i + 1) % loop.size()])];
      if (a[u] == b[u])
        crossings.push_back({ static_cast<int64_t>(a[u]), static_cast<int64_t>(std::min(a[w], b[w])),
          static_cast<int64_t>(std::max(a[w], b[w])) });
      wMin = std::min<int64_t>(wMin, a[w]);
      wMax = std::max<int64_t>(wMax, a[w]);
    }
  std::vector<int64_t> us;
  for (int64_t j = wMin; j < wMax; ++j)
  {
    us.clear();
    for (const auto& c : crossings)
      if (c.w0 <= j && j + 1 <= c.w1)
        us.push_back(c.u);
    std::sort(us.begin(), us.end());
    if (us.size() % 2 != 0)
      throw InputError(Message("face ", face, " is not a closed polygon (odd crossings in a row)"));
    for (size_t k = 0; k + 1 < us.size(); k += 2)
      visit(j, us[k], us[k + 1]);
  }
}

} // namespace polycube
