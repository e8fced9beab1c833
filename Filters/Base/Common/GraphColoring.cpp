#include "Common/GraphColoring.h"

#include <cstddef>

namespace polycube
{

std::vector<int> GreedyColoring(const std::vector<std::vector<int>>& adjacency)
{
  std::vector<int> color(adjacency.size(), -1);
  std::vector<char> taken;
  for (std::size_t node = 0; node < adjacency.size(); ++node)
  {
    taken.assign(adjacency[node].size() + 1, 0);
    for (int n : adjacency[node])
    {
      if (n >= 0 && n < static_cast<int>(color.size()) && color[n] >= 0 &&
        color[n] < static_cast<int>(taken.size()))
        taken[color[n]] = 1;
    }
    int c = 0;
    while (taken[c])
      ++c;
    color[node] = c;
  }
  return color;
}

} // namespace polycube
