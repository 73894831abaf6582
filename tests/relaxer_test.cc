// Tests of Relax(): one body per behaviour, run over every minimiser.
#include "relax/relaxer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "Eigen/Eigenvalues"
#include "glog/logging.h"
#include "gtest/gtest.h"
#include "network/network.h"
#include "network/rigidity.h"
#include "relax/convergence.h"
#include "relax/kernels/energy.h"
#include "relax/kernels/fused_energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/kernels/thread_pool.h"
#include "relax/minimizers/more_thuente.h"
#include "relax/minimizers/paper_lbfgs_passes.h"
#include "relax/minimizers/registry.h"
#include "test_networks.h"

namespace gelnet {
namespace {

// The energy and max free force at displacements u, computed here from the
// nodes' absolute positions and the springs' periodic image shifts in long
// double, independently of the relax layer's kernels (which start from
// reference bond vectors): E = sum_s (k_s / 2) (|d_s| - l0_s)^2
// + g sum_{free n} y_n, d_s = r_b + u_b - r_a - u_a + (shift_s lx,
// shift_y_s ly sqrt(3)/2), dE/du_b = -dE/du_a = k_s (1 - l0_s / |d_s|) d_s
// plus g on every free y.
struct IndependentState {
  long double energy = 0.0L;
  // g sum_{free n} y_n.
  long double gravity_energy = 0.0L;
  double max_force = 0.0;
};

IndependentState EvaluateIndependently(
    const Network& network, const std::vector<double>& u,
    std::vector<double>* gradient_out = nullptr) {
  IndependentState state;
  std::vector<long double> gradient(2 * network.num_nodes(), 0.0L);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    const long double dx =
        static_cast<long double>(network.ReferenceX(b)) + u[2 * b] -
        network.ReferenceX(a) - u[2 * a] +
        static_cast<long double>(network.spring_image_shift[s]) * network.lx;
    const long double dy = static_cast<long double>(network.ReferenceY(b)) +
                           u[2 * b + 1] - network.ReferenceY(a) - u[2 * a + 1] +
                           static_cast<long double>(network.ImageShiftY(s)) *
                               network.ly *
                               static_cast<long double>(kRowHeight);
    const long double length = std::sqrt(dx * dx + dy * dy);
    const long double k = network.stiffness[s];
    const long double stretch = length - network.rest_length[s];
    state.energy += 0.5L * k * stretch * stretch;
    const long double scale = length > 0.0L ? k * stretch / length : 0.0L;
    gradient[2 * b] += scale * dx;
    gradient[2 * b + 1] += scale * dy;
    gradient[2 * a] -= scale * dx;
    gradient[2 * a + 1] -= scale * dy;
  }
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    const long double y =
        static_cast<long double>(network.ReferenceY(n)) + u[2 * n + 1];
    state.gravity_energy += network.gravity * y;
    gradient[2 * n + 1] += network.gravity;
  }
  state.energy += state.gravity_energy;
  if (gradient_out != nullptr) {
    gradient_out->assign(gradient.size(), 0.0);
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (network.node_fixed[n]) continue;
      (*gradient_out)[2 * n] = static_cast<double>(gradient[2 * n]);
      (*gradient_out)[2 * n + 1] = static_cast<double>(gradient[2 * n + 1]);
    }
  }
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    state.max_force = std::max(
        {state.max_force, static_cast<double>(std::fabs(gradient[2 * n])),
         static_cast<double>(std::fabs(gradient[2 * n + 1]))});
  }
  return state;
}

// Every rest length and stiffness 1: the reference lattice is stress-free.
Network UnfrustratedNetwork(int lx, int ly, double gravity) {
  Network network = MakeNetwork(lx, ly, 0.0, 5);
  for (double& l0 : network.rest_length) l0 = 1.0;
  for (double& k : network.stiffness) k = 1.0;
  network.gravity = gravity;
  return network;
}

// The mean relaxed height of the nodes of row `row`.
double MeanRowHeight(const Network& network, const std::vector<double>& u,
                     int row) {
  double sum = 0.0;
  int count = 0;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.lattice().Row(network.node_site[n]) != row) continue;
    sum += network.ReferenceY(n) + u[2 * n + 1];
    ++count;
  }
  return sum / count;
}

class RelaxEveryMinimizer : public ::testing::TestWithParam<std::string> {
 protected:
  RelaxOptions Options() const {
    RelaxOptions options;
    EXPECT_TRUE(StringToMinimizerType(GetParam(), &options.minimizer));
    options.display.quiet = true;
    options.threads = 2;
    return options;
  }
};

TEST_P(RelaxEveryMinimizer, SmallFrustratedNetworkConvergesBelowTolerance) {
  const Network network = MakeNetwork(12, 10, 0.0, 42);
  RelaxOptions options = Options();
  // At this size function-value noise stops line searches near 2e-8 (see
  // docs/minimizers.md, "Precision and stalls"); 1e-7 is comfortably above that
  // floor.
  options.force_tolerance = 1e-7;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_EQ(summary.termination, Termination::kForceTolerance);
  EXPECT_LT(summary.max_force, 1e-7);
  EXPECT_LT(summary.energy, summary.initial_energy);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_GE(summary.evaluations, summary.iterations);
  // The recorded numbers describe the returned displacements, by an
  // evaluation independent of the relax layer's kernels. The two sums
  // differ in order and precision: E ~ 50 is held to 1e-12 relative, and
  // the force, a difference of O(1) terms, to 1e-12 absolute.
  const IndependentState start =
      EvaluateIndependently(network, std::vector<double>(u.size(), 0.0));
  const IndependentState end = EvaluateIndependently(network, u);
  EXPECT_NEAR(summary.initial_energy, static_cast<double>(start.energy),
              1e-12 * summary.initial_energy);
  EXPECT_NEAR(summary.energy, static_cast<double>(end.energy),
              1e-12 * summary.energy);
  EXPECT_NEAR(summary.max_force, end.max_force, 1e-12);
  EXPECT_LT(end.max_force, 1e-7);
}

TEST_P(RelaxEveryMinimizer, NetworkWithVacanciesAndDanglingPartsConverges) {
  // Dangling chains make near-zero-stiffness modes: steepest descent needs
  // about 2e5 iterations for 1e-5 here, so the tolerance is modest.
  const Network network = MakeNetwork(10, 8, 0.3, 8);
  ASSERT_GT(network.vacancies, 0);
  RelaxOptions options = Options();
  options.force_tolerance = 1e-5;
  options.max_iterations = 1000000;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_LT(summary.energy, summary.initial_energy);
}

TEST_P(RelaxEveryMinimizer, PeriodicBulkWithVacanciesConvergesBelowTolerance) {
  // Periodic in y: no substrate, node 0 pinned, the seam's springs relaxed
  // like the rest; checked by the independent evaluation, which forms the
  // seam's bond vectors from absolute rows and the y image shift.
  const Network network = MakePeriodicNetwork(12, 8, 0.3, 1);
  ASSERT_GT(network.vacancies, 0);
  ASSERT_EQ(network.num_free_nodes(), network.num_nodes() - 1);
  RelaxOptions options = Options();
  options.force_tolerance = 1e-5;
  options.max_iterations = 1000000;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_EQ(summary.termination, Termination::kForceTolerance);
  EXPECT_LT(summary.energy, summary.initial_energy);
  EXPECT_EQ(u[0], 0.0);  // the pinned node
  EXPECT_EQ(u[1], 0.0);
  const IndependentState end = EvaluateIndependently(network, u);
  EXPECT_NEAR(summary.energy, static_cast<double>(end.energy),
              1e-12 * summary.energy);
  EXPECT_LT(end.max_force, 1e-5);
}

TEST_P(RelaxEveryMinimizer, UnfrustratedNetworkReturnsToZeroEnergy) {
  // Every rest length 1: the reference lattice is the unique minimum (E = 0)
  // for a substrate-bound triangular network; start from a perturbation.
  Network network = MakeNetwork(10, 8, 0.0, 5);
  for (double& l0 : network.rest_length) l0 = 1.0;
  for (double& k : network.stiffness) k = 1.0;
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> uniform(-0.1, 0.1);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    u[2 * n] = uniform(engine);
    u[2 * n + 1] = uniform(engine);
  }
  RelaxOptions options = Options();
  options.force_tolerance = 1e-9;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_GT(summary.initial_energy, 1e-3);
  // Near the minimum g = H u and E = u'Hu / 2 <= |g|^2 / (2 lambda_min). With
  // 144 free coordinates |g|_2 < 1.2e-8, and the softest mode of this 10 x 8
  // plate bound to the substrate has lambda_min = 0.022 (eigenvalues of the
  // docs/model.md, "Lattice" stiffness matrix, computed with NumPy), so E
  // < 3.3e-15 and |u| < 5.5e-7; a wrong minimum would leave E = O(1e-3).
  EXPECT_LT(summary.energy, 1e-14);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    EXPECT_NEAR(u[2 * n], 0.0, 1e-6);
    EXPECT_NEAR(u[2 * n + 1], 0.0, 1e-6);
  }
}

TEST_P(RelaxEveryMinimizer, IterationCapIsReportedAsNotConverged) {
  const Network network = MakeNetwork(16, 12, 0.0, 1);
  RelaxOptions options = Options();
  options.max_iterations = 5;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.termination, Termination::kMaxIterations)
      << summary.BriefReport();
  EXPECT_EQ(summary.iterations, 5);
  EXPECT_GT(summary.max_force, options.force_tolerance);
}

