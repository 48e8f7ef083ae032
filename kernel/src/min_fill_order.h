// A second elimination order for the KKT matrix, and the count that decides
// between it and AMD's (kkt_structure.cpp).
//
// Greedy minimum fill on the graph of supervariables (Rose, "A graph-theoretic
// study of the numerical solution of sparse positive definite systems", in
// Graph Theory and Computing, 1972; Tinney & Walker's scheme 3, Proc. IEEE
// 55(11), 1967): eliminate next the node whose elimination adds the fewest
// new entries, each supervariable (coordinates or equations with the same
// neighbours: a body's six, a joint's rows) as one node of its size.  AMD
// minimizes an approximate degree instead, which on chains of small bodies
// (a leaf spring's links, a suspension's arms) ties often and breaks the ties
// by position; counting the fill breaks them by what they cost.  On a graph
// with a perfect elimination order (chordal: a tree of blocks, a chain) the
// greedy choice always has a node of zero fill, so it finds one.
#pragma once

#include <utility>
#include <vector>

namespace motive::detail {

// Position in the elimination order of each of the N indices, for the
// symmetric pattern of `entries` (pairs (i, j), either triangle, the
// diagonal implied).  Deterministic: ties go to the smaller weighted degree,
// then to the supervariable of the smallest index.
std::vector<int> min_fill_order(int N, const std::vector<std::pair<int, int>>& entries);

// Structural nonzeros below the diagonal of L, and the multiply-adds of the
// factorization (sum over columns j of c_j (c_j + 1) / 2, c_j the count of
// column j below the diagonal), for the pattern eliminated in the order
// `position` (position[i]: when index i is eliminated).  From the
// elimination tree and the row patterns of L (Liu, SIAM J. Matrix Anal.
// Appl. 11(1), 1990; Davis, ACM TOMS 31(4), 2005).
struct EliminationCount {
  long long nnz_l = 0;
  double multiply_adds = 0;
};
EliminationCount count_elimination(int N, const std::vector<std::pair<int, int>>& entries,
                                   const std::vector<int>& position);

}  // namespace motive::detail
