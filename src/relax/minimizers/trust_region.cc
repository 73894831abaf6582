#include "relax/minimizers/trust_region.h"

#include "ceres/solver.h"
#include "relax/minimizers/ceres_common.h"
#include "relax/minimizers/lbfgs.h"
#include "relax/minimizers/spring_problem.h"

namespace gelnet {

// Ceres TRUST_REGION with SPARSE_NORMAL_CHOLESKY (CHOLMOD) on the residual
// Problem, Ceres' default trust-region settings. Gauss-Newton's model J'J
// drops the geometric-stiffness term sum_i r_i d2r_i/dx2 of the Hessian, which
// is large here (residuals at the minimum are O(0.3)) and negative for
// compressed springs, so the model is a poor local approximation and the
// trust region stays small: convergence is slow (docs/minimizers.md, "Why the
// trust region crawls").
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
  // The function tolerance is the callback's, on the total energy.
  solver_options.function_tolerance = 0.0;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);
  // With gravity: the last iterate is kept (spring_problem.h).
  spring_problem.AttachTo(&solver_options);
  double linear_solver_seconds = 0.0;
  RunSegments(
      options, monitor, &callback,
      [&](int max_iterations, double max_seconds) {
        callback.StartSegment(summary->iterations, summary->evaluations,
                              spring_problem.ResetReference());
        solver_options.max_num_iterations = max_iterations;
        solver_options.max_solver_time_in_seconds = max_seconds;
        SegmentResult result =
            SolveSegment(solver_options, spring_problem.problem());
        spring_problem.FinishSegment(&result);
        linear_solver_seconds += result.linear_solver_seconds;
        return result;
      },
      summary);
  summary->linear_solver_seconds = linear_solver_seconds;
}

}  // namespace gelnet
