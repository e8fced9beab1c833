// Greedy colouring of a graph (faces, patches): neighbours get different colours, so a picture coloured by
// it shows every region apart with a small categorical palette. Deterministic (nodes in index order).
#pragma once

#include <vector>

namespace polycube
{

// adjacency[i]: the neighbours of node i. Returns a colour per node, the smallest one no earlier neighbour has.
std::vector<int> GreedyColoring(const std::vector<std::vector<int>>& adjacency);

} // namespace polycube
