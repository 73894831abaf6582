// WORK IN PROGRESS (trust-region helper session): exploration build with
// environment overrides; the final version replaces this file.
#include "relax/trust_region_relaxer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ceres/iteration_callback.h"
#include "ceres/sized_cost_function.h"
#include "ceres/solver.h"
#include "relax/ceres_common.h"
#include "relax/lbfgs_relaxer.h"
#include "relax/spring_problem.h"

namespace gelnet {
namespace {

double EnvD(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}
int EnvI(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

class ConstantCost final : public ceres::SizedCostFunction<1, 2> {
 public:
  void set_cost(double cost) { residual_ = std::sqrt(2.0 * cost); }
  bool Evaluate(double const* const*, double* residuals,
                double** jacobians) const override {
    residuals[0] = residual_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 0.0;
      jacobians[0][1] = 0.0;
    }
    return true;
  }

 private:
  double residual_ = 0.0;
};

class OffsetGuard final : public ceres::IterationCallback {
 public:
  void Start(double floor) {
    floor_ = floor;
    tripped_ = false;
    costs_.clear();
  }
  // The decrease of Ceres' cost over the last n iterations of the solve.
  double TailDrop(size_t n) const {
    if (costs_.size() < 2) return 0.0;
    const size_t first = costs_.size() > n ? costs_.size() - 1 - n : 0;
    return std::max(0.0, costs_[first] - costs_.back());
  }
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    radius_ = iteration.trust_region_radius;
    final_cost_ = iteration.cost;
    costs_.push_back(iteration.cost);
    static const int trace = EnvI("TR_TRACE", 0);
    if (trace > 0 && iteration.iteration % trace == 0) {
      std::fprintf(stderr,
                   "it %6d cost %.10e gmax %.3e ok %d rho %.3f radius %.3e "
                   "step %.3e floor %.3e\n",
                   iteration.iteration, iteration.cost,
                   iteration.gradient_max_norm, iteration.step_is_successful,
                   iteration.relative_decrease, iteration.trust_region_radius,
                   iteration.step_norm, floor_);
    }
    if (iteration.cost < floor_) {
      tripped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool tripped() const { return tripped_; }
  double radius() const { return radius_; }
  double final_cost() const { return final_cost_; }

 private:
  double floor_ = 0.0;
  bool tripped_ = false;
  double radius_ = 0.0;
  double final_cost_ = 0.0;
  std::vector<double> costs_;
};

}  // namespace

void RelaxWithTrustRegion(const Network& network, const RelaxOptions& options,
                          ConvergenceMonitor* monitor, std::vector<double>* u,
                          RelaxSummary* summary) {
  const bool use_offset = EnvI("TR_OFFSET", 1) != 0;
  const int offset_blocks = EnvI("TR_OFFSET_ALL", 0) ? 1 << 30 : 1;
  std::vector<double*> free_blocks;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) free_blocks.push_back(u->data() + 2 * n);
  }
  const size_t num_offsets =
      use_offset ? std::min<size_t>(free_blocks.size(), offset_blocks) : 0;
  // Declared before the problem that points to them.
  std::unique_ptr<ConstantCost[]> offsets(new ConstantCost[num_offsets]);
  SpringProblem spring_problem(network, u);
  ceres::Problem* problem = spring_problem.problem();
  for (size_t i = 0; i < num_offsets; ++i) {
    problem->AddResidualBlock(&offsets[i], nullptr, free_blocks[i]);
  }

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type =
      options.trust_region_strategy == TrustRegionStrategy::kDogleg
          ? ceres::DOGLEG
          : ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.num_threads = options.threads;
  solver_options.gradient_tolerance = 0.0;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;

  const double initial_radius =
      EnvD("TR_R0", solver_options.initial_trust_region_radius);
  solver_options.max_trust_region_radius =
      EnvD("TR_RMAX", solver_options.max_trust_region_radius);
  solver_options.min_relative_decrease =
      EnvD("TR_MINDEC", solver_options.min_relative_decrease);
  solver_options.use_nonmonotonic_steps = EnvI("TR_NONMONO", 0) != 0;
  solver_options.max_consecutive_nonmonotonic_steps =
      EnvI("TR_NONMONO_N", solver_options.max_consecutive_nonmonotonic_steps);
  solver_options.jacobi_scaling = EnvI("TR_JACOBI", 1) != 0;
  solver_options.min_lm_diagonal =
      EnvD("TR_MINDIAG", solver_options.min_lm_diagonal);
  solver_options.max_lm_diagonal =
      EnvD("TR_MAXDIAG", solver_options.max_lm_diagonal);
  solver_options.dogleg_type = EnvI("TR_SUBSPACE", 0)
                                   ? ceres::SUBSPACE_DOGLEG
                                   : ceres::TRADITIONAL_DOGLEG;
  solver_options.use_inner_iterations = EnvI("TR_INNER", 1) != 0;
  solver_options.inner_iteration_tolerance = EnvD("TR_INNER_TOL", 0.0);
  const int sub_iterations = EnvI("TR_SUBITER", 100000000);
  const double offset_factor = EnvD("TR_OFFSET_FACTOR", 4.0);
  const int carry_radius = EnvI("TR_CARRY", 1);
  const bool full_offset = EnvI("TR_FULL_OFFSET", 0) != 0;
  const bool no_guard = EnvI("TR_NOGUARD", 0) != 0;

