// Tests of the spring Hessian, the CHOLMOD factor and its triangular solves,
// the preconditioned function of preconditioned_lbfgs, its refresh rule, and
// the jacobi and newton variants, and the Steihaug-Toint subproblem of
// newton_trust_region.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "Eigen/Eigenvalues"
#include "gtest/gtest.h"
#include "network/network.h"
#include "network/rigidity.h"
#include "relax/kernels/energy.h"
#include "relax/kernels/fused_energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/linalg/sparse_cholesky.h"
#include "relax/linalg/steihaug_cg.h"
#include "relax/linalg/supernodal_kernels.h"
#include "relax/minimizers/preconditioned_lbfgs.h"
#include "relax/relaxer.h"
#include "test_networks.h"

namespace gelnet {
namespace {

// The dense symmetric matrix of a SpringHessian's upper triangle.
std::vector<std::vector<double>> Dense(const SpringHessian& h) {
  const int64_t n = h.size();
  std::vector<std::vector<double>> a(n, std::vector<double>(n, 0.0));
  for (int64_t j = 0; j < n; ++j) {
    for (int64_t p = h.column_begin()[j]; p < h.column_begin()[j + 1]; ++p) {
      const int64_t i = h.row_index()[p];
      EXPECT_LE(i, j);
      a[i][j] += h.values()[p];
      if (i != j) a[j][i] += h.values()[p];
    }
  }
  return a;
}

std::vector<double> RandomVector(int64_t n, double scale, uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  std::vector<double> v(n);
  for (double& value : v) value = uniform(engine);
  return v;
}

TEST(SpringHessian, FullHessianMatchesFiniteDifferencesOfTheFusedGradient) {
  const Network network = MakeNetwork(6, 5, 0.1, 4);
  const FusedEnergy energy(network, 1);
  const int64_t n = energy.num_parameters();
  const std::vector<double> x = RandomVector(n, 0.2, 1);
  SpringHessian hessian(network);
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  const auto a = Dense(hessian);
  const double h = 1e-6;
  std::vector<double> plus(n), minus(n), xp(x), xm(x);
  for (int64_t j = 0; j < n; ++j) {
    xp[j] = x[j] + h;
    xm[j] = x[j] - h;
    energy.Evaluate(xp.data(), plus.data());
    energy.Evaluate(xm.data(), minus.data());
    xp[j] = xm[j] = x[j];
    for (int64_t i = 0; i < n; ++i) {
      EXPECT_NEAR(a[i][j], (plus[i] - minus[i]) / (2 * h),
                  1e-5 * (1 + std::fabs(a[i][j])))
          << "entry " << i << ", " << j;
    }
  }
}

// Nodes 0 (fixed) and 1, 2 (free); spring A from 0 to 1 along (1/2, sqrt3/2)
// with l0 = 2, k = 1/2 (length 1: compressed, geometric factor 1 - 2 = -1);
// spring B from 1 to 2 along (1, 0) with l0 = 1/2, k = 2 (stretched,
// geometric factor 1/2).
Network TwoSprings() {
  Network network;
  network.lx = 3;
  network.ly = 2;
  network.node_site = {0, 3, 4};
  network.node_fixed = {1, 0, 0};
  network.spring_a = {0, 1};
  network.spring_b = {1, 2};
  network.spring_image_shift = {0, 0};
  network.spring_direction = {BondDirection::kUpRight, BondDirection::kRight};
  network.rest_length = {2.0, 0.5};
  network.stiffness = {0.5, 2.0};
  return network;
}

TEST(SpringHessian, ProductIsTheFiniteDifferenceOfTheGradientAlongV) {
  // newton_trust_region's model curvature: H v by Multiply() on the
  // assembled kFull values must be the directional derivative of the fused
  // gradient, (g(x + h v) - g(x - h v)) / 2h, to O(h^2) plus rounding, at
  // a strained point of a network with vacancies (compressed springs: H
  // indefinite) and of a periodic one.
  for (const bool periodic : {false, true}) {
    SCOPED_TRACE(periodic ? "periodic" : "substrate");
    const Network network = periodic ? MakePeriodicNetwork(8, 6, 0.2, 3)
                                     : MakeNetwork(9, 7, 0.2, 3);
    const FusedEnergy energy(network, 1);
    const int64_t n = energy.num_parameters();
    const std::vector<double> x = RandomVector(n, 0.2, 5);
    const std::vector<double> v = RandomVector(n, 1.0, 6);
    SpringHessian hessian(network);
    hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
    std::vector<double> hv(n);
    hessian.Multiply(v.data(), hv.data());
    const double h = 1e-5;
    std::vector<double> xp(n), xm(n), gp(n), gm(n);
    for (int64_t i = 0; i < n; ++i) {
      xp[i] = x[i] + h * v[i];
      xm[i] = x[i] - h * v[i];
    }
    energy.Evaluate(xp.data(), gp.data());
    energy.Evaluate(xm.data(), gm.data());
    double largest = 0.0;
    for (int64_t i = 0; i < n; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h);
      largest = std::max(largest, std::fabs(hv[i]));
      EXPECT_NEAR(hv[i], fd, 1e-6 * (1.0 + std::fabs(fd)))
          << "coordinate " << i;
    }
    EXPECT_GT(largest, 1.0);  // a product that is there to check
    // The same as the dense matrix of the stored triangle times v.
    const auto a = Dense(hessian);
    for (int64_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (int64_t j = 0; j < n; ++j) sum += a[i][j] * v[j];
      EXPECT_NEAR(hv[i], sum, 1e-12 * (1.0 + std::fabs(sum)));
    }
  }
}

TEST(SpringHessian, TwoSpringBlocksMatchTheHandComputedClippedAndFullForms) {
  const Network network = TwoSprings();
  SpringHessian hessian(network);
  ASSERT_EQ(hessian.size(), 4);
  const std::vector<double> x(4, 0.0);
  const double s = std::sqrt(3.0) / 4.0;
  // Spring A, u = (1/2, sqrt3/2): clipped K = k u u' = 0.5 [1/4 s; s 3/4];
  // full K = k (2 u u' - I) = 0.5 [-1/2 2s; 2s 1/2].
  // Spring B, u = (1, 0): K = 2 [1/2 I + 1/2 u u'] = [2 0; 0 1] either way.
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0);
  auto a = Dense(hessian);
  const double clipped[4][4] = {{2.0 + 0.125, 0.5 * s, -2.0, 0.0},
                                {0.5 * s, 1.0 + 0.375, 0.0, -1.0},
                                {-2.0, 0.0, 2.0, 0.0},
                                {0.0, -1.0, 0.0, 1.0}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a[i][j], clipped[i][j], 1e-15);
  }
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  a = Dense(hessian);
  EXPECT_NEAR(a[0][0], 2.0 - 0.25, 1e-15);
  EXPECT_NEAR(a[0][1], s, 1e-15);
  EXPECT_NEAR(a[1][1], 1.0 + 0.25, 1e-15);
  // A relative shift adds that fraction of the mean diagonal to the diagonal.
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.1);
  const double mean = (2.125 + 1.375 + 2.0 + 1.0) / 4.0;
  EXPECT_NEAR(hessian.mean_diagonal(), mean, 1e-15);
  EXPECT_NEAR(Dense(hessian)[3][3], 1.0 + 0.1 * mean, 1e-15);
}

TEST(SpringHessian, TransverseFloorRaisesOnlyTheClippedGeometricFactor) {
  const Network network = TwoSprings();
  SpringHessian hessian(network);
  const std::vector<double> x(4, 0.0);
  const double s = std::sqrt(3.0) / 4.0;
  // Floor f = 1/4. Spring A (compressed, factor clipped at 0) becomes
  // k [f I + (1 - f) u u'] = 0.5 [1/4 + 3/16, 3s/4; 3s/4, 1/4 + 9/16];
  // spring B's factor 1/2 is above the floor and stays [2 0; 0 1].
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0, 0.25);
  auto a = Dense(hessian);
  EXPECT_NEAR(a[0][0], 2.0 + 0.5 * (0.25 + 0.1875), 1e-15);
  EXPECT_NEAR(a[0][1], 0.5 * 0.75 * s, 1e-15);
  EXPECT_NEAR(a[1][1], 1.0 + 0.5 * (0.25 + 0.5625), 1e-15);
  EXPECT_NEAR(a[2][2], 2.0, 1e-15);
  EXPECT_NEAR(a[3][3], 1.0, 1e-15);
  EXPECT_NEAR(a[1][3], -1.0, 1e-15);
  // The full Hessian ignores the floor.
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0, 0.25);
  a = Dense(hessian);
  EXPECT_NEAR(a[0][0], 2.0 - 0.25, 1e-15);
}

TEST(SpringHessian, TransverseFloorMakesADanglingEndDefiniteWithoutAShift) {
  const Network network = TwoSprings();
  SpringHessian hessian(network);
  // Node 2 moved left by 1/2: spring B (rest length 1/2) is at its rest
  // length, so its clipped block k u u' holds node 2 only along x. The
  // clipped Hessian is singular (node 2's y is a zero mode: a dangling
  // end), and any floor f > 0 makes it positive definite.
  std::vector<double> x(4, 0.0);
  x[2] = -0.5;
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0);
  SparseCholesky factor(hessian, FactorOrdering::kAmd, FactorPrecision::kDouble,
                        1);
  EXPECT_FALSE(factor.Factorize(hessian));
  EXPECT_EQ(Dense(hessian)[3][3], 0.0);
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0, 1e-3);
  EXPECT_TRUE(factor.Factorize(hessian));
  EXPECT_NEAR(Dense(hessian)[3][3], 2.0 * 1e-3, 1e-15);
}

