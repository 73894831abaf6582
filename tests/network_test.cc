// Tests of the triangular lattice (src/network/lattice.h) and of BuildNetwork
// (src/network/network.h) against docs/model.md, "Lattice", "Springs",
// "Vacancies and cluster removal", with every expectation derived independently
// of the code under test.
#include "network/network.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "network/lattice.h"
#include "test_networks.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

const std::vector<std::pair<int, int>>& Sizes() {
  static const std::vector<std::pair<int, int>> sizes = {
      {3, 2}, {3, 3}, {4, 2}, {4, 3}, {5, 4}, {6, 5}, {7, 2}, {8, 8}, {11, 6}};
  return sizes;
}

std::pair<int32_t, int32_t> Unordered(int32_t a, int32_t b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

std::vector<LatticeBond> AllBonds(const TriangularLattice& lattice) {
  std::vector<LatticeBond> bonds;
  lattice.ForEachBond([&](const LatticeBond& bond) { bonds.push_back(bond); });
  return bonds;
}

// The bond set of docs/model.md, "Lattice", written out from the rules.
std::set<std::pair<int32_t, int32_t>> SpecBondSet(int lx, int ly) {
  std::set<std::pair<int32_t, int32_t>> bonds;
  auto id = [lx](int i, int j) { return j * lx + ((i % lx) + lx) % lx; };
  for (int j = 0; j < ly; ++j) {
    for (int i = 0; i < lx; ++i) {
      bonds.insert(Unordered(id(i, j), id(i + 1, j)));
      if (j < ly - 1) {
        bonds.insert(Unordered(id(i, j), id(i, j + 1)));
        bonds.insert(
            Unordered(id(i, j), id(j % 2 == 0 ? i - 1 : i + 1, j + 1)));
      }
    }
  }
  return bonds;
}

// ---------------------------------------------------------------------------
// TriangularLattice

TEST(Lattice, CountsLxTimesThreeLyMinusTwoBonds) {
  for (const auto& [lx, ly] : Sizes()) {
    const TriangularLattice lattice(lx, ly);
    const int64_t expected = int64_t{lx} * (3 * ly - 2);
    EXPECT_EQ(lattice.num_bonds(), expected) << lx << "x" << ly;
    EXPECT_EQ(static_cast<int64_t>(AllBonds(lattice).size()), expected)
        << lx << "x" << ly;
    EXPECT_EQ(lattice.num_sites(), int64_t{lx} * ly);
  }
  // 3 x 2 by hand: 3 + 3 in-row bonds and 2 * 3 between the rows.
  EXPECT_EQ(TriangularLattice(3, 2).num_bonds(), 12);
}

TEST(Lattice, VisitsEachUnorderedSitePairAtMostOnce) {
  for (const auto& [lx, ly] : Sizes()) {
    std::set<std::pair<int32_t, int32_t>> seen;
    for (const LatticeBond& bond : AllBonds(TriangularLattice(lx, ly))) {
      EXPECT_NE(bond.a, bond.b);
      EXPECT_TRUE(seen.insert(Unordered(bond.a, bond.b)).second)
          << "bond " << bond.a << "-" << bond.b << " twice in " << lx << "x"
          << ly;
    }
  }
}

TEST(Lattice, BondSetEqualsTheSpecRules) {
  for (const auto& [lx, ly] : Sizes()) {
    std::set<std::pair<int32_t, int32_t>> visited;
    for (const LatticeBond& bond : AllBonds(TriangularLattice(lx, ly))) {
      ASSERT_GE(bond.a, 0);
      ASSERT_GE(bond.b, 0);
      ASSERT_LT(bond.a, lx * ly);
      ASSERT_LT(bond.b, lx * ly);
      visited.insert(Unordered(bond.a, bond.b));
    }
    EXPECT_EQ(visited, SpecBondSet(lx, ly)) << lx << "x" << ly;
  }
}

TEST(Lattice, CoordinationIsSixExceptFourInBottomAndTopRows) {
  for (const auto& [lx, ly] : Sizes()) {
    const TriangularLattice lattice(lx, ly);
    std::vector<int> degree(lattice.num_sites(), 0);
    for (const LatticeBond& bond : AllBonds(lattice)) {
      ++degree[bond.a];
      ++degree[bond.b];
    }
    for (int j = 0; j < ly; ++j) {
      const int expected = (j == 0 || j == ly - 1) ? 4 : 6;
      for (int i = 0; i < lx; ++i) {
        EXPECT_EQ(degree[j * lx + i], expected)
            << "site (" << i << ", " << j << ") of " << lx << "x" << ly;
      }
    }
  }
}

TEST(Lattice, SiteIdsAndReferencePositionsFollowSpec) {
  const TriangularLattice lattice(5, 4);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 5; ++i) {
      const int32_t site = lattice.Site(i, j);
      EXPECT_EQ(site, j * 5 + i);
      EXPECT_EQ(lattice.Column(site), i);
      EXPECT_EQ(lattice.Row(site), j);
      EXPECT_EQ(lattice.ReferenceX(site), i + 0.5 * (j % 2));
      EXPECT_NEAR(lattice.ReferenceY(site), j * std::sqrt(3.0) / 2.0, 1e-15);
    }
  }
}

TEST(Lattice, ReferenceBondVectorWithImageShiftIsItsUnitDirection) {
  for (const auto& [lx, ly] : Sizes()) {
    const TriangularLattice lattice(lx, ly);
    for (const LatticeBond& bond : AllBonds(lattice)) {
      ASSERT_GE(bond.image_shift, -1);
      ASSERT_LE(bond.image_shift, 1);
      const double vx = lattice.ReferenceX(bond.b) -
                        lattice.ReferenceX(bond.a) + bond.image_shift * lx;
      const double vy = lattice.ReferenceY(bond.b) - lattice.ReferenceY(bond.a);
      double dx = 0.0, dy = 0.0;
      ReferenceBondVector(bond.direction, &dx, &dy);
      // x coordinates are half-integers, so vx is exact; vy is a difference
      // of two multiples of sqrt(3)/2 below ~10: a few ulps of 10.
      EXPECT_EQ(vx, dx) << bond.a << "-" << bond.b << " in " << lx << "x" << ly;
      EXPECT_NEAR(vy, dy, 1e-14) << bond.a << "-" << bond.b;
      EXPECT_NEAR(std::hypot(vx, vy), 1.0, 1e-14);
    }
  }
}

TEST(Lattice, ReferenceBondVectorsAreTheThreeUnitDirections) {
  double dx = 0.0, dy = 0.0;
  ReferenceBondVector(BondDirection::kRight, &dx, &dy);
  EXPECT_EQ(dx, 1.0);
  EXPECT_EQ(dy, 0.0);
  ReferenceBondVector(BondDirection::kUpRight, &dx, &dy);
  EXPECT_EQ(dx, 0.5);
  EXPECT_NEAR(dy, std::sqrt(3.0) / 2.0, 1e-16);
  ReferenceBondVector(BondDirection::kUpLeft, &dx, &dy);
  EXPECT_EQ(dx, -0.5);
  EXPECT_NEAR(dy, std::sqrt(3.0) / 2.0, 1e-16);
}

