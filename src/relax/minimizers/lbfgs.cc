#include "relax/minimizers/lbfgs.h"

#include <stdexcept>

#include "ceres/solver.h"
#include "relax/minimizers/ceres_common.h"
#include "relax/minimizers/spring_problem.h"

namespace gelnet {

SegmentResult SolveSegment(const ceres::Solver::Options& solver_options,
                           ceres::Problem* problem) {
  std::string error;
  if (!solver_options.IsValid(&error)) {
    throw std::invalid_argument("Ceres rejected the relax options: " + error);
  }
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, problem, &ceres_summary);
  SegmentResult result;
  result.iterations = ceres_summary.iterations.empty()
                          ? 0
                          : ceres_summary.iterations.back().iteration;
  // Ceres counts cost-only and cost+gradient evaluations separately.
  result.evaluations = ceres_summary.num_residual_evaluations +
                       ceres_summary.num_jacobian_evaluations;
  result.gradient_evaluations = ceres_summary.num_jacobian_evaluations;
  result.preprocessor_seconds = ceres_summary.preprocessor_time_in_seconds;
  result.evaluation_seconds =
      ceres_summary.residual_evaluation_time_in_seconds +
      ceres_summary.jacobian_evaluation_time_in_seconds;
  result.line_search_seconds =
      ceres_summary.line_search_polynomial_minimization_time_in_seconds;
  result.minimizer_other_seconds =
      ceres_summary.minimizer_time_in_seconds - result.evaluation_seconds -
      result.line_search_seconds - ceres_summary.linear_solver_time_in_seconds;
  result.postprocessor_seconds = ceres_summary.postprocessor_time_in_seconds;
  result.linear_solver_seconds = ceres_summary.linear_solver_time_in_seconds;
  result.termination_type = ceres_summary.termination_type;
  result.message = ceres_summary.message;
  return result;
}

void RelaxWithCeresProblem(const Network& network, const RelaxOptions& options,
                           ConvergenceMonitor* monitor, std::vector<double>* u,
                           RelaxSummary* summary) {
  SpringProblem spring_problem(network, u);
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::LINE_SEARCH;
  SetLineSearchOptions(options, ceres::LBFGS, &solver_options);
  solver_options.num_threads = options.threads;
  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);
  // With gravity: the last iterate is kept (spring_problem.h).
  spring_problem.AttachTo(&solver_options);
  // The parameter blocks are *u itself, current in the callbacks
  // (update_state_every_iteration).
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    checkpoint->displacement = *u;
    checkpoint->evaluations = callback.evaluations();
    checkpoint->restarts = summary->restarts;
  });

  // Each segment re-references the energy at its starting point: residual
  // block i contributes (1/2)(r_i^2 - r_i,ref^2), tiny near the reference, so
  // Ceres' plain summation of millions of terms no longer drowns the energy
  // changes the line search must resolve.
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
        return result;
      },
      summary);
}

}  // namespace gelnet
