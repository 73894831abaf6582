#include "network/rigidity.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace gelnet {
namespace {

// The pebble game's state: per node its free pebbles and the (at most two)
// springs its pebbles cover, as directed edges to the other end. A node's
// free pebbles plus its out-edges are always 2.
class PebbleGame {
 public:
  explicit PebbleGame(int64_t nodes)
      : free_(nodes, 2),
        out_count_(nodes, 0),
        out_(2 * nodes, -1),
        stamp_(nodes, 0),
        parent_(nodes, -1) {}

  int free(int64_t v) const { return free_[v]; }

  // Places the spring (u, v) if it is independent (four pebbles can be
  // gathered on its ends): then one of u's pebbles covers it.
  bool Insert(int32_t u, int32_t v) {
    const int32_t locked[2] = {u, v};
    while (free_[u] < 2 && Gather(u, locked, 2)) {
    }
    while (free_[v] < 2 && Gather(v, locked, 2)) {
    }
    if (free_[u] < 2 || free_[v] < 2) return false;
    --free_[u];
    out_[2 * int64_t{u} + out_count_[u]++] = v;
    return true;
  }

  // Moves a free pebble to `start` from a node reachable along directed
  // edges, never from or through the `locked` nodes (start among them);
  // reverses the edges of the path. Returns false if no free pebble is
  // reachable; visited() then holds every node the search reached.
  bool Gather(int32_t start, const int32_t* locked, int num_locked) {
    ++current_stamp_;
    for (int i = 0; i < num_locked; ++i) stamp_[locked[i]] = current_stamp_;
    stamp_[start] = current_stamp_;
    visited_.clear();
    stack_.clear();
    stack_.push_back(start);
    while (!stack_.empty()) {
      const int32_t node = stack_.back();
      stack_.pop_back();
      for (int e = 0; e < out_count_[node]; ++e) {
        const int32_t next = out_[2 * int64_t{node} + e];
        if (stamp_[next] == current_stamp_) continue;
        stamp_[next] = current_stamp_;
        parent_[next] = node;
        visited_.push_back(next);
        if (free_[next] > 0) {
          Reverse(start, next);
          return true;
        }
        stack_.push_back(next);
      }
    }
    return false;
  }

  const std::vector<int32_t>& visited() const { return visited_; }

 private:
  // The path start -> ... -> target (by parent_) is reversed: target's free
  // pebble covers the last edge, each node's pebble moves one edge back, and
  // start gains a free pebble.
  void Reverse(int32_t start, int32_t target) {
    --free_[target];
    int32_t child = target;
    while (child != start) {
      const int32_t node = parent_[child];
      RemoveOut(node, child);
      out_[2 * int64_t{child} + out_count_[child]++] = node;
      child = node;
    }
    ++free_[start];
  }

  void RemoveOut(int32_t node, int32_t to) {
    int64_t base = 2 * int64_t{node};
    if (out_[base] == to) {
      out_[base] = out_[base + 1];
    } else if (out_[base + 1] != to) {
      throw std::logic_error("pebble game: edge to reverse not found");
    }
    out_[base + 1] = -1;
    --out_count_[node];
  }

  std::vector<int8_t> free_;
  std::vector<int8_t> out_count_;
  std::vector<int32_t> out_;
  std::vector<uint32_t> stamp_;
  std::vector<int32_t> parent_;
  uint32_t current_stamp_ = 0;
  std::vector<int32_t> visited_;
  std::vector<int32_t> stack_;
};

}  // namespace