TEST(Lattice, ImageShiftsAreNonZeroExactlyForTheTwoLyMinusOneWrappingBonds) {
  // By the lattice rules a bond wraps when a neighbour index is taken mod Lx:
  // the in-row bond (Lx-1, j)-(0, j) in each of the Ly rows (shift +1); in
  // each of the Ly-1 gaps between rows exactly one up-bond: (0, j)-(Lx-1, j+1)
  // for even j (shift -1) and (Lx-1, j)-(0, j+1) for odd j (shift +1).
  // Total 2 Ly - 1.
  for (const auto& [lx, ly] : Sizes()) {
    const TriangularLattice lattice(lx, ly);
    int wraps = 0;
    for (const LatticeBond& bond : AllBonds(lattice)) {
      const int ia = lattice.Column(bond.a), ja = lattice.Row(bond.a);
      const int ib = lattice.Column(bond.b), jb = lattice.Row(bond.b);
      int expected_shift = 0;
      if (ja == jb && ia == lx - 1 && ib == 0) expected_shift = 1;
      if (jb == ja + 1 && ja % 2 == 0 && ia == 0 && ib == lx - 1) {
        expected_shift = -1;
      }
      if (jb == ja + 1 && ja % 2 == 1 && ia == lx - 1 && ib == 0) {
        expected_shift = 1;
      }
      EXPECT_EQ(bond.image_shift, expected_shift)
          << "bond (" << ia << "," << ja << ")-(" << ib << "," << jb << ")";
      wraps += (bond.image_shift != 0) ? 1 : 0;
    }
    EXPECT_EQ(wraps, 2 * ly - 1) << lx << "x" << ly;
  }
}

// ---------------------------------------------------------------------------
// BuildNetwork

NetworkOptions Options(int lx, int ly, double c, double gamma = kDefaultGamma) {
  NetworkOptions options;
  options.lx = lx;
  options.ly = ly;
  options.vacancy_concentration = c;
  options.gamma = gamma;
  return options;
}

TEST(BuildNetwork, FullLatticeHasEveryNodeAndSpring) {
  for (const auto& [lx, ly] : Sizes()) {
    const Network net = BuildNetwork(Options(lx, ly, 0.0), 11);
    EXPECT_EQ(net.lx, lx);
    EXPECT_EQ(net.ly, ly);
    EXPECT_EQ(net.seed, 11u);
    EXPECT_EQ(net.num_nodes(), int64_t{lx} * ly);
    EXPECT_EQ(net.num_springs(), int64_t{lx} * (3 * ly - 2));
    EXPECT_EQ(net.vacancies, 0);
    EXPECT_EQ(net.discarded_nodes, 0);
    EXPECT_EQ(net.num_free_nodes(), int64_t{lx} * (ly - 1));
    for (int64_t n = 0; n < net.num_nodes(); ++n) {
      EXPECT_EQ(net.node_site[n], n);
      EXPECT_EQ(net.node_fixed[n], n < lx ? 1 : 0) << "node " << n;
    }
    // Springs connect exactly the lattice bond pairs.
    std::set<std::pair<int32_t, int32_t>> pairs;
    for (int64_t s = 0; s < net.num_springs(); ++s) {
      pairs.insert(Unordered(net.node_site[net.spring_a[s]],
                             net.node_site[net.spring_b[s]]));
    }
    EXPECT_EQ(pairs, SpecBondSet(lx, ly));
  }
}

TEST(BuildNetwork, StiffnessIsReciprocalRestLengthAndArraysAgree) {
  for (double c : {0.0, 0.3}) {
    const Network net = BuildNetwork(Options(20, 15, c), 5);
    const size_t m = net.spring_a.size();
    ASSERT_EQ(net.spring_b.size(), m);
    ASSERT_EQ(net.spring_image_shift.size(), m);
    ASSERT_EQ(net.spring_direction.size(), m);
    ASSERT_EQ(net.rest_length.size(), m);
    ASSERT_EQ(net.stiffness.size(), m);
    ASSERT_EQ(net.node_fixed.size(), net.node_site.size());
    for (size_t s = 0; s < m; ++s) {
      ASSERT_TRUE(std::isfinite(net.rest_length[s]));
      ASSERT_GT(net.rest_length[s], 0.0);
      EXPECT_EQ(net.stiffness[s], 1.0 / net.rest_length[s]) << s;
    }
  }
}

TEST(BuildNetwork, SpringGeometryMatchesReferencePositionsOfItsNodes) {
  for (double c : {0.0, 0.2, 0.4}) {
    const Network net = BuildNetwork(Options(9, 7, c), 21);
    for (int64_t s = 0; s < net.num_springs(); ++s) {
      const int32_t a = net.spring_a[s], b = net.spring_b[s];
      ASSERT_GE(a, 0);
      ASSERT_LT(a, net.num_nodes());
      ASSERT_GE(b, 0);
      ASSERT_LT(b, net.num_nodes());
      const double vx = net.ReferenceX(b) - net.ReferenceX(a) +
                        net.spring_image_shift[s] * net.lx;
      const double vy = net.ReferenceY(b) - net.ReferenceY(a);
      double dx = 0.0, dy = 0.0;
      ReferenceBondVector(net.spring_direction[s], &dx, &dy);
      EXPECT_EQ(vx, dx) << "spring " << s;
      EXPECT_NEAR(vy, dy, 1e-14) << "spring " << s;
    }
  }
}

TEST(BuildNetwork, SameSeedGivesBitIdenticalNetworks) {
  for (double c : {0.0, 0.35}) {
    const Network x = BuildNetwork(Options(17, 13, c), 123456789);
    const Network y = BuildNetwork(Options(17, 13, c), 123456789);
    EXPECT_EQ(x.vacancies, y.vacancies);
    EXPECT_EQ(x.discarded_nodes, y.discarded_nodes);
    EXPECT_EQ(x.node_site, y.node_site);
    EXPECT_EQ(x.node_fixed, y.node_fixed);
    EXPECT_EQ(x.spring_a, y.spring_a);
    EXPECT_EQ(x.spring_b, y.spring_b);
    EXPECT_EQ(x.spring_image_shift, y.spring_image_shift);
    EXPECT_TRUE(x.spring_direction == y.spring_direction);
    EXPECT_EQ(x.rest_length, y.rest_length);
    EXPECT_EQ(x.stiffness, y.stiffness);
    ASSERT_EQ(x.rest_length.size(), y.rest_length.size());
    EXPECT_EQ(std::memcmp(x.rest_length.data(), y.rest_length.data(),
                          x.rest_length.size() * sizeof(double)),
              0);
    EXPECT_EQ(std::memcmp(x.stiffness.data(), y.stiffness.data(),
                          x.stiffness.size() * sizeof(double)),
              0);
  }
}