TEST(SpringHessian, AShiftMaskShiftsOnlyTheFlaggedNodes) {
  const Network network = TwoSprings();
  SpringHessian hessian(network);
  const std::vector<double> x(4, 0.0);
  // Mean diagonal (2.125 + 1.375 + 2 + 1) / 4 = 1.625 (see above). Node 0
  // (the first free node) flagged: + 0.1 x 1.625; node 1: + 0.01 x 1.625.
  const std::vector<uint8_t> flagged = {1, 0};
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.1, 0.0, &flagged, 0.01);
  const auto a = Dense(hessian);
  EXPECT_NEAR(a[0][0], 2.125 + 0.1625, 1e-15);
  EXPECT_NEAR(a[1][1], 1.375 + 0.1625, 1e-15);
  EXPECT_NEAR(a[2][2], 2.0 + 0.01625, 1e-15);
  EXPECT_NEAR(a[3][3], 1.0 + 0.01625, 1e-15);
  EXPECT_NEAR(a[0][2], -2.0, 1e-15);
}

// Per-node displacements u (3 per node, zeros at fixed nodes) of the free
// parameters x (3 per free node, in node order) of a 3D network, and back.
std::vector<double> NodeDisplacements3d(const Network& network,
                                        const std::vector<double>& x) {
  std::vector<double> u(3 * network.num_nodes(), 0.0);
  int64_t p = 0;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    for (int c = 0; c < 3; ++c) u[3 * n + c] = x[3 * p + c];
    ++p;
  }
  return u;
}

std::vector<double> FreeGradient3d(const Network& network,
                                   const std::vector<double>& gradient) {
  std::vector<double> g;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    for (int c = 0; c < 3; ++c) g.push_back(gradient[3 * n + c]);
  }
  return g;
}

double SmallestEigenvalue(const std::vector<std::vector<double>>& a) {
  const int64_t n = static_cast<int64_t>(a.size());
  Eigen::MatrixXd dense(n, n);
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t j = 0; j < n; ++j) dense(i, j) = a[i][j];
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense,
                                                        Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

TEST(SpringHessian, ThreeDimensionalPatternHasThreeByThreeBlocks) {
  const Network network = MakeFccNetwork(4, 4, 3, 0.2, 7);
  SpringHessian hessian(network);
  EXPECT_EQ(hessian.dimension(), 3);
  EXPECT_EQ(hessian.size(), 3 * network.num_free_nodes());
  // Column 3n + c holds 3 rows per lower neighbour and then rows 3n .. 3n+c,
  // ascending, the diagonal last.
  for (int64_t j = 0; j < hessian.size(); ++j) {
    const int64_t begin = hessian.column_begin()[j];
    const int64_t end = hessian.column_begin()[j + 1];
    ASSERT_GE(end - begin, j % 3 + 1);
    EXPECT_EQ((end - begin - (j % 3 + 1)) % 3, 0) << "column " << j;
    EXPECT_EQ(hessian.row_index()[end - 1], j);
    for (int64_t p = begin + 1; p < end; ++p) {
      EXPECT_LT(hessian.row_index()[p - 1], hessian.row_index()[p]);
    }
  }
}

TEST(SpringHessian, ThreeDimensionalProductIsTheFiniteDifferenceOfTheGradient) {
  // H v by Multiply() on the kFull values against the central difference
  // (g(x + h v) - g(x - h v)) / 2h of NetworkEnergy's 3D gradient, at a
  // strained point (displacements up to 0.2: compressed and stretched
  // springs, H indefinite) of an FCC network with vacancies. The difference
  // errs by h^2 |d3g/dx3| |v|^3 / 6 (about 1e-10 for h = 1e-5, springs of
  // length >= 0.5 and |v_i| <= 1) plus eps |g| / h (about 1e-11): 1e-7
  // leaves a wide margin and still catches a wrong entry (order 1).
  const Network network = MakeFccNetwork(5, 4, 4, 0.2, 3);
  SpringHessian hessian(network);
  const int64_t n = hessian.size();
  ASSERT_EQ(n, 3 * network.num_free_nodes());
  const std::vector<double> x = RandomVector(n, 0.2, 5);
  const std::vector<double> v = RandomVector(n, 1.0, 6);
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  std::vector<double> hv(n);
  hessian.Multiply(v.data(), hv.data());
  const double h = 1e-5;
  std::vector<double> xp(n), xm(n), gp, gm;
  for (int64_t i = 0; i < n; ++i) {
    xp[i] = x[i] + h * v[i];
    xm[i] = x[i] - h * v[i];
  }
  NetworkEnergy(network, NodeDisplacements3d(network, xp), &gp);
  NetworkEnergy(network, NodeDisplacements3d(network, xm), &gm);
  gp = FreeGradient3d(network, gp);
  gm = FreeGradient3d(network, gm);
  double largest = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    const double fd = (gp[i] - gm[i]) / (2 * h);
    largest = std::max(largest, std::fabs(hv[i]));
    EXPECT_NEAR(hv[i], fd, 1e-7 * (1.0 + std::fabs(fd))) << "coordinate " << i;
  }
  EXPECT_GT(largest, 1.0);  // a product that is there to check
}

TEST(SpringHessian,
     ThreeDimensionalClippedIsSemiDefiniteAndFullWhereStretched) {
  Network network = MakeFccNetwork(4, 4, 3, 0.2, 11);
  SpringHessian hessian(network);
  const int64_t n = hessian.size();
  // Strained: some springs compressed, kFull indefinite, kClipped not.
  const std::vector<double> x = RandomVector(n, 0.25, 12);
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  EXPECT_LT(SmallestEigenvalue(Dense(hessian)), -1e-3);
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0);
  EXPECT_GE(SmallestEigenvalue(Dense(hessian)), -1e-12);
  // Rest lengths 0.7 and displacements below 0.05: every spring is
  // stretched (l >= 1 - 2 sqrt(3) 0.05 > 0.8), nothing is clipped and the
  // two kinds are the same numbers.
  for (double& l0 : network.rest_length) l0 = 0.7;
  SpringHessian stretched(network);
  const std::vector<double> y = RandomVector(n, 0.05, 13);
  stretched.Assemble(y.data(), HessianKind::kFull, 0.0);
  const std::vector<double> full = stretched.values();
  stretched.Assemble(y.data(), HessianKind::kClipped, 0.0);
  EXPECT_EQ(stretched.values(), full);
}

TEST(SpringHessian, OneFreeNodeOnOneFccSpringIsTheHandComputedBlock) {
  // Node 0 fixed, node 1 free, one spring from 0 to 1 along kAboveRight,
  // n = (1/2, sqrt3/6, sqrt(2/3)) (unit), l = 1, l0 = 2, k = 1/2: geometric
  // factor g = 1 - 2 = -1. kFull K = k [g I + (1 - g) n n'] = k (2 n n' - I);
  // kClipped (g -> 0) K = k n n'.
  Network network;
  network.dimension = 3;
  network.lx = 2;
  network.ly = 4;
  network.lz = 2;
  network.node_site = {0, 8};
  network.node_fixed = {1, 0};
  network.spring_a = {0};
  network.spring_b = {1};
  network.spring_image_shift = {0};
  network.spring_direction = {BondDirection::kAboveRight};
  network.rest_length = {2.0};
  network.stiffness = {0.5};
  SpringHessian hessian(network);
  ASSERT_EQ(hessian.size(), 3);
  ASSERT_EQ(hessian.nonzeros(), 6);
  const double unit[3] = {0.5, std::sqrt(3.0) / 6.0, std::sqrt(2.0 / 3.0)};
  const std::vector<double> x(3, 0.0);
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  auto a = Dense(hessian);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double expected = 0.5 * (2.0 * unit[i] * unit[j] - (i == j));
      EXPECT_NEAR(a[i][j], expected, 1e-15) << i << ", " << j;
    }
  }
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0);
  a = Dense(hessian);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(a[i][j], 0.5 * unit[i] * unit[j], 1e-15) << i << ", " << j;
    }
  }
  // The mean diagonal is the trace over 3 (k |n|^2 / 3 = 1/6), and a
  // relative shift adds its fraction to each of the three diagonals.
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.5);
  EXPECT_NEAR(hessian.mean_diagonal(), 0.5 / 3.0, 1e-15);
  a = Dense(hessian);
  EXPECT_NEAR(a[2][2], 0.5 * 2.0 / 3.0 + 0.5 / 6.0, 1e-15);
}

double RelativeDifference(const std::vector<double>& a,
                          const std::vector<double>& b) {
  double difference = 0.0, norm = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    difference = std::max(difference, std::fabs(a[i] - b[i]));
    norm = std::max(norm, std::fabs(b[i]));
  }
  return difference / norm;
}

