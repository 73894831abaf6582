// Tests of vacancies and connectivity (src/network/vacancies.h, docs/model.md,
// "Vacancies and cluster removal"): the vacancy count, the uniformity of their
// placement, and the cluster labelling and floating-cluster removal against an
// independent breadth-first search over an adjacency built straight from the
// docs/model.md, "Lattice" rules.
#include "network/vacancies.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "network/lattice.h"
#include "network/random.h"

namespace gelnet {
namespace {

// ---------------------------------------------------------------------------
// Independent reference: adjacency from the lattice rules and BFS.

std::vector<std::vector<int32_t>> SpecAdjacency(int lx, int ly) {
  std::vector<std::vector<int32_t>> adj(static_cast<size_t>(lx) * ly);
  auto id = [lx](int i, int j) { return j * lx + ((i % lx) + lx) % lx; };
  auto link = [&adj](int32_t a, int32_t b) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  };
  for (int j = 0; j < ly; ++j) {
    for (int i = 0; i < lx; ++i) {
      link(id(i, j), id(i + 1, j));
      if (j + 1 < ly) {
        link(id(i, j), id(i, j + 1));
        link(id(i, j), id(j % 2 == 0 ? i - 1 : i + 1, j + 1));
      }
    }
  }
  return adj;
}

// component[site] = index of its BFS component, -1 for vacant sites.
std::vector<int32_t> BfsComponents(const std::vector<std::vector<int32_t>>& adj,
                                   const std::vector<uint8_t>& occupied) {
  const int32_t n = static_cast<int32_t>(adj.size());
  std::vector<int32_t> component(n, -1);
  int32_t next = 0;
  for (int32_t start = 0; start < n; ++start) {
    if (!occupied[start] || component[start] >= 0) continue;
    std::queue<int32_t> queue;
    queue.push(start);
    component[start] = next;
    while (!queue.empty()) {
      const int32_t v = queue.front();
      queue.pop();
      for (int32_t w : adj[v]) {
        if (occupied[w] && component[w] < 0) {
          component[w] = next;
          queue.push(w);
        }
      }
    }
    ++next;
  }
  return component;
}

// Sites reached by BFS from the occupied row-0 sites.
std::vector<uint8_t> BfsFromRowZero(
    const std::vector<std::vector<int32_t>>& adj,
    const std::vector<uint8_t>& occupied, int lx) {
  std::vector<uint8_t> reached(adj.size(), 0);
  std::queue<int32_t> queue;
  for (int32_t s = 0; s < lx; ++s) {
    if (occupied[s]) {
      reached[s] = 1;
      queue.push(s);
    }
  }
  while (!queue.empty()) {
    const int32_t v = queue.front();
    queue.pop();
    for (int32_t w : adj[v]) {
      if (occupied[w] && !reached[w]) {
        reached[w] = 1;
        queue.push(w);
      }
    }
  }
  return reached;
}

// Exactly `vacant` of n sites vacant, from the test's own generator
// (std::mt19937_64's output sequence is fixed by the C++ standard).
std::vector<uint8_t> RandomOccupation(int64_t n, int64_t vacant,
                                      std::mt19937_64* gen) {
  std::vector<int32_t> order(n);
  for (int64_t k = 0; k < n; ++k) order[k] = static_cast<int32_t>(k);
  std::vector<uint8_t> occupied(n, 1);
  for (int64_t k = 0; k < vacant; ++k) {
    const int64_t pick = k + static_cast<int64_t>((*gen)() % (n - k));
    std::swap(order[k], order[pick]);
    occupied[order[k]] = 0;
  }
  return occupied;
}

std::vector<uint8_t> Occupation(int64_t n, const std::set<int32_t>& sites) {
  std::vector<uint8_t> occupied(n, 0);
  for (int32_t s : sites) occupied[s] = 1;
  return occupied;
}

// ---------------------------------------------------------------------------
// VacancyCount

TEST(VacancyCount, RoundsToNearestWithHalvesUp) {
  EXPECT_EQ(VacancyCount(0.0, 100), 0);
  EXPECT_EQ(VacancyCount(0.5, 1), 1);     // 0.5  -> 1
  EXPECT_EQ(VacancyCount(0.25, 6), 2);    // 1.5  -> 2
  EXPECT_EQ(VacancyCount(0.125, 20), 3);  // 2.5  -> 3 (not to even)
  EXPECT_EQ(VacancyCount(0.5, 15), 8);    // 7.5  -> 8
  EXPECT_EQ(VacancyCount(0.3, 7), 2);     // 2.1  -> 2
  EXPECT_EQ(VacancyCount(0.45, 9), 4);    // 4.05 -> 4
  EXPECT_EQ(VacancyCount(0.49, 3), 1);    // 1.47 -> 1
  EXPECT_EQ(VacancyCount(0.7, 10), 7);
  EXPECT_EQ(VacancyCount(0.0004, 1000), 0);  // 0.4 -> 0
  EXPECT_EQ(VacancyCount(0.0006, 1000), 1);  // 0.6 -> 1
  EXPECT_EQ(VacancyCount(0.999, 1000), 999);
  // Production size 1024 x 768 = 786432 sites.
  EXPECT_EQ(VacancyCount(0.1, 786432), 78643);     // 78643.2
  EXPECT_EQ(VacancyCount(0.495, 786432), 389284);  // 389283.84
  EXPECT_EQ(VacancyCount(0.5, 786432), 393216);
}

// Regression: floor(x + 0.5) is not round(x)
// for x = 0.5 - 2^-54 = 0.49999999999999994: x + 0.5 rounds to 1.0, so
// VacancyCount returns 1 where round(c * n) is 0. Reachable from a valid
// configuration: c = 0.0049999999999999992 on a 10 x 10 lattice, where
// c * 100 evaluates to exactly 0.49999999999999994.
TEST(VacancyCount, RoundsJustBelowOneHalfDown) {
  const double below_half = std::nextafter(0.5, 0.0);
  EXPECT_EQ(VacancyCount(below_half, 1), 0);
  const double c = 0.0049999999999999992;
  ASSERT_EQ(c * 100.0, below_half);
  EXPECT_EQ(VacancyCount(c, 100), 0);
}

// ---------------------------------------------------------------------------
// PlaceVacancies

TEST(PlaceVacancies, RemovesExactlyCountSites) {
  for (int64_t n : {1, 6, 20, 97, 500}) {
    for (int64_t count : {int64_t{0}, int64_t{1}, n / 3, n / 2, n - 1, n}) {
      Xoshiro256StarStar rng(static_cast<uint64_t>(n * 1000 + count));
      const std::vector<uint8_t> occupied = PlaceVacancies(n, count, &rng);
      ASSERT_EQ(static_cast<int64_t>(occupied.size()), n);
      int64_t vacant = 0;
      for (uint8_t o : occupied) {
        ASSERT_TRUE(o == 0 || o == 1);
        vacant += o ? 0 : 1;
      }
      EXPECT_EQ(vacant, count) << "n " << n << " count " << count;
    }
  }
}

TEST(PlaceVacancies, RemovesEverySiteWithFrequencyCountOverSites) {
  // Each site is vacant with probability p = count/n in every trial; over T
  // independent seeds its vacancy count is Binomial(T, p). 5 sigma per site:
  // with 30 sites a false failure has probability ~2e-5.
  const int64_t n = 30, count = 11;
  const int trials = 40000;
  std::vector<int64_t> vacant(n, 0);
  for (int t = 0; t < trials; ++t) {
    Xoshiro256StarStar rng(DeriveSeed(12345, static_cast<uint64_t>(t), 0, 2));
    const std::vector<uint8_t> occupied = PlaceVacancies(n, count, &rng);
    for (int64_t s = 0; s < n; ++s) vacant[s] += occupied[s] ? 0 : 1;
  }
  const double p = static_cast<double>(count) / n;
  const double sigma = std::sqrt(p * (1 - p) / trials);
  for (int64_t s = 0; s < n; ++s) {
    EXPECT_NEAR(static_cast<double>(vacant[s]) / trials, p, 5 * sigma)
        << "site " << s;
  }
}

TEST(PlaceVacancies, EverySubsetIsEquallyLikelyByChiSquare) {
  // n = 5, count = 2: the 10 possible vacancy pairs should be uniform.
  // chi-square with 9 degrees of freedom, upper 0.1% point 27.877 (tables).
  const int trials = 100000;
  std::map<int, int64_t> counts;
  for (int t = 0; t < trials; ++t) {
    Xoshiro256StarStar rng(static_cast<uint64_t>(t) + 1);
    const std::vector<uint8_t> occupied = PlaceVacancies(5, 2, &rng);
    int mask = 0;
    for (int s = 0; s < 5; ++s) mask |= occupied[s] ? 0 : (1 << s);
    ++counts[mask];
  }
  ASSERT_EQ(counts.size(), 10u);
  const double expected = trials / 10.0;
  double chi2 = 0.0;
  for (const auto& [mask, c] : counts) {
    EXPECT_EQ(__builtin_popcount(mask), 2);
    chi2 += (c - expected) * (c - expected) / expected;
  }
  EXPECT_LT(chi2, 27.877);
}

// ---------------------------------------------------------------------------
// LabelClusters and RemoveFloatingClusters against BFS on random lattices.

struct RandomCase {
  int lx;
  int ly;
  double c;
  std::vector<uint8_t> occupied;
};

std::vector<RandomCase> RandomCases() {
  std::vector<RandomCase> cases;
  std::mt19937_64 gen(20240607);
  const double concentrations[] = {0.0, 0.1, 0.3, 0.45, 0.5, 0.55, 0.7, 0.9};
  for (int rep = 0; rep < 40; ++rep) {
    for (double c : concentrations) {
      RandomCase rc;
      rc.lx = 3 + static_cast<int>(gen() % 10);  // 3..12
      rc.ly = 2 + static_cast<int>(gen() % 11);  // 2..12
      rc.c = c;
      const int64_t n = int64_t{rc.lx} * rc.ly;
      rc.occupied = RandomOccupation(n, std::llround(c * n), &gen);
      cases.push_back(std::move(rc));
    }
  }
  return cases;  // 320 lattices
}

TEST(LabelClusters, AgreesWithBreadthFirstSearchOnRandomLattices) {
  for (const RandomCase& rc : RandomCases()) {
    const TriangularLattice lattice(rc.lx, rc.ly);
    const std::vector<int32_t> label = LabelClusters(lattice, rc.occupied);
    const std::vector<int32_t> component =
        BfsComponents(SpecAdjacency(rc.lx, rc.ly), rc.occupied);
    const int32_t n = static_cast<int32_t>(rc.occupied.size());
    ASSERT_EQ(static_cast<int32_t>(label.size()), n);
    // The smallest site of every BFS component.
    std::map<int32_t, int32_t> smallest;
    for (int32_t s = n - 1; s >= 0; --s) {
      if (component[s] >= 0) smallest[component[s]] = s;
    }
    for (int32_t s = 0; s < n; ++s) {
      if (!rc.occupied[s]) {
        ASSERT_EQ(label[s], -1) << "vacant site " << s;
        continue;
      }
      ASSERT_EQ(label[s], smallest[component[s]])
          << "site " << s << " of " << rc.lx << "x" << rc.ly << " c " << rc.c;
    }
    // Same label iff same component (pairwise; implied above, kept explicit).
    for (int32_t s = 0; s < n; ++s) {
      for (int32_t t = s + 1; t < n; ++t) {
        if (!rc.occupied[s] || !rc.occupied[t]) continue;
        ASSERT_EQ(label[s] == label[t], component[s] == component[t])
            << s << " " << t;
      }
    }
  }
}

TEST(RemoveFloatingClusters, KeepsExactlyTheSitesReachableFromRowZero) {
  int64_t total_removed = 0;
  for (const RandomCase& rc : RandomCases()) {
    const TriangularLattice lattice(rc.lx, rc.ly);
    const std::vector<uint8_t> reached =
        BfsFromRowZero(SpecAdjacency(rc.lx, rc.ly), rc.occupied, rc.lx);
    std::vector<uint8_t> occupied = rc.occupied;
    const int64_t removed = RemoveFloatingClusters(lattice, &occupied);
    int64_t before = 0, after = 0;
    for (size_t s = 0; s < occupied.size(); ++s) {
      before += rc.occupied[s];
      after += occupied[s];
      ASSERT_EQ(occupied[s], reached[s])
          << "site " << s << " of " << rc.lx << "x" << rc.ly << " c " << rc.c;
    }
    EXPECT_EQ(removed, before - after);
    total_removed += removed;
  }
  EXPECT_GT(total_removed, 0);  // the random cases do exercise removal
}

// FCC (111) layers: the adjacency written out from docs/model.md, "The
// three-dimensional model": in each layer the triangular rules periodic in
// x and y; from site (i, j) of layer k to layer k + 1 the three sites over
// the centroid of the upward triangle, which in the (x, y) units (1/2,
// sqrt(3)/6) of X = 2i + (j mod 2) + (k mod 3), Y = 3j + (k mod 3) are the
// steps (1, 1), (-1, 1) and (0, -2), found here by search.
std::vector<std::vector<int32_t>> SpecFccAdjacency(int lx, int ly, int lz) {
  std::vector<std::vector<int32_t>> adj(static_cast<size_t>(lx) * ly * lz);
  auto id = [lx, ly](int i, int j, int k) {
    return (k * ly + ((j % ly) + ly) % ly) * lx + ((i % lx) + lx) % lx;
  };
  auto link = [&adj](int32_t a, int32_t b) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  };
  for (int k = 0; k < lz; ++k) {
    for (int j = 0; j < ly; ++j) {
      for (int i = 0; i < lx; ++i) {
        link(id(i, j, k), id(i + 1, j, k));
        link(id(i, j, k), id(i, j + 1, k));
        link(id(i, j, k), id(j % 2 == 0 ? i - 1 : i + 1, j + 1, k));
        if (k + 1 == lz) continue;
        const int x = 2 * i + j % 2 + k % 3, y = 3 * j + k % 3;
        for (const auto& [step_x, step_y] :
             {std::pair{1, 1}, std::pair{-1, 1}, std::pair{0, -2}}) {
          // The site (i2, j2) of layer k + 1 at (x + step_x, y + step_y),
          // j2 and i2 searched over a window and wrapped.
          for (int j2 = j - 2; j2 <= j + 2; ++j2) {
            for (int i2 = i - 2; i2 <= i + 2; ++i2) {
              const int parity = ((j2 % 2) + 2) % 2;
              if (2 * i2 + parity + (k + 1) % 3 == x + step_x &&
                  3 * j2 + (k + 1) % 3 == y + step_y) {
                link(id(i, j, k), id(i2, j2, k + 1));
              }
            }
          }
        }
      }
    }
  }
  return adj;
}

