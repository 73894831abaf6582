// Tests of the pebble game (network/rigidity.h): hand-built frameworks with
// known answers, and random diluted networks against an independent linear
// algebra computation (the rank and null space of the rigidity matrix at
// random, hence generic, positions).
#include "network/rigidity.h"

#include <cstdint>
#include <random>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "network/network.h"
#include "test_networks.h"

namespace gelnet {
namespace {

// A network of `fixed` fixed nodes followed by free ones, with springs
// between the given node pairs (geometry is irrelevant to the game).
Network Framework(int fixed, int free,
                  const std::vector<std::pair<int, int>>& springs) {
  Network network;
  network.lx = 3;
  network.ly = 2;
  for (int v = 0; v < fixed + free; ++v) {
    network.node_site.push_back(v);
    network.node_fixed.push_back(v < fixed ? 1 : 0);
  }
  for (const auto& [a, b] : springs) {
    network.spring_a.push_back(a);
    network.spring_b.push_back(b);
    network.spring_image_shift.push_back(0);
    network.spring_direction.push_back(BondDirection::kRight);
    network.rest_length.push_back(1.0);
    network.stiffness.push_back(1.0);
  }
  return network;
}

TEST(Rigidity, ANodeOnTwoSpringsToTheSubstrateIsRigid) {
  // Fixed 0, 1; free 2 joined to both.
  const RigidityAnalysis r = AnalyzeRigidity(Framework(2, 1, {{0, 2}, {1, 2}}));
  EXPECT_EQ(r.floppy_modes, 0);
  EXPECT_EQ(r.redundant_springs, 0);
  EXPECT_EQ(r.rigid_with_substrate, (std::vector<uint8_t>{1, 1, 1}));
  EXPECT_EQ(r.rigid_free_nodes, 1);
}

TEST(Rigidity, ADanglingEndIsFloppyAndItsAnchorRigid) {
  // Free 2 held by two springs; free 3 hangs from 2 by one spring; a spring
  // between the two fixed nodes constrains nothing and is ignored.
  const RigidityAnalysis r =
      AnalyzeRigidity(Framework(2, 2, {{0, 1}, {0, 2}, {1, 2}, {2, 3}}));
  EXPECT_EQ(r.floppy_modes, 1);
  EXPECT_EQ(r.independent_springs, 3);
  EXPECT_EQ(r.redundant_springs, 0);
  EXPECT_EQ(r.rigid_with_substrate, (std::vector<uint8_t>{1, 1, 1, 0}));
}

TEST(Rigidity, AThirdSpringToARigidNodeIsRedundant) {
  const RigidityAnalysis r =
      AnalyzeRigidity(Framework(3, 1, {{0, 3}, {1, 3}, {2, 3}}));
  EXPECT_EQ(r.floppy_modes, 0);
  EXPECT_EQ(r.redundant_springs, 1);
  EXPECT_EQ(r.rigid_with_substrate, (std::vector<uint8_t>{1, 1, 1, 1}));
}

TEST(Rigidity, ATriangleOnOneHingeTurnsAsAWhole) {
  // Free triangle 1-2-3 attached to the single fixed node 0 by one spring
  // from 1: 6 degrees of freedom, 4 springs, 2 floppy modes (turning about
  // 0 and about 1), and no node rigid but the fixed one.
  const RigidityAnalysis r =
      AnalyzeRigidity(Framework(1, 3, {{1, 2}, {2, 3}, {1, 3}, {0, 1}}));
  EXPECT_EQ(r.floppy_modes, 2);
  EXPECT_EQ(r.redundant_springs, 0);
  EXPECT_EQ(r.rigid_with_substrate, (std::vector<uint8_t>{1, 0, 0, 0}));
}

TEST(Rigidity, ATriangleOnThreeBarsIsRigidThoughNoNodeHasTwoRigidNeighbours) {
  // Free triangle 3-4-5, each corner on its own bar to its own fixed node:
  // three bars fix a rigid body's three motions, so all is rigid, but no
  // free node has two springs to the substrate (the Henneberg pre-pass
  // finds nothing; the pebble game must).
  const RigidityAnalysis r = AnalyzeRigidity(
      Framework(3, 3, {{3, 4}, {4, 5}, {3, 5}, {0, 3}, {1, 4}, {2, 5}}));
  EXPECT_EQ(r.floppy_modes, 0);
  EXPECT_EQ(r.redundant_springs, 0);
  EXPECT_EQ(r.rigid_free_nodes, 3);
  // With one bar fewer it turns about the remaining two.
  const RigidityAnalysis loose = AnalyzeRigidity(
      Framework(3, 3, {{3, 4}, {4, 5}, {3, 5}, {0, 3}, {1, 4}}));
  EXPECT_EQ(loose.floppy_modes, 1);
  EXPECT_EQ(loose.rigid_free_nodes, 0);
}

TEST(Rigidity, AnIntactLatticeIsRigidThroughout) {
  const Network network = MakeNetwork(12, 9);
  const RigidityAnalysis r = AnalyzeRigidity(network);
  EXPECT_EQ(r.floppy_modes, 0);
  EXPECT_EQ(r.rigid_free_nodes, network.num_free_nodes());
  int64_t constraining = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    constraining += network.node_fixed[network.spring_a[s]] &&
                            network.node_fixed[network.spring_b[s]]
                        ? 0
                        : 1;
  }
  EXPECT_EQ(r.redundant_springs, constraining - 2 * network.num_free_nodes());
}

// The rigidity matrix R (one row per spring with a free end, two columns
// per free node) at random positions: row s has e = (p_b - p_a) / |.| at
// b's columns and -e at a's. floppy modes = 2 N_free - rank R; a free node
// is rigid with the substrate iff every null vector of R vanishes on it.
struct BruteForce {
  int64_t floppy_modes;
  std::vector<uint8_t> rigid;
};

BruteForce RigidityByLinearAlgebra(const Network& network, uint64_t seed) {
  const int64_t n = network.num_nodes();
  std::vector<int> column(n, -1);
  int free_nodes = 0;
  for (int64_t v = 0; v < n; ++v) {
    if (!network.node_fixed[v]) column[v] = 2 * free_nodes++;
  }
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> px(n), py(n);
  for (int64_t v = 0; v < n; ++v) {
    px[v] = uniform(engine);
    py[v] = uniform(engine);
  }
  std::vector<Eigen::RowVectorXd> rows;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int a = network.spring_a[s], b = network.spring_b[s];
    if (column[a] < 0 && column[b] < 0) continue;
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(2 * free_nodes);
    const double ex = px[b] - px[a], ey = py[b] - py[a];
    if (column[b] >= 0) row(column[b]) += ex, row(column[b] + 1) += ey;
    if (column[a] >= 0) row(column[a]) -= ex, row(column[a] + 1) -= ey;
    rows.push_back(row);
  }
  Eigen::MatrixXd r(rows.size(), 2 * free_nodes);
  for (size_t i = 0; i < rows.size(); ++i) r.row(i) = rows[i];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double tolerance = 1e-9 * (sigma.size() > 0 ? sigma(0) : 1.0);
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > tolerance ? 1 : 0;
  BruteForce result;
  result.floppy_modes = 2 * free_nodes - rank;
  result.rigid.assign(n, 1);
  const Eigen::MatrixXd null_space =
      svd.matrixV().rightCols(2 * free_nodes - rank);
  for (int64_t v = 0; v < n; ++v) {
    if (column[v] < 0) continue;
    const double weight = null_space.row(column[v]).squaredNorm() +
                          null_space.row(column[v] + 1).squaredNorm();
    result.rigid[v] = weight < 1e-12 ? 1 : 0;
  }
  return result;
}