// Golden networks: 8 x 6, seed 2002, gamma = 1/pi, c = 0.3 and c = 0.5.
//
// How the values were obtained: once from BuildNetwork at commit baaa385, and
// checked equal (integers exactly, rest lengths bit for bit) against an
// independent /usr/bin/python3 reimplementation of the published generators
// (splitmix64.c, xoshiro256starstar.c; see tests/random_test.cc, which pins
// the generators and DeriveSeed to published vectors) and of the recipe in
// src/network/network.h and vacancies.h:
//   vacancy stream  seeded(derive(2002, 0, 0, 2));  count = round(c * 48);
//     order = [0..47]; for k < count: pick = k + uniform_int(48 - k),
//     swap order[k], order[pick], site order[k] is vacant;
//   discarded = occupied sites not reached by a breadth-first search from the
//     occupied sites of row 0 over lattice bonds with both ends occupied
//     (python uses a search, gelnet union-find: independent methods);
//   nodes = surviving sites in increasing order;
//   rest-length stream seeded(derive(2002, 0, 0, 1)): for every lattice bond
//     in the canonical order (row by row, site by site: right, then for an
//     even row (i, j+1), (i-1, j+1), for an odd row (i, j+1), (i+1, j+1)),
//     l0 = sqrt(-log1p(-uniform_open()) / gamma), kept if both ends are nodes.
// The integers are compared exactly. The rest lengths agreed bit for bit, but
// are compared to 1e-15 relative because log1p need not be correctly rounded
// and may differ by an ulp between C libraries.
//
// If this test fails, the network for a given config and seed has changed:
// every stored result (data/regression/, any published run) changes with it.
// That must be a deliberate decision, never a side effect of a refactoring.
struct GoldenSpring {
  int32_t a;
  int32_t b;
  double rest_length;
};

void ExpectGoldenSprings(const Network& net,
                         const std::vector<GoldenSpring>& golden) {
  ASSERT_GE(net.num_springs(), static_cast<int64_t>(golden.size()));
  for (size_t s = 0; s < golden.size(); ++s) {
    EXPECT_EQ(net.spring_a[s], golden[s].a) << "spring " << s;
    EXPECT_EQ(net.spring_b[s], golden[s].b) << "spring " << s;
    EXPECT_NEAR(net.rest_length[s], golden[s].rest_length,
                1e-15 * golden[s].rest_length)
        << "spring " << s;
    EXPECT_EQ(net.stiffness[s], 1.0 / net.rest_length[s]) << "spring " << s;
  }
}

TEST(BuildNetwork, GoldenNetworkEightBySixSeed2002AtThirtyPercent) {
  const Network net = BuildNetwork(Options(8, 6, 0.3), 2002);
  EXPECT_EQ(net.vacancies, 14);  // round(0.3 * 48) = round(14.4)
  EXPECT_EQ(net.discarded_nodes, 0);
  // Vacant: 0 4 9 10 14 18 20 23 24 29 30 32 38 42 (tests/vacancies_test.cc).
  const std::vector<int32_t> nodes = {
      1,  2,  3,  5,  6,  7,  8,  11, 12, 13, 15, 16, 17, 19, 21, 22, 25,
      26, 27, 28, 31, 33, 34, 35, 36, 37, 39, 40, 41, 43, 44, 45, 46, 47};
  EXPECT_EQ(net.node_site, nodes);
  EXPECT_EQ(net.num_springs(), 59);
  ExpectGoldenSprings(net, {
                               {0, 1, 0x1.40d105d940592p+0},   // sites 1-2
                               {0, 6, 0x1.154a9d19dbf22p+1},   // sites 1-8
                               {1, 2, 0x1.7fe73797515fap+0},   // sites 2-3
                               {2, 7, 0x1.8e212b0ff64acp+0},   // sites 3-11
                               {3, 4, 0x1.4b13d7cb2aed5p+0},   // sites 5-6
                               {3, 9, 0x1.3805cce237597p+1},   // sites 5-13
                               {3, 8, 0x1.87ece4e41da6ap+0},   // sites 5-12
                               {4, 5, 0x1.2f6b396dd60ccp-2},   // sites 6-7
                               {4, 9, 0x1.7c3ee7bbbd602p+0},   // sites 6-13
                               {5, 10, 0x1.7c359f8bbb588p+0},  // sites 7-15
                           });
  ASSERT_EQ(net.num_springs(), 59);
  EXPECT_EQ(net.spring_a[58], 33);
  EXPECT_EQ(net.spring_b[58], 27);
  EXPECT_NEAR(net.rest_length[58], 0x1.21cd4385f0658p+0,
              1e-15 * 0x1.21cd4385f0658p+0);
}

TEST(BuildNetwork, GoldenNetworkEightBySixSeed2002AtFiftyPercent) {
  // The same seed at c = 0.5 cuts sites 8 and 17 off the substrate; the
  // springs it keeps carry the c = 0.3 network's rest lengths (same bonds).
  const Network net = BuildNetwork(Options(8, 6, 0.5), 2002);
  EXPECT_EQ(net.vacancies, 24);
  EXPECT_EQ(net.discarded_nodes, 2);
  const std::vector<int32_t> nodes = {2,  3,  5,  6,  7,  11, 12, 13,
                                      19, 26, 28, 33, 34, 35, 36, 37,
                                      39, 40, 41, 43, 44, 47};
  EXPECT_EQ(net.node_site, nodes);
  EXPECT_EQ(net.num_springs(), 30);
  ExpectGoldenSprings(net, {
                               {0, 1, 0x1.7fe73797515fap+0},  // sites 2-3
                               {1, 5, 0x1.8e212b0ff64acp+0},  // sites 3-11
                               {2, 3, 0x1.4b13d7cb2aed5p+0},  // sites 5-6
                               {2, 7, 0x1.3805cce237597p+1},  // sites 5-13
                           });
}

TEST(BuildNetwork, DifferentSeedsGiveDifferentRestLengths) {
  const Network x = BuildNetwork(Options(10, 8, 0.0), 1);
  const Network y = BuildNetwork(Options(10, 8, 0.0), 2);
  ASSERT_EQ(x.rest_length.size(), y.rest_length.size());
  // Two independent continuous draws coincide with probability ~2^-53.
  int equal = 0;
  for (size_t s = 0; s < x.rest_length.size(); ++s) {
    equal += (x.rest_length[s] == y.rest_length[s]) ? 1 : 0;
  }
  EXPECT_EQ(equal, 0);
}

TEST(BuildNetwork, DifferentSeedsPlaceDifferentVacancies) {
  const Network x = BuildNetwork(Options(12, 10, 0.3), 1);
  const Network y = BuildNetwork(Options(12, 10, 0.3), 2);
  EXPECT_NE(x.node_site, y.node_site);
}

TEST(BuildNetwork, RestLengthsDoNotDependOnVacancies) {
  for (uint64_t seed : {3u, 77u, 2024u}) {
    const Network full = BuildNetwork(Options(14, 11, 0.0), seed);
    std::map<std::pair<int32_t, int32_t>, double> full_rest;
    for (int64_t s = 0; s < full.num_springs(); ++s) {
      full_rest[Unordered(full.node_site[full.spring_a[s]],
                          full.node_site[full.spring_b[s]])] =
          full.rest_length[s];
    }
    for (double c : {0.1, 0.3, 0.45}) {
      const Network holed = BuildNetwork(Options(14, 11, c), seed);
      ASSERT_GT(holed.num_springs(), 0);
      for (int64_t s = 0; s < holed.num_springs(); ++s) {
        const auto key = Unordered(holed.node_site[holed.spring_a[s]],
                                   holed.node_site[holed.spring_b[s]]);
        const auto it = full_rest.find(key);
        ASSERT_NE(it, full_rest.end());
        EXPECT_EQ(
            std::memcmp(&it->second, &holed.rest_length[s], sizeof(double)), 0)
            << "sites " << key.first << "-" << key.second << " at c " << c;
      }
    }
  }
}