TEST(RemoveFloatingClusters, FccKeepsExactlyTheSitesReachableFromLayerZero) {
  std::mt19937_64 gen(2026);
  int64_t total_removed = 0;
  for (const auto& [lx, ly, lz] :
       {std::array<int, 3>{3, 4, 3}, std::array<int, 3>{6, 6, 5},
        std::array<int, 3>{8, 4, 9}}) {
    const FccLattice lattice(lx, ly, lz);
    const std::vector<std::vector<int32_t>> adj = SpecFccAdjacency(lx, ly, lz);
    for (size_t s = 0; s < adj.size(); ++s) ASSERT_EQ(adj[s].size() > 0, true);
    for (const double c : {0.2, 0.6, 0.75, 0.85}) {
      const int64_t n = lattice.num_sites();
      const std::vector<uint8_t> initial =
          RandomOccupation(n, std::llround(c * n), &gen);
      // BFS from the occupied sites of layer 0.
      std::vector<uint8_t> reached(n, 0);
      std::queue<int32_t> queue;
      for (int32_t site = 0; site < lx * ly; ++site) {
        if (initial[site]) {
          reached[site] = 1;
          queue.push(site);
        }
      }
      while (!queue.empty()) {
        const int32_t v = queue.front();
        queue.pop();
        for (const int32_t w : adj[v]) {
          if (initial[w] && !reached[w]) {
            reached[w] = 1;
            queue.push(w);
          }
        }
      }
      std::vector<uint8_t> occupied = initial;
      const int64_t removed = RemoveFloatingClusters(lattice, &occupied);
      int64_t cleared = 0;
      for (int32_t site = 0; site < n; ++site) {
        ASSERT_EQ(occupied[site], reached[site]) << site << " c " << c;
        cleared += initial[site] && !reached[site];
      }
      EXPECT_EQ(removed, cleared);
      total_removed += removed;
    }
  }
  EXPECT_GT(total_removed, 0);
}

