// Tests of the spring energy: the one spring law (spring_law.h) and every
// kernel that calls it, the weight of weak gravity (gravity_law.h), the Ceres
// residuals of the reference path and gelnet's own compensated
// energy/gradient evaluation.
#include "relax/kernels/energy.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "network/network.h"
#include "relax/kernels/fused_energy.h"
#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_cost.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/kernels/spring_law.h"
#include "relax/minimizers/spring_problem.h"
#include "test_networks.h"

namespace gelnet {
namespace {

Network SmallNetwork(double c, uint64_t seed) {
  return MakeNetwork(6, 5, c, seed);
}

// The same network with every free node weighted by g.
Network WithGravity(Network network, double gravity) {
  network.gravity = gravity;
  return network;
}

// g sum over free nodes of (Y + u_y), in long double: the weight energy by
// its definition.
long double WeightByDefinition(const Network& network,
                               const std::vector<double>& u) {
  long double sum = 0.0L;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    sum += static_cast<long double>(network.ReferenceY(n)) + u[2 * n + 1];
  }
  return network.gravity * sum;
}

// Random displacements of free nodes, fixed nodes at zero.
std::vector<double> RandomDisplacement(const Network& network, double scale,
                                       unsigned seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    u[2 * n] = uniform(engine);
    u[2 * n + 1] = uniform(engine);
  }
  return u;
}

TEST(SpringEnergy, MatchesHalfStiffnessTimesSquaredStretch) {
  double gx, gy;
  // A 3-4-5 triangle: l = 5, l0 = 2, k = 0.5: E = 0.25 * 9 = 2.25, and
  // dE/dd = k (l - l0) d / l = 0.5 * 3 * (3, 4) / 5 = (0.9, 1.2).
  EXPECT_DOUBLE_EQ(EvaluateSpring(3.0, 4.0, 2.0, 0.5, &gx, &gy), 2.25);
  EXPECT_DOUBLE_EQ(gx, 0.9);
  EXPECT_DOUBLE_EQ(gy, 1.2);
}

TEST(SpringEnergy, ZeroLengthSpringHasFiniteEnergyAndZeroGradient) {
  double gx = 1.0, gy = 1.0;
  const double energy = EvaluateSpring(0.0, 0.0, 1.5, 2.0, &gx, &gy);
  EXPECT_DOUBLE_EQ(energy, 0.5 * 2.0 * 1.5 * 1.5);
  EXPECT_EQ(gx, 0.0);
  EXPECT_EQ(gy, 0.0);
}

TEST(SpringCost, ResidualIsSqrtStiffnessTimesStretch) {
  SpringCost cost;
  cost.Set(1.0, 0.0, 0.5, 4.0);
  const double u_a[2] = {0.25, -1.0};
  const double u_b[2] = {0.25, 3.0};  // d = (1, 4), |d| = sqrt(17)
  const double* parameters[2] = {u_a, u_b};
  double residual;
  double jacobian_a[2], jacobian_b[2];
  double* jacobians[2] = {jacobian_a, jacobian_b};
  ASSERT_TRUE(cost.Evaluate(parameters, &residual, jacobians));
  EXPECT_DOUBLE_EQ(residual, 2.0 * (std::sqrt(17.0) - 0.5));
  EXPECT_DOUBLE_EQ(jacobian_b[0], 2.0 / std::sqrt(17.0));
  EXPECT_DOUBLE_EQ(jacobian_b[1], 8.0 / std::sqrt(17.0));
  EXPECT_DOUBLE_EQ(jacobian_a[0], -jacobian_b[0]);
  EXPECT_DOUBLE_EQ(jacobian_a[1], -jacobian_b[1]);
}

// Central differences of a residual w.r.t. every parameter (blocks of
// kDimension, 2 or 3), against the analytic Jacobian.
// (ceres::GradientChecker's Ridders differences disagreed with both the
// analytic and the central-difference derivative by up to 4e-4 on 2 of 100
// random springs of this test, so gelnet checks its own way.)
template <int kDimension = 2, typename Cost>
double WorstJacobianError(const Cost& cost, double* const* blocks,
                          int num_blocks) {
  const double* parameters[2] = {blocks[0],
                                 num_blocks > 1 ? blocks[1] : nullptr};
  double residual;
  double jacobian[2][kDimension];
  double* jacobians[2] = {jacobian[0], jacobian[1]};
  EXPECT_TRUE(cost.Evaluate(parameters, &residual, jacobians));
  double worst = 0.0;
  const double h = 1e-6;
  for (int block = 0; block < num_blocks; ++block) {
    for (int i = 0; i < kDimension; ++i) {
      const double saved = blocks[block][i];
      double plus = 0.0, minus = 0.0;
      blocks[block][i] = saved + h;
      EXPECT_TRUE(cost.Evaluate(parameters, &plus, nullptr));
      blocks[block][i] = saved - h;
      EXPECT_TRUE(cost.Evaluate(parameters, &minus, nullptr));
      blocks[block][i] = saved;
      worst = std::max(
          worst, std::fabs(jacobian[block][i] - (plus - minus) / (2 * h)));
    }
  }
  return worst;
}

TEST(SpringCost, AnalyticJacobianAgreesWithCentralDifferences) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> uniform(-0.4, 0.4);
  const double directions[3][2] = {
      {1.0, 0.0}, {0.5, kRowHeight}, {-0.5, kRowHeight}};
  for (int trial = 0; trial < 300; ++trial) {
    SpringCost cost;
    const auto& d = directions[trial % 3];
    cost.Set(d[0], d[1], 0.2 + 2.0 * (uniform(engine) + 0.4),
             0.5 + (uniform(engine) + 0.4));
    double u_a[2] = {uniform(engine), uniform(engine)};
    double u_b[2] = {uniform(engine), uniform(engine)};
    double* blocks[2] = {u_a, u_b};
    // Truncation h^2 |r'''| / 6 and rounding eps |r| / h are both below 1e-9
    // for the lengths drawn here (|d| > 0.1); measured worst 1.6e-10.
    EXPECT_LT(WorstJacobianError(cost, blocks, 2), 1e-8) << "trial " << trial;
  }
}

TEST(FixedEndSpringCost, AnalyticJacobianAgreesWithCentralDifferences) {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> uniform(-0.4, 0.4);
  for (int trial = 0; trial < 300; ++trial) {
    FixedEndSpringCost cost;
    cost.Set(-0.5, -kRowHeight, 0.3 + 3.0 * (uniform(engine) + 0.4),
             0.4 + (uniform(engine) + 0.4));
    double u[2] = {uniform(engine), uniform(engine)};
    double* blocks[1] = {u};
    EXPECT_LT(WorstJacobianError(cost, blocks, 1), 1e-8) << "trial " << trial;
  }
}

TEST(SpringCost, ZeroLengthGivesZeroJacobianNotNaN) {
  SpringCost cost;
  cost.Set(1.0, 0.0, 1.2, 1.0);
  const double u_a[2] = {0.5, 0.0};
  const double u_b[2] = {-0.5, 0.0};  // d = 0
  const double* parameters[2] = {u_a, u_b};
  double residual;
  double jacobian_a[2], jacobian_b[2];
  double* jacobians[2] = {jacobian_a, jacobian_b};
  ASSERT_TRUE(cost.Evaluate(parameters, &residual, jacobians));
  EXPECT_DOUBLE_EQ(residual, -1.2);
  for (double value :
       {jacobian_a[0], jacobian_a[1], jacobian_b[0], jacobian_b[1]}) {
    EXPECT_EQ(value, 0.0);
  }
}

TEST(NetworkEnergy, HalfSumOfSquaredResidualsOfTheSpringCosts) {
  const Network network = SmallNetwork(0.2, 3);
  const std::vector<double> u = RandomDisplacement(network, 0.3, 5);
  double expected = 0.0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    SpringCost cost;
    double dx, dy;
    ReferenceBondVector(network.spring_direction[s], &dx, &dy);
    cost.Set(dx, dy, network.rest_length[s], network.stiffness[s]);
    const double* parameters[2] = {&u[2 * network.spring_a[s]],
                                   &u[2 * network.spring_b[s]]};
    double residual;
    ASSERT_TRUE(cost.Evaluate(parameters, &residual, nullptr));
    expected += 0.5 * residual * residual;
  }
  EXPECT_NEAR(NetworkEnergy(network, u, nullptr), expected, 1e-12 * expected);
}

