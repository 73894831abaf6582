#include "relax/trust_region_relaxer.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "ceres/solver.h"
#include "relax/ceres_common.h"
#include "relax/lbfgs_relaxer.h"
#include "relax/spring_problem.h"

namespace gelnet {
namespace {
// EXPLORATION ONLY: to be removed.
double EnvD(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}
int EnvI(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}
}  // namespace

void RelaxWithTrustRegion(const Network& network, const RelaxOptions& options,
                          ConvergenceMonitor* monitor, std::vector<double>* u,
                          RelaxSummary* summary) {
  SpringProblem spring_problem(network, u);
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

  solver_options.initial_trust_region_radius =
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
  solver_options.dogleg_type =
      EnvI("TR_SUBSPACE", 0) ? ceres::SUBSPACE_DOGLEG : ceres::TRADITIONAL_DOGLEG;
  solver_options.use_inner_iterations = EnvI("TR_INNER", 0) != 0;

  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);

  double linear_solver_seconds = 0.0;
  RunSegments(
      options, monitor, &callback,
      [&](int max_iterations, double max_seconds) {
        callback.StartSegment(summary->iterations,
                              spring_problem.ResetReference());
        solver_options.max_num_iterations = max_iterations;
        solver_options.max_solver_time_in_seconds = max_seconds;
        SegmentResult result =
            SolveSegment(solver_options, spring_problem.problem());
        linear_solver_seconds += result.linear_solver_seconds;
        if (std::getenv("TR_DEBUG")) {
          std::fprintf(stderr, "segment: %lld iterations, %s\n",
                       static_cast<long long>(result.iterations),
                       result.message.c_str());
        }
        return result;
      },
      summary);
  summary->linear_solver_seconds = linear_solver_seconds;
  if (std::getenv("TR_DEBUG")) {
    std::fprintf(stderr,
                 "TRSUM iters %lld restarts %d evals %lld grads %lld wall %.3f "
                 "linsolve %.3f eval %.3f other %.3f term %s\n",
                 static_cast<long long>(summary->iterations), summary->restarts,
                 static_cast<long long>(summary->evaluations),
                 static_cast<long long>(summary->gradient_evaluations),
                 monitor->ElapsedSeconds(), summary->linear_solver_seconds,
                 summary->evaluation_seconds, summary->minimizer_other_seconds,
                 summary->termination_message.c_str());
  }
}

}  // namespace gelnet