TEST(LabelClusters, FccLabelsAgreeWithBreadthFirstComponents) {
  std::mt19937_64 gen(7);
  const FccLattice lattice(6, 6, 5);
  const std::vector<std::vector<int32_t>> adj = SpecFccAdjacency(6, 6, 5);
  for (const double c : {0.5, 0.8}) {
    const int64_t n = lattice.num_sites();
    const std::vector<uint8_t> occupied =
        RandomOccupation(n, std::llround(c * n), &gen);
    const std::vector<int32_t> label = LabelClusters(lattice, occupied);
    const std::vector<int32_t> component = BfsComponents(adj, occupied);
    // Same partition: equal labels exactly where the components are equal.
    std::map<int32_t, int32_t> label_of_component;
    for (int32_t site = 0; site < n; ++site) {
      if (!occupied[site]) continue;
      const auto [it, inserted] =
          label_of_component.emplace(component[site], label[site]);
      EXPECT_EQ(it->second, label[site]) << site;
    }
    std::set<int32_t> labels;
    for (const auto& entry : label_of_component) labels.insert(entry.second);
    EXPECT_EQ(labels.size(), label_of_component.size());
  }
}

// ---------------------------------------------------------------------------
// Hand-built cases.

// Golden vacancy sets of the 8 x 6 networks of seed 2002 (the golden
// networks of tests/network_test.cc): the vacancy stream is
// Xoshiro256StarStar(DeriveSeed(2002, 0, 0, RandomStream::kVacancies)).
// Obtained once from PlaceVacancies / RemoveFloatingClusters at commit
// baaa385 and checked equal against an independent /usr/bin/python3
// reimplementation of the published generators (tests/random_test.cc) and
// the partial Fisher-Yates of vacancies.h: order = [0..47]; for k < count:
// pick = k + uniform_int(48 - k) (Lemire with rejection), swap order[k] and
// order[pick], site order[k] becomes vacant; floating sites by breadth-first
// search from row 0. A change here changes every network built from a seed
// with vacancies, and so every stored result.
TEST(PlaceVacancies, GoldenVacancySetsForSeed2002OnEightBySix) {
  const uint64_t seed =
      DeriveSeed(2002, 0, 0, static_cast<uint64_t>(RandomStream::kVacancies));
  {
    Xoshiro256StarStar rng(seed);
    EXPECT_EQ(PlaceVacancies(48, 14, &rng),  // c = 0.3
              Occupation(48, {1,  2,  3,  5,  6,  7,  8,  11, 12, 13, 15, 16,
                              17, 19, 21, 22, 25, 26, 27, 28, 31, 33, 34, 35,
                              36, 37, 39, 40, 41, 43, 44, 45, 46, 47}));
    // Vacant: 0 4 9 10 14 18 20 23 24 29 30 32 38 42; nothing floats.
  }
  {
    Xoshiro256StarStar rng(seed);
    std::vector<uint8_t> occupied = PlaceVacancies(48, 24, &rng);  // c = 0.5
    // The first 14 picks are those of c = 0.3 (the same stream), plus
    // 1 15 16 21 22 25 27 31 45 46.
    EXPECT_EQ(occupied,
              Occupation(48, {2,  3,  5,  6,  7,  8,  11, 12, 13, 17, 19, 26,
                              28, 33, 34, 35, 36, 37, 39, 40, 41, 43, 44, 47}));
    const TriangularLattice lattice(8, 6);
    const std::vector<int32_t> label = LabelClusters(lattice, occupied);
    // (0,1) = 8 and (1,2) = 17 form a cluster whose row-0 neighbours
    // 0, 1 (of 8) are vacant: its label is its smallest site, 8.
    EXPECT_EQ(label[8], 8);
    EXPECT_EQ(label[17], 8);
    EXPECT_EQ(label[2], 2);
    EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 2);
    EXPECT_EQ(occupied,
              Occupation(48, {2,  3,  5,  6,  7,  11, 12, 13, 19, 26, 28,
                              33, 34, 35, 36, 37, 39, 40, 41, 43, 44, 47}));
  }
}