TEST(NetworkEnergy, GradientAgreesWithCentralFiniteDifferences) {
  for (double c : {0.0, 0.3}) {
    const Network network = SmallNetwork(c, 17);
    std::vector<double> u = RandomDisplacement(network, 0.3, 23);
    std::vector<double> gradient;
    NetworkEnergy(network, u, &gradient);
    const double h = 1e-6;
    for (size_t i = 0; i < u.size(); ++i) {
      if (network.node_fixed[i / 2]) {
        EXPECT_EQ(gradient[i], 0.0);
        continue;
      }
      const double saved = u[i];
      u[i] = saved + h;
      const double plus = NetworkEnergy(network, u, nullptr);
      u[i] = saved - h;
      const double minus = NetworkEnergy(network, u, nullptr);
      u[i] = saved;
      // Central difference error ~ h^2 E''' / 6 plus rounding ~ eps E / h.
      EXPECT_NEAR(gradient[i], (plus - minus) / (2 * h), 1e-6)
          << "coordinate " << i << " at c = " << c;
    }
  }
}

TEST(NetworkEnergy, GravityGradientAgreesWithCentralFiniteDifferences) {
  // A network with vacancies; E includes g sum (Y + u_y) ~ 0.1 * 15 * 2.
  const Network network = WithGravity(SmallNetwork(0.3, 29), 0.1);
  ASSERT_GT(network.vacancies, 0);
  std::vector<double> u = RandomDisplacement(network, 0.3, 31);
  std::vector<double> gradient;
  NetworkEnergy(network, u, &gradient);
  const double h = 1e-6;
  int free_coordinates = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    if (network.node_fixed[i / 2]) {
      EXPECT_EQ(gradient[i], 0.0);
      continue;
    }
    ++free_coordinates;
    const double saved = u[i];
    u[i] = saved + h;
    const double plus = NetworkEnergy(network, u, nullptr);
    u[i] = saved - h;
    const double minus = NetworkEnergy(network, u, nullptr);
    u[i] = saved;
    // The weight is linear (no truncation error); E ~ 10 rounds to ~1e-15,
    // so the difference quotient carries ~1e-9 of rounding.
    EXPECT_NEAR(gradient[i], (plus - minus) / (2 * h), 1e-6)
        << "coordinate " << i;
  }
  EXPECT_GT(free_coordinates, 20);
}

TEST(NetworkEnergy, GravityAddsTheWeightByDefinitionAndGOnEveryFreeY) {
  const Network plain = SmallNetwork(0.3, 37);
  const Network weighted = WithGravity(plain, 0.0375);
  const std::vector<double> u = RandomDisplacement(plain, 0.3, 41);
  std::vector<double> plain_gradient, gradient;
  const double plain_energy = NetworkEnergy(plain, u, &plain_gradient);
  const double energy = NetworkEnergy(weighted, u, &gradient);
  const long double weight = WeightByDefinition(weighted, u);
  EXPECT_NEAR(energy - plain_energy, static_cast<double>(weight),
              1e-13 * energy);
  EXPECT_NEAR(GravityEnergy(weighted, u), static_cast<double>(weight),
              1e-15 * static_cast<double>(weight));
  EXPECT_EQ(GravityEnergy(plain, u), 0.0);
  for (int64_t n = 0; n < plain.num_nodes(); ++n) {
    const double g = plain.node_fixed[n] ? 0.0 : 0.0375;
    EXPECT_EQ(gradient[2 * n], plain_gradient[2 * n]) << "node " << n;
    // The springs' sum, then + g: one rounding, the same as here.
    EXPECT_EQ(gradient[2 * n + 1], plain_gradient[2 * n + 1] + g)
        << "node " << n;
  }
}

TEST(NetworkEnergy, GravityZeroIsBitForBitTheSpringEnergy) {
  // The energy and gradient of the model without gravity, as NetworkEnergy
  // computed them before the weight existed: the compensated sum of the
  // springs' law in spring order, their gradients accumulated in the same
  // order, zeros on fixed nodes.
  const Network network = SmallNetwork(0.2, 43);
  ASSERT_EQ(network.gravity, 0.0);
  const std::vector<double> u = RandomDisplacement(network, 0.3, 47);
  CompensatedSum expected;
  std::vector<double> expected_gradient(u.size(), 0.0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    double dx, dy, gx, gy;
    SpringVector(network, s, u.data(), &dx, &dy);
    expected.Add(EvaluateSpring(dx, dy, network.rest_length[s],
                                network.stiffness[s], &gx, &gy));
    expected_gradient[2 * network.spring_b[s]] += gx;
    expected_gradient[2 * network.spring_b[s] + 1] += gy;
    expected_gradient[2 * network.spring_a[s]] -= gx;
    expected_gradient[2 * network.spring_a[s] + 1] -= gy;
  }
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) continue;
    expected_gradient[2 * n] = expected_gradient[2 * n + 1] = 0.0;
  }
  std::vector<double> gradient;
  EXPECT_EQ(NetworkEnergy(network, u, &gradient), expected.Result());
  for (size_t i = 0; i < u.size(); ++i) {
    // Bitwise, signed zeros included.
    EXPECT_EQ(std::signbit(gradient[i]), std::signbit(expected_gradient[i]));
    EXPECT_EQ(gradient[i], expected_gradient[i]) << "coordinate " << i;
  }
}

TEST(NetworkEnergy, UnitRestLengthsGiveZeroEnergyAndZeroForce) {
  Network network = SmallNetwork(0.0, 1);
  for (double& l0 : network.rest_length) l0 = 1.0;
  for (double& k : network.stiffness) k = 1.0;
  const std::vector<double> u(2 * network.num_nodes(), 0.0);
  std::vector<double> gradient;
  // sqrt(1/4 + kRowHeight^2) is 1 only to rounding: E ~ S eps^2, |g| ~ eps.
  EXPECT_LT(NetworkEnergy(network, u, &gradient), 1e-28);
  EXPECT_LT(MaxFreeForce(network, gradient), 1e-15);
}

TEST(NetworkEnergy, ForcesOnTheTwoEndsOfEverySpringAreEqualAndOpposite) {
  // Translating every node (fixed ones included) leaves E unchanged, so the
  // gradient summed over all nodes vanishes when fixed nodes are counted.
  Network network = SmallNetwork(0.0, 9);
  for (uint8_t& fixed : network.node_fixed) fixed = 0;
  const std::vector<double> u = RandomDisplacement(network, 0.2, 3);
  std::vector<double> gradient;
  NetworkEnergy(network, u, &gradient);
  double sum_x = 0.0, sum_y = 0.0, scale = 0.0;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    sum_x += gradient[2 * n];
    sum_y += gradient[2 * n + 1];
    scale += std::fabs(gradient[2 * n]) + std::fabs(gradient[2 * n + 1]);
  }
  EXPECT_NEAR(sum_x, 0.0, 1e-13 * scale);
  EXPECT_NEAR(sum_y, 0.0, 1e-13 * scale);
}

TEST(NetworkEnergy, FixedSpringEnergyIsTheRowZeroInRowSprings) {
  const Network network = SmallNetwork(0.0, 4);
  double expected = 0.0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const bool a_fixed = network.node_fixed[network.spring_a[s]];
    const bool b_fixed = network.node_fixed[network.spring_b[s]];
    if (a_fixed && b_fixed) {
      EXPECT_EQ(network.spring_direction[s], BondDirection::kRight);
      const double stretch = 1.0 - network.rest_length[s];
      expected += 0.5 * network.stiffness[s] * stretch * stretch;
    }
  }
  EXPECT_NEAR(FixedSpringEnergy(network), expected, 1e-14 * expected);
}

TEST(CompensatedSum, RecoversWhatNaiveSummationLoses) {
  // 1 + 1e-16 added 1e6 times: naive double summation returns exactly 1.
  CompensatedSum sum;
  double naive = 1.0;
  sum.Add(1.0);
  for (int i = 0; i < 1000000; ++i) {
    sum.Add(1e-16);
    naive += 1e-16;
  }
  EXPECT_EQ(naive, 1.0);
  EXPECT_NEAR(sum.Result(), 1.0 + 1e-10, 1e-16);
}