// Error bounds for the triangular solves with a rounded factor, to first
// order in the unit round-offs (Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., Thm. 8.5 and Sec. 7.1):
//
//  - The stored factor is L~ = L + dL with |dL| <= u_s |L| elementwise: u_s =
//    2^-11 for half (binary16 has an 11-bit significand), 2^-24 for single,
//    0 for double (the solves use CHOLMOD's values).
//  - The solves run in arithmetic with unit round-off u_a (2^-24 in float,
//    2^-53 in double). The right-hand side is rounded to it on the way in
//    (|db| <= u_a |b|), and row i of L~ y = b is solved in some order of at
//    most m operations (m = the most non-zeros in a row of L, plus the
//    multiplication by the stored, rounded 1 / L_ii): the computed y^
//    satisfies (L~ + D) y^ = b + db with |D| <= gamma(m + 2) |L~|,
//    gamma(k) = k u_a / (1 - k u_a). Hence
//      |y^ - L~^-1 b| <= |L~^-1| (gamma(m + 2) |L~| |y^| + u_a |b|),
//    and against the double factor, since L~^-1 - L^-1 = -L^-1 dL L~^-1,
//      |y^ - L^-1 b| <= the same + u_s |L^-1| |L| |y^|.
//    The transposed solve: the same with L', and the solve with A = L L' by
//    composing the two (the error of the first, carried through the second).
//  - The references (the test's own double solve with the rounded factor,
//    CHOLMOD's with the double one) carry the same bound with u_a = 2^-53.
// Every entry must lie within twice its bound (the factor 2 covers the
// neglected second-order terms). |L~^-1| comes from the explicit inverse.
// A factor rounded wrongly (e.g. truncated) differs from the test's own
// correctly rounded one by up to u_s |L|, ~100 times the arithmetic bound
// for half storage, and fails the comparison with the rounded factor.
class FactorAlgebra {
 public:
  FactorAlgebra(const SparseCholesky::FactorCopy& copy, int64_t n)
      : copy_(copy), n_(n), inverse_(n * n, 0.0) {
    std::vector<int64_t> row_count(n, 0);
    for (const int64_t i : copy.row_index) ++row_count[i];
    max_row_ = *std::max_element(row_count.begin(), row_count.end());
    // Column j of L~^-1 (lower triangular), stored row-major.
    std::vector<double> e(n);
    for (int64_t j = 0; j < n; ++j) {
      std::fill(e.begin(), e.end(), 0.0);
      e[j] = 1.0;
      const std::vector<double> column = Solve(e, /*transpose=*/false);
      for (int64_t i = j; i < n; ++i) inverse_[i * n + j] = column[i];
    }
  }
  int64_t max_row() const { return max_row_; }

  // L~^-1 v or L~^-T v in double, with the stored (or the exact) values.
  std::vector<double> Solve(std::vector<double> v, bool transpose,
                            bool exact = false) const {
    const std::vector<double>& l = exact ? copy_.exact : copy_.stored;
    const auto& begin = copy_.column_begin;
    if (!transpose) {
      for (int64_t j = 0; j < n_; ++j) {
        v[j] /= l[begin[j]];
        for (int64_t p = begin[j] + 1; p < begin[j + 1]; ++p) {
          v[copy_.row_index[p]] -= l[p] * v[j];
        }
      }
    } else {
      for (int64_t j = n_ - 1; j >= 0; --j) {
        double sum = v[j];
        for (int64_t p = begin[j] + 1; p < begin[j + 1]; ++p) {
          sum -= l[p] * v[copy_.row_index[p]];
        }
        v[j] = sum / l[begin[j]];
      }
    }
    return v;
  }
  // |L| |v| or |L'| |v|, with the stored or the exact values.
  std::vector<double> AbsFactorTimes(const std::vector<double>& v,
                                     bool transpose, bool exact = false) const {
    const std::vector<double>& l = exact ? copy_.exact : copy_.stored;
    std::vector<double> result(n_, 0.0);
    for (int64_t j = 0; j < n_; ++j) {
      for (int64_t p = copy_.column_begin[j]; p < copy_.column_begin[j + 1];
           ++p) {
        const int64_t i = copy_.row_index[p];
        if (transpose) {
          result[j] += std::fabs(l[p] * v[i]);
        } else {
          result[i] += std::fabs(l[p] * v[j]);
        }
      }
    }
    return result;
  }
  // |L~^-1| |v| or |L~^-T| |v|.
  std::vector<double> AbsInverseTimes(const std::vector<double>& v,
                                      bool transpose) const {
    std::vector<double> result(n_, 0.0);
    for (int64_t i = 0; i < n_; ++i) {
      for (int64_t j = 0; j <= i; ++j) {
        const double a = std::fabs(inverse_[i * n_ + j]);
        if (transpose) {
          result[j] += a * std::fabs(v[i]);
        } else {
          result[i] += a * std::fabs(v[j]);
        }
      }
    }
    return result;
  }

 private:
  const SparseCholesky::FactorCopy& copy_;
  int64_t n_;
  int64_t max_row_ = 0;
  std::vector<double> inverse_;
};

double Gamma(int64_t k, double u) { return k * u / (1 - k * u); }

// a + s b, elementwise.
std::vector<double> Axpy(std::vector<double> a, double s,
                         const std::vector<double>& b) {
  for (size_t i = 0; i < a.size(); ++i) a[i] += s * b[i];
  return a;
}

// The largest |computed_i - reference_i| / bound_i (<= 1 passes).
double WorstRatio(const std::vector<double>& computed,
                  const std::vector<double>& reference,
                  const std::vector<double>& bound) {
  double worst = 0.0;
  for (size_t i = 0; i < computed.size(); ++i) {
    worst = std::max(worst, std::fabs(computed[i] - reference[i]) / bound[i]);
  }
  return worst;
}

// The test's own rounding of a double to the stored precision (through
// float, as the factor is stored: see ToHalf), by std::nearbyint on the
// scaled significand: independent of the conversion under test.
double RoundToStorage(double value, FactorPrecision precision) {
  if (precision == FactorPrecision::kDouble) return value;
  const float single = static_cast<float>(value);
  if (precision == FactorPrecision::kSingle || single == 0.0f) return single;
  // Half: 11 significant bits for |x| >= 2^-14, multiples of 2^-24 below.
  const int exponent = std::max(std::ilogb(single), -14);
  return std::ldexp(std::nearbyint(std::ldexp(double{single}, 10 - exponent)),
                    exponent - 10);
}

class SparseCholeskySolves
    : public ::testing::TestWithParam<std::tuple<FactorPrecision, int>> {};