TEST(LabelClusters, AllSitesOfTheFullLatticeShareLabelZero) {
  const TriangularLattice lattice(5, 4);
  const std::vector<int32_t> label =
      LabelClusters(lattice, std::vector<uint8_t>(20, 1));
  for (int32_t l : label) EXPECT_EQ(l, 0);
}

TEST(RemoveFloatingClusters, RemovesAFloatingIsland) {
  // 4 x 4: full row 0, empty row 1, island {9 = (1,2), 10 = (2,2),
  // 13 = (1,3)} joined by (1,2)-(2,2) and (1,2)-(1,3).
  const TriangularLattice lattice(4, 4);
  std::vector<uint8_t> occupied = Occupation(16, {0, 1, 2, 3, 9, 10, 13});
  const std::vector<int32_t> label = LabelClusters(lattice, occupied);
  for (int32_t s : {0, 1, 2, 3}) EXPECT_EQ(label[s], 0);
  for (int32_t s : {9, 10, 13}) EXPECT_EQ(label[s], 9);
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 3);
  EXPECT_EQ(occupied, Occupation(16, {0, 1, 2, 3}));
}

TEST(RemoveFloatingClusters, KeepsClusterJoinedToRowZeroOnlyByUpLeftWrap) {
  // 4 x 3: (0,0) = 0 bonds up-left across the boundary to (3,1) = 7, which
  // bonds up to (3,2) = 11. Nothing else joins 7 to row 0.
  const TriangularLattice lattice(4, 3);
  std::vector<uint8_t> occupied = Occupation(12, {0, 7, 11});
  const std::vector<int32_t> label = LabelClusters(lattice, occupied);
  for (int32_t s : {0, 7, 11}) EXPECT_EQ(label[s], 0);
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 0);
  EXPECT_EQ(occupied, Occupation(12, {0, 7, 11}));
  // Control: with (1,0) = 1 instead of (0,0) in row 0, {7, 11} floats.
  occupied = Occupation(12, {1, 7, 11});
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 2);
  EXPECT_EQ(occupied, Occupation(12, {1}));
}