TEST(FusedEnergy, AgreesWithTheReferenceEvaluationToRounding) {
  for (const double c : {0.0, 0.3}) {
    for (const int threads : {1, 2, 3}) {
      for (const double gravity : {0.0, 0.05}) {
        const Network network = WithGravity(SmallNetwork(c, 21), gravity);
        const std::vector<double> u = RandomDisplacement(network, 0.4, 8);
        std::vector<double> gradient;
        const double energy = NetworkEnergy(network, u, &gradient);
        const FusedEnergy fused(network, threads);
        std::vector<double> x(fused.num_parameters()), fused_gradient(x.size());
        fused.ToParameters(u, x.data());
        const double fused_energy =
            fused.Evaluate(x.data(), fused_gradient.data()).Result();
        EXPECT_NEAR(fused_energy, energy, 1e-12 * energy);
        std::vector<double> mapped;
        fused.FromParameters(fused_gradient.data(), &mapped);
        double scale = 0.0;
        for (double g : gradient) scale = std::max(scale, std::fabs(g));
        for (size_t i = 0; i < gradient.size(); ++i) {
          EXPECT_NEAR(mapped[i], gradient[i], 1e-12 * scale)
              << "c " << c << " threads " << threads << " gravity " << gravity
              << " coordinate " << i;
        }
        // Without the gradient, the same energy.
        EXPECT_EQ(fused.Evaluate(x.data(), nullptr).Result(), fused_energy);
        std::vector<double> round_trip;
        fused.FromParameters(x.data(), &round_trip);
        EXPECT_EQ(round_trip, u);
      }
    }
  }
}

TEST(FusedEnergy, GravityAddsTheWeightByDefinitionOnEveryThreadCount) {
  // 16 x 12 so that three threads get node ranges of their own.
  const Network plain = MakeNetwork(16, 12, 0.2, 53);
  const Network weighted = WithGravity(plain, 0.02);
  const std::vector<double> u = RandomDisplacement(plain, 0.3, 59);
  const long double weight = WeightByDefinition(weighted, u);
  for (const int threads : {1, 2, 3}) {
    const FusedEnergy fused_plain(plain, threads);
    const FusedEnergy fused(weighted, threads);
    std::vector<double> x(fused.num_parameters());
    std::vector<double> g_plain(x.size()), g(x.size());
    fused.ToParameters(u, x.data());
    const double e_plain =
        fused_plain.Evaluate(x.data(), g_plain.data()).Result();
    const double e = fused.Evaluate(x.data(), g.data()).Result();
    EXPECT_NEAR(e - e_plain, static_cast<double>(weight), 1e-13 * e)
        << threads << " threads";
    for (size_t i = 0; i < x.size(); ++i) {
      // g first, then the springs: a different order of O(1) terms.
      EXPECT_NEAR(g[i], g_plain[i] + (i % 2 == 1 ? 0.02 : 0.0), 1e-14)
          << threads << " threads, parameter " << i;
    }
  }
}

TEST(FusedEnergy, IsBitwiseDeterministicForAGivenThreadCount) {
  const Network network = SmallNetwork(0.1, 4);
  const std::vector<double> u = RandomDisplacement(network, 0.3, 2);
  const FusedEnergy fused(network, 2);
  std::vector<double> x(fused.num_parameters()), g1(x.size()), g2(x.size());
  fused.ToParameters(u, x.data());
  const double e1 = fused.Evaluate(x.data(), g1.data()).Result();
  const double e2 = fused.Evaluate(x.data(), g2.data()).Result();
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(g1, g2);
}

TEST(SpringProblem, CeresCostPlusReferenceIsTheEnergyAndGradientAgrees) {
  for (const double gravity : {0.0, 0.05}) {
    SCOPED_TRACE(gravity);
    const Network network = WithGravity(SmallNetwork(0.2, 13), gravity);
    std::vector<double> u = RandomDisplacement(network, 0.3, 6);
    SpringProblem spring_problem(network, &u);
    // One residual per spring with a free end, and with gravity one per free
    // node.
    int64_t springs_with_a_free_end = 0;
    for (int64_t s = 0; s < network.num_springs(); ++s) {
      springs_with_a_free_end += !network.node_fixed[network.spring_a[s]] ||
                                 !network.node_fixed[network.spring_b[s]];
    }
    EXPECT_EQ(spring_problem.problem()->NumResidualBlocks(),
              springs_with_a_free_end +
                  (gravity > 0.0 ? network.num_free_nodes() : 0));
    const double reference = spring_problem.ResetReference();
    EXPECT_NEAR(reference, NetworkEnergy(network, u, nullptr),
                1e-13 * reference);
    // Move away from the reference, then compare E and dE/du with gelnet's.
    for (size_t i = 0; i < u.size(); ++i) {
      if (!network.node_fixed[i / 2]) u[i] += 0.01 * std::cos(1.0 * i);
    }
    double cost = 0.0;
    std::vector<double> ceres_gradient;
    ceres::Problem::EvaluateOptions options;
    ASSERT_TRUE(spring_problem.problem()->Evaluate(options, &cost, nullptr,
                                                   &ceres_gradient, nullptr));
    std::vector<double> gradient;
    const double energy = NetworkEnergy(network, u, &gradient);
    EXPECT_NEAR(cost + reference, energy, 1e-12 * energy);
    // Ceres orders the gradient by parameter block: the free nodes in order.
    size_t k = 0;
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (network.node_fixed[n]) continue;
      EXPECT_NEAR(ceres_gradient[k], gradient[2 * n], 1e-12);
      EXPECT_NEAR(ceres_gradient[k + 1], gradient[2 * n + 1], 1e-12);
      k += 2;
    }
    EXPECT_EQ(k, ceres_gradient.size());
  }
}

TEST(SpringProblem, WeightResidualsFollowTheNodesAcrossReReferences) {
  // Sink every free node by 1.5 M in three steps of M / 2, re-referencing
  // before each: every floor moves with its node, so the cost stays
  // evaluable and cost + reference stays the energy.
  const Network network = WithGravity(SmallNetwork(0.0, 19), 0.2);
  const double margin = SpringProblem::WeightMargin(network);
  EXPECT_EQ(margin, std::max(1.0, 4 * kRowHeight));
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  SpringProblem spring_problem(network, &u);
  ceres::Problem::EvaluateOptions options;
  for (int step = 1; step <= 3; ++step) {
    const double reference = spring_problem.ResetReference();
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (!network.node_fixed[n]) u[2 * n + 1] -= 0.5 * margin;
    }
    double cost = 0.0;
    ASSERT_TRUE(spring_problem.problem()->Evaluate(options, &cost, nullptr,
                                                   nullptr, nullptr))
        << "step " << step;
    const double energy = NetworkEnergy(network, u, nullptr);
    EXPECT_NEAR(cost + reference, energy, 1e-12 * std::fabs(energy))
        << "step " << step;
  }
  // A node M below its floor (without a re-reference) is not evaluable.
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) u[2 * n + 1] -= margin;
  }
  double cost = 0.0;
  EXPECT_FALSE(spring_problem.problem()->Evaluate(options, &cost, nullptr,
                                                  nullptr, nullptr));
}