  ForceToleranceCallback callback(monitor);
  OffsetGuard guard;
  solver_options.callbacks.push_back(&callback);
  solver_options.callbacks.push_back(&guard);

  double linear_solver_seconds = 0.0;
  double radius = initial_radius;
  double last_drop = 0.0;
  double tail_drop = 0.0;
  int segments = 0;
  const double tail_factor = EnvD("TR_TAIL_FACTOR", 100.0);
  const size_t tail_n = EnvI("TR_TAIL_N", 20);
  int sub_solves = 0;
  RunSegments(
      options, monitor, &callback,
      [&](int max_iterations, double max_seconds) {
        SegmentResult total;
        const double start_seconds = monitor->ElapsedSeconds();
        for (;;) {
          const int remaining =
              max_iterations - static_cast<int>(total.iterations);
          const double seconds_left =
              max_seconds - (monitor->ElapsedSeconds() - start_seconds);
          if (remaining <= 0 || seconds_left <= 0.0) {
            total.termination_type = ceres::NO_CONVERGENCE;
            total.message = remaining <= 0
                                ? "Maximum number of iterations reached."
                                : "Maximum solver time reached.";
            break;
          }
          const double reference = spring_problem.ResetReference();
          double offset = 0.0;
          if (num_offsets > 0) {
            if (segments == 0 || full_offset) {
              offset = reference;
            } else if (total.iterations == 0) {
              offset = std::min(reference,
                                std::max(tail_factor * tail_drop,
                                         1e-14 * reference));
            } else {
              offset = std::min(reference, offset_factor * last_drop);
            }
            for (size_t i = 0; i < num_offsets; ++i) {
              offsets[i].set_cost(offset / num_offsets);
            }
          }
          callback.StartSegment(summary->iterations + total.iterations,
                                reference - offset);
          guard.Start(num_offsets > 0 && !no_guard && offset < reference
                          ? 0.25 * offset
                          : -std::numeric_limits<double>::infinity());
          const int cap = std::min(remaining, sub_iterations);
          solver_options.max_num_iterations = cap;
          solver_options.max_solver_time_in_seconds = seconds_left;
          solver_options.initial_trust_region_radius =
              carry_radius && sub_solves > 0 ? radius : initial_radius;
          SegmentResult result;
          if (EnvI("TR_DEBUG", 0) >= 3) {
            ceres::Solver::Summary cs;
            ceres::Solve(solver_options, problem, &cs);
            std::fprintf(stderr,
                         "  inner steps %d / %d iterations, inner time %.3f\n",
                         cs.num_inner_iteration_steps,
                         static_cast<int>(cs.iterations.size()) - 1,
                         cs.inner_iteration_time_in_seconds);
            result.iterations = cs.iterations.back().iteration;
            result.termination_type = cs.termination_type;
            result.message = cs.message;
          } else {
            result = SolveSegment(solver_options, problem);
          }
          ++sub_solves;
          radius = std::max(guard.radius(), 1e-8);
          last_drop = std::max(0.0, offset - guard.final_cost());
          tail_drop = guard.TailDrop(tail_n);
          total.iterations += result.iterations;
          total.evaluations += result.evaluations;
          total.gradient_evaluations += result.gradient_evaluations;
          total.preprocessor_seconds += result.preprocessor_seconds;
          total.evaluation_seconds += result.evaluation_seconds;
          total.line_search_seconds += result.line_search_seconds;
          total.minimizer_other_seconds += result.minimizer_other_seconds;
          total.postprocessor_seconds += result.postprocessor_seconds;
          total.linear_solver_seconds += result.linear_solver_seconds;
          linear_solver_seconds += result.linear_solver_seconds;
          total.termination_type = result.termination_type;
          total.message = result.message;
          if (EnvI("TR_DEBUG", 0) > 1) {
            std::fprintf(stderr,
                         "sub-solve: %lld its, offset %.3e drop %.3e radius "
                         "%.3e guard %d: %s\n",
                         static_cast<long long>(result.iterations), offset,
                         last_drop, radius, guard.tripped(),
                         result.message.c_str());
          }
          if (callback.met()) break;
          const bool hit_local_cap =
              result.termination_type == ceres::NO_CONVERGENCE &&
              result.iterations >= cap && cap < remaining &&
              result.message.find("time") == std::string::npos;
          if (!guard.tripped() && !hit_local_cap) break;
        }
        ++segments;
        if (std::getenv("TR_DEBUG")) {
          std::fprintf(stderr, "segment: %lld iterations, %s\n",
                       static_cast<long long>(total.iterations),
                       total.message.c_str());
        }
        return total;
      },
      summary);
  summary->linear_solver_seconds = linear_solver_seconds;
  if (std::getenv("TR_DEBUG")) {
    std::fprintf(stderr,
                 "TRSUM iters %lld restarts %d evals %lld grads %lld wall %.3f "
                 "lowest %.3e linsolve %.3f eval %.3f other %.3f subsolves %d "
                 "term %s\n",
                 static_cast<long long>(summary->iterations), summary->restarts,
                 static_cast<long long>(summary->evaluations),
                 static_cast<long long>(summary->gradient_evaluations),
                 monitor->ElapsedSeconds(), callback.lowest_max_force(),
                 summary->linear_solver_seconds, summary->evaluation_seconds,
                 summary->minimizer_other_seconds, sub_solves,
                 summary->termination_message.c_str());
  }
}

}  // namespace gelnet