RigidityAnalysis AnalyzeRigidity(const Network& network) {
  const int64_t n = network.num_nodes();
  if (n + 2 > INT32_MAX) {
    throw std::invalid_argument("AnalyzeRigidity: too many nodes");
  }
  RigidityAnalysis result;
  int64_t free_nodes = 0;
  for (int64_t v = 0; v < n; ++v) free_nodes += network.node_fixed[v] ? 0 : 1;

  // Henneberg pre-pass: a free node joined by springs to two distinct nodes
  // that are rigid with the substrate is rigid with it too (generically),
  // by exactly two independent springs. Grown from the fixed nodes, this
  // finds most of a weakly diluted network in O(springs) and merges it into
  // the substrate, so that the pebble game below never searches the big
  // overconstrained cluster: there every redundant spring's failed search
  // would visit the whole cluster (quadratic time; 15 minutes were not
  // enough at 1024 x 768, c = 0.1). Springs between two such nodes beyond
  // the two per node are redundant.
  std::vector<int64_t> begin(n + 1, 0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    ++begin[network.spring_a[s] + 1];
    ++begin[network.spring_b[s] + 1];
  }
  for (int64_t v = 0; v < n; ++v) begin[v + 1] += begin[v];
  std::vector<int32_t> neighbour(begin[n]);
  {
    std::vector<int64_t> next(begin.begin(), begin.end() - 1);
    for (int64_t s = 0; s < network.num_springs(); ++s) {
      const int32_t a = network.spring_a[s], b = network.spring_b[s];
      neighbour[next[a]++] = b;
      neighbour[next[b]++] = a;
    }
  }
  std::vector<uint8_t> ground(network.node_fixed.begin(),
                              network.node_fixed.end());
  std::vector<int8_t> rigid_neighbours(n, 0);
  std::vector<int32_t> last_counted(n, -1);  // distinct neighbours only
  std::vector<int32_t> queue;
  for (int64_t v = 0; v < n; ++v) {
    if (ground[v]) queue.push_back(static_cast<int32_t>(v));
  }
  int64_t henneberg_nodes = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int32_t p = queue[head];
    for (int64_t e = begin[p]; e < begin[p + 1]; ++e) {
      const int32_t w = neighbour[e];
      if (ground[w] || last_counted[w] == p) continue;
      last_counted[w] = p;
      if (++rigid_neighbours[w] == 2) {
        ground[w] = 1;
        ++henneberg_nodes;
        queue.push_back(w);
      }
    }
  }

  // Nodes 0..n-1 of the network and two virtual points of the substrate.
  const int32_t ground_a = static_cast<int32_t>(n);
  const int32_t ground_b = static_cast<int32_t>(n + 1);
  PebbleGame game(n + 2);
  // The substrate: the two virtual points and every node known to be rigid
  // with it, each joined to both points (a Henneberg construction:
  // minimally rigid).
  game.Insert(ground_a, ground_b);
  for (int64_t v = 0; v < n; ++v) {
    if (!ground[v]) continue;
    game.Insert(static_cast<int32_t>(v), ground_a);
    game.Insert(static_cast<int32_t>(v), ground_b);
  }
  result.independent_springs = 2 * henneberg_nodes;
  int64_t constraining = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int32_t a = network.spring_a[s], b = network.spring_b[s];
    if (a == b || (network.node_fixed[a] && network.node_fixed[b])) continue;
    ++constraining;
    if (ground[a] && ground[b]) continue;
    if (game.Insert(a, b)) ++result.independent_springs;
  }
  result.redundant_springs = constraining - result.independent_springs;
  result.floppy_modes = 2 * free_nodes - result.independent_springs;

  // Three pebbles held on the substrate (the most a rigid body keeps free);
  // then a node is rigid with it iff no free pebble can be drawn to it, and
  // every node a failed search reached is rigid too.
  const int32_t substrate[2] = {ground_a, ground_b};
  while (game.free(ground_a) < 2 && game.Gather(ground_a, substrate, 2)) {
  }
  while (game.free(ground_b) < 2 && game.Gather(ground_b, substrate, 2)) {
  }
  result.rigid_with_substrate.assign(n, 0);
  std::vector<uint8_t> decided(n, 0);
  for (int64_t v = 0; v < n; ++v) {
    if (ground[v]) {
      result.rigid_with_substrate[v] = 1;
      decided[v] = 1;
    }
  }
  for (int64_t v = 0; v < n; ++v) {
    if (decided[v]) continue;
    decided[v] = 1;
    if (game.free(v) > 0) continue;  // it can move on its own
    const int32_t search_locked[3] = {static_cast<int32_t>(v), ground_a,
                                      ground_b};
    if (game.Gather(static_cast<int32_t>(v), search_locked, 3)) continue;
    result.rigid_with_substrate[v] = 1;
    for (const int32_t w : game.visited()) {
      if (w >= n) continue;
      result.rigid_with_substrate[w] = 1;
      decided[w] = 1;
    }
  }
  for (int64_t v = 0; v < n; ++v) {
    if (!network.node_fixed[v] && result.rigid_with_substrate[v]) {
      ++result.rigid_free_nodes;
    }
  }
  return result;
}

}  // namespace gelnet