TEST(RemoveFloatingClusters, KeepsClusterJoinedToRowZeroOnlyByInRowWrap) {
  // 4 x 4: (1,0) = 1 bonds up to (0,1) = 4; (0,1) and (3,1) = 7 are joined
  // only by the in-row wrap; (2,1) = 6 hangs on 7. (2,3) = 14 floats.
  const TriangularLattice lattice(4, 4);
  std::vector<uint8_t> occupied = Occupation(16, {1, 4, 6, 7, 14});
  const std::vector<int32_t> label = LabelClusters(lattice, occupied);
  for (int32_t s : {1, 4, 6, 7}) EXPECT_EQ(label[s], 1);
  EXPECT_EQ(label[14], 14);
  EXPECT_EQ(label[0], -1);
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 1);
  EXPECT_EQ(occupied, Occupation(16, {1, 4, 6, 7}));
}

TEST(RemoveFloatingClusters, KeepsClusterJoinedToRowZeroOnlyByUpRightWrap) {
  // 4 x 3: (3,0) = 3 bonds up to (3,1) = 7, which bonds up-right across the
  // boundary (odd row) to (0,2) = 8.
  const TriangularLattice lattice(4, 3);
  std::vector<uint8_t> occupied = Occupation(12, {3, 7, 8});
  const std::vector<int32_t> label = LabelClusters(lattice, occupied);
  for (int32_t s : {3, 7, 8}) EXPECT_EQ(label[s], 3);
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 0);
  EXPECT_EQ(occupied, Occupation(12, {3, 7, 8}));
}

