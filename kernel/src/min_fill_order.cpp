#include "min_fill_order.h"

#include <algorithm>
#include <limits>
#include <map>

namespace motive::detail {

namespace {

// neighbours of each index, the index itself included, sorted
std::vector<std::vector<int>> closed_neighbours(int N, const std::vector<std::pair<int, int>>& entries) {
  std::vector<std::vector<int>> adj(N);
  for (int i = 0; i < N; ++i) adj[i].push_back(i);
  for (auto [i, j] : entries) {
    if (i == j) continue;
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

// parent of each position in the elimination tree of the pattern eliminated
// in the order `position`, -1 for a root (Liu 1990; ldl_symbolic's walk),
// calling visit(i) for each nonzero L_ki below the diagonal
template <class Visit>
std::vector<int> elimination_tree(int N, const std::vector<std::pair<int, int>>& entries,
                                  const std::vector<int>& position, Visit&& visit) {
  // the upper triangle by column in elimination order (duplicates are
  // harmless: the walk stops at a node already reached)
  std::vector<std::vector<int>> above(N);
  for (auto [i, j] : entries) {
    const int a = position[i], b = position[j];
    if (a != b) above[std::max(a, b)].push_back(std::min(a, b));
  }
  // row k of L: the nodes reached from A's rows above k walking up the tree
  std::vector<int> parent(N, -1), flag(N, -1);
  for (int k = 0; k < N; ++k) {
    flag[k] = k;
    for (int i0 : above[k])
      for (int i = i0; flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        flag[i] = k;
        visit(i);  // L_ki is a nonzero
      }
  }
  return parent;
}

}  // namespace

std::vector<int> min_fill_order(int N, const std::vector<std::pair<int, int>>& entries) {
  const std::vector<std::vector<int>> adj = closed_neighbours(N, entries);
  // supervariables, numbered by their first index
  std::map<std::vector<int>, int> id_of;
  std::vector<int> sv(N);
  std::vector<std::vector<int>> members;
  for (int i = 0; i < N; ++i) {
    const auto [it, added] = id_of.emplace(adj[i], static_cast<int>(members.size()));
    if (added) members.emplace_back();
    sv[i] = it->second;
    members[it->second].push_back(i);
  }
  const int S = static_cast<int>(members.size());
  std::vector<std::vector<int>> g(S);  // quotient graph, sorted, without the node itself
  for (int s = 0; s < S; ++s) {
    for (int j : adj[members[s][0]])
      if (sv[j] != s) g[s].push_back(sv[j]);
    std::sort(g[s].begin(), g[s].end());
    g[s].erase(std::unique(g[s].begin(), g[s].end()), g[s].end());
  }
  std::vector<double> w(S);
  for (int s = 0; s < S; ++s) w[s] = static_cast<double>(members[s].size());

  // fill of eliminating s: scalar entries between its neighbours not yet
  // joined; its weighted degree breaks ties
  std::vector<double> fill(S), degree(S);
  std::vector<int> mark(S, -1);
  int stamp = 0;
  auto score = [&](int s) {
    double f = 0, d = 0;
    for (std::size_t p = 0; p < g[s].size(); ++p) {
      const int a = g[s][p];
      d += w[a];
      ++stamp;
      for (int b : g[a]) mark[b] = stamp;
      for (std::size_t q = p + 1; q < g[s].size(); ++q)
        if (mark[g[s][q]] != stamp) f += w[a] * w[g[s][q]];
    }
    fill[s] = f;
    degree[s] = d;
  };
  for (int s = 0; s < S; ++s) score(s);

  std::vector<char> done(S, 0);
  std::vector<int> touched(S, -1);
  std::vector<int> position(N);
  int next = 0;
  std::vector<int> merged;
  for (int step = 0; step < S; ++step) {
    int v = -1;
    for (int s = 0; s < S; ++s) {
      if (done[s]) continue;
      if (v < 0 || fill[s] < fill[v] || (fill[s] == fill[v] && degree[s] < degree[v])) v = s;
    }
    done[v] = 1;
    for (int i : members[v]) position[i] = next++;
    // v's neighbours become a clique
    const std::vector<int> nb = std::move(g[v]);
    g[v].clear();
    for (int a : nb) {
      merged.clear();
      std::set_union(g[a].begin(), g[a].end(), nb.begin(), nb.end(), std::back_inserter(merged));
      merged.erase(std::remove_if(merged.begin(), merged.end(), [&](int b) { return b == a || b == v; }),
                   merged.end());
      g[a].swap(merged);
    }
    // the scores that changed: of v's neighbours and of theirs
    for (int a : nb) {
      if (touched[a] != step) {
        touched[a] = step;
        score(a);
      }
      for (int b : g[a])
        if (touched[b] != step) {
          touched[b] = step;
          score(b);
        }
    }
  }
  return position;
}

EliminationCount count_elimination(int N, const std::vector<std::pair<int, int>>& entries,
                                   const std::vector<int>& position) {
  std::vector<long long> count(N, 0);
  EliminationCount c;
  elimination_tree(N, entries, position, [&](int i) {
    ++count[i];
    ++c.nnz_l;
  });
  for (long long cj : count) c.multiply_adds += 0.5 * static_cast<double>(cj) * static_cast<double>(cj + 1);
  return c;
}

}  // namespace motive::detail