TEST(WeightCost, HalfSquaredResidualIsTheWeightAboveItsFloor) {
  // g = 0.125, M = 2, u_ref = -0.5, u_y = 0.5: h = 3, r = sqrt(2 g h) =
  // sqrt(0.75), r^2 / 2 = g h = 0.375, dr/du = (0, g / r).
  WeightCost cost;
  std::atomic<bool> floor_reached{false};
  cost.Set(0.125, 2.0, &floor_reached);
  cost.set_reference(-0.5);
  const double u[2] = {7.0, 0.5};
  const double* parameters[1] = {u};
  double residual, jacobian[2];
  double* jacobians[1] = {jacobian};
  ASSERT_TRUE(cost.Evaluate(parameters, &residual, jacobians));
  EXPECT_DOUBLE_EQ(residual, std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(0.5 * residual * residual, 0.375);
  EXPECT_EQ(jacobian[0], 0.0);
  EXPECT_DOUBLE_EQ(jacobian[1], 0.125 / std::sqrt(0.75));
  // The gradient J' r is g.
  EXPECT_DOUBLE_EQ(jacobian[1] * residual, 0.125);
  EXPECT_FALSE(floor_reached.load());
  // At and below the floor (u_y <= u_ref - M = -2.5) it is not evaluable,
  // and says so.
  for (const double below : {-2.5, -2.5000001, -10.0}) {
    const double v[2] = {0.0, below};
    const double* at[1] = {v};
    floor_reached = false;
    EXPECT_FALSE(cost.Evaluate(at, &residual, jacobians)) << below;
    EXPECT_TRUE(floor_reached.load()) << below;
  }
}

TEST(WeightCost, AnalyticJacobianAgreesWithCentralDifferences) {
  std::mt19937_64 engine(61);
  std::uniform_real_distribution<double> uniform(-0.4, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    WeightCost cost;
    cost.Set(0.01 + 0.1 * (uniform(engine) + 0.4), 1.0 + trial % 7, nullptr);
    cost.set_reference(uniform(engine));
    double u[2] = {uniform(engine), uniform(engine)};
    double* blocks[1] = {u};
    // h >= 0.2 and g <= 0.09: the third derivative 3 g^3 / r^5 of r is
    // below 1, so truncation (h^2 / 6 of it) and rounding stay below 1e-10.
    EXPECT_LT(WorstJacobianError(cost, blocks, 1), 1e-8) << "trial " << trial;
  }
}

TEST(GravityLaw, MatchesTheHandComputedValues) {
  // g = 0.25: E at height 3 is 0.75; r at h = 2 is sqrt(2 * 0.25 * 2) = 1,
  // dr/du = g / r = 0.25, and r^2 / 2 = g h = 0.5.
  EXPECT_EQ(WeightEnergy(0.25, 3.0), 0.75);
  EXPECT_EQ(WeightEnergy(0.25, -0.5), -0.125);
  EXPECT_EQ(WeightResidual(0.25, 2.0), 1.0);
  EXPECT_EQ(WeightJacobian(0.25, 1.0), 0.25);
  EXPECT_EQ(WeightResidual(0.25, 8.0), 2.0);
}

// ---------------------------------------------------------------------------
// The spring law.

// A random spring: bond vector of length in [0.5, 2] in any direction, rest
// length and stiffness in [0.5, 2] (so about half of them are compressed).
struct TestSpring {
  double dx, dy, rest_length, stiffness;
};

TestSpring RandomSpring(std::mt19937_64* engine) {
  const double pi = std::acos(-1.0);
  std::uniform_real_distribution<double> range(0.5, 2.0);
  std::uniform_real_distribution<double> angle(-pi, pi);
  const double length = range(*engine), theta = angle(*engine);
  const double rest_length = range(*engine), stiffness = range(*engine);
  return {length * std::cos(theta), length * std::sin(theta), rest_length,
          stiffness};
}

// The law's gradient g = scale d.
void LawGradient(double dx, double dy, double rest_length, double stiffness,
                 double* gx, double* gy) {
  const double length = SpringLength(dx, dy);
  const double stretch = SpringStretch(length, rest_length);
  const double scale =
      LengthGradientScale(SpringTension(stiffness, stretch), length);
  *gx = scale * dx;
  *gy = scale * dy;
}

double LawEnergy(double dx, double dy, double rest_length, double stiffness) {
  return SpringEnergy(stiffness,
                      SpringStretch(SpringLength(dx, dy), rest_length));
}

// Eigenvalues (low, high) of the symmetric block [xx xy; xy yy].
void Eigenvalues(const SpringHessianBlock& k, double* low, double* high) {
  const double mean = 0.5 * (k.xx + k.yy);
  const double radius = std::hypot(0.5 * (k.xx - k.yy), k.xy);
  *low = mean - radius;
  *high = mean + radius;
}

TEST(SpringLaw, ThreeFourFiveTriangleMatchesTheHandComputedValues) {
  // d = (3, 4), l = 5, l0 = 4, k = 2: stretch 1, E = (2/2) 1^2 = 1,
  // T = 2, g = (T / l) d = 0.4 (3, 4) = (1.2, 1.6), r = sqrt2,
  // dr/dd = (sqrt2 / 5) (3, 4).
  const double length = SpringLength(3.0, 4.0);
  const double stretch = SpringStretch(length, 4.0);
  EXPECT_EQ(length, 5.0);
  EXPECT_EQ(stretch, 1.0);
  EXPECT_EQ(SpringEnergy(2.0, stretch), 1.0);
  const double tension = SpringTension(2.0, stretch);
  EXPECT_EQ(tension, 2.0);
  EXPECT_EQ(TwiceSpringEnergy(tension, stretch), 2.0);
  double gx, gy;
  LawGradient(3.0, 4.0, 4.0, 2.0, &gx, &gy);
  EXPECT_DOUBLE_EQ(gx, 1.2);
  EXPECT_DOUBLE_EQ(gy, 1.6);
  SpringGradient(3.0, 4.0, tension, length, &gx, &gy);
  EXPECT_DOUBLE_EQ(gx, 1.2);
  EXPECT_DOUBLE_EQ(gy, 1.6);
  const double sqrt_k = SpringResidualScale(2.0);
  EXPECT_DOUBLE_EQ(SpringResidual(sqrt_k, stretch), std::sqrt(2.0));
  const double jacobian_scale = LengthGradientScale(sqrt_k, length);
  EXPECT_DOUBLE_EQ(jacobian_scale * 3.0, 0.6 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(jacobian_scale * 4.0, 0.8 * std::sqrt(2.0));
  // n = (0.6, 0.8), n n' = [0.36 0.48; 0.48 0.64], c = 1 - 4/5 = 0.2:
  // K = 2 [0.2 I + 0.8 n n'] = [0.976 0.768; 0.768 1.424] in both kinds.
  for (const HessianKind kind : {HessianKind::kFull, HessianKind::kClipped}) {
    const SpringHessianBlock k =
        SpringHessianOf(3.0, 4.0, SpringLength(3.0, 4.0), 4.0, 2.0, kind);
    EXPECT_NEAR(k.xx, 0.976, 1e-15);
    EXPECT_NEAR(k.xy, 0.768, 1e-15);
    EXPECT_NEAR(k.yy, 1.424, 1e-15);
  }
  // Compressed, l0 = 10: c = -1, full K = 2 [-I + 2 n n'] =
  // [-0.56 1.92; 1.92 0.56] (eigenvalues k = 2 along n, k c = -2 across);
  // clipped c = 0: K = 2 n n' = [0.72 0.96; 0.96 1.28] (eigenvalues 2, 0).
  const SpringHessianBlock full = SpringHessianOf(
      3.0, 4.0, SpringLength(3.0, 4.0), 10.0, 2.0, HessianKind::kFull);
  EXPECT_NEAR(full.xx, -0.56, 1e-15);
  EXPECT_NEAR(full.xy, 1.92, 1e-15);
  EXPECT_NEAR(full.yy, 0.56, 1e-15);
  const SpringHessianBlock clipped = SpringHessianOf(
      3.0, 4.0, SpringLength(3.0, 4.0), 10.0, 2.0, HessianKind::kClipped);
  EXPECT_NEAR(clipped.xx, 0.72, 1e-15);
  EXPECT_NEAR(clipped.xy, 0.96, 1e-15);
  EXPECT_NEAR(clipped.yy, 1.28, 1e-15);
}

TEST(SpringLaw, GradientAndHessianAgreeWithCentralDifferences) {
  // Central differences with step h err by h^2 |f'''| / 6 plus eps |f| / h.
  // For l in [0.5, 2], l0 and k in [0.5, 2] (|d| stays above 0.49 under the
  // step), the third derivatives of E are below 3 k l0 / l^2 <= 48 and the
  // fourth below 15 k l0 / l^3 <= 480, so with h = 1e-4 the gradient errs by
  // at most 8 h^2 = 8e-8 and the Hessian by 80 h^2 = 8e-7 (rounding ~1e-11):
  // the tolerance is 100 h^2.
  const double h = 1e-4, tolerance = 100 * h * h;
  std::mt19937_64 engine(2002);
  for (int trial = 0; trial < 500; ++trial) {
    const TestSpring s = RandomSpring(&engine);
    const double d[2] = {s.dx, s.dy};
    double g[2];
    LawGradient(s.dx, s.dy, s.rest_length, s.stiffness, &g[0], &g[1]);
    const SpringHessianBlock k =
        SpringHessianOf(s.dx, s.dy, SpringLength(s.dx, s.dy), s.rest_length,
                        s.stiffness, HessianKind::kFull);
    const double hessian[2][2] = {{k.xx, k.xy}, {k.xy, k.yy}};
    const double sqrt_k = SpringResidualScale(s.stiffness);
    const double length = SpringLength(s.dx, s.dy);
    const double stretch = SpringStretch(length, s.rest_length);
    const double jacobian_scale = LengthGradientScale(sqrt_k, length);
    for (int j = 0; j < 2; ++j) {
      double plus[2] = {d[0], d[1]}, minus[2] = {d[0], d[1]};
      plus[j] += h;
      minus[j] -= h;
      const double energy_difference =
          (LawEnergy(plus[0], plus[1], s.rest_length, s.stiffness) -
           LawEnergy(minus[0], minus[1], s.rest_length, s.stiffness)) /
          (2 * h);
      EXPECT_NEAR(g[j], energy_difference, tolerance) << "trial " << trial;
      double g_plus[2], g_minus[2];
      LawGradient(plus[0], plus[1], s.rest_length, s.stiffness, &g_plus[0],
                  &g_plus[1]);
      LawGradient(minus[0], minus[1], s.rest_length, s.stiffness, &g_minus[0],
                  &g_minus[1]);
      for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(hessian[i][j], (g_plus[i] - g_minus[i]) / (2 * h),
                    tolerance)
            << "trial " << trial << " entry " << i << ", " << j;
      }
      // The Ceres Jacobian is the gradient of the residual (|r'''| is below
      // 3 sqrt(k) / l^2 <= 17: the same tolerance holds).
      const double r_plus = SpringResidual(
          sqrt_k, SpringStretch(SpringLength(plus[0], plus[1]), s.rest_length));
      const double r_minus = SpringResidual(
          sqrt_k,
          SpringStretch(SpringLength(minus[0], minus[1]), s.rest_length));
      EXPECT_NEAR(jacobian_scale * d[j], (r_plus - r_minus) / (2 * h),
                  tolerance)
          << "trial " << trial;
    }
    // E = r^2 / 2 to a few roundings.
    const double r = SpringResidual(sqrt_k, stretch);
    const double energy = LawEnergy(s.dx, s.dy, s.rest_length, s.stiffness);
    EXPECT_NEAR(0.5 * r * r, energy, 1e-15 * energy) << "trial " << trial;
  }
}

TEST(SpringLaw, TwiceTheEnergyFromTheTensionIsExactlyTwiceTheEnergy) {
  // Halving is exact, so the fused loop's T (l - l0), halved, is the same
  // double as (k/2) (l - l0)^2 (away from underflow).
  std::mt19937_64 engine(5);
  for (int trial = 0; trial < 1000; ++trial) {
    const TestSpring s = RandomSpring(&engine);
    const double stretch =
        SpringStretch(SpringLength(s.dx, s.dy), s.rest_length);
    EXPECT_EQ(
        0.5 * TwiceSpringEnergy(SpringTension(s.stiffness, stretch), stretch),
        SpringEnergy(s.stiffness, stretch));
  }
}

TEST(SpringLaw, ZeroLengthGivesZeroGradientAndFiniteHessianNotNaN) {
  const double length = SpringLength(0.0, 0.0);
  const double stretch = SpringStretch(length, 1.5);
  EXPECT_EQ(length, 0.0);
  EXPECT_EQ(stretch, -1.5);
  EXPECT_EQ(SpringEnergy(2.0, stretch), 2.25);
  double gx = 1.0, gy = 1.0;
  LawGradient(0.0, 0.0, 1.5, 2.0, &gx, &gy);
  EXPECT_EQ(gx, 0.0);
  EXPECT_EQ(gy, 0.0);
  SpringGradient(0.0, 0.0, SpringTension(2.0, stretch), length, &gx, &gy);
  EXPECT_EQ(gx, 0.0);
  EXPECT_EQ(gy, 0.0);
  EXPECT_EQ(LengthGradientScale(SpringResidualScale(2.0), 0.0), 0.0);
  for (const HessianKind kind : {HessianKind::kFull, HessianKind::kClipped}) {
    const SpringHessianBlock k =
        SpringHessianOf(0.0, 0.0, SpringLength(0.0, 0.0), 1.5, 2.0, kind);
    EXPECT_EQ(k.xx, 2.0);  // K = k I
    EXPECT_EQ(k.xy, 0.0);
    EXPECT_EQ(k.yy, 2.0);
  }
}

TEST(SpringLaw, ClippedHessianIsSemiDefiniteFullOneIndefiniteWhenCompressed) {
  std::mt19937_64 engine(31);
  int compressed = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const TestSpring s = RandomSpring(&engine);
    const double k = s.stiffness;
    const double length = SpringLength(s.dx, s.dy);
    const double geometric = 1.0 - s.rest_length / length;
    // Eigenvalues k (along d) and k c (across), c = 1 - l0/l, clipped at 0:
    // the entries are of size k, so their rounding moves the eigenvalues by
    // a few eps k.
    double low, high;
    Eigenvalues(SpringHessianOf(s.dx, s.dy, length, s.rest_length, k,
                                HessianKind::kClipped),
                &low, &high);
    EXPECT_GE(low, -1e-15 * k) << "trial " << trial;
    EXPECT_NEAR(low, k * std::max(0.0, geometric), 1e-14 * k);
    EXPECT_NEAR(high, k, 1e-14 * k);
    Eigenvalues(SpringHessianOf(s.dx, s.dy, length, s.rest_length, k,
                                HessianKind::kFull),
                &low, &high);
    EXPECT_NEAR(low, k * geometric, 1e-14 * k) << "trial " << trial;
    EXPECT_NEAR(high, k, 1e-14 * k) << "trial " << trial;
    if (length < s.rest_length) {
      ++compressed;
      EXPECT_LT(low, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GT(compressed, 100);  // the draw covers compressed springs
}

// ---------------------------------------------------------------------------
// Every kernel evaluates the law bit for bit on the same bond vector.

// One spring along (1/2, sqrt3/2) from node 0 (site 4, row 1) to node 1
// (site 8, row 2) of a 4 x 3 lattice.
Network OneSpring(bool a_fixed, bool b_fixed, double rest_length,
                  double stiffness) {
  Network network;
  network.lx = 4;
  network.ly = 3;
  network.node_site = {4, 8};
  network.node_fixed = {a_fixed, b_fixed};
  network.spring_a = {0};
  network.spring_b = {1};
  network.spring_image_shift = {0};
  network.spring_direction = {BondDirection::kUpRight};
  network.rest_length = {rest_length};
  network.stiffness = {stiffness};
  return network;
}

// The dense symmetric matrix of a SpringHessian's upper triangle.
std::vector<std::vector<double>> DenseHessian(const SpringHessian& h) {
  std::vector<std::vector<double>> a(h.size(),
                                     std::vector<double>(h.size(), 0.0));
  for (int64_t j = 0; j < h.size(); ++j) {
    for (int64_t p = h.column_begin()[j]; p < h.column_begin()[j + 1]; ++p) {
      a[h.row_index()[p]][j] = a[j][h.row_index()[p]] = h.values()[p];
    }
  }
  return a;
}

TEST(SpringLaw, CeresCostsEvaluateTheLawBitForBit) {
  std::mt19937_64 engine(41);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  for (int trial = 0; trial < 100; ++trial) {
    const TestSpring s = RandomSpring(&engine);
    const double u_a[2] = {uniform(engine), uniform(engine)};
    const double u_b[2] = {uniform(engine), uniform(engine)};
    // Both costs round d as (D + u_b) - u_a.
    const double dx = s.dx + u_b[0] - u_a[0], dy = s.dy + u_b[1] - u_a[1];
    const double sqrt_k = SpringResidualScale(s.stiffness);
    const double length = SpringLength(dx, dy);
    const double stretch = SpringStretch(length, s.rest_length);
    const double residual = SpringResidual(sqrt_k, stretch);
    const double scale = LengthGradientScale(sqrt_k, length);

    SpringCost cost;
    cost.Set(s.dx, s.dy, s.rest_length, s.stiffness);
    const double* parameters[2] = {u_a, u_b};
    double r, jacobian_a[2], jacobian_b[2];
    double* jacobians[2] = {jacobian_a, jacobian_b};
    ASSERT_TRUE(cost.Evaluate(parameters, &r, jacobians));
    EXPECT_EQ(r, residual);
    EXPECT_EQ(jacobian_b[0], scale * dx);
    EXPECT_EQ(jacobian_b[1], scale * dy);
    EXPECT_EQ(jacobian_a[0], -scale * dx);
    EXPECT_EQ(jacobian_a[1], -scale * dy);

    // The fixed-end cost from D' = D + u_b at free displacement -u_a: the
    // same d.
    FixedEndSpringCost fixed_end;
    fixed_end.Set(s.dx + u_b[0], s.dy + u_b[1], s.rest_length, s.stiffness);
    const double minus_u_a[2] = {-u_a[0], -u_a[1]};
    const double* fixed_parameters[1] = {minus_u_a};
    double* fixed_jacobians[1] = {jacobian_b};
    ASSERT_TRUE(fixed_end.Evaluate(fixed_parameters, &r, fixed_jacobians));
    EXPECT_EQ(r, residual);
    EXPECT_EQ(jacobian_b[0], scale * dx);
    EXPECT_EQ(jacobian_b[1], scale * dy);
  }
}

TEST(SpringLaw, EvaluateSpringIsTheLawBitForBit) {
  std::mt19937_64 engine(43);
  for (int trial = 0; trial < 100; ++trial) {
    const TestSpring s = RandomSpring(&engine);
    double gx, gy, law_gx, law_gy;
    EXPECT_EQ(EvaluateSpring(s.dx, s.dy, s.rest_length, s.stiffness, &gx, &gy),
              LawEnergy(s.dx, s.dy, s.rest_length, s.stiffness));
    const double length = SpringLength(s.dx, s.dy);
    const double stretch = SpringStretch(length, s.rest_length);
    SpringGradient(s.dx, s.dy, SpringTension(s.stiffness, stretch), length,
                   &law_gx, &law_gy);
    EXPECT_EQ(gx, law_gx);
    EXPECT_EQ(gy, law_gy);
    // The fused loop's form scale * d is the same double away from l = 0.
    LawGradient(s.dx, s.dy, s.rest_length, s.stiffness, &law_gx, &law_gy);
    EXPECT_EQ(gx, law_gx);
    EXPECT_EQ(gy, law_gy);
  }
}

TEST(SpringLaw, FusedEnergyAndSpringHessianOfOneSpringAreTheLawBitForBit) {
  std::mt19937_64 engine(47);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  std::uniform_real_distribution<double> range(0.5, 2.0);
  for (int trial = 0; trial < 120; ++trial) {
    // Both ends free (the fused loop), or one end fixed (the fused
    // fixed-end springs, by EvaluateSpring).
    const bool a_fixed = trial % 3 == 1, b_fixed = trial % 3 == 2;
    const double rest_length = range(engine), stiffness = range(engine);
    const Network network = OneSpring(a_fixed, b_fixed, rest_length, stiffness);
    const FusedEnergy fused(network, 1);
    SpringHessian hessian(network);
    std::vector<double> u(4, 0.0);
    for (int i = 0; i < 4; ++i) {
      if (!network.node_fixed[i / 2]) u[i] = uniform(engine);
    }
    std::vector<double> x(fused.num_parameters()), gradient(x.size());
    ASSERT_EQ(x.size(), a_fixed || b_fixed ? 2u : 4u);
    fused.ToParameters(u, x.data());
    const double energy = fused.Evaluate(x.data(), gradient.data()).Result();
    std::vector<double> node_gradient;
    fused.FromParameters(gradient.data(), &node_gradient);

    // The law at d as the fused kernel rounds it: (D + u_b) - u_a with both
    // ends free; with one fixed end, the vector from it: D + u_b, or
    // -D + u_a.
    double dx = 0.5, dy = kRowHeight, sign = 1.0;
    if (a_fixed) {
      dx += u[2];
      dy += u[3];
    } else if (b_fixed) {
      dx = -dx + u[0];
      dy = -dy + u[1];
      sign = -1.0;
    } else {
      dx = dx + u[2] - u[0];
      dy = dy + u[3] - u[1];
    }
    const double length = SpringLength(dx, dy);
    const double stretch = SpringStretch(length, rest_length);
    const double tension = SpringTension(stiffness, stretch);
    if (a_fixed || b_fixed) {
      EXPECT_EQ(energy, SpringEnergy(stiffness, stretch));
    } else {
      EXPECT_EQ(energy, 0.5 * TwiceSpringEnergy(tension, stretch));
    }
    // dE/du_b = g = -dE/du_a, zero on a fixed node; with b fixed, d points
    // from b to a and dE/du_a = g.
    const double scale = LengthGradientScale(tension, length);
    const double g[2] = {scale * dx, scale * dy};
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(node_gradient[i], a_fixed ? 0.0 : -sign * g[i]);
      EXPECT_EQ(node_gradient[2 + i], b_fixed ? 0.0 : g[i]);
    }

    // SpringHessian: K on each free node's block, -K between two free ones.
    // With b fixed it forms D - u_a, the exact negation of -D + u_a, and K
    // is even in d.
    for (const HessianKind kind : {HessianKind::kFull, HessianKind::kClipped}) {
      const SpringHessianBlock k =
          SpringHessianOf(dx, dy, length, rest_length, stiffness, kind);
      const double block[2][2] = {{k.xx, k.xy}, {k.xy, k.yy}};
      hessian.Assemble(x.data(), kind, 0.0);
      const std::vector<std::vector<double>> a = DenseHessian(hessian);
      ASSERT_EQ(a.size(), x.size());
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          EXPECT_EQ(a[i][j], block[i][j]);
          if (a_fixed || b_fixed) continue;
          EXPECT_EQ(a[2 + i][2 + j], block[i][j]);
          EXPECT_EQ(a[i][2 + j], -block[i][j]);
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Periodic in y (network.periodic_y).

// Periodic in y every kernel takes a spring's reference vector D from its
// BondDirection, so the 2 lx seam springs (row ly-1 to row 0, y image shift 1)
// are unit springs like every other, never the (ly-1) sqrt(3)/2 of the
// absolute rows. With each rest length set to the rounded length of its D
// (1 in a row, sqrt(1/4 + kRowHeight^2) = 1 - 2^-53 on a diagonal) the
// unrelaxed network's energy and gradient are exactly 0 in every kernel.
Network PeriodicNetworkAtTheLatticeLengths(double rest_length_override) {
  Network network = MakePeriodicNetwork(6, 4, 0.0, 5);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    double dx, dy;
    ReferenceBondVector(network.spring_direction[s], &dx, &dy);
    network.rest_length[s] = rest_length_override > 0.0 ? rest_length_override
                                                        : SpringLength(dx, dy);
    network.stiffness[s] = 1.0 / network.rest_length[s];
  }
  return network;
}

TEST(NetworkEnergy, PeriodicInYAtTheLatticeLengthsIsExactlyZeroInEveryKernel) {
  const Network network = PeriodicNetworkAtTheLatticeLengths(0.0);
  ASSERT_EQ(network.num_springs(), 72);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  std::vector<double> gradient;
  EXPECT_EQ(NetworkEnergy(network, u, &gradient), 0.0);
  for (const double g : gradient) EXPECT_EQ(g, 0.0);
  for (const int threads : {1, 2}) {
    const FusedEnergy fused(network, threads);
    std::vector<double> x(fused.num_parameters(), 0.0), g(x.size(), 1.0);
    EXPECT_EQ(fused.Evaluate(x.data(), g.data()).Result(), 0.0);
    for (const double value : g) EXPECT_EQ(value, 0.0);
  }
  SpringProblem spring_problem(network, &u);
  EXPECT_EQ(spring_problem.ResetReference(), 0.0);
  double cost = 1.0;
  std::vector<double> ceres_gradient;
  ASSERT_TRUE(spring_problem.problem()->Evaluate(
      ceres::Problem::EvaluateOptions(), &cost, nullptr, &ceres_gradient,
      nullptr));
  EXPECT_EQ(cost, 0.0);
  for (const double value : ceres_gradient) EXPECT_EQ(value, 0.0);
  // The Hessian of every spring is k n n' along its unit D: the seam's
  // blocks are those of any spring of the same direction.
  SpringHessian hessian(network);
  std::vector<double> free_x(2 * network.num_free_nodes(), 0.0);
  hessian.Assemble(free_x.data(), HessianKind::kFull, 0.0);
  const std::vector<std::vector<double>> dense = DenseHessian(hessian);
  // Every free node has six unit neighbours: the trace of its 2 x 2 diagonal
  // block is sum over them of k |n|^2 = 6 (k = 1/l0, l0 = 1 or 1 - 2^-53).
  for (size_t i = 0; i + 1 < dense.size(); i += 2) {
    EXPECT_NEAR(dense[i][i] + dense[i + 1][i + 1], 6.0, 1e-14) << "row " << i;
  }
}

TEST(NetworkEnergy, PeriodicInYWithUnitRestLengthsHasZeroEnergyToRounding) {
  // l0 = 1 everywhere: each of the 2 lx ly diagonal springs (the seam's
  // included) is 1 - 2^-53 long, so E = 2 lx ly (1/2) (2^-53)^2 (about
  // 1e-30), the in-row springs add 0, and |g| ~ 2^-53.
  const Network network = PeriodicNetworkAtTheLatticeLengths(1.0);
  const std::vector<double> u(2 * network.num_nodes(), 0.0);
  std::vector<double> gradient;
  const double stretch = SpringLength(0.5, kRowHeight) - 1.0;
  const double expected = 2 * 6 * 4 * SpringEnergy(1.0, stretch);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(NetworkEnergy(network, u, &gradient), expected, 1e-12 * expected);
  EXPECT_LT(MaxFreeForce(network, gradient), 1e-15);
}

TEST(NetworkEnergy,
     PeriodicInYGradientAgreesWithFiniteDifferencesAcrossTheSeam) {
  for (const double c : {0.0, 0.3}) {
    const Network network = MakePeriodicNetwork(6, 6, c, 19);
    std::vector<double> u = RandomDisplacement(network, 0.3, 29);
    std::vector<double> gradient;
    const double energy = NetworkEnergy(network, u, &gradient);
    // The kernels agree across the seam too.
    const FusedEnergy fused(network, 2);
    std::vector<double> x(fused.num_parameters()), fused_gradient(x.size());
    fused.ToParameters(u, x.data());
    EXPECT_NEAR(fused.Evaluate(x.data(), fused_gradient.data()).Result(),
                energy, 1e-12 * energy);
    std::vector<double> mapped;
    fused.FromParameters(fused_gradient.data(), &mapped);
    int seam_coordinates = 0;
    const double h = 1e-6;
    for (size_t i = 0; i < u.size(); ++i) {
      if (network.node_fixed[i / 2]) {
        EXPECT_EQ(gradient[i], 0.0);
        continue;
      }
      const int row = network.node_site[i / 2] / network.lx;
      seam_coordinates += (row == 0 || row == network.ly - 1) ? 1 : 0;
      const double saved = u[i];
      u[i] = saved + h;
      const double plus = NetworkEnergy(network, u, nullptr);
      u[i] = saved - h;
      const double minus = NetworkEnergy(network, u, nullptr);
      u[i] = saved;
      EXPECT_NEAR(gradient[i], (plus - minus) / (2 * h), 1e-6)
          << "coordinate " << i << " (row " << row << ") at c = " << c;
      EXPECT_NEAR(mapped[i], gradient[i], 1e-12) << "coordinate " << i;
    }
    EXPECT_GT(seam_coordinates, 0);
  }
}

// ---------------------------------------------------------------------------
// 3D (network.dimension 3): the same spring law on the FCC network.

Network SmallFccNetwork(double c, uint64_t seed) {
  return MakeFccNetwork(4, 4, 3, c, seed);
}

// Random displacements of free nodes (3 per node), fixed nodes at zero.
std::vector<double> RandomDisplacement3d(const Network& network, double scale,
                                         unsigned seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  std::vector<double> u(3 * network.num_nodes(), 0.0);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    for (int c = 0; c < 3; ++c) u[3 * n + c] = uniform(engine);
  }
  return u;
}

TEST(NetworkEnergy, ThreeDimensionalEnergyIsTheSumOfTheSpringLaw) {
  // By definition, in long double: every spring's (1/2) k (|D + u_b - u_a|
  // - l0)^2 with D from the reference positions and the image shifts.
  const Network network = SmallFccNetwork(0.2, 5);
  const std::vector<double> u = RandomDisplacement3d(network, 0.3, 9);
  long double expected = 0.0L;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int64_t a = network.spring_a[s], b = network.spring_b[s];
    const long double dx = network.ReferenceX(b) - network.ReferenceX(a) +
                           network.spring_image_shift[s] * network.lx +
                           u[3 * b] - u[3 * a];
    const long double dy = network.ReferenceY(b) - network.ReferenceY(a) +
                           network.ImageShiftY(s) * network.period_y() +
                           u[3 * b + 1] - u[3 * a + 1];
    const long double dz = network.ReferenceZ(b) - network.ReferenceZ(a) +
                           u[3 * b + 2] - u[3 * a + 2];
    const long double stretch =
        std::sqrt(dx * dx + dy * dy + dz * dz) - network.rest_length[s];
    expected += 0.5L * network.stiffness[s] * stretch * stretch;
  }
  const double energy = NetworkEnergy(network, u, nullptr);
  EXPECT_NEAR(energy, static_cast<double>(expected), 1e-12 * energy);
}

TEST(NetworkEnergy, ThreeDimensionalGradientAgreesWithCentralDifferences) {
  for (double c : {0.0, 0.3}) {
    const Network network = SmallFccNetwork(c, 17);
    std::vector<double> u = RandomDisplacement3d(network, 0.3, 23);
    std::vector<double> gradient;
    NetworkEnergy(network, u, &gradient);
    ASSERT_EQ(gradient.size(), u.size());
    const double h = 1e-6;
    for (size_t i = 0; i < u.size(); ++i) {
      if (network.node_fixed[i / 3]) {
        EXPECT_EQ(gradient[i], 0.0);
        continue;
      }
      const double saved = u[i];
      u[i] = saved + h;
      const double plus = NetworkEnergy(network, u, nullptr);
      u[i] = saved - h;
      const double minus = NetworkEnergy(network, u, nullptr);
      u[i] = saved;
      EXPECT_NEAR(gradient[i], (plus - minus) / (2 * h), 1e-6)
          << "coordinate " << i << " at c = " << c;
    }
    double worst = 0.0;
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (network.node_fixed[n]) continue;
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::fabs(gradient[3 * n + k]));
      }
    }
    EXPECT_EQ(MaxFreeForce(network, gradient), worst);
  }
}