TEST(BuildNetwork, RestLengthsHaveTheRayleighMean) {
  // 64 x 48 lattice: 9088 springs, mean pi/2 for gamma = 1/pi and
  // sqrt(pi/gamma)/2 = sqrt(pi/8) for gamma = 2; 5 standard errors.
  for (double gamma : {kDefaultGamma, 2.0}) {
    const Network net = BuildNetwork(Options(64, 48, 0.0, gamma), 9);
    double sum = 0.0;
    for (double l : net.rest_length) sum += l;
    const double n = static_cast<double>(net.rest_length.size());
    const double sigma = std::sqrt((4.0 - kPi) / (4.0 * gamma));
    EXPECT_NEAR(sum / n, std::sqrt(kPi / gamma) / 2.0,
                5.0 * sigma / std::sqrt(n))
        << "gamma " << gamma;
  }
  EXPECT_NEAR(kDefaultGamma, 1.0 / kPi, 1e-16);
}

TEST(BuildNetwork, PlacesExactlyRoundCTimesSitesVacancies) {
  const std::vector<std::pair<int, int>> sizes = {
      {3, 2}, {5, 3}, {10, 10}, {13, 7}};
  for (const auto& [lx, ly] : sizes) {
    const int64_t sites = int64_t{lx} * ly;
    for (double c :
         {0.0, 0.05, 0.1, 0.25, 0.3, 0.45, 0.5, 0.55, 0.7, 0.9, 0.99}) {
      const Network net = BuildNetwork(Options(lx, ly, c), 4);
      EXPECT_EQ(net.vacancies, std::llround(c * static_cast<double>(sites)))
          << lx << "x" << ly << " c " << c;
      EXPECT_EQ(net.num_nodes() + net.vacancies + net.discarded_nodes, sites);
      EXPECT_GE(net.discarded_nodes, 0);
      EXPECT_EQ(net.vacancy_concentration, c);
    }
  }
}

TEST(BuildNetwork, KeepsOnlySubstrateConnectedNodesAndAllTheirSprings) {
  // Independent checks on a network with vacancies: (1) every node reaches a
  // fixed node through the network's springs; (2) the springs are exactly
  // the lattice bonds with both sites kept; (3) fixed nodes are the row-0 ones.
  int64_t total_discarded = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const int lx = 12, ly = 9;
    const Network net = BuildNetwork(Options(lx, ly, 0.4), seed);
    total_discarded += net.discarded_nodes;
    const int64_t n = net.num_nodes();
    std::vector<std::vector<int32_t>> adj(n);
    for (int64_t s = 0; s < net.num_springs(); ++s) {
      adj[net.spring_a[s]].push_back(net.spring_b[s]);
      adj[net.spring_b[s]].push_back(net.spring_a[s]);
    }
    std::vector<uint8_t> reached(n, 0);
    std::queue<int32_t> queue;
    for (int64_t v = 0; v < n; ++v) {
      EXPECT_EQ(net.node_fixed[v], net.node_site[v] < lx ? 1 : 0);
      if (net.node_site[v] < lx) {
        reached[v] = 1;
        queue.push(static_cast<int32_t>(v));
      }
      if (v > 0) {
        EXPECT_LT(net.node_site[v - 1], net.node_site[v]);
      }
    }
    while (!queue.empty()) {
      const int32_t v = queue.front();
      queue.pop();
      for (int32_t w : adj[v]) {
        if (!reached[w]) {
          reached[w] = 1;
          queue.push(w);
        }
      }
    }
    for (int64_t v = 0; v < n; ++v) {
      EXPECT_TRUE(reached[v]) << "floating node at site " << net.node_site[v];
    }
    std::set<int32_t> kept(net.node_site.begin(), net.node_site.end());
    std::set<std::pair<int32_t, int32_t>> expected;
    for (const auto& bond : SpecBondSet(lx, ly)) {
      if (kept.count(bond.first) && kept.count(bond.second))
        expected.insert(bond);
    }
    std::set<std::pair<int32_t, int32_t>> actual;
    for (int64_t s = 0; s < net.num_springs(); ++s) {
      actual.insert(Unordered(net.node_site[net.spring_a[s]],
                              net.node_site[net.spring_b[s]]));
    }
    EXPECT_EQ(static_cast<size_t>(net.num_springs()), actual.size());
    EXPECT_EQ(actual, expected) << "seed " << seed;
  }
  // At c = 0.4 on 12 x 9 floating clusters are common: the case was tested.
  EXPECT_GT(total_discarded, 0);
}

// ---------------------------------------------------------------------------
// NetworkOptions

TEST(NetworkOptions, DefaultsAndSmallestSizeAreValid) {
  std::string error;
  EXPECT_TRUE(NetworkOptions().IsValid(&error)) << error;
  EXPECT_TRUE(Options(3, 2, 0.0).IsValid(&error)) << error;
  EXPECT_TRUE(Options(3, 2, 0.999).IsValid(&error)) << error;
  EXPECT_TRUE(Options(3, 2, 0.0, 1e-6).IsValid(&error)) << error;
}

TEST(NetworkOptions, RejectsOutOfRangeFieldsAndBuildNetworkThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<NetworkOptions> invalid = {
      Options(2, 5, 0.0),      Options(0, 5, 0.0),
      Options(-3, 5, 0.0),     Options(5, 1, 0.0),
      Options(5, 0, 0.0),      Options(5, -2, 0.0),
      Options(5, 5, 0.0, 0.0), Options(5, 5, 0.0, -1.0),
      Options(5, 5, 0.0, nan), Options(5, 5, -0.1),
      Options(5, 5, -1e-300),  Options(5, 5, 1.0),
      Options(5, 5, 1.5),      Options(5, 5, nan),
  };
  for (const NetworkOptions& options : invalid) {
    std::string error;
    EXPECT_FALSE(options.IsValid(&error))
        << options.lx << " " << options.ly << " " << options.gamma << " "
        << options.vacancy_concentration;
    EXPECT_FALSE(error.empty());
    EXPECT_THROW(BuildNetwork(options, 1), std::invalid_argument);
  }
}

// ---------------------------------------------------------------------------
// Periodic in y (network.periodic_y, docs/model.md, "Periodic bulk")

// The bond set of the rules with y wrapping too: (i, j) to (i+1, j),
// (i, j+1) and (i-1, j+1) from an even row or (i+1, j+1) from an odd one,
// every index mod lx or ly.
std::set<std::pair<int32_t, int32_t>> PeriodicSpecBondSet(int lx, int ly) {
  std::set<std::pair<int32_t, int32_t>> bonds;
  auto id = [lx, ly](int i, int j) {
    return ((j % ly) + ly) % ly * lx + ((i % lx) + lx) % lx;
  };
  for (int j = 0; j < ly; ++j) {
    for (int i = 0; i < lx; ++i) {
      bonds.insert(Unordered(id(i, j), id(i + 1, j)));
      bonds.insert(Unordered(id(i, j), id(i, j + 1)));
      bonds.insert(Unordered(id(i, j), id(j % 2 == 0 ? i - 1 : i + 1, j + 1)));
    }
  }
  return bonds;
}