TEST_P(SparseCholeskySolves, OwnTriangularSolvesMeetTheRoundOffBounds) {
  const auto [precision, threads] = GetParam();
  // Large enough for the two-thread split of the elimination tree.
  const Network network = MakeNetwork(40, 30, 0.0, 9);
  SpringHessian hessian(network);
  const std::vector<double> x = RandomVector(hessian.size(), 0.1, 2);
  hessian.Assemble(x.data(), HessianKind::kClipped, 1e-6);
  SparseCholesky factor(hessian, FactorOrdering::kMetis, precision, threads);
  ASSERT_TRUE(factor.Factorize(hessian));
  EXPECT_GT(factor.factor_nonzeros(), hessian.nonzeros());
  if (threads == 2) {
    EXPECT_TRUE(factor.split());
  }
  const int64_t n = hessian.size();
  const SparseCholesky::FactorCopy copy = factor.CopyFactor();
  // The references use the test's own rounding of CHOLMOD's factor; the
  // stored one should be the same.
  SparseCholesky::FactorCopy reference = copy;
  int64_t misrounded = 0;
  for (size_t p = 0; p < copy.exact.size(); ++p) {
    reference.stored[p] = RoundToStorage(copy.exact[p], precision);
    misrounded += copy.stored[p] != reference.stored[p];
  }
  EXPECT_EQ(misrounded, 0) << "of " << copy.exact.size();
  const FactorAlgebra algebra(reference, n);
  const double u_s = precision == FactorPrecision::kDouble ? 0.0
                     : precision == FactorPrecision::kSingle
                         ? std::ldexp(1.0, -24)
                         : std::ldexp(1.0, -11);
  const double u_a = precision == FactorPrecision::kDouble
                         ? std::ldexp(1.0, -53)
                         : std::ldexp(1.0, -24);
  const double u_d = std::ldexp(1.0, -53);
  const double gamma = Gamma(algebra.max_row() + 2, u_a);
  const double gamma_d = Gamma(algebra.max_row() + 2, u_d);
  const std::vector<double> b = RandomVector(n, 1.0, 3);
  std::vector<double> pb(n);
  for (int64_t k = 0; k < n; ++k) pb[k] = b[copy.permutation[k]];

  // y = L^-1 P b.
  std::vector<double> mine(n), cholmod(n);
  factor.SolveL(b.data(), mine.data());
  factor.CholmodSolve(SparseCholesky::kSystemL, b.data(), cholmod.data());
  const std::vector<double> rounded = algebra.Solve(pb, false);
  // |L~^-1| (gamma |L~| |y^| + u_a |b|) and the reference's own bound.
  const std::vector<double> forward_bound = algebra.AbsInverseTimes(
      Axpy(algebra.AbsFactorTimes(mine, false), u_a / gamma, pb), false);
  const std::vector<double> forward_mine =
      Axpy(std::vector<double>(n, 0.0), gamma, forward_bound);
  const std::vector<double> reference_bound =
      Axpy(std::vector<double>(n, 0.0), gamma_d, forward_bound);
  EXPECT_LE(WorstRatio(mine, rounded, Axpy(forward_mine, 1.0, reference_bound)),
            2.0);
  // Against the double factor: + u_s |L^-1| |L| |y^|.
  const std::vector<double> forward_exact =
      Axpy(Axpy(forward_mine, 1.0, reference_bound), u_s,
           algebra.AbsInverseTimes(algebra.AbsFactorTimes(mine, false, true),
                                   false));
  EXPECT_LE(WorstRatio(mine, cholmod, forward_exact), 2.0);
  const std::vector<double> y = mine;

  // x = P' L^-T b, compared in the permuted order w = L^-T b.
  factor.SolveLt(b.data(), mine.data());
  factor.CholmodSolve(SparseCholesky::kSystemLt, b.data(), cholmod.data());
  std::vector<double> w(n), w_cholmod(n);
  for (int64_t k = 0; k < n; ++k) {
    w[k] = mine[copy.permutation[k]];
    w_cholmod[k] = cholmod[copy.permutation[k]];
  }
  const std::vector<double> backward_bound = algebra.AbsInverseTimes(
      Axpy(algebra.AbsFactorTimes(w, true), u_a / gamma, b), true);
  const std::vector<double> backward_all =
      Axpy(std::vector<double>(n, 0.0), gamma + gamma_d, backward_bound);
  EXPECT_LE(WorstRatio(w, algebra.Solve(b, true), backward_all), 2.0);
  EXPECT_LE(WorstRatio(w, w_cholmod,
                       Axpy(backward_all, u_s,
                            algebra.AbsInverseTimes(
                                algebra.AbsFactorTimes(w, true, true), true))),
            2.0);

  // x = A^-1 b = P' L^-T L^-1 P b: the backward solve of the computed y
  // (rounded to u_a on the way in) plus the forward error carried through
  // L~^-T.
  factor.Solve(b.data(), mine.data());
  factor.CholmodSolve(SparseCholesky::kSystemA, b.data(), cholmod.data());
  for (int64_t k = 0; k < n; ++k) {
    w[k] = mine[copy.permutation[k]];
    w_cholmod[k] = cholmod[copy.permutation[k]];
  }
  const std::vector<double> carried =
      algebra.AbsInverseTimes(Axpy(forward_mine, 1.0, reference_bound), true);
  const std::vector<double> solve_bound =
      Axpy(carried, gamma + gamma_d,
           algebra.AbsInverseTimes(
               Axpy(algebra.AbsFactorTimes(w, true), u_a / gamma, y), true));
  EXPECT_LE(
      WorstRatio(w, algebra.Solve(algebra.Solve(pb, false), true), solve_bound),
      2.0);
  // Against the double factor: x~ - x = L~^-T (y~ - y) + (L~^-T - L^-T) y,
  // bounded by u_s |L^-T| (|L^-1| |L| |y| + |L'| |x|).
  const std::vector<double> factor_part = algebra.AbsInverseTimes(
      Axpy(algebra.AbsInverseTimes(algebra.AbsFactorTimes(y, false, true),
                                   false),
           1.0, algebra.AbsFactorTimes(w, true, true)),
      true);
  EXPECT_LE(WorstRatio(w, w_cholmod, Axpy(solve_bound, u_s, factor_part)), 2.0);

  // cholmod_solve2 with reused workspace: CHOLMOD's cholmod_solve on the
  // same double factor (same kernels: equal up to the order of its BLAS
  // operations), twice, for every system.
  for (const int system : {SparseCholesky::kSystemL, SparseCholesky::kSystemLt,
                           SparseCholesky::kSystemA}) {
    factor.CholmodSolve(system, b.data(), cholmod.data());
    for (int repeat = 0; repeat < 2; ++repeat) {
      std::fill(mine.begin(), mine.end(), 0.0);
      factor.CholmodSolve2(system, b.data(), mine.data());
      EXPECT_LT(RelativeDifference(mine, cholmod), 1e-14)
          << "system " << system;
    }
  }

  // The fused passes: max |b| from the gather, base added in the scatter.
  double largest = 0.0;
  for (const double value : b) largest = std::max(largest, std::fabs(value));
  double max_abs_b = -1.0;
  factor.SolveL(b.data(), mine.data(), &max_abs_b);
  EXPECT_EQ(max_abs_b, largest);
  const std::vector<double> base = RandomVector(hessian.size(), 10.0, 4);
  std::vector<double> shifted(b.size());
  factor.SolveLt(b.data(), mine.data());
  factor.SolveLt(b.data(), shifted.data(), base.data());
  for (size_t k = 0; k < b.size(); ++k) {
    ASSERT_EQ(shifted[k], base[k] + mine[k]) << "entry " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(
    PrecisionsAndThreads, SparseCholeskySolves,
    ::testing::Combine(::testing::Values(FactorPrecision::kDouble,
                                         FactorPrecision::kSingle,
                                         FactorPrecision::kHalf),
                       ::testing::Values(1, 2)));

// One random supernode block (column-major rows x columns, leading
// dimension rows) stored as Storage, and the same rounded values as doubles.
// The unused upper triangle of L11 and the padding after the block are NaN:
// a kernel that reads them into a result fails.
template <typename Storage>
struct StoredBlock {
  std::vector<Storage> stored;
  std::vector<double> rounded;
};

template <typename Storage, typename Round>
StoredBlock<Storage> MakeBlock(int64_t rows, int64_t columns,
                               std::mt19937_64* engine, Round round) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> exact(rows * columns + kSupernodePadding, nan);
  for (int64_t c = 0; c < columns; ++c) {
    exact[c * rows + c] = 1.5 + 0.5 * uniform(*engine);
    for (int64_t r = c + 1; r < rows; ++r) {
      exact[c * rows + r] = 0.5 * uniform(*engine) / columns;
    }
  }
  StoredBlock<Storage> block;
  block.stored.resize(exact.size());
  block.rounded.resize(exact.size());
  for (size_t k = 0; k < exact.size(); ++k) {
    block.stored[k] = round(exact[k], &block.rounded[k]);
  }
  return block;
}

// w1 <- L11^-1 w1, w2 <- w2 - L21 w1 (forward) or w1 <- L11^-T (w1 - L21' w2)
// (backward), in double on the rounded values, by the textbook loops.
std::vector<double> ReferenceSolve(const std::vector<double>& l, int64_t rows,
                                   int64_t columns, std::vector<double> w,
                                   bool forward) {
  auto at = [&](int64_t r, int64_t c) { return l[c * rows + r]; };
  if (forward) {
    for (int64_t c = 0; c < columns; ++c) {
      double sum = w[c];
      for (int64_t k = 0; k < c; ++k) sum -= at(c, k) * w[k];
      w[c] = sum / at(c, c);
    }
    for (int64_t r = columns; r < rows; ++r) {
      for (int64_t k = 0; k < columns; ++k) w[r] -= at(r, k) * w[k];
    }
  } else {
    for (int64_t c = columns - 1; c >= 0; --c) {
      double sum = w[c];
      for (int64_t r = c + 1; r < rows; ++r) sum -= at(r, c) * w[r];
      w[c] = sum / at(c, c);
    }
  }
  return w;
}

template <typename Storage, typename Scalar, typename Round>
void CheckKernelsOnEveryShape(Round round, double tolerance) {
  std::mt19937_64 engine(17);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int shapes = 0;
  for (int64_t rows = 1; rows <= 41; ++rows) {
    for (int64_t columns = 1; columns <= std::min<int64_t>(rows, 13);
         ++columns) {
      const StoredBlock<Storage> block =
          MakeBlock<Storage>(rows, columns, &engine, round);
      std::vector<Scalar> inverse(columns);
      for (int64_t c = 0; c < columns; ++c) {
        inverse[c] =
            Scalar(1) / static_cast<Scalar>(block.rounded[c * rows + c]);
      }
      std::vector<double> w(rows);
      for (double& value : w) value = uniform(engine);
      for (const bool forward : {true, false}) {
        // The kernels in use (vectorised on AVX2 + F16C machines) and the
        // portable ones, which are compiled everywhere.
        std::vector<Scalar> mine(rows + kSupernodePadding, Scalar(0));
        for (int64_t r = 0; r < rows; ++r) mine[r] = static_cast<Scalar>(w[r]);
        std::vector<Scalar> portable_w(mine);
        if (forward) {
          SupernodeForward(block.stored.data(), inverse.data(), rows, columns,
                           mine.data());
          portable::SupernodeForward(block.stored.data(), inverse.data(), rows,
                                     columns, portable_w.data());
        } else {
          SupernodeBackward(block.stored.data(), inverse.data(), rows, columns,
                            mine.data());
          portable::SupernodeBackward(block.stored.data(), inverse.data(), rows,
                                      columns, portable_w.data());
        }
        const std::vector<double> expected =
            ReferenceSolve(block.rounded, rows, columns, w, forward);
        for (int64_t r = 0; r < rows; ++r) {
          ASSERT_NEAR(mine[r], expected[r], tolerance)
              << (forward ? "forward" : "backward") << " rows " << rows
              << " columns " << columns << " row " << r;
          ASSERT_NEAR(portable_w[r], expected[r], tolerance)
              << "portable " << (forward ? "forward" : "backward") << " rows "
              << rows << " columns " << columns << " row " << r;
          ASSERT_NEAR(mine[r], portable_w[r], 2 * tolerance)
              << (forward ? "forward" : "backward") << " rows " << rows
              << " columns " << columns << " row " << r;
        }
        // The padding after the rows is never written.
        for (int64_t r = rows; r < rows + kSupernodePadding; ++r) {
          ASSERT_EQ(mine[r], Scalar(0));
          ASSERT_EQ(portable_w[r], Scalar(0));
        }
      }
      ++shapes;
    }
  }
  EXPECT_EQ(shapes, 41 * 13 - 12 * 13 / 2);
}

// Blocks of four columns and their remainders, full and partial groups of
// eight rows, for each storage precision.
TEST(SupernodalKernels, SolveTheStoredBlockForEveryShape) {
  CheckKernelsOnEveryShape<double, double>(
      [](double x, double* rounded) {
        *rounded = x;
        return x;
      },
      1e-13);
  CheckKernelsOnEveryShape<float, float>(
      [](double x, double* rounded) {
        const float value = static_cast<float>(x);
        *rounded = value;
        return value;
      },
      2e-6);
  CheckKernelsOnEveryShape<uint16_t, float>(
      [](double x, double* rounded) {
        uint16_t half;
        ToHalf(&x, 1, &half);
        *rounded = HalfToFloat(half);
        return half;
      },
      2e-6);
}

TEST(SupernodalKernels, HalfRoundsToNearestEvenAndOverflowsToInfinity) {
  // 2^-10 is the spacing of halves in [1, 2); 2^-24 the smallest subnormal.
  const std::vector<float> inputs = {1.0f,
                                     -2.5f,
                                     1.0f + 1.0f / 4096,
                                     1.0f + 1.0f / 2048,
                                     1.0f + 3.0f / 2048,
                                     65504.0f,
                                     70000.0f,
                                     std::ldexp(1.0f, -24) * 1.01f};
  const std::vector<float> expected = {1.0f,
                                       -2.5f,
                                       1.0f,
                                       1.0f,
                                       1.0f + 2.0f / 1024,
                                       65504.0f,
                                       std::numeric_limits<float>::infinity(),
                                       std::ldexp(1.0f, -24)};
  // Twice, so that both the groups of eight and the one-by-one tail run.
  std::vector<double> values;
  for (int copy = 0; copy < 2; ++copy) {
    values.insert(values.end(), inputs.begin(), inputs.end());
  }
  values.push_back(1.0);  // expected[16 % 8]
  std::vector<uint16_t> half(values.size());
  ToHalf(values.data(), values.size(), half.data());
  for (size_t k = 0; k < values.size(); ++k) {
    EXPECT_EQ(HalfToFloat(half[k]), expected[k % inputs.size()])
        << "value " << values[k];
  }
}

uint32_t FloatBits(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

float FloatFromBits(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

// The value of a binary16 bit pattern from its definition: (-1)^s 2^(e-15)
// (1 + m/1024) for 0 < e < 31, (-1)^s 2^-14 m/1024 for e = 0, infinity or
// NaN for e = 31.
double HalfValue(uint16_t half) {
  const int e = (half >> 10) & 0x1f;
  const int m = half & 0x3ff;
  const double sign = (half & 0x8000) ? -1.0 : 1.0;
  if (e == 31) {
    return m == 0 ? sign * std::numeric_limits<double>::infinity()
                  : std::numeric_limits<double>::quiet_NaN();
  }
  if (e == 0) return sign * std::ldexp(m, -24);
  return sign * std::ldexp(1024 + m, e - 25);
}

TEST(SupernodalKernels, HalfToFloatIsExactForEveryBitPattern) {
  int nans = 0;
  for (uint32_t bits = 0; bits <= 0xffff; ++bits) {
    const uint16_t half = static_cast<uint16_t>(bits);
    const double expected = HalfValue(half);
    const float in_use = HalfToFloat(half);
    const float portable_value = portable::HalfToFloat(half);
    if (std::isnan(expected)) {
      ASSERT_TRUE(std::isnan(in_use)) << std::hex << bits;
      ASSERT_TRUE(std::isnan(portable_value)) << std::hex << bits;
      ++nans;
    } else {
      ASSERT_EQ(static_cast<double>(portable_value), expected)
          << std::hex << bits;
      // The sign of zero too.
      ASSERT_EQ(std::signbit(portable_value), (bits & 0x8000) != 0);
    }
    // Bit for bit what the kernels in use (F16C's vcvtph2ps) give, NaN
    // payloads included.
    ASSERT_EQ(FloatBits(portable_value), FloatBits(in_use)) << std::hex << bits;
  }
  EXPECT_EQ(nans, 2 * 1023);
}

TEST(SupernodalKernels, EveryHalfRoundTripsThroughFloatAndDouble) {
  for (uint32_t bits = 0; bits <= 0xffff; ++bits) {
    const uint16_t half = static_cast<uint16_t>(bits);
    const float value = portable::HalfToFloat(half);
    if (std::isnan(value)) {
      // NaN stays NaN (quieted: the top mantissa bit set).
      EXPECT_EQ(portable::FloatToHalf(value) & 0x7e00, 0x7e00);
      continue;
    }
    ASSERT_EQ(portable::FloatToHalf(value), half) << std::hex << bits;
    ASSERT_EQ(FloatToHalf(value), half) << std::hex << bits;
    const double exact = value;
    uint16_t from_double = 0, portable_from_double = 0;
    ToHalf(&exact, 1, &from_double);
    portable::ToHalf(&exact, 1, &portable_from_double);
    ASSERT_EQ(from_double, half) << std::hex << bits;
    ASSERT_EQ(portable_from_double, half) << std::hex << bits;
  }
}

// For every pair of neighbouring halves of one sign (the largest finite
// half and infinity included, whose tie is 65520), the float halfway between
// them rounds to the one with the even bit pattern, and the floats just
// inside the halfway point round to the nearer one.
TEST(SupernodalKernels, FloatToHalfRoundsTiesToEvenAtEveryTie) {
  int ties = 0;
  for (const uint16_t sign : {uint16_t{0}, uint16_t{0x8000}}) {
    for (uint16_t low = 0; low < 0x7c00; ++low) {
      const uint16_t a = sign | low, b = sign | (low + 1);
      const double next =
          low + 1 == 0x7c00 ? (sign ? -65536.0 : 65536.0) : HalfValue(b);
      const float tie = static_cast<float>((HalfValue(a) + next) / 2);
      ASSERT_EQ(static_cast<double>(tie), (HalfValue(a) + next) / 2);
      const uint16_t even = (a & 1) == 0 ? a : b;
      const float toward_a =
          std::nextafter(tie, static_cast<float>(HalfValue(a)));
      const float toward_b = std::nextafter(tie, static_cast<float>(next));
      for (const auto& convert :
           {std::function<uint16_t(float)>(portable::FloatToHalf),
            std::function<uint16_t(float)>(FloatToHalf)}) {
        ASSERT_EQ(convert(tie), even) << std::hex << a;
        ASSERT_EQ(convert(toward_a), a) << std::hex << a;
        ASSERT_EQ(convert(toward_b), b) << std::hex << a;
      }
      ++ties;
    }
  }
  EXPECT_EQ(ties, 2 * 0x7c00);
  EXPECT_EQ(portable::FloatToHalf(1e10f), 0x7c00);
  EXPECT_EQ(portable::FloatToHalf(-std::numeric_limits<float>::infinity()),
            0xfc00);
  EXPECT_EQ(portable::FloatToHalf(std::ldexp(1.0f, -26)), 0);
  EXPECT_EQ(portable::FloatToHalf(-std::ldexp(1.0f, -26)), 0x8000);
}

TEST(SupernodalKernels, PortableConversionIsBitExactWithTheKernelsInUse) {
  // Random float bit patterns (NaN payloads, subnormals, every exponent) and
  // doubles near the ties between halves, where rounding through float
  // matters: the portable conversion reproduces vcvtps2ph (vcvtpd2ps
  // first for doubles) bit for bit.
  // On a machine or build without the vectorised kernels both sides are
  // the portable conversion (the other tests still check it).
  RecordProperty("vector_kernels_in_use", VectorKernelsInUse() ? 1 : 0);
  std::mt19937_64 engine(23);
  std::vector<double> doubles;
  for (int k = 0; k < 1 << 20; ++k) {
    const uint32_t bits = static_cast<uint32_t>(engine());
    const float value = FloatFromBits(bits);
    ASSERT_EQ(portable::FloatToHalf(value), FloatToHalf(value))
        << std::hex << bits;
    if (k % 8 == 0) {
      const uint16_t half = static_cast<uint16_t>(engine() & 0x7bff);
      const double tie = (HalfValue(half) + HalfValue(half + 1)) / 2;
      const double offset =
          std::ldexp(static_cast<double>(engine() % 64) - 32, -40) *
          std::fabs(tie);
      doubles.push_back(tie + offset);
      doubles.push_back(static_cast<double>(value));
    }
  }
  std::vector<uint16_t> in_use(doubles.size()), portable_half(doubles.size());
  ToHalf(doubles.data(), doubles.size(), in_use.data());
  portable::ToHalf(doubles.data(), doubles.size(), portable_half.data());
  for (size_t k = 0; k < doubles.size(); ++k) {
    ASSERT_EQ(portable_half[k], in_use[k]) << doubles[k];
  }
}

TEST(SparseCholesky, ReportsAnIndefiniteMatrix) {
  const Network network = TwoSprings();
  SpringHessian hessian(network);
  const std::vector<double> x(4, 0.0);
  // Spring A's full block has eigenvalue -1/2 along (-sqrt3/2, 1/2); with
  // spring B's the matrix is still indefinite.
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  SparseCholesky factor(hessian, FactorOrdering::kAmd, FactorPrecision::kDouble,
                        1);
  EXPECT_FALSE(factor.Factorize(hessian));
  hessian.Assemble(x.data(), HessianKind::kClipped, 0.0);
  EXPECT_TRUE(factor.Factorize(hessian));
}

class PreconditionedFunction
    : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(PreconditionedFunction, GradientIsTheMappedTrueGradient) {
  const auto [preconditioner, precision] = GetParam();
  const Network network = MakeNetwork(16, 12, 0.3, 21);
  RelaxOptions options;
  ASSERT_TRUE(
      StringToPreconditionerType(preconditioner, &options.preconditioned.type));
  ASSERT_TRUE(
      StringToFactorPrecision(precision, &options.preconditioned.precision));
  options.threads = 2;
  const FusedEnergy energy(network, 2);
  const int64_t n = energy.num_parameters();
  const std::vector<double> base = RandomVector(n, 0.05, 5);
  auto p = MakePreconditioner(network, options);
  ASSERT_TRUE(p->Refresh(base.data()));
  PreconditionedEnergy function(&energy, p.get());
  function.Rebase(base.data());
  const std::vector<double> z = RandomVector(n, 0.01, 6);
  double cost;
  std::vector<double> gz(n);
  function.Evaluate(z.data(), &cost, gz.data());
  // The true gradient at x(z), mapped by M' = L^-1 P (CHOLMOD's own solve)
  // or D^-1/2.
  std::vector<double> x(n), g(n), expected(n);
  function.ToDisplacements(z.data(), x.data());
  energy.Evaluate(x.data(), g.data());
  double largest = 0.0;
  for (const double value : g) largest = std::max(largest, std::fabs(value));
  EXPECT_DOUBLE_EQ(function.MaxForceAt(z.data()), largest);
  if (options.preconditioned.type == PreconditionerType::kCholeskyClipped) {
    auto* cholesky = static_cast<CholeskyPreconditioner*>(p.get());
    cholesky->factor()->CholmodSolve(SparseCholesky::kSystemL, g.data(),
                                     expected.data());
  } else {
    p->MapGradient(g.data(), expected.data());
  }
  const double tolerance = precision == "single" ? 1e-5 : 1e-13;
  EXPECT_LT(RelativeDifference(gz, expected), tolerance);
  // And it is the derivative of f: central differences along a direction.
  const std::vector<double> d = RandomVector(n, 1.0, 7);
  // Single-precision solves round x(z) to float accuracy (~5e-4 here).
  const double h = precision == "single" ? 1e-5 : 1e-6;
  std::vector<double> zp(z), zm(z);
  for (int64_t i = 0; i < n; ++i) {
    zp[i] += h * d[i];
    zm[i] -= h * d[i];
  }
  double fp, fm, directional = 0.0;
  function.Evaluate(zp.data(), &fp, nullptr);
  function.Evaluate(zm.data(), &fm, nullptr);
  for (int64_t i = 0; i < n; ++i) directional += gz[i] * d[i];
  EXPECT_NEAR((fp - fm) / (2 * h), directional,
              (precision == "single" ? 1e-3 : 1e-6) * std::fabs(directional));
}

INSTANTIATE_TEST_SUITE_P(
    Variants, PreconditionedFunction,
    ::testing::Values(std::make_tuple("cholesky_clipped", "double"),
                      std::make_tuple("cholesky_clipped", "single"),
                      std::make_tuple("jacobi", "double")),
    [](const auto& info) {
      return std::get<0>(info.param) + "_" + std::get<1>(info.param);
    });

struct Variant {
  const char* name;
  const char* minimizer;
  const char* preconditioner;
  const char* precision;
  const char* ordering;
};

class PreconditionedVariants : public ::testing::TestWithParam<Variant> {
 protected:
  RelaxOptions Options() const {
    RelaxOptions options;
    EXPECT_TRUE(
        StringToMinimizerType(GetParam().minimizer, &options.minimizer));
    EXPECT_TRUE(StringToPreconditionerType(GetParam().preconditioner,
                                           &options.preconditioned.type));
    EXPECT_TRUE(StringToFactorPrecision(GetParam().precision,
                                        &options.preconditioned.precision));
    EXPECT_TRUE(StringToFactorOrdering(GetParam().ordering,
                                       &options.preconditioned.ordering));
    options.display.quiet = true;
    options.threads = 2;
    return options;
  }
};

TEST_P(PreconditionedVariants, ConvergesWithoutVacancies) {
  const Network network = MakeNetwork(32, 24, 0.0, 11);
  const RelaxOptions options = Options();
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_GE(summary.factorizations, 1);
}

TEST_P(PreconditionedVariants, ConvergesWithFloppyDanglingParts) {
  // c = 0.3 leaves dangling chains and floppy corners: the clipped Hessian
  // is singular there and only the shift makes P positive definite.
  for (const uint64_t seed : {3u, 4u, 5u}) {
    const Network network = MakeNetwork(24, 16, 0.3, seed);
    ASSERT_GT(network.vacancies, 0);
    const RelaxOptions options = Options();
    std::vector<double> u;
    const RelaxSummary summary = Relax(network, options, &u);
    EXPECT_TRUE(summary.converged)
        << "seed " << seed << ": " << summary.BriefReport() << " "
        << summary.termination_message;
    EXPECT_LT(summary.energy, summary.initial_energy);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Minimizers, PreconditionedVariants,
    ::testing::Values(
        Variant{"cholesky_single_metis", "preconditioned_lbfgs",
                "cholesky_clipped", "single", "metis"},
        Variant{"cholesky_double_amd", "preconditioned_lbfgs",
                "cholesky_clipped", "double", "amd"},
        Variant{"cholesky_half_metis", "preconditioned_lbfgs",
                "cholesky_clipped", "half", "metis"},
        Variant{"jacobi", "preconditioned_lbfgs", "jacobi", "double", "metis"},
        Variant{"newton", "newton", "cholesky_clipped", "double", "metis"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(PreconditionedLbfgs, ARefreshNeverIncreasesTheEnergy) {
  // Frequent refreshes: at every force decade and after 20 stalled
  // iterations.
  for (const double c : {0.0, 0.3}) {
    const Network network = MakeNetwork(24, 16, c, 17);
    RelaxOptions options;
    options.minimizer = MinimizerType::kPreconditionedLbfgs;
    options.display.quiet = true;
    options.preconditioned.refresh_forces = {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5};
    options.preconditioned.intact.refresh_stall_iterations = 20;
    options.preconditioned.with_vacancies.refresh_stall_iterations = 20;
    std::vector<double> u;
    const RelaxSummary summary = Relax(network, options, &u);
    EXPECT_TRUE(summary.converged) << summary.BriefReport();
    ASSERT_GE(summary.refreshes.size(), 3u);
    EXPECT_EQ(summary.factorizations,
              static_cast<int>(summary.refreshes.size()) + 1);
    for (const auto& refresh : summary.refreshes) {
      EXPECT_LE(refresh.energy_after, refresh.energy_before)
          << "refresh at iteration " << refresh.iteration;
    }
    // Nor does anything else: the energy falls monotonically along the run.
    for (size_t i = 1; i < summary.trace.size(); ++i) {
      EXPECT_LE(summary.trace[i].energy,
                summary.trace[i - 1].energy * (1 + 1e-14))
          << "trace point " << i;
    }
  }
}

TEST(PreconditionedLbfgs, RefreshesAtEachForceThresholdOnce) {
  const Network network = MakeNetwork(32, 24, 0.0, 12);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  options.preconditioned.refresh_forces = {1e-2, 1e-4};
  options.preconditioned.intact.refresh_stall_iterations = 0;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged);
  ASSERT_EQ(summary.refreshes.size(), 2u);
  EXPECT_LT(summary.refreshes[0].max_force, 1e-2);
  EXPECT_GE(summary.refreshes[0].max_force, 1e-4);
  EXPECT_LT(summary.refreshes[1].max_force, 1e-4);
}

// A Cholesky preconditioner whose refresh number `failing` (0 is the first
// factorisation) reports failure without factorising. It counts its
// refreshes in *calls, which outlives it.
class FailingOncePreconditioner final : public Preconditioner {
 public:
  FailingOncePreconditioner(const Network& network, const RelaxOptions& options,
                            int failing, int* calls)
      : inner_(network, options), failing_(failing), calls_(calls) {}
  bool Refresh(const double* x) override {
    if ((*calls_)++ == failing_) return false;
    return inner_.Refresh(x);
  }
  void MapStep(const double* z, const double* base, double* x) override {
    inner_.MapStep(z, base, x);
  }
  void MapGradient(const double* g, double* gz, double* max_abs_g) override {
    inner_.MapGradient(g, gz, max_abs_g);
  }
  int64_t factor_nonzeros() const override { return inner_.factor_nonzeros(); }

 private:
  CholeskyPreconditioner inner_;
  int failing_;
  int* calls_;
};

TEST(PreconditionedLbfgs, AFailedRefreshRetriedSuccessfullyStillConverges) {
  // The first refresh after the initial factorisation fails: the segment
  // ends, the restart factorises again, and the run converges. It must then
  // say force_tolerance, not "stalled" because of the earlier failure.
  const Network network = MakeNetwork(32, 24, 0.0, 12);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  options.preconditioned.refresh_forces = {1e-2, 1e-4};
  int calls = 0;
  const PreconditionerFactory make = [&calls](const Network& n,
                                              const RelaxOptions& o) {
    return std::unique_ptr<Preconditioner>(
        std::make_unique<FailingOncePreconditioner>(n, o, 1, &calls));
  };
  ConvergenceMonitor monitor(options, network.num_springs(), nullptr);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  RelaxSummary summary;
  RelaxWithPreconditionedLbfgs(network, options, &monitor, &u, &summary, make);
  EXPECT_GE(calls, 3);  // initial, the failure, the retry
  EXPECT_EQ(summary.restarts, 1);
  EXPECT_EQ(summary.termination, Termination::kForceTolerance)
      << summary.termination_message;
  std::vector<double> gradient;
  NetworkEnergy(network, u, &gradient);
  EXPECT_LT(MaxFreeForce(network, gradient), options.force_tolerance);
}

// M M' = P^-1 applied to g, i.e. P^-1 g for the last factorised P.
std::vector<double> ApplyInverse(Preconditioner* p, std::vector<double> g) {
  std::vector<double> gz(g.size()), d(g.size());
  p->MapGradient(g.data(), gz.data());
  p->MapStep(gz.data(), nullptr, d.data());
  return d;
}

TEST(CholeskyPreconditioner, AFullHessianRefreshFallsBackWhereItIsIndefinite) {
  RelaxOptions options;
  options.preconditioned.refresh_full_hessian = true;
  options.preconditioned.precision = FactorPrecision::kDouble;
  // Two springs at x = 0: the full Hessian is indefinite (see
  // SparseCholesky.ReportsAnIndefiniteMatrix), the clipped one is not.
  const Network two = TwoSprings();
  CholeskyPreconditioner indefinite(two, options);
  const std::vector<double> x(4, 0.0);
  ASSERT_TRUE(indefinite.Refresh(x.data()));  // the first: always clipped
  EXPECT_EQ(indefinite.factorizations(), 1);
  ASSERT_TRUE(indefinite.Refresh(x.data()));  // full fails, then clipped
  EXPECT_EQ(indefinite.factorizations(), 3);
  EXPECT_EQ(indefinite.full_factorizations(), 0);

  // At a relaxed minimum, where compressed springs make the full and the
  // clipped Hessians differ, the full one (plus the shift) is positive
  // definite and a refresh factorises it: P^-1 g solves (H + shift) d = g.
  const Network network = MakeNetwork(12, 10, 0.0, 3);
  RelaxOptions relax = options;
  relax.minimizer = MinimizerType::kPreconditionedLbfgs;
  relax.display.quiet = true;
  std::vector<double> u;
  ASSERT_TRUE(Relax(network, relax, &u).converged);
  const FusedEnergy energy(network, 1);
  std::vector<double> minimum(energy.num_parameters());
  energy.ToParameters(u, minimum.data());
  CholeskyPreconditioner full(network, options);
  ASSERT_TRUE(full.Refresh(minimum.data()));
  const std::vector<double> g = RandomVector(energy.num_parameters(), 1.0, 8);
  const std::vector<double> clipped_solution = ApplyInverse(&full, g);
  ASSERT_TRUE(full.Refresh(minimum.data()));
  EXPECT_EQ(full.factorizations(), 2);
  EXPECT_EQ(full.full_factorizations(), 1);
  const std::vector<double> d = ApplyInverse(&full, g);
  SpringHessian h(network);
  h.Assemble(minimum.data(), HessianKind::kFull,
             options.preconditioned.intact.shift);
  const auto a = Dense(h);
  std::vector<double> hd(d.size(), 0.0);
  for (size_t i = 0; i < d.size(); ++i) {
    for (size_t j = 0; j < d.size(); ++j) hd[i] += a[i][j] * d[j];
  }
  EXPECT_LT(RelativeDifference(hd, g), 1e-8);
  // ... and differs from the clipped preconditioner's solution.
  EXPECT_GT(RelativeDifference(d, clipped_solution), 1e-3);
}

TEST(PreconditionedLbfgs, WarmupRunsPlainLbfgsForItsIterationsFirst) {
  const Network network = MakeNetwork(24, 16, 0.2, 5);
  ASSERT_GT(network.vacancies, 0);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  // A network with vacancies takes the vacancy key, one without the other.
  options.preconditioned.with_vacancies.warmup_iterations = 40;
  options.preconditioned.intact.warmup_iterations = 7;
  EXPECT_EQ(options.preconditioned.ForNetwork(MakeNetwork(24, 16, 0.0, 5))
                .warmup_iterations,
            7);
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_EQ(summary.warmup_iterations, 40);
  EXPECT_GT(summary.iterations, 40);
  EXPECT_GE(summary.factorizations, 1);
  // One numbering and one clock across both phases.
  for (size_t i = 1; i < summary.trace.size(); ++i) {
    EXPECT_GT(summary.trace[i].iteration, summary.trace[i - 1].iteration);
    EXPECT_GE(summary.trace[i].seconds, summary.trace[i - 1].seconds);
  }
}

TEST(PreconditionedLbfgs, AResumedRunFinishesItsWarmupAndCountsIt) {
  const Network network = MakeNetwork(24, 16, 0.2, 5);
  ASSERT_GT(network.vacancies, 0);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  options.display.trace_every_iteration = true;
  options.checkpoint_seconds = 1e-9;  // a checkpoint at every iteration
  const auto relax_with_checkpoints =
      [&](std::vector<RelaxCheckpoint>* checkpoints) {
        std::vector<double> u;
        return Relax(network, options, &u, nullptr, nullptr,
                     [checkpoints](const RelaxCheckpoint& checkpoint) {
                       checkpoints->push_back(checkpoint);
                     });
      };
  const auto resume_from = [&](const RelaxCheckpoint& checkpoint) {
    RelaxOptions resumed = options;
    resumed.checkpoint_seconds = 0.0;
    std::vector<double> u;
    return Relax(network, resumed, &u, nullptr, &checkpoint);
  };
  const auto at_iteration = [](const std::vector<RelaxCheckpoint>& all,
                               int64_t iteration) {
    for (const RelaxCheckpoint& checkpoint : all) {
      if (checkpoint.iterations == iteration) return checkpoint;
    }
    ADD_FAILURE() << "no checkpoint at iteration " << iteration;
    return RelaxCheckpoint();
  };

  // A warm-up of 40 iterations, killed after 15 and after 60.
  options.preconditioned.with_vacancies.warmup_iterations = 40;
  std::vector<RelaxCheckpoint> checkpoints;
  const RelaxSummary full = relax_with_checkpoints(&checkpoints);
  ASSERT_TRUE(full.converged) << full.BriefReport();
  ASSERT_EQ(full.warmup_iterations, 40);
  const RelaxCheckpoint in_warmup = at_iteration(checkpoints, 15);
  EXPECT_EQ(in_warmup.state_integers, (std::vector<int64_t>{0, 0}));
  const RelaxSummary from_warmup = resume_from(in_warmup);
  EXPECT_TRUE(from_warmup.converged) << from_warmup.BriefReport();
  EXPECT_EQ(from_warmup.warmup_iterations, 40);
  const RelaxCheckpoint after_warmup = at_iteration(checkpoints, 60);
  EXPECT_EQ(after_warmup.state_integers, (std::vector<int64_t>{1, 40}));
  const RelaxSummary from_after = resume_from(after_warmup);
  EXPECT_TRUE(from_after.converged) << from_after.BriefReport();
  EXPECT_EQ(from_after.warmup_iterations, 40);
  EXPECT_GE(from_after.factorizations, 1);

  // A warm-up to a max force of 1e-2, killed half-way through it: the
  // resumed run goes on with plain L-BFGS until the force is below 1e-2.
  options.preconditioned.with_vacancies.warmup_iterations = 0;
  options.preconditioned.warmup_force = 1e-2;
  checkpoints.clear();
  const RelaxSummary by_force = relax_with_checkpoints(&checkpoints);
  ASSERT_TRUE(by_force.converged) << by_force.BriefReport();
  ASSERT_GT(by_force.warmup_iterations, 10);
  const RelaxCheckpoint half_way =
      at_iteration(checkpoints, by_force.warmup_iterations / 2);
  const RelaxSummary resumed = resume_from(half_way);
  EXPECT_TRUE(resumed.converged) << resumed.BriefReport();
  EXPECT_GT(resumed.warmup_iterations, half_way.iterations);
  EXPECT_LT(resumed.warmup_iterations, resumed.iterations);
  for (const TracePoint& point : resumed.trace) {
    if (point.iteration > half_way.iterations &&
        point.iteration < resumed.warmup_iterations) {
      EXPECT_GE(point.max_force, 1e-2) << "iteration " << point.iteration;
    }
    if (point.iteration == resumed.warmup_iterations) {
      EXPECT_LT(point.max_force, 1e-2);
    }
  }
}

TEST(PreconditionedLbfgs, AWarmupToConvergenceIsPlainFusedLbfgs) {
  const Network network = MakeNetwork(24, 16, 0.0, 6);
  RelaxOptions options;
  options.display.quiet = true;
  options.threads = 1;
  options.minimizer = MinimizerType::kFusedLbfgs;
  std::vector<double> plain;
  const RelaxSummary fused = Relax(network, options, &plain);
  ASSERT_TRUE(fused.converged);
  // A warm-up without a force of its own runs to the tolerance: nothing is
  // left to precondition, and nothing is factorised.
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.preconditioned.intact.warmup_iterations = 1000000;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged);
  EXPECT_EQ(summary.factorizations, 0);
  EXPECT_EQ(summary.warmup_iterations, fused.iterations);
  EXPECT_EQ(summary.iterations, fused.iterations);
  EXPECT_EQ(summary.energy, fused.energy);
  EXPECT_EQ(u, plain);
}

TEST(PreconditionedLbfgs, NetworksWithVacanciesGetTheVacancyStallRule) {
  const Network holes = MakeNetwork(24, 16, 0.3, 17);
  ASSERT_GT(holes.vacancies, 0);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  options.preconditioned.refresh_forces = {
      0.0};  // only the stall rule refreshes
  options.preconditioned.with_vacancies.warmup_iterations = 0;
  options.preconditioned.intact.refresh_stall_iterations = 0;
  options.preconditioned.with_vacancies.refresh_stall_iterations = 20;
  EXPECT_EQ(options.preconditioned.ForNetwork(holes).refresh_stall_iterations,
            20);
  EXPECT_EQ(options.preconditioned.ForNetwork(MakeNetwork(24, 16, 0.0, 17))
                .refresh_stall_iterations,
            0);
  std::vector<double> u;
  const RelaxSummary stalls = Relax(holes, options, &u);
  EXPECT_TRUE(stalls.converged) << stalls.BriefReport();
  EXPECT_GE(stalls.refreshes.size(), 1u);
  // The other key is the one for networks without vacancies: no refresh.
  options.preconditioned.intact.refresh_stall_iterations = 20;
  options.preconditioned.with_vacancies.refresh_stall_iterations = 0;
  u.clear();
  const RelaxSummary none = Relax(holes, options, &u);
  EXPECT_TRUE(none.converged) << none.BriefReport();
  EXPECT_EQ(none.refreshes.size(), 0u);
  EXPECT_EQ(none.factorizations, 1);
}

TEST(PreconditionedLbfgs, AFloppyShiftScopeShiftsThePebbleGamesFloppyNodes) {
  const Network network = MakeNetwork(24, 16, 0.35, 7);
  const RigidityAnalysis rigidity = AnalyzeRigidity(network);
  const int64_t floppy = network.num_free_nodes() - rigidity.rigid_free_nodes;
  ASSERT_GT(floppy, 0);
  ASSERT_GT(rigidity.rigid_free_nodes, 0);
  RelaxOptions options;
  options.display.quiet = true;
  options.preconditioned.with_vacancies.shift_scope = ShiftScope::kFloppy;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.termination_message;
  EXPECT_EQ(summary.floppy_nodes, floppy);
  // Scope all runs no pebble game.
  options.preconditioned.with_vacancies.shift_scope = ShiftScope::kAll;
  EXPECT_EQ(Relax(network, options, &u).floppy_nodes, -1);
}

TEST(PreconditionedLbfgs, NetworksWithVacanciesGetTheVacancyKeys) {
  RelaxOptions options;
  // The defaults: intact {1e-6, 0, 0, 0, all}, with vacancies {1e-2, 300,
  // 300, 0.1, floppy}.
  const Network intact_network = MakeNetwork(10, 8, 0.0, 1);
  const PreconditionerOptions::PerNetwork& intact =
      options.preconditioned.ForNetwork(intact_network);
  EXPECT_EQ(&intact, &options.preconditioned.intact);
  EXPECT_EQ(intact.shift, 1e-6);
  EXPECT_EQ(intact.refresh_stall_iterations, 0);
  EXPECT_EQ(intact.warmup_iterations, 0);
  const Network holes = MakeNetwork(10, 8, 0.3, 1);
  ASSERT_GT(holes.vacancies, 0);
  const PreconditionerOptions::PerNetwork& with_holes =
      options.preconditioned.ForNetwork(holes);
  EXPECT_EQ(&with_holes, &options.preconditioned.with_vacancies);
  EXPECT_EQ(with_holes.shift, 1e-2);
  EXPECT_EQ(with_holes.transverse_stiffness, 0.1);
  EXPECT_EQ(with_holes.shift_scope, ShiftScope::kFloppy);
  EXPECT_EQ(intact.shift_scope, ShiftScope::kAll);
  EXPECT_EQ(intact.transverse_stiffness, 0.0);
  EXPECT_EQ(with_holes.refresh_stall_iterations, 300);
  EXPECT_EQ(with_holes.warmup_iterations, 300);
  // Selecting does not change the options: the intact settings stay as they
  // were after a network with vacancies.
  EXPECT_EQ(options.preconditioned.intact.shift, 1e-6);
  EXPECT_EQ(options.preconditioned.ForNetwork(intact_network).shift, 1e-6);
}

// A dense symmetric operator for the subproblem tests.
LinearOperator DenseOperator(const std::vector<std::vector<double>>& a) {
  return [a](const double* v, double* y) {
    for (size_t i = 0; i < a.size(); ++i) {
      y[i] = 0.0;
      for (size_t j = 0; j < a.size(); ++j) y[i] += a[i][j] * v[j];
    }
  };
}

// The model m(p) = g'p + p'A p / 2 and the P-norm, computed directly.
double Model(const std::vector<std::vector<double>>& a,
             const std::vector<double>& g, const std::vector<double>& p) {
  double m = 0.0;
  for (size_t i = 0; i < g.size(); ++i) {
    m += g[i] * p[i];
    for (size_t j = 0; j < g.size(); ++j) m += 0.5 * p[i] * a[i][j] * p[j];
  }
  return m;
}

TEST(SteihaugCg, WithAWideRadiusItIsPreconditionedCgOnTheNewtonSystem) {
  // A positive definite A and a diagonal P: far inside the region the step
  // solves A p = -g to the relative tolerance (in the P^-1 norm), and the
  // reported model value, curvature and P-norm are those of the step.
  const int n = 12;
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::vector<double>> b(n, std::vector<double>(n)), a = b;
  for (auto& row : b)
    for (double& value : row) value = uniform(engine);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) a[i][j] += b[k][i] * b[k][j];
    }
    a[i][i] += 0.1 * (i + 1);
  }
  std::vector<double> g(n), diagonal(n), p(n);
  for (int i = 0; i < n; ++i) {
    g[i] = uniform(engine);
    diagonal[i] = a[i][i];
  }
  const LinearOperator precondition = [&](const double* r, double* z) {
    for (int i = 0; i < n; ++i) z[i] = r[i] / diagonal[i];
  };
  SteihaugOptions options;
  options.relative_tolerance = 1e-10;
  options.max_iterations = 200;
  const SteihaugResult result = SolveTrustRegionSubproblem(
      n, g.data(), DenseOperator(a), precondition, 1e6, options, p.data());
  EXPECT_EQ(result.exit, SteihaugExit::kConverged);
  EXPECT_GE(result.products, 2);
  std::vector<double> residual(n);
  DenseOperator(a)(p.data(), residual.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(residual[i], -g[i], 1e-8);
  EXPECT_NEAR(result.model_value, Model(a, g, p), 1e-10);
  double pp = 0.0;
  for (int i = 0; i < n; ++i) pp += diagonal[i] * p[i] * p[i];
  EXPECT_NEAR(result.step_norm, std::sqrt(pp), 1e-9 * std::sqrt(pp));
  EXPECT_LT(result.model_value, 0.0);
}

TEST(SteihaugCg, NegativeCurvatureIsFollowedToTheBoundary) {
  // A = diag(1, -1, 2): along the second axis the model has no minimum.
  // The step must end on the boundary ||p||_P = radius (P = I here) with a
  // model value below that of the Cauchy point, and say why it stopped.
  const std::vector<std::vector<double>> a = {
      {1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {0.0, 0.0, 2.0}};
  const std::vector<double> g = {1.0, 0.5, -1.0};
  const LinearOperator identity = [](const double* r, double* z) {
    for (int i = 0; i < 3; ++i) z[i] = r[i];
  };
  for (const double radius : {0.3, 2.0, 50.0}) {
    SCOPED_TRACE(radius);
    std::vector<double> p(3);
    const SteihaugResult result =
        SolveTrustRegionSubproblem(3, g.data(), DenseOperator(a), identity,
                                   radius, SteihaugOptions(), p.data());
    const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    EXPECT_NEAR(norm, radius, 1e-12 * radius);
    EXPECT_NEAR(result.step_norm, radius, 1e-12 * radius);
    EXPECT_TRUE(result.exit == SteihaugExit::kNegativeCurvature ||
                result.exit == SteihaugExit::kBoundary)
        << SteihaugExitToString(result.exit);
    EXPECT_NEAR(result.model_value, Model(a, g, p),
                1e-12 * (1 + radius * radius));
    // The Cauchy point: the model's minimum along -g within the region
    // (g'A g = 1 - 0.25 + 2 = 2.75 > 0).
    const double gg = 1.0 + 0.25 + 1.0, gag = 2.75;
    const double t = std::min(gg / gag, radius / std::sqrt(gg));
    const double cauchy = -t * gg + 0.5 * t * t * gag;
    EXPECT_LE(result.model_value, cauchy + 1e-12);
  }
  // With a wide radius the iterates leave along the negative-curvature
  // axis: the step grows with the radius instead of converging.
  std::vector<double> p(3);
  const SteihaugResult wide =
      SolveTrustRegionSubproblem(3, g.data(), DenseOperator(a), identity, 50.0,
                                 SteihaugOptions(), p.data());
  EXPECT_EQ(wide.exit, SteihaugExit::kNegativeCurvature);
  EXPECT_GT(std::fabs(p[1]), 0.8 * 50.0);
}

TEST(SteihaugCg, AZeroGradientGivesAZeroStep) {
  const std::vector<std::vector<double>> a = {{2.0, 0.0}, {0.0, 3.0}};
  const std::vector<double> g = {0.0, 0.0};
  std::vector<double> p = {1.0, 1.0};
  const LinearOperator identity = [](const double* r, double* z) {
    z[0] = r[0];
    z[1] = r[1];
  };
  const SteihaugResult result =
      SolveTrustRegionSubproblem(2, g.data(), DenseOperator(a), identity, 1.0,
                                 SteihaugOptions(), p.data());
  EXPECT_EQ(result.exit, SteihaugExit::kZeroGradient);
  EXPECT_EQ(result.products, 0);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_EQ(result.model_value, 0.0);
}

}  // namespace
}  // namespace gelnet