TEST(RemoveFloatingClusters, RemovesEverythingWhenRowZeroIsEmpty) {
  const TriangularLattice lattice(3, 3);
  std::vector<uint8_t> occupied = Occupation(9, {3, 4, 5, 6, 7, 8});
  EXPECT_EQ(RemoveFloatingClusters(lattice, &occupied), 6);
  EXPECT_EQ(occupied, std::vector<uint8_t>(9, 0));
}

// ---------------------------------------------------------------------------
// RemoveAllButLargestCluster (periodic in y: no substrate)

// 8 x 4, periodic in y. A = (0..2, 0) (3 sites), B = (0..3, 2) (4 sites);
// row 1 is empty, and (4, 3), (5, 3) of the top row join (5, 0), (6, 0) of
// row 0 only across the seam: (i, 3) is bonded to (i, 0) and (i+1, 0).
int32_t Site8(int i, int j) { return j * 8 + i; }

TEST(RemoveAllButLargestCluster, KeepsTheLargestClusterOfAHandMadeOccupancy) {
  const TriangularLattice lattice(8, 4, /*periodic_y=*/true);
  // C = (5, 3), (5, 0), (6, 0): 3 sites, B (4) is the largest.
  std::vector<uint8_t> occupied = Occupation(
      32, {Site8(0, 0), Site8(1, 0), Site8(2, 0), Site8(0, 2), Site8(1, 2),
           Site8(2, 2), Site8(3, 2), Site8(5, 3), Site8(5, 0), Site8(6, 0)});
  EXPECT_EQ(RemoveAllButLargestCluster(lattice, &occupied), 6);
  EXPECT_EQ(occupied, Occupation(32, {Site8(0, 2), Site8(1, 2), Site8(2, 2),
                                      Site8(3, 2)}));
}