TEST(SpringLaw, ThreeDimensionalHessianAgreesWithCentralDifferences) {
  // d^2E/dd^2 of one spring against central differences of the analytic
  // gradient, stretched and compressed, in every FCC direction.
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  for (int trial = 0; trial < 60; ++trial) {
    double d[3];
    ReferenceBondVector(static_cast<BondDirection>(trial % 6), &d[0], &d[1],
                        &d[2]);
    for (double& component : d) component += uniform(engine);
    const double rest_length = 0.5 + 2.0 * (uniform(engine) + 0.3);
    const double stiffness = 1.0 / rest_length;
    const double length = SpringLength(d[0], d[1], d[2]);
    const SpringHessianBlock3d block = SpringHessian3dOf(
        d[0], d[1], d[2], length, rest_length, stiffness, HessianKind::kFull);
    const double analytic[3][3] = {{block.xx, block.xy, block.xz},
                                   {block.xy, block.yy, block.yz},
                                   {block.xz, block.yz, block.zz}};
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      double plus[3], minus[3];
      double shifted[3] = {d[0], d[1], d[2]};
      shifted[j] = d[j] + h;
      EvaluateSpring(shifted[0], shifted[1], shifted[2], rest_length, stiffness,
                     &plus[0], &plus[1], &plus[2]);
      shifted[j] = d[j] - h;
      EvaluateSpring(shifted[0], shifted[1], shifted[2], rest_length, stiffness,
                     &minus[0], &minus[1], &minus[2]);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(analytic[i][j], (plus[i] - minus[i]) / (2 * h), 1e-8)
            << "trial " << trial << " (" << i << ", " << j << ")";
      }
    }
    // The gradient itself against differences of the energy.
    double gradient[3];
    EvaluateSpring(d[0], d[1], d[2], rest_length, stiffness, &gradient[0],
                   &gradient[1], &gradient[2]);
    for (int j = 0; j < 3; ++j) {
      double shifted[3] = {d[0], d[1], d[2]};
      double unused[3];
      shifted[j] = d[j] + h;
      const double plus =
          EvaluateSpring(shifted[0], shifted[1], shifted[2], rest_length,
                         stiffness, &unused[0], &unused[1], &unused[2]);
      shifted[j] = d[j] - h;
      const double minus =
          EvaluateSpring(shifted[0], shifted[1], shifted[2], rest_length,
                         stiffness, &unused[0], &unused[1], &unused[2]);
      EXPECT_NEAR(gradient[j], (plus - minus) / (2 * h), 1e-8);
    }
  }
  // In the plane z = 0 the 3D block is the 2D one, bit for bit.
  const SpringHessianBlock3d flat = SpringHessian3dOf(
      0.7, 0.4, 0.0, SpringLength(0.7, 0.4, 0.0), 1.3, 0.8, HessianKind::kFull);
  const SpringHessianBlock plane = SpringHessianOf(
      0.7, 0.4, SpringLength(0.7, 0.4), 1.3, 0.8, HessianKind::kFull);
  EXPECT_EQ(flat.xx, plane.xx);
  EXPECT_EQ(flat.xy, plane.xy);
  EXPECT_EQ(flat.yy, plane.yy);
  EXPECT_EQ(flat.xz, 0.0);
  EXPECT_EQ(flat.yz, 0.0);
  EXPECT_EQ(flat.zz, 0.8 * (1.0 - 1.3 / SpringLength(0.7, 0.4)));
}