TEST_P(RelaxEveryMinimizer, ObserverStopsTheRunAsInterruptedWithTheStateSoFar) {
  // The observer asks to stop at the first iteration it sees past 5: every
  // minimiser ends there (a Ceres-based one from its iteration callback),
  // reports kInterrupted, and returns a finite state of lower energy. The
  // observer is not called again once it has asked.
  const Network network = MakeNetwork(16, 12, 0.2, 3);
  RelaxOptions options = Options();
  int64_t asked_at = -1;
  int calls_after = 0;
  std::vector<TracePoint> seen;
  const IterationObserver observer = [&](const TracePoint& point) {
    if (asked_at >= 0) ++calls_after;
    seen.push_back(point);
    if (point.iteration > 5) {
      asked_at = point.iteration;
      return true;
    }
    return false;
  };
  std::vector<double> u;
  const RelaxSummary summary =
      Relax(network, options, &u, nullptr, nullptr, nullptr, observer);
  ASSERT_GE(asked_at, 6) << summary.BriefReport();
  EXPECT_EQ(calls_after, 0);
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.termination, Termination::kInterrupted)
      << summary.BriefReport();
  EXPECT_STREQ(TerminationToString(summary.termination), "interrupted");
  EXPECT_NE(summary.termination_message.find("stopped on request"),
            std::string::npos);
  // It stopped where it was asked (preconditioned_lbfgs and gradient_flow
  // report the same iteration; a trust-region step may end the iteration
  // it was in).
  EXPECT_LE(summary.iterations, asked_at + 1) << summary.BriefReport();
  EXPECT_LT(summary.energy, summary.initial_energy);
  for (const double value : u) ASSERT_TRUE(std::isfinite(value));
  // The observer saw what the trace records: totals, increasing iterations.
  for (size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].iteration, seen[i - 1].iteration);
    EXPECT_GE(seen[i].seconds, seen[i - 1].seconds);
  }
  // Without the observer the same run goes on past that iteration: the
  // stop was the observer's.
  options.max_iterations = static_cast<int>(asked_at) + 20;
  std::vector<double> longer;
  const RelaxSummary unobserved = Relax(network, options, &longer);
  EXPECT_NE(unobserved.termination, Termination::kInterrupted);
  EXPECT_GT(unobserved.iterations, summary.iterations)
      << unobserved.BriefReport();
}

TEST(Relax, ObserverThatNeverAsksChangesNothing) {
  const Network network = MakeNetwork(12, 10, 0.0, 42);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.display.quiet = true;
  options.threads = 1;
  std::vector<double> plain, observed;
  const RelaxSummary a = Relax(network, options, &plain);
  int calls = 0;
  const RelaxSummary b = Relax(network, options, &observed, nullptr, nullptr,
                               nullptr, [&calls](const TracePoint&) {
                                 ++calls;
                                 return false;
                               });
  // At least one call per iteration (a new segment observes its first
  // iteration again).
  EXPECT_GE(calls, b.iterations + 1);
  EXPECT_EQ(plain, observed);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.termination, b.termination);
}

TEST_P(RelaxEveryMinimizer, UnreachableToleranceIsAStallNotConvergence) {
  // 1e-300 is far below what double precision can resolve: the minimiser must
  // end without claiming convergence, and say why.
  const Network network = MakeNetwork(6, 4, 0.0, 2);
  RelaxOptions options = Options();
  options.force_tolerance = 1e-300;
  options.max_iterations = 20000;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_FALSE(summary.converged);
  if (GetParam() == "fire") {
    // FIRE's only stall detector is fire_n_negative_max consecutive uphill
    // steps, which round-off at a force of 1e-15 does not produce: it runs
    // into the iteration cap, and must say so.
    EXPECT_EQ(summary.termination, Termination::kMaxIterations)
        << summary.BriefReport();
  } else {
    // Exactly a stall: neither convergence nor one of the limits.
    EXPECT_EQ(summary.termination, Termination::kStalled)
        << summary.BriefReport();
    EXPECT_LT(summary.iterations, options.max_iterations);
  }
  EXPECT_FALSE(summary.termination_message.empty());
}

TEST_P(RelaxEveryMinimizer, WallClockCapIsReportedAsSuch) {
  // 1e-4 s is less than the first few iterations take on 48 x 36: the run
  // must say it hit the time limit, not the (unreached) iteration cap.
  const Network network = MakeNetwork(48, 36, 0.0, 3);
  RelaxOptions options = Options();
  options.max_wall_seconds = 1e-4;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.termination, Termination::kMaxWallSeconds)
      << summary.BriefReport();
  EXPECT_LT(summary.iterations, options.max_iterations);
}

TEST_P(RelaxEveryMinimizer, FunctionToleranceActsOnTheTotalEnergy) {
  // With function_tolerance f the run ends at the first iteration whose
  // energy change is at most f |E| of the TOTAL energy. Ceres' own test
  // compares with its re-referenced cost (only the decrease since the
  // last restart), which ended runs at arbitrary points. Checked on the
  // every-iteration trace: the last step is below f |E|, no earlier one is.
  const Network network = MakeNetwork(16, 12, 0.0, 4);
  RelaxOptions options = Options();
  options.threads = 1;
  options.function_tolerance = 1e-6;
  options.display.trace_every_iteration = true;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_EQ(summary.termination, Termination::kFunctionTolerance)
      << summary.BriefReport();
  EXPECT_FALSE(summary.converged);
  // The trust region reports a rejected step with its candidate's energy
  // and then stays where it was: its steps are the trace's new lows. Every
  // other minimiser's steps are all its iterations.
  std::vector<TracePoint> trace;
  for (const TracePoint& point : summary.trace) {
    if (GetParam() == "trust_region" && !trace.empty() &&
        !(point.energy < trace.back().energy)) {
      continue;
    }
    trace.push_back(point);
  }
  ASSERT_GE(trace.size(), 2u);
  EXPECT_EQ(summary.trace.back().iteration, summary.iterations);
  const auto relative_change = [&](size_t i) {
    return std::fabs(trace[i].energy - trace[i - 1].energy) /
           std::fabs(trace[i].energy);
  };
  EXPECT_LE(relative_change(trace.size() - 1), options.function_tolerance);
  for (size_t i = 1; i + 1 < trace.size(); ++i) {
    EXPECT_GT(relative_change(i), options.function_tolerance)
        << "iteration " << trace[i].iteration;
  }
}

TEST_P(RelaxEveryMinimizer, ResumedFromACheckpointMeetsTheSameCriterion) {
  RelaxOptions options = Options();
  if (!MinimizerSupportsCheckpoints(options.minimizer)) {
    // No checkpoints: asking for them changes nothing and writes none.
    options.checkpoint_seconds = 1e-9;
    int written = 0;
    std::vector<double> u;
    const RelaxSummary summary =
        Relax(MakeNetwork(8, 6, 0.0, 3), options, &u, nullptr, nullptr,
              [&written](const RelaxCheckpoint&) { ++written; });
    EXPECT_EQ(written, 0);
    EXPECT_EQ(summary.checkpoints, 0);
    return;
  }
  // A checkpoint at every iteration (checkpoint_seconds far below one
  // iteration's time); resume from the one taken at a third of the run.
  const Network network = MakeNetwork(12, 10, 0.0, 42);
  options.force_tolerance = 1e-7;
  options.checkpoint_seconds = 1e-9;
  std::vector<RelaxCheckpoint> checkpoints;
  std::vector<double> u_full;
  const RelaxSummary full =
      Relax(network, options, &u_full, nullptr, nullptr,
            [&](const RelaxCheckpoint& c) { checkpoints.push_back(c); });
  ASSERT_TRUE(full.converged) << full.BriefReport();
  ASSERT_GT(checkpoints.size(), 3u);
  EXPECT_EQ(full.checkpoints, static_cast<int>(checkpoints.size()));
  const RelaxCheckpoint& middle = checkpoints[checkpoints.size() / 3];
  EXPECT_EQ(middle.minimizer, options.minimizer);
  EXPECT_EQ(middle.initial_energy, full.initial_energy);
  EXPECT_GT(middle.iterations, 0);
  EXPECT_LT(middle.iterations, full.iterations);
  ASSERT_FALSE(middle.trace.empty());
  EXPECT_EQ(middle.trace.back().iteration, middle.iterations);
  // The checkpoint's displacements are where the run was: their energy is
  // the trace's energy at that iteration.
  EXPECT_NEAR(NetworkEnergy(network, middle.displacement, nullptr),
              middle.trace.back().energy, 1e-9 * full.initial_energy);
  // Each checkpoint counts the evaluations made up to it, those of the
  // segment it interrupts included: the last one, taken at the iteration
  // that met the criterion, holds all of the run's.
  for (size_t i = 1; i < checkpoints.size(); ++i) {
    ASSERT_GE(checkpoints[i].evaluations, checkpoints[i - 1].evaluations)
        << "checkpoint " << i;
    ASSERT_GE(checkpoints[i].evaluations, checkpoints[i].iterations)
        << "checkpoint " << i;
  }
  EXPECT_EQ(checkpoints.back().iterations, full.iterations);
  EXPECT_EQ(checkpoints.back().evaluations, full.evaluations);

  options.checkpoint_seconds = 0.0;
  std::vector<double> u_resumed(u_full.size(), 0.0);
  const RelaxSummary resumed =
      Relax(network, options, &u_resumed, nullptr, &middle);
  EXPECT_TRUE(resumed.converged) << resumed.BriefReport();
  EXPECT_LT(EvaluateIndependently(network, u_resumed).max_force, 1e-7);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_EQ(resumed.resumed_at_iteration, middle.iterations);
  EXPECT_GT(resumed.iterations, middle.iterations);
  EXPECT_GT(resumed.evaluations, middle.evaluations);
  EXPECT_EQ(resumed.initial_energy, full.initial_energy);
  EXPECT_GE(resumed.wall_seconds, middle.wall_seconds);
  EXPECT_EQ(resumed.trace.front().iteration, 0);
  EXPECT_EQ(resumed.trace.back().iteration, resumed.iterations);
}

TEST_P(RelaxEveryMinimizer, RefusesACheckpointOfAnotherMinimizerOrSize) {
  const Network network = MakeNetwork(8, 6, 0.0, 3);
  RelaxOptions options = Options();
  RelaxCheckpoint checkpoint;
  checkpoint.minimizer = options.minimizer;
  checkpoint.displacement.assign(2 * network.num_nodes() + 2, 0.0);
  std::vector<double> u;
  EXPECT_THROW(Relax(network, options, &u, nullptr, &checkpoint),
               std::invalid_argument);
  checkpoint.displacement.assign(2 * network.num_nodes(), 0.0);
  checkpoint.minimizer = options.minimizer == MinimizerType::kFire
                             ? MinimizerType::kNewton
                             : MinimizerType::kFire;
  EXPECT_THROW(Relax(network, options, &u, nullptr, &checkpoint),
               std::invalid_argument);
}