TEST(RemoveAllButLargestCluster, BreaksATieByTheLowestSiteAcrossTheSeam) {
  const TriangularLattice lattice(8, 4, /*periodic_y=*/true);
  // C = (4, 3), (5, 3), (5, 0), (6, 0): 4 sites joined only across the seam,
  // lowest site 5, against B's 4 sites from site 16: C is kept.
  const std::set<int32_t> c = {Site8(4, 3), Site8(5, 3), Site8(5, 0),
                               Site8(6, 0)};
  std::set<int32_t> sites = {Site8(0, 0), Site8(1, 0), Site8(2, 0), Site8(0, 2),
                             Site8(1, 2), Site8(2, 2), Site8(3, 2)};
  sites.insert(c.begin(), c.end());
  std::vector<uint8_t> occupied = Occupation(32, sites);
  EXPECT_EQ(RemoveAllButLargestCluster(lattice, &occupied), 7);
  EXPECT_EQ(occupied, Occupation(32, c));
  // Without the seam C is two pairs, and B alone is the largest.
  occupied = Occupation(32, sites);
  const std::vector<int32_t> open_label =
      LabelClusters(TriangularLattice(8, 4), occupied);
  EXPECT_NE(open_label[Site8(4, 3)], open_label[Site8(5, 0)]);
}

TEST(RemoveAllButLargestCluster, AgreesWithTheLargestBreadthFirstComponent) {
  int64_t total_removed = 0;
  for (const RandomCase& rc : RandomCases()) {
    if (rc.ly < 4 || rc.ly % 2 != 0) continue;
    const TriangularLattice lattice(rc.lx, rc.ly, true);
    // The spec adjacency plus the seam: (i, ly-1) to (i, 0) and (i+1, 0).
    std::vector<std::vector<int32_t>> adj = SpecAdjacency(rc.lx, rc.ly);
    for (int i = 0; i < rc.lx; ++i) {
      const int32_t top = (rc.ly - 1) * rc.lx + i;
      for (const int32_t bottom : {i, (i + 1) % rc.lx}) {
        adj[top].push_back(bottom);
        adj[bottom].push_back(top);
      }
    }
    const std::vector<int32_t> component = BfsComponents(adj, rc.occupied);
    // The largest component, of equal ones the one found first (from the
    // lowest site).
    std::map<int32_t, int64_t> size;
    for (const int32_t k : component) {
      if (k >= 0) ++size[k];
    }
    int32_t largest = -1;
    for (const auto& [k, n] : size) {
      if (largest < 0 || n > size[largest]) largest = k;
    }
    std::vector<uint8_t> occupied = rc.occupied;
    const int64_t removed = RemoveAllButLargestCluster(lattice, &occupied);
    int64_t before = 0, after = 0;
    for (size_t s = 0; s < occupied.size(); ++s) {
      before += rc.occupied[s];
      after += occupied[s];
      ASSERT_EQ(occupied[s], component[s] >= 0 && component[s] == largest)
          << "site " << s << " of " << rc.lx << "x" << rc.ly << " c " << rc.c;
    }
    EXPECT_EQ(removed, before - after);
    total_removed += removed;
  }
  EXPECT_GT(total_removed, 0);
}

TEST(RemoveAllButLargestCluster, RemovesNothingFromAnEmptyLattice) {
  std::vector<uint8_t> occupied(32, 0);
  EXPECT_EQ(
      RemoveAllButLargestCluster(TriangularLattice(8, 4, true), &occupied), 0);
}

}  // namespace
}  // namespace gelnet