TEST(SpringLaw, ThreeDimensionalZeroLengthSpringHasZeroGradientNotNaN) {
  double gx = 1.0, gy = 1.0, gz = 1.0;
  EXPECT_EQ(EvaluateSpring(0.0, 0.0, 0.0, 1.5, 2.0, &gx, &gy, &gz),
            0.5 * 2.0 * 1.5 * 1.5);
  EXPECT_EQ(gx, 0.0);
  EXPECT_EQ(gy, 0.0);
  EXPECT_EQ(gz, 0.0);
  const SpringHessianBlock3d block =
      SpringHessian3dOf(0.0, 0.0, 0.0, 0.0, 1.5, 2.0, HessianKind::kFull);
  EXPECT_EQ(block.xx, 2.0);
  EXPECT_EQ(block.zz, 2.0);
  EXPECT_EQ(block.xz, 0.0);
}

TEST(SpringCost, ThreeDimensionalJacobiansAgreeWithCentralDifferences) {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  for (int trial = 0; trial < 120; ++trial) {
    double d[3];
    ReferenceBondVector(static_cast<BondDirection>(trial % 6), &d[0], &d[1],
                        &d[2]);
    const double rest_length = 0.4 + 2.0 * (uniform(engine) + 0.3);
    const double stiffness = 1.0 / rest_length;
    SpringCost3d cost;
    cost.Set(d[0], d[1], d[2], rest_length, stiffness);
    double u_a[3] = {uniform(engine), uniform(engine), uniform(engine)};
    double u_b[3] = {uniform(engine), uniform(engine), uniform(engine)};
    double* blocks[2] = {u_a, u_b};
    EXPECT_LT(WorstJacobianError<3>(cost, blocks, 2), 1e-8) << trial;
    // (1/2) r^2 is the spring's energy.
    const double* parameters[2] = {u_a, u_b};
    double residual;
    cost.Evaluate(parameters, &residual, nullptr);
    double g[3];
    const double energy = EvaluateSpring(
        d[0] + u_b[0] - u_a[0], d[1] + u_b[1] - u_a[1], d[2] + u_b[2] - u_a[2],
        rest_length, stiffness, &g[0], &g[1], &g[2]);
    EXPECT_NEAR(0.5 * residual * residual, energy, 1e-14 * (1.0 + energy));
    FixedEndSpringCost3d fixed_end;
    fixed_end.Set(d[0], d[1], d[2], rest_length, stiffness);
    double* one_block[1] = {u_b};
    EXPECT_LT(WorstJacobianError<3>(fixed_end, one_block, 1), 1e-8) << trial;
  }
}