// One free node (site (0, 1) of a 4 x 2 lattice) hanging from the fixed
// node (0, 0) by one spring of rest length l0 and stiffness k = 1/l0.
Network HangingNode(double rest_length, double gravity) {
  Network network;
  network.lx = 4;
  network.ly = 2;
  network.gravity = gravity;
  network.node_site = {0, 4};
  network.node_fixed = {1, 0};
  network.spring_a = {0};
  network.spring_b = {1};
  network.spring_image_shift = {0};
  network.spring_direction = {BondDirection::kUpRight};
  network.rest_length = {rest_length};
  network.stiffness = {1.0 / rest_length};
  return network;
}

TEST_P(RelaxEveryMinimizer, NodeHangingFromOneSpringStretchesByItsWeight) {
  // In equilibrium the node hangs straight below the fixed end with
  // k (l - l0) = g, i.e. l = l0 + g l0 (k = 1/l0), so E = (k/2) (g l0)^2
  // + g y with y = -l: E = -g l0 - g^2 l0 / 2, its weight part -g l0 (1 + g).
  const double l0 = 1.25, g = 0.1;
  const Network network = HangingNode(l0, g);
  // Start 1.6 straight below the fixed end (stretched beyond l): the spring
  // stays vertical (the x forces are exactly 0) and the node rises to l.
  std::vector<double> u = {0.0, 0.0, -0.5, -1.6 - kRowHeight};
  RelaxOptions options = Options();
  options.force_tolerance = 1e-8;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  // Relative to the fixed end at (0, 0). A residual force f leaves the
  // length within f / k = 1.25 f.
  const double x = 0.5 + u[2], y = kRowHeight + u[3];
  EXPECT_EQ(x, 0.0);
  EXPECT_NEAR(-y, l0 + g * l0, 2 * options.force_tolerance);
  EXPECT_NEAR(summary.energy, -g * l0 - 0.5 * g * g * l0, 1e-12);
  EXPECT_NEAR(summary.gravity_energy, -g * l0 * (1.0 + g),
              0.2 * options.force_tolerance);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
}

TEST(Relax, ResidualMinimizersFollowANodeBelowItsWeightFloor) {
  // lbfgs and trust_region hold the weight as residuals whose floors hang
  // M = 1 (the height of this 2-row lattice) below the nodes at each
  // segment's start. Started 0.01 below the fixed end (compressed), the node
  // must sink 1.365 to l = l0 (1 + g): past its first floor. The segment
  // that meets the floor must not be lost (Ceres discards a failed
  // segment's iterates) and the next must start from where it ended, with
  // the floor hung lower, without counting as a restart.
  const double l0 = 1.25, g = 0.1;
  const Network network = HangingNode(l0, g);
  for (const MinimizerType minimizer :
       {MinimizerType::kLbfgs, MinimizerType::kTrustRegion}) {
    SCOPED_TRACE(MinimizerTypeToString(minimizer));
    std::vector<double> u = {0.0, 0.0, -0.5, -0.01 - kRowHeight};
    RelaxOptions options;
    options.minimizer = minimizer;
    options.display.quiet = true;
    options.force_tolerance = 1e-8;
    options.max_restarts = 0;
    const RelaxSummary summary = Relax(network, options, &u);
    ASSERT_TRUE(summary.converged) << summary.BriefReport();
    EXPECT_EQ(summary.restarts, 0);
    const double y = kRowHeight + u[3];
    EXPECT_LT(y + 0.01, -1.0);  // sank by more than M
    EXPECT_NEAR(-y, l0 + g * l0, 2e-8);
    EXPECT_EQ(0.5 + u[2], 0.0);
  }
}

TEST_P(RelaxEveryMinimizer, WithGravityReachesThePlainLbfgsMinimum) {
  // An unfrustrated plate under its weight has one minimum near the
  // reference (the sagged plate, about 0.19 down at the top), so every
  // minimiser must reach the minimum Ceres' L-BFGS on the residual problem
  // reaches. Both stop at max force < 1e-8 (near the weight terms'
  // rounding floor for steepest descent here): with |grad E|_2 below
  // sqrt(140) 1e-8, the energies then differ by less than
  // |grad E|^2 / lambda_min = 7e-13 and the displacements by less than
  // |grad E| / lambda_min = 5e-6 (lambda_min = 0.022, see
  // UnfrustratedNetworkReturnsToZeroEnergy).
  const Network network = UnfrustratedNetwork(10, 8, 0.01);
  RelaxOptions reference_options = Options();
  reference_options.minimizer = MinimizerType::kLbfgs;
  reference_options.force_tolerance = 1e-8;
  std::vector<double> u_reference;
  const RelaxSummary reference =
      Relax(network, reference_options, &u_reference);
  ASSERT_TRUE(reference.converged) << reference.BriefReport();
  RelaxOptions options = Options();
  options.force_tolerance = 1e-8;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_NEAR(summary.energy, reference.energy, 1e-11);
  EXPECT_NEAR(summary.gravity_energy, reference.gravity_energy, 1e-6);
  for (size_t i = 0; i < u.size(); ++i) {
    EXPECT_NEAR(u[i], u_reference[i], 1e-5) << "coordinate " << i;
  }
  // The weight did something: the top row sank.
  EXPECT_LT(MeanRowHeight(network, u, 7), 7 * kRowHeight - 0.1);
}

TEST_P(RelaxEveryMinimizer,
       UnfrustratedPlateSagsByItsWeightOverTheRowStiffness) {
  // Under a uniform weight g per node the unfrustrated plate compresses
  // homogeneously along x (periodic, the two up-springs of a node mirror
  // each other): each node's two springs to the row above, at 60 degrees,
  // give the link between rows j and j+1 the vertical stiffness
  // 2 k sin^2(60) = 3/2 per column, and it carries the weight of the
  // ly - 1 - j rows above it. To first order in g, row J therefore sinks by
  //   (g / 1.5) sum_{j < J} (ly - 1 - j),
  // g ly (ly - 1) / 3 = 0.0187 at the top. The next order softens the
  // bottom link by 0.43 of its strain (0.5% here: 0.2% more sag); the
  // residual force 1e-9 moves a row by less than 5e-7 (1e-4 of row 1's).
  const int ly = 8;
  const double g = 1e-3;
  const Network network = UnfrustratedNetwork(10, ly, g);
  RelaxOptions options = Options();
  options.force_tolerance = 1e-9;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  double carried = 0.0;
  for (int row = 1; row < ly; ++row) {
    carried += ly - row;  // the rows row .. ly - 1, above link row - 1
    const double predicted = g / 1.5 * carried;
    const double drop = row * kRowHeight - MeanRowHeight(network, u, row);
    EXPECT_NEAR(drop, predicted, 5e-3 * predicted) << "row " << row;
  }
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    EXPECT_NEAR(u[2 * n], 0.0, 1e-6) << "node " << n;
  }
}