TEST(Rigidity, AgreesWithTheRankOfTheRigidityMatrixOnDilutedNetworks) {
  // Around rigidity percolation (c about 0.3) and above, every floppy
  // structure occurs: dangling ends and chains, hinged clusters, sliding
  // rows.
  int networks = 0;
  int64_t floppy_seen = 0, rigid_seen = 0;
  for (const double c : {0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45}) {
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      const Network network = MakeNetwork(9, 7, c, seed);
      const RigidityAnalysis game = AnalyzeRigidity(network);
      const BruteForce reference = RigidityByLinearAlgebra(network, 100 + seed);
      EXPECT_EQ(game.floppy_modes, reference.floppy_modes)
          << "c " << c << " seed " << seed;
      EXPECT_EQ(game.rigid_with_substrate, reference.rigid)
          << "c " << c << " seed " << seed;
      ++networks;
      for (int64_t v = 0; v < network.num_nodes(); ++v) {
        if (network.node_fixed[v]) continue;
        (reference.rigid[v] ? rigid_seen : floppy_seen) += 1;
      }
    }
  }
  EXPECT_EQ(networks, 42);
  // Both kinds of node occur, so the comparison means something.
  EXPECT_GT(floppy_seen, 100);
  EXPECT_GT(rigid_seen, 100);
}

}  // namespace
}  // namespace gelnet