TEST(Lattice, PeriodicInYHasThreeLxLyBondsAndSixNeighboursAtEverySite) {
  // 4 x 4 by hand: 4 in-row bonds per row (16), 8 between each of the three
  // pairs of adjacent rows (24) and 8 across the seam: 48 = 3 lx ly.
  EXPECT_EQ(TriangularLattice(4, 4, true).num_bonds(), 48);
  for (const auto& [lx, ly] : std::vector<std::pair<int, int>>{
           {3, 4}, {4, 4}, {5, 6}, {8, 6}, {7, 10}}) {
    const TriangularLattice lattice(lx, ly, /*periodic_y=*/true);
    const std::vector<LatticeBond> bonds = AllBonds(lattice);
    EXPECT_EQ(lattice.num_bonds(), 3 * int64_t{lx} * ly);
    ASSERT_EQ(static_cast<int64_t>(bonds.size()), 3 * int64_t{lx} * ly);
    std::set<std::pair<int32_t, int32_t>> seen;
    std::vector<int> degree(lattice.num_sites(), 0);
    for (const LatticeBond& bond : bonds) {
      EXPECT_NE(bond.a, bond.b);
      EXPECT_TRUE(seen.insert(Unordered(bond.a, bond.b)).second)
          << "bond " << bond.a << "-" << bond.b << " twice in " << lx << "x"
          << ly;
      ++degree[bond.a];
      ++degree[bond.b];
    }
    EXPECT_EQ(seen, PeriodicSpecBondSet(lx, ly)) << lx << "x" << ly;
    for (int32_t site = 0; site < lattice.num_sites(); ++site) {
      EXPECT_EQ(degree[site], 6)
          << "site " << site << " of " << lx << "x" << ly;
    }
  }
}

TEST(Lattice, PeriodicInYSeamBondsHaveTheOddToEvenRowDirectionsAndShiftOne) {
  const int lx = 5, ly = 6;
  const TriangularLattice lattice(lx, ly, true);
  const double period_y = ly * kRowHeight;
  EXPECT_EQ(lattice.period_y(), period_y);
  int seam = 0;
  std::vector<LatticeBond> bonds = AllBonds(lattice);
  // The first lx (3 ly - 2) bonds are those of the lattice that is not
  // periodic, in its order: rest lengths drawn in this order are shared.
  const std::vector<LatticeBond> open = AllBonds(TriangularLattice(lx, ly));
  for (size_t k = 0; k < open.size(); ++k) {
    EXPECT_EQ(bonds[k].a, open[k].a);
    EXPECT_EQ(bonds[k].b, open[k].b);
    EXPECT_EQ(bonds[k].image_shift_y, 0);
  }
  for (const LatticeBond& bond : bonds) {
    ASSERT_TRUE(bond.image_shift_y == 0 || bond.image_shift_y == 1);
    // r_b - r_a + (s lx, t ly sqrt(3)/2) is the direction's unit vector.
    double dx, dy;
    ReferenceBondVector(bond.direction, &dx, &dy);
    const double vx = lattice.ReferenceX(bond.b) - lattice.ReferenceX(bond.a) +
                      bond.image_shift * lx;
    const double vy = lattice.ReferenceY(bond.b) - lattice.ReferenceY(bond.a) +
                      bond.image_shift_y * period_y;
    EXPECT_NEAR(vx, dx, 1e-12);
    EXPECT_NEAR(vy, dy, 1e-12);
    if (bond.image_shift_y == 0) continue;
    ++seam;
    EXPECT_EQ(lattice.Row(bond.a), ly - 1);
    EXPECT_EQ(lattice.Row(bond.b), 0);
    // As from odd row j to row j + 1: (i, j+1) up-left, (i+1, j+1) up-right.
    const int i = lattice.Column(bond.a);
    if (bond.direction == BondDirection::kUpLeft) {
      EXPECT_EQ(lattice.Column(bond.b), i);
      EXPECT_EQ(bond.image_shift, 0);
    } else {
      ASSERT_EQ(bond.direction, BondDirection::kUpRight);
      EXPECT_EQ(lattice.Column(bond.b), (i + 1) % lx);
      EXPECT_EQ(bond.image_shift, i + 1 == lx ? 1 : 0);
    }
  }
  EXPECT_EQ(seam, 2 * lx);
}

NetworkOptions PeriodicOptions(int lx, int ly, double c) {
  NetworkOptions options = Options(lx, ly, c);
  options.periodic_y = true;
  return options;
}

TEST(BuildNetwork, PeriodicInYPinsNodeZeroAndSharesTheOpenLatticesRestLengths) {
  const Network open = BuildNetwork(Options(6, 4, 0.0), 77);
  const Network net = BuildNetwork(PeriodicOptions(6, 4, 0.0), 77);
  EXPECT_TRUE(net.periodic_y);
  EXPECT_EQ(net.num_nodes(), 24);
  EXPECT_EQ(net.num_springs(), 72);  // 3 lx ly
  EXPECT_EQ(net.num_free_nodes(), 23);
  for (int64_t n = 0; n < net.num_nodes(); ++n) {
    EXPECT_EQ(net.node_fixed[n], n == 0 ? 1 : 0) << "node " << n;
  }
  ASSERT_EQ(static_cast<int64_t>(net.spring_image_shift_y.size()),
            net.num_springs());
  EXPECT_TRUE(open.spring_image_shift_y.empty());
  int seam = 0;
  for (int64_t s = 0; s < net.num_springs(); ++s) {
    seam += net.ImageShiftY(s);
    EXPECT_EQ(net.stiffness[s], 1.0 / net.rest_length[s]);
    if (s < open.num_springs()) {
      EXPECT_EQ(net.rest_length[s], open.rest_length[s]) << "spring " << s;
      EXPECT_EQ(net.spring_a[s], open.spring_a[s]);
      EXPECT_EQ(net.spring_b[s], open.spring_b[s]);
    }
  }
  EXPECT_EQ(seam, 12);
}

TEST(BuildNetwork, PeriodicInYKeepsOneConnectedClusterWithItsFirstNodePinned) {
  for (const double c : {0.3, 0.45, 0.55}) {
    for (const uint64_t seed : {1u, 2u, 3u}) {
      const Network net = BuildNetwork(PeriodicOptions(10, 8, c), seed);
      ASSERT_GT(net.num_nodes(), 0);
      EXPECT_EQ(net.vacancies + net.discarded_nodes + net.num_nodes(), 80);
      EXPECT_EQ(net.num_free_nodes(), net.num_nodes() - 1);
      EXPECT_EQ(net.node_fixed[0], 1);
      // Every node reachable from node 0 along the springs.
      std::vector<std::vector<int32_t>> adjacent(net.num_nodes());
      for (int64_t s = 0; s < net.num_springs(); ++s) {
        adjacent[net.spring_a[s]].push_back(net.spring_b[s]);
        adjacent[net.spring_b[s]].push_back(net.spring_a[s]);
      }
      std::vector<uint8_t> reached(net.num_nodes(), 0);
      std::vector<int32_t> stack = {0};
      reached[0] = 1;
      int64_t count = 1;
      while (!stack.empty()) {
        const int32_t v = stack.back();
        stack.pop_back();
        for (const int32_t w : adjacent[v]) {
          if (reached[w]) continue;
          reached[w] = 1;
          ++count;
          stack.push_back(w);
        }
      }
      EXPECT_EQ(count, net.num_nodes()) << "c " << c << " seed " << seed;
    }
  }
}