TEST_P(RelaxEveryMinimizer, FrustratedNetworkWithGravityConvergesToItsEnergy) {
  // As SmallFrustratedNetworkConvergesBelowTolerance, with a weight: the
  // reported energy, its weight part and the force are those of the
  // returned displacements, by the independent evaluation.
  Network network = MakeNetwork(12, 10, 0.0, 42);
  network.gravity = 0.005;
  RelaxOptions options = Options();
  options.force_tolerance = 1e-7;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_LT(summary.energy, summary.initial_energy);
  const IndependentState start =
      EvaluateIndependently(network, std::vector<double>(u.size(), 0.0));
  const IndependentState end = EvaluateIndependently(network, u);
  EXPECT_NEAR(summary.initial_energy, static_cast<double>(start.energy),
              1e-12 * summary.initial_energy);
  EXPECT_NEAR(summary.energy, static_cast<double>(end.energy),
              1e-12 * summary.energy);
  EXPECT_NEAR(summary.gravity_energy, static_cast<double>(end.gravity_energy),
              1e-12 * summary.gravity_energy);
  EXPECT_GT(summary.gravity_energy, 0.0);
  EXPECT_NEAR(summary.max_force, end.max_force, 1e-12);
  EXPECT_LT(end.max_force, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Minimizers, RelaxEveryMinimizer,
                         ::testing::ValuesIn(MinimizerTypeNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(MinimizerTable, HasOneRowPerMinimizerTypeWithDistinctNames) {
  // The enum is dense from kLbfgs to kNewtonTrustRegion: every value has
  // exactly one row (with a function), and names convert both ways through
  // the table.
  const int last = static_cast<int>(MinimizerType::kNewtonTrustRegion);
  ASSERT_EQ(MinimizerTable().size(), static_cast<size_t>(last + 1));
  std::vector<std::string> seen;
  for (int value = 0; value <= last; ++value) {
    const MinimizerType type = static_cast<MinimizerType>(value);
    const MinimizerEntry* entry = FindMinimizer(type);
    ASSERT_NE(entry, nullptr) << value;
    EXPECT_NE(entry->relax, nullptr) << entry->name;
    EXPECT_GT(std::string(entry->description).size(), 10u) << entry->name;
    EXPECT_EQ(std::string(MinimizerTypeToString(type)), entry->name);
    MinimizerType back{};
    ASSERT_TRUE(StringToMinimizerType(entry->name, &back));
    EXPECT_EQ(back, type);
    for (const std::string& name : seen) EXPECT_NE(name, entry->name);
    seen.emplace_back(entry->name);
  }
  EXPECT_EQ(MinimizerTypeNames(), seen);
  MinimizerType unused{};
  EXPECT_FALSE(StringToMinimizerType("lbfgs ", &unused));
}

// A small 3D network (FCC layers, network.dimension 3).
Network SmallFccNetwork(double c, uint64_t seed) {
  return MakeFccNetwork(6, 6, 4, c, seed);
}

TEST(Relax, ThreeDimensionalNetworkConvergesWithLbfgs) {
  for (const double c : {0.0, 0.3}) {
    const Network network = SmallFccNetwork(c, 42);
    RelaxOptions options;
    EXPECT_TRUE(StringToMinimizerType("lbfgs", &options.minimizer));
    options.display.quiet = true;
    options.threads = 2;
    options.force_tolerance = 1e-6;
    std::vector<double> u;
    const RelaxSummary summary = Relax(network, options, &u);
    EXPECT_TRUE(summary.converged) << summary.BriefReport();
    EXPECT_EQ(summary.termination, Termination::kForceTolerance);
    ASSERT_EQ(u.size(), 3 * static_cast<size_t>(network.num_nodes()));
    EXPECT_LT(summary.energy, summary.initial_energy);
    // The recorded force is that of the returned displacements, and the
    // fixed layer has not moved.
    std::vector<double> gradient;
    const double energy = NetworkEnergy(network, u, &gradient);
    EXPECT_NEAR(summary.energy, energy, 1e-12 * energy);
    EXPECT_LT(MaxFreeForce(network, gradient), 1e-6);
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (!network.node_fixed[n]) continue;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(u[3 * n + k], 0.0);
    }
  }
}

// The smallest eigenvalue of the full spring Hessian at the displacements u
// (3 per node) of a 3D network, over its mean diagonal entry: >= 0 up to
// rounding at a local minimum, negative at a saddle.
double RelativeSmallestHessianEigenvalue3d(const Network& network,
                                           const std::vector<double>& u) {
  const FusedEnergy energy(network, 1);
  std::vector<double> x(energy.num_parameters());
  energy.ToParameters(u, x.data());
  SpringHessian hessian(network);
  hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
  const int64_t n = hessian.size();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int64_t j = 0; j < n; ++j) {
    for (int64_t p = hessian.column_begin()[j];
         p < hessian.column_begin()[j + 1]; ++p) {
      const int64_t i = hessian.row_index()[p];
      dense(i, j) = dense(j, i) = hessian.values()[p];
    }
  }
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                              dense, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .minCoeff();
  return smallest / hessian.mean_diagonal();
}

TEST(Relax, ThreeDimensionalNetworkConvergesWithPreconditionedLbfgs) {
  // preconditioned_lbfgs (the fused energy and the clipped Hessian in 3D)
  // to max force 1e-6 on 6 x 6 x 5, against lbfgs on the same network. The
  // network is frustrated (random rest lengths) and has many local minima:
  // two minimisers from u = 0 need not end in the same one (in 2D the
  // regression's minimisers spread by 3% in energy, and the preconditioned
  // minima lie 1-2% above plain L-BFGS's: docs/minimizers.md), so what is
  // checked is that both reach a minimum: max force < 1e-6 (the gradient
  // criterion), a full Hessian there with no negative eigenvalue beyond
  // rounding (1e-9 of its mean diagonal: a minimum, not a saddle), and an
  // energy within 5% of lbfgs'. At c = 0.2 the vacancy warm-up (300 plain
  // iterations) is switched off so that the preconditioned segments do the
  // work, with the vacancy keys' floppy shift scope, which in 3D is the
  // uniform shift (no 2D pebble game: floppy_nodes stays -1).
  for (const double c : {0.0, 0.2}) {
    SCOPED_TRACE("c = " + std::to_string(c));
    const Network network = MakeFccNetwork(6, 6, 5, c, 42);
    RelaxOptions options;
    options.display.quiet = true;
    options.threads = 2;
    options.force_tolerance = 1e-6;
    options.minimizer = MinimizerType::kLbfgs;
    std::vector<double> u_lbfgs;
    const RelaxSummary lbfgs = Relax(network, options, &u_lbfgs);
    ASSERT_TRUE(lbfgs.converged) << lbfgs.BriefReport();
    options.minimizer = MinimizerType::kPreconditionedLbfgs;
    options.preconditioned.with_vacancies.warmup_iterations = 0;
    std::vector<double> u;
    const RelaxSummary summary = Relax(network, options, &u);
    EXPECT_TRUE(summary.converged) << summary.BriefReport();
    EXPECT_EQ(summary.termination, Termination::kForceTolerance);
    EXPECT_EQ(summary.warmup_iterations, 0);
    EXPECT_GE(summary.factorizations, 1);
    EXPECT_GT(summary.factor_nonzeros, 0);
    EXPECT_EQ(summary.floppy_nodes, -1);
    ASSERT_EQ(u.size(), 3 * static_cast<size_t>(network.num_nodes()));
    std::vector<double> gradient;
    const double energy = NetworkEnergy(network, u, &gradient);
    EXPECT_NEAR(summary.energy, energy, 1e-12 * energy);
    EXPECT_LT(MaxFreeForce(network, gradient), 1e-6);
    EXPECT_LT(energy, summary.initial_energy);
    EXPECT_NEAR(energy, lbfgs.energy, 0.05 * lbfgs.energy);
    EXPECT_GT(RelativeSmallestHessianEigenvalue3d(network, u), -1e-9);
    EXPECT_GT(RelativeSmallestHessianEigenvalue3d(network, u_lbfgs), -1e-9);
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (!network.node_fixed[n]) continue;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(u[3 * n + k], 0.0);
    }
  }
}