TEST(FusedEnergy, ThreeDimensionalAgreesWithNetworkEnergyToRounding) {
  // The fused loop against NetworkEnergy's 3D evaluation: the same spring
  // law, summed in another order (blocks, threads, fixed-end springs
  // apart) and with d rounded as (D + u_b) - u_a rather than D + (u_b -
  // u_a): the energies agree to a few roundings of their sum, the gradients
  // to a few roundings of the largest component. 8 x 6 x 5 so that three
  // threads get node ranges of their own and overlap buffers.
  for (const double c : {0.0, 0.3}) {
    const Network network = MakeFccNetwork(8, 6, 5, c, 31);
    const std::vector<double> u = RandomDisplacement3d(network, 0.3, 37);
    std::vector<double> gradient;
    const double energy = NetworkEnergy(network, u, &gradient);
    for (const int threads : {1, 2, 3}) {
      const FusedEnergy fused(network, threads);
      EXPECT_EQ(fused.dimension(), 3);
      ASSERT_EQ(fused.num_parameters(), 3 * network.num_free_nodes());
      std::vector<double> x(fused.num_parameters()), fused_gradient(x.size());
      fused.ToParameters(u, x.data());
      const double fused_energy =
          fused.Evaluate(x.data(), fused_gradient.data()).Result();
      EXPECT_NEAR(fused_energy, energy, 1e-12 * energy)
          << "c " << c << " threads " << threads;
      std::vector<double> mapped;
      fused.FromParameters(fused_gradient.data(), &mapped);
      ASSERT_EQ(mapped.size(), gradient.size());
      double scale = 0.0;
      for (double g : gradient) scale = std::max(scale, std::fabs(g));
      for (size_t i = 0; i < gradient.size(); ++i) {
        EXPECT_NEAR(mapped[i], gradient[i], 1e-12 * scale)
            << "c " << c << " threads " << threads << " coordinate " << i;
      }
      EXPECT_EQ(fused.Evaluate(x.data(), nullptr).Result(), fused_energy);
      std::vector<double> round_trip;
      fused.FromParameters(x.data(), &round_trip);
      EXPECT_EQ(round_trip, u);
    }
  }
}

TEST(FusedEnergy, ThreeDimensionalGradientAgreesWithCentralDifferences) {
  // Central differences of the fused energy itself: error h^2 |E'''| / 6 +
  // eps E / h, about 1e-12 + 1e-10 for h = 1e-6 and E of order 10.
  const Network network = SmallFccNetwork(0.3, 41);
  const std::vector<double> u = RandomDisplacement3d(network, 0.3, 43);
  const FusedEnergy fused(network, 2);
  std::vector<double> x(fused.num_parameters()), gradient(x.size());
  fused.ToParameters(u, x.data());
  fused.Evaluate(x.data(), gradient.data());
  const double h = 1e-6;
  double worst = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double saved = x[i];
    x[i] = saved + h;
    const double plus = fused.Evaluate(x.data(), nullptr).Result();
    x[i] = saved - h;
    const double minus = fused.Evaluate(x.data(), nullptr).Result();
    x[i] = saved;
    EXPECT_NEAR(gradient[i], (plus - minus) / (2 * h), 1e-6)
        << "parameter " << i;
    worst = std::max(worst, std::fabs(gradient[i]));
  }
  EXPECT_GT(worst, 0.1);  // a gradient that is there to check
}

}  // namespace
}  // namespace gelnet