TEST(NetworkOptions, PeriodicInYNeedsAnEvenLyOfAtLeastFour) {
  std::string error;
  EXPECT_TRUE(PeriodicOptions(3, 4, 0.0).IsValid(&error)) << error;
  EXPECT_TRUE(PeriodicOptions(5, 10, 0.2).IsValid(&error)) << error;
  for (const int ly : {2, 3, 5, 7}) {
    error.clear();
    EXPECT_FALSE(PeriodicOptions(4, ly, 0.0).IsValid(&error)) << "ly " << ly;
    EXPECT_NE(error.find("network.periodic_y"), std::string::npos) << error;
    EXPECT_NE(error.find("even ly >= 4"), std::string::npos) << error;
    EXPECT_THROW(BuildNetwork(PeriodicOptions(4, ly, 0.0), 1),
                 std::invalid_argument);
  }
}

TEST(NetworkOptions, GravityMustBeFiniteAndNotNegative) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double ok : {0.0, 1e-300, 0.01, 5.0}) {
    NetworkOptions options = Options(5, 5, 0.0);
    options.gravity = ok;
    std::string error;
    EXPECT_TRUE(options.IsValid(&error)) << ok << ": " << error;
  }
  for (const double bad : {-0.01, -1e-300, -inf, inf, nan}) {
    NetworkOptions options = Options(5, 5, 0.0);
    options.gravity = bad;
    std::string error;
    EXPECT_FALSE(options.IsValid(&error)) << bad;
    EXPECT_NE(error.find("gravity"), std::string::npos) << error;
    EXPECT_THROW(BuildNetwork(options, 1), std::invalid_argument);
  }
}

TEST(BuildNetwork, GravityIsCopiedAndChangesNothingElse) {
  for (const double c : {0.0, 0.3}) {
    NetworkOptions weighted = Options(12, 9, c);
    weighted.gravity = 0.025;
    const Network plain = BuildNetwork(Options(12, 9, c), 77);
    const Network net = BuildNetwork(weighted, 77);
    EXPECT_EQ(plain.gravity, 0.0);
    EXPECT_EQ(net.gravity, 0.025);
    EXPECT_EQ(net.node_site, plain.node_site);
    EXPECT_EQ(net.node_fixed, plain.node_fixed);
    EXPECT_EQ(net.spring_a, plain.spring_a);
    EXPECT_EQ(net.spring_b, plain.spring_b);
    EXPECT_EQ(net.rest_length, plain.rest_length);
    EXPECT_EQ(net.stiffness, plain.stiffness);
    EXPECT_EQ(net.vacancies, plain.vacancies);
    EXPECT_EQ(net.discarded_nodes, plain.discarded_nodes);
  }
}

// ---------------------------------------------------------------------------
// FCC in triangular (111) layers (network.dimension 3, docs/model.md, "The
// three-dimensional model")

constexpr double kSqrt3 = 1.73205080756887729353;

struct Point3 {
  double x, y, z;
};

// The reference position of site (i, j, k) written out from docs/model.md:
// the triangular layer shifted by (1/2, sqrt(3)/6) per layer (mod 3), layers
// sqrt(2/3) apart.
Point3 SpecFccPosition(int i, int j, int k) {
  return {i + 0.5 * (j % 2) + 0.5 * (k % 3),
          j * kSqrt3 / 2 + (k % 3) * kSqrt3 / 6, k * std::sqrt(2.0 / 3.0)};
}

// The component of a - b nearest to zero over the images of period p.
double MinimumImage(double d, double p) { return d - p * std::round(d / p); }

// The FCC bond set by brute force: every pair of sites at unit
// minimum-image distance (periodic in x and y, not in z).
std::set<std::pair<int32_t, int32_t>> BruteForceFccBondSet(int lx, int ly,
                                                           int lz) {
  std::vector<Point3> position;
  for (int k = 0; k < lz; ++k) {
    for (int j = 0; j < ly; ++j) {
      for (int i = 0; i < lx; ++i) position.push_back(SpecFccPosition(i, j, k));
    }
  }
  std::set<std::pair<int32_t, int32_t>> bonds;
  const int32_t n = static_cast<int32_t>(position.size());
  for (int32_t a = 0; a < n; ++a) {
    for (int32_t b = a + 1; b < n; ++b) {
      const double dx = MinimumImage(position[b].x - position[a].x, lx);
      const double dy =
          MinimumImage(position[b].y - position[a].y, ly * kSqrt3 / 2);
      const double dz = position[b].z - position[a].z;
      if (std::abs(std::sqrt(dx * dx + dy * dy + dz * dz) - 1.0) < 1e-9) {
        bonds.insert({a, b});
      }
    }
  }
  return bonds;
}

std::vector<LatticeBond> AllBonds(const FccLattice& lattice) {
  std::vector<LatticeBond> bonds;
  lattice.ForEachBond([&](const LatticeBond& bond) { bonds.push_back(bond); });
  return bonds;
}

const std::vector<std::array<int, 3>>& FccSizes() {
  static const std::vector<std::array<int, 3>> sizes = {
      {3, 4, 2}, {3, 4, 3}, {4, 4, 4}, {5, 6, 3}, {6, 4, 7}};
  return sizes;
}

TEST(FccLattice, CountsSixLzMinusThreeBondsPerLayerSite) {
  for (const auto& [lx, ly, lz] : FccSizes()) {
    const FccLattice lattice(lx, ly, lz);
    const int64_t expected = int64_t{lx} * ly * (6 * lz - 3);
    EXPECT_EQ(lattice.num_bonds(), expected);
    EXPECT_EQ(static_cast<int64_t>(AllBonds(lattice).size()), expected);
    EXPECT_EQ(lattice.num_sites(), int64_t{lx} * ly * lz);
  }
  // 3 x 4 x 2 by hand: 3 x 12 = 36 in each of the two layers, 3 x 12 = 36
  // between them.
  EXPECT_EQ(FccLattice(3, 4, 2).num_bonds(), 108);
}

TEST(FccLattice, BondSetIsEveryPairAtUnitMinimumImageDistance) {
  for (const auto& [lx, ly, lz] : FccSizes()) {
    std::set<std::pair<int32_t, int32_t>> visited;
    for (const LatticeBond& bond : AllBonds(FccLattice(lx, ly, lz))) {
      EXPECT_TRUE(visited.insert(Unordered(bond.a, bond.b)).second)
          << "bond " << bond.a << "-" << bond.b << " visited twice";
    }
    EXPECT_EQ(visited, BruteForceFccBondSet(lx, ly, lz))
        << lx << "x" << ly << "x" << lz;
  }
}