TEST(Relax, ThreeDimensionalNetworkIsRefusedByTheTwoDimensionalMinimizers) {
  const Network network = SmallFccNetwork(0.0, 1);
  for (const MinimizerEntry& entry : MinimizerTable()) {
    if (entry.type == MinimizerType::kLbfgs ||
        entry.type == MinimizerType::kPreconditionedLbfgs) {
      continue;
    }
    RelaxOptions options;
    options.minimizer = entry.type;
    options.display.quiet = true;
    std::vector<double> u;
    try {
      Relax(network, options, &u);
      ADD_FAILURE() << entry.name << " relaxed a 3D network";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(
                    "relaxes 2D networks only; a 3D network (network.dimension "
                    "3) is relaxed by lbfgs or preconditioned_lbfgs"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Relax, NetworkWithoutFreeNodesIsTriviallyConverged) {
  // ly = 2 at a high concentration can leave only row 0; build one by hand.
  Network network = MakeNetwork(4, 2, 0.0, 1);
  for (uint8_t& fixed : network.node_fixed) fixed = 1;
  RelaxOptions options;
  options.display.quiet = true;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  EXPECT_TRUE(summary.converged);
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.energy, summary.initial_energy);
}

TEST(Relax, RejectsInvalidOptionsWithAMessage) {
  const Network network = MakeNetwork(4, 3, 0.0, 1);
  RelaxOptions options;
  options.force_tolerance = -1.0;
  std::vector<double> u;
  try {
    Relax(network, options, &u);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("force_tolerance"), std::string::npos);
  }
}

TEST(Relax, ChangesNoProcessWideSetting) {
  // Process-wide settings (glog's level, the allocator's thresholds) belong
  // to the program's main() through ConfigureProcessForRelaxation(), which
  // sets them together; glog's level stands for both here.
  FLAGS_minloglevel = google::GLOG_INFO;
  const Network network = MakeNetwork(6, 4, 0.0, 2);
  RelaxOptions options;
  options.display.quiet = true;
  std::vector<double> u;
  Relax(network, options, &u);
  EXPECT_EQ(FLAGS_minloglevel, google::GLOG_INFO);
  ConfigureProcessForRelaxation();
  EXPECT_EQ(FLAGS_minloglevel, google::GLOG_ERROR);
}

TEST(Relax, RejectsDisplacementOfTheWrongSize) {
  const Network network = MakeNetwork(4, 3, 0.0, 1);
  RelaxOptions options;
  std::vector<double> u(3, 0.0);
  EXPECT_THROW(Relax(network, options, &u), std::invalid_argument);
}

TEST(Relax, ProgressLinesReportIterationEnergyAndForce) {
  const Network network = MakeNetwork(8, 6, 0.0, 3);
  RelaxOptions options;
  options.display.progress_interval_seconds = 0.0;
  std::vector<std::string> lines;
  std::vector<double> u;
  const RelaxSummary summary =
      Relax(network, options, &u,
            [&lines](const std::string& line) { lines.push_back(line); });
  ASSERT_GE(lines.size(), 2u);
  EXPECT_NE(lines.front().find("iter        0"), std::string::npos);
  EXPECT_NE(lines.front().find("max force"), std::string::npos);
  EXPECT_NE(lines.back().find(std::to_string(summary.iterations)),
            std::string::npos);
  options.display.quiet = true;
  lines.clear();
  Relax(network, options, &u,
        [&lines](const std::string& line) { lines.push_back(line); });
  EXPECT_TRUE(lines.empty());
}

TEST(Relax, TraceEveryIterationRecordsEachIterationOnce) {
  const Network network = MakeNetwork(12, 10, 0.0, 3);
  for (const MinimizerType minimizer :
       {MinimizerType::kFusedLbfgs, MinimizerType::kPreconditionedLbfgs}) {
    RelaxOptions options;
    options.minimizer = minimizer;
    options.display.quiet = true;
    std::vector<double> u;  // empty: both runs start from the reference
    const RelaxSummary sampled = Relax(network, options, &u);
    options.display.trace_every_iteration = true;
    u.clear();
    const RelaxSummary every = Relax(network, options, &u);
    ASSERT_TRUE(every.converged);
    EXPECT_EQ(every.iterations, sampled.iterations);
    // Iterations 0, 1, ..., N (the preconditioned segments' restarts keep
    // one numbering), against fewer points when sampled by 2% steps.
    ASSERT_EQ(every.trace.size(), static_cast<size_t>(every.iterations) + 1);
    for (size_t i = 0; i < every.trace.size(); ++i) {
      EXPECT_EQ(every.trace[i].iteration, static_cast<int64_t>(i));
    }
    EXPECT_LT(sampled.trace.size(), every.trace.size());
  }
}

TEST(Relax, GravityLowersTheTopRowOfAFrustratedNetwork) {
  // The same frustrated network relaxed without and with a weight by the
  // default minimiser: the weight compresses it, so the free surface sinks
  // (by about g ly^2 / 3 for a plate of row stiffness 3/2; the frustrated
  // network is softer).
  Network network = MakeNetwork(16, 12, 0.0, 7);
  RelaxOptions options;
  options.display.quiet = true;
  std::vector<double> u_plain;
  const RelaxSummary plain = Relax(network, options, &u_plain);
  ASSERT_TRUE(plain.converged) << plain.BriefReport();
  EXPECT_EQ(plain.gravity_energy, 0.0);
  network.gravity = 0.01;
  std::vector<double> u;
  const RelaxSummary weighted = Relax(network, options, &u);
  ASSERT_TRUE(weighted.converged) << weighted.BriefReport();
  const double drop =
      MeanRowHeight(network, u_plain, 11) - MeanRowHeight(network, u, 11);
  EXPECT_GT(drop, 0.01 * 12 * 11 / 3.0) << "top row sank by " << drop;
}

TEST(MinimizerType, StringConvertersRoundTrip) {
  for (const std::string& name : MinimizerTypeNames()) {
    MinimizerType type;
    ASSERT_TRUE(StringToMinimizerType(name, &type));
    EXPECT_EQ(MinimizerTypeToString(type), name);
  }
  MinimizerType type;
  EXPECT_FALSE(StringToMinimizerType("bfgs", &type));
}

TEST(Relax, FusedLbfgsFollowsTheReferenceIteratesAtFirst) {
  // Same network and options: the residual path and the fused path hand Ceres
  // the same function (up to rounding), so L-BFGS takes the same first steps.
  const Network network = MakeNetwork(16, 12, 0.0, 31);
  RelaxOptions options;
  options.minimizer = MinimizerType::kLbfgs;
  options.display.quiet = true;
  options.max_iterations = 12;
  // Every iteration: the default sampling also records a point when the
  // elapsed time has grown by 2%, which differs between the two runs.
  options.display.trace_every_iteration = true;
  std::vector<double> u_reference, u_fused;
  const RelaxSummary reference = Relax(network, options, &u_reference);
  options.minimizer = MinimizerType::kFusedLbfgs;
  const RelaxSummary fused = Relax(network, options, &u_fused);
  ASSERT_EQ(reference.trace.size(), fused.trace.size());
  for (size_t i = 0; i < reference.trace.size(); ++i) {
    ASSERT_EQ(reference.trace[i].iteration, fused.trace[i].iteration);
    EXPECT_NEAR(fused.trace[i].energy, reference.trace[i].energy,
                1e-9 * reference.trace[i].energy)
        << "iteration " << reference.trace[i].iteration;
  }
  EXPECT_NEAR(fused.energy, reference.energy, 1e-9 * reference.energy);
}

TEST(Relax, FusedLbfgsIsDeterministicOnTwoThreads) {
  const Network network = MakeNetwork(12, 10, 0.2, 5);
  RelaxOptions options;
  options.display.quiet = true;
  options.minimizer = MinimizerType::kFusedLbfgs;
  options.threads = 2;
  std::vector<double> u1, u2;
  const RelaxSummary first = Relax(network, options, &u1);
  const RelaxSummary second = Relax(network, options, &u2);
  EXPECT_EQ(first.iterations, second.iterations);
  EXPECT_EQ(u1, u2);
}

TEST(MoreThuente, QuadraticIsMinimisedByItsFirstInterpolation) {
  // phi(a) = (a - 0.3)^2 from a = 1: phi(1) = 0.49 > phi(0) = 0.09 (case 1),
  // and cubic and quadratic interpolation of a quadratic both give its
  // minimiser 0.3, where phi' = 0: two evaluations, both Wolfe conditions.
  int evaluations = 0;
  const LineFunction phi = [&](double a, double* f, double* d) {
    ++evaluations;
    *f = (a - 0.3) * (a - 0.3);
    *d = 2.0 * (a - 0.3);
    return true;
  };
  const MoreThuenteResult result = MoreThuenteSearch(phi, 0.09, -0.6, 1.0);
  EXPECT_EQ(result.status, MoreThuenteStatus::kConverged);
  EXPECT_EQ(result.evaluations, 2);
  EXPECT_EQ(evaluations, 2);
  EXPECT_NEAR(result.step, 0.3, 1e-15);
}

TEST(MoreThuente, ReproducesThePublishedSearchesOfItsFirstTwoTestFunctions) {
  // More and Thuente, ACM TOMS 20, 286 (1994), Tables 1 and 2: function
  // (5.1) phi(a) = -a / (a^2 + 2) with ftol 1e-3, gtol 0.1, and (5.2)
  // phi(a) = (a + 0.004)^5 - 2 (a + 0.004)^4 with ftol = gtol = 0.1, from
  // a0 = 1e-3, 1e-1, 1e1, 1e3. The tables give the evaluations, the final
  // step to two digits and phi' there to two digits.
  struct Row {
    double a0;
    int evaluations;
    double step;
    double derivative;
  };
  const Row table1[] = {{1e-3, 6, 1.4, -9.2e-3},
                        {1e-1, 3, 1.4, 4.7e-3},
                        {1e1, 1, 10, 9.4e-3},
                        {1e3, 4, 37, 7.3e-4}};
  for (const Row& row : table1) {
    const LineFunction phi = [](double a, double* f, double* d) {
      *f = -a / (a * a + 2.0);
      *d = (a * a - 2.0) / ((a * a + 2.0) * (a * a + 2.0));
      return true;
    };
    MoreThuenteOptions options;
    options.ftol = 1e-3;
    options.gtol = 0.1;
    const MoreThuenteResult r =
        MoreThuenteSearch(phi, 0.0, -0.5, row.a0, options);
    EXPECT_EQ(r.status, MoreThuenteStatus::kConverged) << row.a0;
    EXPECT_EQ(r.evaluations, row.evaluations) << row.a0;
    EXPECT_NEAR(r.step, row.step, 0.05 * row.step) << row.a0;
    EXPECT_NEAR(r.derivative, row.derivative, 0.06 * std::fabs(row.derivative))
        << row.a0;
    // The strong Wolfe conditions themselves.
    EXPECT_LE(r.value, 0.0 + options.ftol * r.step * -0.5);
    EXPECT_LE(std::fabs(r.derivative), options.gtol * 0.5);
  }
  const Row table2[] = {{1e-3, 12, 1.6, 0.0},
                        {1e-1, 8, 1.6, 0.0},
                        {1e1, 8, 1.6, 0.0},
                        {1e3, 11, 1.6, 0.0}};
  for (const Row& row : table2) {
    const LineFunction phi = [](double a, double* f, double* d) {
      const double b = a + 0.004;
      *f = std::pow(b, 5) - 2.0 * std::pow(b, 4);
      *d = 5.0 * std::pow(b, 4) - 8.0 * std::pow(b, 3);
      return true;
    };
    double f0 = 0.0, d0 = 0.0;
    phi(0.0, &f0, &d0);
    MoreThuenteOptions options;
    options.ftol = 0.1;
    options.gtol = 0.1;
    const MoreThuenteResult r = MoreThuenteSearch(phi, f0, d0, row.a0, options);
    EXPECT_EQ(r.status, MoreThuenteStatus::kConverged) << row.a0;
    EXPECT_EQ(r.evaluations, row.evaluations) << row.a0;
    // The minimiser of phi is a = 1.6 - 0.004; the table's |phi'| are at
    // most 2.3e-8.
    EXPECT_NEAR(r.step, 1.596, 1e-3) << row.a0;
    EXPECT_LT(std::fabs(r.derivative), 3e-8) << row.a0;
  }
}

TEST(MoreThuente, RejectsAnAscentDirectionWithoutEvaluating) {
  int evaluations = 0;
  const LineFunction phi = [&](double, double*, double*) {
    ++evaluations;
    return true;
  };
  EXPECT_EQ(MoreThuenteSearch(phi, 0.0, 0.5, 1.0).status,
            MoreThuenteStatus::kInvalidInput);
  EXPECT_EQ(evaluations, 0);
}

TEST(PaperLbfgs, EvaluationCapStopsAtTheLastAcceptedIterate) {
  // A run capped at 300 evaluations ends (max_evaluations) at an accepted
  // iterate k with at most 300 evaluations; an uncapped run stopped at
  // max_iterations = k has taken the same steps, so it ends at the same
  // point bit for bit (one thread: the same sums in the same order).
  const Network network = MakeNetwork(16, 12, 0.2, 7);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPaperLbfgs;
  options.display.quiet = true;
  options.threads = 1;
  options.paper.max_evaluations = 300;
  std::vector<double> u_capped;
  const RelaxSummary capped = Relax(network, options, &u_capped);
  EXPECT_EQ(capped.termination, Termination::kMaxEvaluations)
      << capped.BriefReport();
  EXPECT_FALSE(capped.converged);
  EXPECT_LE(capped.evaluations, 300);
  EXPECT_GE(capped.evaluations, 300 - 20);  // a search takes <= 20
  ASSERT_GT(capped.iterations, 10);

  options.paper.max_evaluations = 0;
  options.max_iterations = static_cast<int>(capped.iterations);
  std::vector<double> u_stopped;
  const RelaxSummary stopped = Relax(network, options, &u_stopped);
  EXPECT_EQ(stopped.termination, Termination::kMaxIterations);
  EXPECT_EQ(stopped.iterations, capped.iterations);
  EXPECT_EQ(u_stopped, u_capped);
  EXPECT_EQ(stopped.energy, capped.energy);
}

TEST(PaperLbfgs, ResumedFromACheckpointEndsBitForBitAsTheUninterruptedRun) {
  // The paper's protocol stops at its evaluation cap, not at a minimum, so
  // a resumed run must retrace the uninterrupted one exactly: same steps,
  // same evaluations, the same final point. Checkpoints at every iteration;
  // resume from three of them, the last after a line-search restart if one
  // happened.
  const Network network = MakeNetwork(16, 12, 0.2, 7);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPaperLbfgs;
  options.display.quiet = true;
  options.threads = 1;
  options.paper.max_evaluations = 400;
  options.checkpoint_seconds = 1e-9;
  std::vector<RelaxCheckpoint> checkpoints;
  std::vector<double> u_full;
  const RelaxSummary full =
      Relax(network, options, &u_full, nullptr, nullptr,
            [&](const RelaxCheckpoint& c) { checkpoints.push_back(c); });
  ASSERT_EQ(full.termination, Termination::kMaxEvaluations)
      << full.BriefReport();
  ASSERT_GT(checkpoints.size(), 20u);
  options.checkpoint_seconds = 0.0;
  for (const size_t k :
       {size_t{0}, checkpoints.size() / 2, checkpoints.size() - 1}) {
    const RelaxCheckpoint& checkpoint = checkpoints[k];
    EXPECT_FALSE(checkpoint.state.empty());
    std::vector<double> u;
    const RelaxSummary resumed =
        Relax(network, options, &u, nullptr, &checkpoint);
    EXPECT_EQ(u, u_full) << "from iteration " << checkpoint.iterations;
    EXPECT_EQ(resumed.iterations, full.iterations);
    EXPECT_EQ(resumed.evaluations, full.evaluations);
    EXPECT_EQ(resumed.restarts, full.restarts);
    EXPECT_EQ(resumed.energy, full.energy);
    EXPECT_EQ(resumed.termination, full.termination);
  }
  // A checkpoint without its state restarts from the displacements: the
  // same criterion, not the same path.
  RelaxCheckpoint positions = checkpoints[checkpoints.size() / 2];
  positions.state.clear();
  positions.state_integers.clear();
  std::vector<double> u;
  const RelaxSummary restarted =
      Relax(network, options, &u, nullptr, &positions);
  EXPECT_EQ(restarted.termination, Termination::kMaxEvaluations);
  EXPECT_LE(restarted.evaluations, options.paper.max_evaluations);
  // ... and a different end point: what makes the exact state necessary.
  EXPECT_NE(u, u_full);
}

TEST(PaperLbfgs, FirstStepIsAlongTheSteepestDescentDirection) {
  // Liu and Nocedal's first iteration searches along -g from the trial step
  // 1 / |g|_2, i.e. a first trial displacement of unit length. After one
  // iteration u - u0 is a multiple of -g(u0), the multiple being the
  // accepted step.
  const Network network = MakeNetwork(8, 6, 0.0, 11);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPaperLbfgs;
  options.display.quiet = true;
  options.threads = 1;
  options.max_iterations = 1;
  std::vector<double> u;
  Relax(network, options, &u);
  // g(0) by the independent evaluation's finite differences is not needed:
  // its direction is the displacement's direction; compare u with the
  // independent force field at u = 0.
  const std::vector<double> zero(2 * network.num_nodes(), 0.0);
  double uu = 0.0, ug = 0.0, gg = 0.0;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    for (int k = 0; k < 2; ++k) {
      // Central difference of the independent energy.
      std::vector<double> plus = zero, minus = zero;
      plus[2 * n + k] = 1e-6;
      minus[2 * n + k] = -1e-6;
      const double g =
          static_cast<double>((EvaluateIndependently(network, plus).energy -
                               EvaluateIndependently(network, minus).energy) /
                              2e-6L);
      uu += u[2 * n + k] * u[2 * n + k];
      ug += u[2 * n + k] * g;
      gg += g * g;
    }
  }
  // Anti-parallel: cos(u, g) = -1.
  EXPECT_NEAR(ug / std::sqrt(uu * gg), -1.0, 1e-6);
}