TEST(FccLattice, TwelveNeighboursInTheBulkAndNineInTheBottomAndTopLayers) {
  const FccLattice lattice(5, 6, 4);
  std::vector<int> degree(lattice.num_sites(), 0);
  for (const LatticeBond& bond : AllBonds(lattice)) {
    ++degree[bond.a];
    ++degree[bond.b];
  }
  for (int32_t site = 0; site < lattice.num_sites(); ++site) {
    const int layer = lattice.Layer(site);
    EXPECT_EQ(degree[site], layer == 0 || layer == 3 ? 9 : 12) << site;
  }
}

TEST(FccLattice, SiteIdsAndReferencePositionsFollowSpec) {
  const FccLattice lattice(5, 6, 4);
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < 5; ++i) {
        const int32_t site = lattice.Site(i, j, k);
        EXPECT_EQ(site, (k * 6 + j) * 5 + i);
        EXPECT_EQ(lattice.Column(site), i);
        EXPECT_EQ(lattice.Row(site), j);
        EXPECT_EQ(lattice.Layer(site), k);
        const Point3 p = SpecFccPosition(i, j, k);
        EXPECT_NEAR(lattice.ReferenceX(site), p.x, 1e-14);
        EXPECT_NEAR(lattice.ReferenceY(site), p.y, 1e-14);
        EXPECT_NEAR(lattice.ReferenceZ(site), p.z, 1e-14);
      }
    }
  }
  // Layer spacing sqrt(2/3) a, by hand.
  EXPECT_NEAR(lattice.ReferenceZ(lattice.Site(0, 0, 1)), 0.816496580927726,
              1e-15);
  EXPECT_NEAR(lattice.ReferenceZ(lattice.Site(0, 0, 3)), 3 * 0.816496580927726,
              1e-14);
}

TEST(FccLattice, LayersStackABCNotABAB) {
  // In-plane position of site (0, 0) of each layer, reduced to the 2D cell
  // of the triangular lattice: layers 0, 1, 2 sit at three distinct points
  // (A, B, C), layer 3 over layer 0.
  const FccLattice lattice(6, 6, 4);
  auto in_plane = [&](int k) {
    const int32_t site = lattice.Site(0, 0, k);
    return std::make_pair(lattice.ReferenceX(site), lattice.ReferenceY(site));
  };
  EXPECT_EQ(in_plane(0), std::make_pair(0.0, 0.0));
  EXPECT_NEAR(in_plane(1).first, 0.5, 1e-15);
  EXPECT_NEAR(in_plane(1).second, kSqrt3 / 6, 1e-15);
  EXPECT_NEAR(in_plane(2).first, 1.0, 1e-15);
  EXPECT_NEAR(in_plane(2).second, kSqrt3 / 3, 1e-15);
  // Layer 2's (1, sqrt(3)/3) is no lattice vector of layer 0 (its y is not
  // a multiple of sqrt(3)/2): C differs from A; layer 3 is A again.
  EXPECT_EQ(in_plane(3), in_plane(0));
}

TEST(FccLattice, BondVectorWithImageShiftsIsItsUnitReferenceDirection) {
  for (const auto& [lx, ly, lz] : FccSizes()) {
    const FccLattice lattice(lx, ly, lz);
    int wrapped_x = 0, wrapped_y = 0;
    for (const LatticeBond& bond : AllBonds(lattice)) {
      const double vx = lattice.ReferenceX(bond.b) -
                        lattice.ReferenceX(bond.a) + bond.image_shift * lx;
      const double vy = lattice.ReferenceY(bond.b) -
                        lattice.ReferenceY(bond.a) +
                        bond.image_shift_y * ly * kSqrt3 / 2;
      const double vz = lattice.ReferenceZ(bond.b) - lattice.ReferenceZ(bond.a);
      double dx = 0.0, dy = 0.0, dz = 0.0;
      ReferenceBondVector(bond.direction, &dx, &dy, &dz);
      EXPECT_NEAR(vx, dx, 1e-13);
      EXPECT_NEAR(vy, dy, 1e-13);
      EXPECT_NEAR(vz, dz, 1e-13);
      EXPECT_NEAR(dx * dx + dy * dy + dz * dz, 1.0, 1e-15);
      EXPECT_GE(dz, 0.0);  // in-layer or up
      wrapped_x += bond.image_shift != 0;
      wrapped_y += bond.image_shift_y != 0;
    }
    EXPECT_GT(wrapped_x, 0);
    EXPECT_GT(wrapped_y, 0);
  }
}

TEST(FccLattice, BackBondOfTheCornerWrapsInXAndY) {
  // By hand, 4 x 4 x 2: above (0, 0, 0), at -sqrt(3)/3 in y, the nearest
  // layer-1 site is (3, 3, 1) at (4, 3 sqrt(3)/2 + sqrt(3)/6) seen through
  // the image (-4, -2 sqrt(3)): s = -1, t = -1.
  const LatticeBond bond =
      FccLattice(4, 4, 2).BondAbove(0, 0, 0, BondDirection::kAboveBack);
  EXPECT_EQ(bond.a, 0);
  EXPECT_EQ(bond.b, (1 * 4 + 3) * 4 + 3);
  EXPECT_EQ(bond.image_shift, -1);
  EXPECT_EQ(bond.image_shift_y, -1);
  // And the up-right bond of (3, 3, 0) to (0, 0, 0)'s row crosses both
  // seams the other way: the top row's in-layer bond wraps with t = 1.
  const FccLattice lattice(4, 4, 2);
  bool found = false;
  lattice.ForEachBond([&](const LatticeBond& b) {
    if (b.a == lattice.Site(3, 3, 0) &&
        b.direction == BondDirection::kUpRight) {
      EXPECT_EQ(b.b, lattice.Site(0, 0, 0));
      EXPECT_EQ(b.image_shift, 1);
      EXPECT_EQ(b.image_shift_y, 1);
      found = true;
    }
  });
  EXPECT_TRUE(found);
}

TEST(BuildNetwork, FullFccNetworkHasEveryNodeAndSpringAndLayerZeroFixed) {
  const Network net = BuildNetwork(FccOptions(5, 6, 4, 0.0), 3);
  EXPECT_EQ(net.dimension, 3);
  EXPECT_EQ(net.lz, 4);
  EXPECT_EQ(net.num_nodes(), 5 * 6 * 4);
  EXPECT_EQ(net.num_springs(), 5 * 6 * (6 * 4 - 3));
  EXPECT_EQ(net.num_free_nodes(), 5 * 6 * 3);
  EXPECT_EQ(net.rest_length_distribution, RestLengthDistribution::kMaxwell);
  ASSERT_EQ(net.spring_image_shift_y.size(),
            static_cast<size_t>(net.num_springs()));
  for (int64_t n = 0; n < net.num_nodes(); ++n) {
    EXPECT_EQ(net.node_fixed[n], n < 30 ? 1 : 0);
    EXPECT_EQ(net.ReferenceHeight(n), net.ReferenceZ(n));
  }
  std::set<std::pair<int32_t, int32_t>> pairs;
  for (int64_t s = 0; s < net.num_springs(); ++s) {
    pairs.insert(Unordered(net.node_site[net.spring_a[s]],
                           net.node_site[net.spring_b[s]]));
    EXPECT_EQ(net.stiffness[s], 1.0 / net.rest_length[s]);
  }
  EXPECT_EQ(pairs, BruteForceFccBondSet(5, 6, 4));
}