// Liu and Nocedal's L-BFGS as the paper_lbfgs code of commit dc7ccd1 wrote
// it, vectors throughout: the two-loop recursion by dot products and axpys
// over the stored s and y (dot products summed in long double), the same
// energy (FusedEnergy) and More-Thuente search, stopped after `iterations`
// accepted steps or at the first search that does not converge. One entry
// per accepted iterate: its displacements, energy and the evaluations so far.
struct ReferenceIterate {
  std::vector<double> u;
  double energy = 0.0;
  int64_t evaluations = 0;
};

std::vector<ReferenceIterate> ReferencePaperLbfgs(const Network& network,
                                                  int threads, int memory,
                                                  int iterations) {
  const FusedEnergy energy(network, threads);
  const int64_t n = energy.num_parameters();
  const auto dot = [n](const double* a, const double* b) {
    long double sum = 0.0L;
    for (int64_t i = 0; i < n; ++i)
      sum += static_cast<long double>(a[i]) * b[i];
    return static_cast<double>(sum);
  };
  std::vector<double> x(n), g(n), x0(n), g0(n), d(n);
  std::vector<std::vector<double>> s, y;  // oldest first
  std::vector<double> rho;
  energy.ToParameters(std::vector<double>(2 * network.num_nodes(), 0.0),
                      x.data());
  CompensatedSum reference = energy.Evaluate(x.data(), g.data());
  int64_t evaluations = 1;
  std::vector<ReferenceIterate> iterates;
  for (int k = 0; k < iterations; ++k) {
    for (int64_t i = 0; i < n; ++i) d[i] = -g[i];
    double initial_step = 1.0;
    const int pairs = static_cast<int>(s.size());
    std::vector<double> alpha(pairs);
    if (pairs == 0) {
      initial_step = 1.0 / std::sqrt(dot(g.data(), g.data()));
    } else {
      for (int j = pairs - 1; j >= 0; --j) {
        alpha[j] = rho[j] * dot(s[j].data(), d.data());
        for (int64_t i = 0; i < n; ++i) d[i] -= alpha[j] * y[j][i];
      }
      const double scale = 1.0 / (rho[pairs - 1] * dot(y[pairs - 1].data(),
                                                       y[pairs - 1].data()));
      for (int64_t i = 0; i < n; ++i) d[i] *= scale;
      for (int j = 0; j < pairs; ++j) {
        const double beta = rho[j] * dot(y[j].data(), d.data());
        for (int64_t i = 0; i < n; ++i) d[i] += (alpha[j] - beta) * s[j][i];
      }
    }
    x0 = x;
    g0 = g;
    CompensatedSum trial = reference;
    const LineFunction phi = [&](double step, double* value,
                                 double* derivative) {
      for (int64_t i = 0; i < n; ++i) x[i] = x0[i] + step * d[i];
      trial = energy.Evaluate(x.data(), g.data());
      ++evaluations;
      *value = trial.Minus(reference);
      *derivative = dot(g.data(), d.data());
      return true;
    };
    const MoreThuenteResult search =
        MoreThuenteSearch(phi, 0.0, dot(g0.data(), d.data()), initial_step);
    if (search.status != MoreThuenteStatus::kConverged) break;
    if (pairs == memory) {
      s.erase(s.begin());
      y.erase(y.begin());
      rho.erase(rho.begin());
    }
    s.emplace_back(n);
    y.emplace_back(n);
    for (int64_t i = 0; i < n; ++i) {
      s.back()[i] = search.step * d[i];
      y.back()[i] = g[i] - g0[i];
    }
    rho.push_back(1.0 / dot(y.back().data(), s.back().data()));
    reference = trial;
    ReferenceIterate iterate;
    energy.FromParameters(x.data(), &iterate.u);
    iterate.energy = reference.Result();
    iterate.evaluations = evaluations;
    iterates.push_back(std::move(iterate));
  }
  return iterates;
}

TEST(PaperLbfgs, IteratesAgreeWithTheVectorTwoLoopRecursionToRounding) {
  // paper_lbfgs takes the two-loop recursion in dot products and its sums
  // in blocks; the vector recursion above takes them one vector operation at
  // a time. The algorithm is the same, so for the first 20 iterations the
  // line searches take the same steps (the same evaluations) and the
  // iterates agree to rounding: measured, relative differences of at most
  // about 1e-12 in the displacements and 1e-15 in the energy at 64 x 48;
  // asserted 1e-9 and 1e-12. 64 x 48 has 6,016 parameters: three blocks of
  // the passes, on two threads.
  const Network network = MakeNetwork(64, 48, 0.0, 77);
  constexpr int kIterations = 20;
  RelaxOptions options;
  options.minimizer = MinimizerType::kPaperLbfgs;
  options.display.quiet = true;
  options.threads = 2;
  options.checkpoint_seconds = 1e-9;  // one checkpoint per iteration
  options.max_iterations = kIterations;
  std::vector<RelaxCheckpoint> checkpoints;
  std::vector<double> u;
  const RelaxSummary summary =
      Relax(network, options, &u, nullptr, nullptr,
            [&](const RelaxCheckpoint& c) { checkpoints.push_back(c); });
  ASSERT_EQ(summary.iterations, kIterations) << summary.BriefReport();
  ASSERT_EQ(checkpoints.size(), static_cast<size_t>(kIterations));

  const std::vector<ReferenceIterate> reference = ReferencePaperLbfgs(
      network, options.threads, options.paper.memory, kIterations);
  ASSERT_EQ(reference.size(), static_cast<size_t>(kIterations));
  const FusedEnergy energy(network, options.threads);
  std::vector<double> x(energy.num_parameters());
  double largest_u = 0.0, largest_energy = 0.0;
  for (int k = 0; k < kIterations; ++k) {
    const RelaxCheckpoint& c = checkpoints[k];
    ASSERT_EQ(c.iterations, k + 1);
    EXPECT_EQ(c.evaluations, reference[k].evaluations) << "iteration " << k + 1;
    double scale = 0.0, difference = 0.0;
    for (size_t i = 0; i < c.displacement.size(); ++i) {
      scale = std::max(scale, std::fabs(reference[k].u[i]));
      difference = std::max(difference,
                            std::fabs(c.displacement[i] - reference[k].u[i]));
    }
    energy.ToParameters(c.displacement, x.data());
    const double e = energy.Evaluate(x.data(), nullptr).Result();
    const double energy_difference =
        std::fabs(e - reference[k].energy) / std::fabs(reference[k].energy);
    EXPECT_LE(difference, 1e-9 * scale) << "iteration " << k + 1;
    EXPECT_LE(energy_difference, 1e-12) << "iteration " << k + 1;
    largest_u = std::max(largest_u, difference / scale);
    largest_energy = std::max(largest_energy, energy_difference);
  }
  std::printf("largest relative differences: displacement %.2e, energy %.2e\n",
              largest_u, largest_energy);
  // And the iterates do move: the last is far from the first.
  EXPECT_LT(reference.back().energy, 0.5 * reference.front().energy);
}

TEST(PaperLbfgs, ResumesACheckpointOfTheEarlierLayoutOnTheSamePath) {
  // A checkpoint written before the fused passes (layout 1: x, g, the m s
  // and y slots, rho; integers n, m, pairs, newest, fresh) is converted: the
  // run continues the same algorithm, to rounding the same steps as the
  // uninterrupted run (measured: relative differences of 1e-16 after one
  // iteration, 1e-15 after five; this network's floppy parts amplify them
  // to 1e-7 over 40). It is built here from current checkpoints, one with
  // m pairs stored and one with fewer, the pairs in slots 1 .. pairs of the
  // old ring (a ring that has wrapped when pairs = m).
  const Network network = MakeNetwork(16, 12, 0.2, 7);
  RelaxOptions options;
  options.minimizer = MinimizerType::kPaperLbfgs;
  options.display.quiet = true;
  options.threads = 1;
  options.max_iterations = 40;
  options.checkpoint_seconds = 1e-9;
  std::vector<RelaxCheckpoint> checkpoints;
  std::vector<double> u_full;
  const RelaxSummary full =
      Relax(network, options, &u_full, nullptr, nullptr,
            [&](const RelaxCheckpoint& c) { checkpoints.push_back(c); });
  ASSERT_EQ(full.iterations, 40) << full.BriefReport();
  ASSERT_EQ(checkpoints.size(), 40u);
  constexpr int kMore = 5;
  int tested_full = 0, tested_partial = 0;
  for (size_t k = 0; k + kMore < checkpoints.size(); ++k) {
    const RelaxCheckpoint& current = checkpoints[k];
    const std::vector<int64_t>& integers = current.state_integers;
    ASSERT_EQ(integers.size(), 4u);
    const int64_t n = integers[1];
    const int m = static_cast<int>(integers[2]);
    const int pairs = static_cast<int>(integers[3]);
    if (pairs == 0 || (pairs == m ? tested_full : tested_partial) > 0) {
      continue;
    }
    ++(pairs == m ? tested_full : tested_partial);
    const double* state = current.state.data();
    const double* g = state + n;
    const double* d = state + 2 * n;
    const double* g_start = state + (2 + m) * n;
    const double* step = state + (2 + 2 * m) * n;
    const double* scalars = step + m + 2 * m * m + 2 * m + 1;
    RelaxCheckpoint old = current;
    std::vector<double>& layout1 = old.state;
    layout1.assign((2 + 2 * m) * n + m + 5, 0.0);
    std::copy(state, state + 2 * n, layout1.begin());  // x and g
    for (int j = 0; j < pairs; ++j) {
      const int slot = (1 + j) % m;
      const double* g_end = j + 1 < pairs ? g_start + (j + 1) * n : g;
      double* s_slot = &layout1[(2 + slot) * n];
      double* y_slot = &layout1[(2 + m + slot) * n];
      long double sy = 0.0L;
      for (int64_t i = 0; i < n; ++i) {
        s_slot[i] = step[j] * d[j * n + i];
        y_slot[i] = g_end[i] - g_start[j * n + i];
        sy += static_cast<long double>(s_slot[i]) * y_slot[i];
      }
      layout1[(2 + 2 * m) * n + slot] = static_cast<double>(1.0L / sy);
    }
    std::copy(scalars, scalars + 5, &layout1[(2 + 2 * m) * n + m]);
    old.state_integers = {n, m, pairs, pairs % m, 0};

    RelaxOptions more = options;
    more.checkpoint_seconds = 0.0;
    more.max_iterations = static_cast<int>(current.iterations) + kMore;
    std::vector<double> u;
    const RelaxSummary resumed = Relax(network, more, &u, nullptr, &old);
    const RelaxCheckpoint& later = checkpoints[k + kMore];
    ASSERT_EQ(resumed.iterations, later.iterations);
    EXPECT_EQ(resumed.evaluations, later.evaluations);
    double scale = 0.0, difference = 0.0;
    for (size_t i = 0; i < u.size(); ++i) {
      scale = std::max(scale, std::fabs(later.displacement[i]));
      difference =
          std::max(difference, std::fabs(u[i] - later.displacement[i]));
    }
    EXPECT_GT(difference, 0.0);  // converted: another rounding
    EXPECT_LE(difference, 1e-12 * scale)
        << "from iteration " << current.iterations << ", " << pairs << " pairs";

    // A state of neither layout is refused.
    RelaxCheckpoint broken = current;
    broken.state_integers[0] = 3;
    EXPECT_THROW(Relax(network, more, &u, nullptr, &broken),
                 std::invalid_argument);
  }
  EXPECT_EQ(tested_full, 1);
  EXPECT_EQ(tested_partial, 1);
}

// Random vectors for the pass tests.
std::vector<double> RandomVector(int64_t n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& value : v) value = uniform(*rng);
  return v;
}

long double LongDot(const std::vector<double>& a, const std::vector<double>& b,
                    const std::vector<double>* b_minus = nullptr) {
  long double sum = 0.0L;
  for (size_t i = 0; i < a.size(); ++i) {
    const double bi = b_minus != nullptr ? b[i] - (*b_minus)[i] : b[i];
    sum += static_cast<long double>(a[i]) * bi;
  }
  return sum;
}

TEST(PaperLbfgsPasses, SumsAreTheSameBitsOnAnyThreadCountAndInstructionSet) {
  // 3 blocks and 7 entries: a partial last block, whose length is not a
  // multiple of the lanes. Every pass on 1, 2 and 3 threads, with the
  // baseline kernels and the AVX2 ones (where the CPU has AVX2), gives the
  // same bits; and the sums agree with long-double dot products to
  // rounding.
  constexpr int64_t n = 3 * LbfgsPasses::kBlock + 7;
  constexpr int kPairs = 3;
  std::mt19937_64 rng(5);
  std::vector<std::vector<double>> gradient(kPairs + 2), direction(kPairs + 1);
  for (auto& v : gradient) v = RandomVector(n, &rng);
  for (auto& v : direction) v = RandomVector(n, &rng);
  gradient[kPairs + 1][1234] = -7.5;  // the largest |g| of the trial gradient
  const std::vector<double> x0 = RandomVector(n, &rng);
  std::vector<const double*> gradients, directions;
  for (int j = 0; j <= kPairs; ++j) gradients.push_back(gradient[j].data());
  for (int j = 0; j < kPairs; ++j) directions.push_back(direction[j].data());
  const double c_d[kPairs] = {0.3, -0.2, 0.7};
  const double c_y[kPairs] = {-1.1, 0.4, 0.25};
  struct Result {
    std::vector<double> d, x, x_trial, sums;
    bool avx2 = false;
  };
  auto run = [&](int threads, bool baseline_only) {
    ThreadPool pool(threads);
    LbfgsPasses passes(&pool, n, kPairs, baseline_only);
    Result r;
    r.avx2 = passes.uses_avx2();
    r.d.assign(n, 0.0);
    r.x.assign(n, 0.0);
    r.x_trial.assign(n, 0.0);
    r.sums.push_back(passes.Direction(kPairs, gradients.data(),
                                      directions.data(), -0.9, c_d, c_y,
                                      x0.data(), 0.5, r.d.data(), r.x.data()));
    passes.Trial(x0.data(), 0.5, r.d.data(), r.x_trial.data());
    std::vector<double> after(5 + 4 * (kPairs - 1));
    double largest = 0.0;
    passes.AfterTrial(gradient[kPairs + 1].data(), r.d.data(), kPairs - 1,
                      gradients.data() + 1, directions.data() + 1, after.data(),
                      &largest);
    r.sums.insert(r.sums.end(), after.begin(), after.end());
    r.sums.push_back(largest);
    const double* a[] = {gradients[0], directions[1]};
    const double* b[] = {gradients[2], gradients[0]};
    double dots[2];
    passes.Dots(2, a, b, dots, gradients[0], &largest);
    r.sums.insert(r.sums.end(), {dots[0], dots[1], largest});
    return r;
  };
  const Result first = run(1, true);
  for (const int threads : {1, 2, 3}) {
    for (const bool baseline_only : {true, false}) {
      const Result r = run(threads, baseline_only);
      EXPECT_EQ(r.d, first.d) << threads << " " << baseline_only;
      EXPECT_EQ(r.x, first.x) << threads << " " << baseline_only;
      EXPECT_EQ(r.x_trial, first.x) << threads << " " << baseline_only;
      EXPECT_EQ(r.sums, first.sums) << threads << " " << baseline_only;
      if (!baseline_only && __builtin_cpu_supports("avx2")) {
        EXPECT_TRUE(r.avx2);
      }
    }
  }
  // The direction against its definition, and the sums against long double.
  const std::vector<double>& g = gradient[kPairs];
  const std::vector<double>& g_trial = gradient[kPairs + 1];
  for (int64_t i = 0; i < n; i += 997) {
    double q = -0.9 * g[i];
    for (int j = 0; j < kPairs; ++j) {
      q += c_d[j] * direction[j][i] +
           c_y[j] * (gradient[j + 1][i] - gradient[j][i]);
    }
    EXPECT_EQ(first.d[i], q) << i;
    EXPECT_EQ(first.x[i], x0[i] + 0.5 * q) << i;
  }
  const auto near = [](double value, long double exact) {
    EXPECT_NEAR(value, static_cast<double>(exact),
                1e-13 * (1.0 + std::fabs(static_cast<double>(exact))));
  };
  const std::vector<double>& d = first.d;
  std::vector<double> y(n);
  for (int64_t i = 0; i < n; ++i) y[i] = g_trial[i] - g[i];
  near(first.sums[0], LongDot(d, g));
  near(first.sums[1], LongDot(g_trial, d));
  near(first.sums[2], LongDot(d, y));
  near(first.sums[3], LongDot(y, y));
  near(first.sums[4], LongDot(g_trial, y));
  near(first.sums[5], LongDot(g_trial, g_trial));
  for (int j = 0; j < kPairs - 1; ++j) {
    const int pair = j + 1;
    const double* sums = &first.sums[6 + 4 * j];
    near(sums[0], LongDot(direction[pair], y));
    near(sums[1], LongDot(y, gradient[pair + 1], &gradient[pair]));
    near(sums[2], LongDot(g_trial, direction[pair]));
    near(sums[3], LongDot(g_trial, gradient[pair + 1], &gradient[pair]));
  }
  EXPECT_EQ(first.sums[6 + 4 * (kPairs - 1)], 7.5);
  const size_t dots = 7 + 4 * (kPairs - 1);
  near(first.sums[dots], LongDot(gradient[0], gradient[2]));
  near(first.sums[dots + 1], LongDot(direction[1], gradient[0]));
  double largest = 0.0;
  for (const double v : gradient[0]) largest = std::max(largest, std::fabs(v));
  EXPECT_EQ(first.sums[dots + 2], largest);
}

// Three nodes in a row of a 4 x 2 lattice, the outer two fixed, joined by two
// springs of rest length 1 and k = 1 (unstressed in the reference): the
// middle node displaced by d across the row has E = 2 (k/2) (sqrt(1 + d^2)
// - 1)^2 = d^4 / 4 + O(d^6), quartic, with no harmonic part at all.
Network TautString() {
  Network network;
  network.lx = 4;
  network.ly = 2;
  network.node_site = {4, 5, 6};
  network.node_fixed = {1, 0, 1};
  network.spring_a = {0, 1};
  network.spring_b = {1, 2};
  network.spring_image_shift = {0, 0};
  network.spring_direction = {BondDirection::kRight, BondDirection::kRight};
  network.rest_length = {1.0, 1.0};
  network.stiffness = {1.0, 1.0};
  return network;
}