TEST(BuildNetwork, MaxwellRestLengthsHaveTheRayleighLawsMeanHalfPi) {
  const Network net = BuildNetwork(FccOptions(16, 16, 8, 0.0), 2002);
  double sum = 0.0;
  for (const double l0 : net.rest_length) sum += l0;
  const double mean = sum / static_cast<double>(net.num_springs());
  // Maxwell with g = 16/pi^3: standard deviation sqrt((3 - 8/pi)/(2 g)) =
  // 0.66; over 11520 springs the mean's is 0.0062; 5 of them.
  EXPECT_NEAR(mean, kPi / 2, 0.031);
  EXPECT_NEAR(MaxwellGammaWithRayleighMean(1.0 / kPi), 16.0 / (kPi * kPi * kPi),
              1e-16);
}

TEST(BuildNetwork, FccVacanciesLeaveOnlyClustersConnectedToLayerZero) {
  for (const double c : {0.3, 0.6, 0.75}) {
    const Network net = BuildNetwork(FccOptions(6, 6, 6, c), 17);
    const int64_t sites = 6 * 6 * 6;
    EXPECT_EQ(net.vacancies, std::llround(c * sites));
    EXPECT_EQ(net.num_nodes(), sites - net.vacancies - net.discarded_nodes);
    // Breadth-first search through the springs from the fixed nodes
    // reaches every node, and the fixed ones are exactly those of layer 0.
    std::vector<std::vector<int32_t>> adjacent(net.num_nodes());
    for (int64_t s = 0; s < net.num_springs(); ++s) {
      adjacent[net.spring_a[s]].push_back(net.spring_b[s]);
      adjacent[net.spring_b[s]].push_back(net.spring_a[s]);
    }
    std::vector<uint8_t> reached(net.num_nodes(), 0);
    std::queue<int32_t> queue;
    for (int32_t n = 0; n < net.num_nodes(); ++n) {
      EXPECT_EQ(net.node_fixed[n] != 0, net.node_site[n] < 36) << n;
      if (net.node_fixed[n]) {
        reached[n] = 1;
        queue.push(n);
      }
    }
    while (!queue.empty()) {
      const int32_t v = queue.front();
      queue.pop();
      for (const int32_t w : adjacent[v]) {
        if (!reached[w]) {
          reached[w] = 1;
          queue.push(w);
        }
      }
    }
    for (int32_t n = 0; n < net.num_nodes(); ++n) EXPECT_TRUE(reached[n]) << n;
    // Every spring between surviving sites is there.
    std::set<int32_t> kept(net.node_site.begin(), net.node_site.end());
    int64_t expected_springs = 0;
    for (const auto& [a, b] : BruteForceFccBondSet(6, 6, 6)) {
      expected_springs += kept.count(a) && kept.count(b);
    }
    EXPECT_EQ(net.num_springs(), expected_springs);
  }
  // At c = 0.75 (occupation 0.25, near FCC's threshold 0.199) clusters are
  // cut off.
  EXPECT_GT(BuildNetwork(FccOptions(6, 6, 6, 0.75), 17).discarded_nodes, 0);
}

TEST(BuildNetwork, TwoDimensionalNetworkIsUntouchedByTheThreeDimensionalKeys) {
  NetworkOptions with_keys = Options(12, 9, 0.3);
  with_keys.lz = 5;
  with_keys.rest_length_distribution = RestLengthDistribution::kRayleigh;
  const Network plain = BuildNetwork(Options(12, 9, 0.3), 77);
  const Network net = BuildNetwork(with_keys, 77);
  EXPECT_EQ(net.dimension, 2);
  EXPECT_EQ(net.lz, 1);
  EXPECT_EQ(net.node_site, plain.node_site);
  EXPECT_EQ(net.spring_a, plain.spring_a);
  EXPECT_EQ(net.spring_b, plain.spring_b);
  EXPECT_EQ(net.rest_length, plain.rest_length);
  EXPECT_TRUE(net.spring_image_shift_y.empty());
}

TEST(NetworkOptions,
     ThreeDimensionalNeedsAnEvenLyOfFourAndNoTwoDimensionalKeys) {
  std::string error;
  EXPECT_TRUE(FccOptions(3, 4, 2, 0.0).IsValid(&error)) << error;
  NetworkOptions rayleigh = FccOptions(3, 4, 2, 0.0);
  rayleigh.rest_length_distribution = RestLengthDistribution::kRayleigh;
  EXPECT_TRUE(rayleigh.IsValid(&error)) << error;
  NetworkOptions periodic = FccOptions(4, 4, 3, 0.0);
  periodic.periodic_y = true;
  NetworkOptions heavy = FccOptions(4, 4, 3, 0.0);
  heavy.gravity = 0.01;
  NetworkOptions maxwell_2d = Options(5, 5, 0.0);
  maxwell_2d.rest_length_distribution = RestLengthDistribution::kMaxwell;
  NetworkOptions dimension_4 = FccOptions(4, 4, 3, 0.0);
  dimension_4.dimension = 4;
  NetworkOptions dimension_1 = Options(4, 4, 0.0);
  dimension_1.dimension = 1;
  const std::vector<std::pair<NetworkOptions, std::string>> invalid = {
      {FccOptions(4, 5, 3, 0.0), "even ly"},
      {FccOptions(4, 2, 3, 0.0), "even ly"},
      {FccOptions(4, 4, 1, 0.0), "lz"},
      {FccOptions(2, 4, 3, 0.0), "lx"},
      {periodic, "periodic_y"},
      {heavy, "gravity"},
      {maxwell_2d, "maxwell"},
      {dimension_4, "dimension"},
      {dimension_1, "dimension"},
  };
  for (const auto& [options, phrase] : invalid) {
    EXPECT_FALSE(options.IsValid(&error)) << phrase;
    EXPECT_NE(error.find(phrase), std::string::npos) << error;
    EXPECT_THROW(BuildNetwork(options, 1), std::invalid_argument);
  }
}

TEST(RestLengthDistribution, NamesRoundTripAndResolveByDimension) {
  for (const std::string& name : RestLengthDistributionNames()) {
    RestLengthDistribution law{};
    ASSERT_TRUE(StringToRestLengthDistribution(name, &law)) << name;
    EXPECT_EQ(RestLengthDistributionToString(law), name);
  }
  RestLengthDistribution law{};
  EXPECT_FALSE(StringToRestLengthDistribution("gaussian", &law));
  EXPECT_EQ(
      ResolveRestLengthDistribution(RestLengthDistribution::kByDimension, 2),
      RestLengthDistribution::kRayleigh);
  EXPECT_EQ(
      ResolveRestLengthDistribution(RestLengthDistribution::kByDimension, 3),
      RestLengthDistribution::kMaxwell);
  EXPECT_EQ(ResolveRestLengthDistribution(RestLengthDistribution::kRayleigh, 3),
            RestLengthDistribution::kRayleigh);
}

}  // namespace
}  // namespace gelnet