TEST(NewtonTrustRegion, ShrinksAQuarticDisplacementByTwoThirdsPerStep) {
  // The argument for the exact Hessian: for E = a d^4 a Newton step is
  // d -> d - E'/E'' = 2d/3, so E falls by (2/3)^4 = 0.1975 per step, a fixed
  // rate, where the clipped Hessian plus a shift (and so a gradient step)
  // slows down as d^2 does. Every accepted step must show that rate (to 2%:
  // the O(d^6) terms and the first steps' trust region) and the run must
  // take the 12 steps (2/3)^k from d = 0.1 to force d^3 < 1e-9 needs.
  const Network network = TautString();
  RelaxOptions options;
  options.minimizer = MinimizerType::kNewtonTrustRegion;
  options.display.quiet = true;
  options.threads = 1;
  options.force_tolerance = 1e-9;
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  u[3] = 0.1;
  std::vector<TracePoint> seen;
  const RelaxSummary summary = Relax(network, options, &u, nullptr, nullptr,
                                     nullptr, [&seen](const TracePoint& point) {
                                       seen.push_back(point);
                                       return false;
                                     });
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_EQ(summary.rejected_steps, 0) << summary.termination_message;
  EXPECT_GE(summary.iterations, 11);
  EXPECT_LE(summary.iterations, 13);
  ASSERT_GE(seen.size(), 6u);
  for (size_t i = 1; i < seen.size(); ++i) {
    EXPECT_NEAR(seen[i].energy / seen[i - 1].energy, 16.0 / 81.0,
                0.02 * 16.0 / 81.0)
        << "step " << i;
  }
  EXPECT_NEAR(u[3], 0.0, 2e-3);
  EXPECT_NEAR(u[2], 0.0, 1e-9);
}

TEST(NewtonTrustRegion, RelaxesAFloppyNetworkInFewStepsWithExactCurvature) {
  // Most nodes of a network at c = 0.4 are floppy (pebble game): there
  // plain L-BFGS needs thousands of iterations and its minima drift along
  // flat valleys. The trust-region Newton method must reach a tight force
  // tolerance (checked by the independent evaluation) in far fewer steps,
  // with the work it reports: Hessian-vector products, one factorisation
  // per accepted step by default, the pebble game's count of floppy nodes.
  const Network network = MakeNetwork(16, 12, 0.4, 2);
  const RigidityAnalysis rigidity = AnalyzeRigidity(network);
  ASSERT_GT(network.num_free_nodes() - rigidity.rigid_free_nodes,
            network.num_free_nodes() / 2);
  RelaxOptions options;
  options.minimizer = MinimizerType::kNewtonTrustRegion;
  options.display.quiet = true;
  options.threads = 1;
  options.force_tolerance = 1e-9;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_LT(EvaluateIndependently(network, u).max_force, 1e-9);
  EXPECT_GT(summary.hessian_vector_products, summary.iterations);
  // At the start and after every accepted step but the last.
  EXPECT_EQ(summary.factorizations, summary.iterations)
      << summary.termination_message;
  EXPECT_EQ(summary.floppy_nodes,
            network.num_free_nodes() - rigidity.rigid_free_nodes);
  // Plain L-BFGS stalls at its rounding floor above 1e-9 here: to 1e-7.
  options.minimizer = MinimizerType::kFusedLbfgs;
  options.force_tolerance = 1e-7;
  options.max_iterations = 10000000;
  std::vector<double> plain;
  const RelaxSummary lbfgs = Relax(network, options, &plain);
  ASSERT_TRUE(lbfgs.converged) << lbfgs.BriefReport();
  EXPECT_LT(5 * summary.iterations, lbfgs.iterations)
      << summary.BriefReport() << "\n"
      << lbfgs.BriefReport();
}

TEST(NewtonTrustRegion, WarmupForceRunsPlainLbfgsUntilThatForceFirst) {
  // newton_tr_warmup_force: plain L-BFGS (fused_lbfgs) on the same monitor
  // until the max force falls below it, then trust-region Newton steps to
  // the force tolerance; the summary counts both, the warm-up apart. A
  // warm-up force at or below the tolerance means no warm-up.
  const Network network = MakeNetwork(16, 12, 0.4, 2);
  RelaxOptions options;
  options.minimizer = MinimizerType::kNewtonTrustRegion;
  options.display.quiet = true;
  options.threads = 1;
  options.force_tolerance = 1e-8;
  options.newton_tr.warmup_force = 1e-2;
  std::vector<double> u;
  const RelaxSummary summary = Relax(network, options, &u);
  ASSERT_TRUE(summary.converged) << summary.BriefReport();
  EXPECT_LT(EvaluateIndependently(network, u).max_force, 1e-8);
  EXPECT_GT(summary.warmup_iterations, 0);
  EXPECT_LT(summary.warmup_iterations, summary.iterations);
  EXPECT_GT(summary.hessian_vector_products, 0);

  options.newton_tr.warmup_force = options.force_tolerance;
  std::vector<double> v;
  const RelaxSummary none = Relax(network, options, &v);
  ASSERT_TRUE(none.converged) << none.BriefReport();
  EXPECT_EQ(none.warmup_iterations, 0);
}

// The largest distance between the nodes of two configurations.
double LargestNodeDistance(const std::vector<double>& u,
                           const std::vector<double>& v) {
  double largest = 0.0;
  for (size_t i = 0; i + 1 < u.size(); i += 2) {
    largest = std::max(largest, std::hypot(u[i] - v[i], u[i + 1] - v[i + 1]));
  }
  return largest;
}

TEST(GradientFlow, EndsWhereTheOverdampedDynamicsEnds) {
  // A network with floppy parts has flat valleys of minima, and where a
  // relaxation ends along them depends on its path. gradient_flow follows
  // du/dt = -dE/du: its end point must be that of the dynamics integrated
  // independently here by explicit Euler with a step far below the
  // stiffest mode's 2 / lambda_max (lambda_max <= 4 max_n sum_s k_s at
  // node n), on the independent force field.
  const Network network = MakeNetwork(8, 6, 0.35, 4);
  std::vector<double> node_stiffness(network.num_nodes(), 0.0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    node_stiffness[network.spring_a[s]] += network.stiffness[s];
    node_stiffness[network.spring_b[s]] += network.stiffness[s];
  }
  const double lambda_max =
      4.0 * *std::max_element(node_stiffness.begin(), node_stiffness.end());
  const double dt = 0.1 / lambda_max;
  std::vector<double> euler(2 * network.num_nodes(), 0.0), gradient;
  int64_t steps = 0;
  while (EvaluateIndependently(network, euler, &gradient).max_force > 1e-9 &&
         steps < 20000000) {
    for (size_t i = 0; i < euler.size(); ++i) euler[i] -= dt * gradient[i];
    ++steps;
  }
  ASSERT_LT(EvaluateIndependently(network, euler).max_force, 1e-9);

  RelaxOptions options;
  options.minimizer = MinimizerType::kGradientFlow;
  options.display.quiet = true;
  options.threads = 1;
  // The subproblems' line searches stall near max force 4e-9 here.
  options.force_tolerance = 1e-8;
  options.flow.error_tolerance = 1e-4;
  std::vector<double> flow;
  const RelaxSummary flow_summary = Relax(network, options, &flow);
  ASSERT_TRUE(flow_summary.converged) << flow_summary.termination_message;
  EXPECT_LT(LargestNodeDistance(flow, euler), 1e-2) << steps << " Euler steps";

  // The network does have a path-dependent end: the floor preconditioner,
  // which moves floppy parts as a whole, ends elsewhere.
  options.minimizer = MinimizerType::kPreconditionedLbfgs;
  options.preconditioned.with_vacancies.shift = 1e-6;
  options.preconditioned.with_vacancies.shift_scope = ShiftScope::kAll;
  options.preconditioned.with_vacancies.warmup_iterations = 0;
  std::vector<double> floor;
  ASSERT_TRUE(Relax(network, options, &floor).converged);
  EXPECT_GT(LargestNodeDistance(floor, euler), 0.1);
}

TEST(RelaxStatistical, EveryMinimizerReachesTheSameEnergyPerSpringWithinNoise) {
  // Different minimisers stop in different nearby minima of a frustrated
  // network; over three 12 x 10 networks their mean energies per spring
  // agree within 5% (measured: 0.0509 to 0.0523, gradient_flow lowest,
  // preconditioned_lbfgs highest).
  const std::vector<std::string> names = MinimizerTypeNames();
  std::vector<double> mean(names.size(), 0.0);
  for (int seed = 1; seed <= 3; ++seed) {
    const Network network = MakeNetwork(12, 10, 0.0, 100 + seed);
    for (size_t m = 0; m < names.size(); ++m) {
      RelaxOptions options;
      options.display.quiet = true;
      options.force_tolerance = 1e-5;
      options.max_iterations = 1000000;
      ASSERT_TRUE(StringToMinimizerType(names[m], &options.minimizer));
      std::vector<double> u;
      const RelaxSummary summary = Relax(network, options, &u);
      ASSERT_TRUE(summary.converged)
          << names[m] << " " << summary.BriefReport();
      mean[m] += summary.energy / network.num_springs() / 3.0;
    }
  }
  for (size_t m = 0; m < names.size(); ++m) {
    std::printf("%-17s mean E/spring %.6f\n", names[m].c_str(), mean[m]);
    EXPECT_NEAR(mean[m], mean[0], 0.05 * mean[0]) << names[m];
  }
}

// The phase after preconditioned_lbfgs's warm-up (or a restarted segment)
// observes its first iteration again, later (after a factorisation): the
// trace keeps it once, with the time rule as with the iteration rule.
TEST(ConvergenceMonitor, TracesAnIterationOnceWhenItIsObservedAgainLater) {
  RelaxOptions options;
  options.display.quiet = true;
  ConvergenceMonitor monitor(options, 10, nullptr);
  monitor.Observe(0, 5.0, 1.0);
  monitor.Observe(40, 4.0, 0.5);
  // Far more than 2% of the elapsed time plus 0.01 s.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  monitor.Observe(40, 4.0, 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  monitor.Observe(41, 3.9, 0.4);
  ASSERT_EQ(monitor.trace().size(), 3u);
  EXPECT_EQ(monitor.trace()[0].iteration, 0);
  EXPECT_EQ(monitor.trace()[1].iteration, 40);
  EXPECT_EQ(monitor.trace()[2].iteration, 41);
}

}  // namespace
}  // namespace gelnet
