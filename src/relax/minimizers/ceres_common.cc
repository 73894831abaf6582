#include "relax/minimizers/ceres_common.h"

#include <optional>
#include <stdexcept>

namespace gelnet {

SegmentResult SolveGradientSegment(
    const ceres::GradientProblemSolver::Options& solver_options,
    const ceres::GradientProblem& problem, double* x) {
  std::string error;
  if (!solver_options.IsValid(&error)) {
    throw std::invalid_argument("Ceres rejected the relax options: " + error);
  }
  ceres::GradientProblemSolver::Summary ceres_summary;
  ceres::Solve(solver_options, problem, x, &ceres_summary);
  SegmentResult result;
  result.iterations = ceres_summary.iterations.empty()
                          ? 0
                          : ceres_summary.iterations.back().iteration;
  result.evaluations = ceres_summary.num_cost_evaluations +
                       ceres_summary.num_gradient_evaluations;
  result.gradient_evaluations = ceres_summary.num_gradient_evaluations;
  result.evaluation_seconds = ceres_summary.cost_evaluation_time_in_seconds +
                              ceres_summary.gradient_evaluation_time_in_seconds;
  result.line_search_seconds =
      ceres_summary.line_search_polynomial_minimization_time_in_seconds;
  result.minimizer_other_seconds = ceres_summary.total_time_in_seconds -
                                   result.evaluation_seconds -
                                   result.line_search_seconds;
  result.termination_type = ceres_summary.termination_type;
  result.message = ceres_summary.message;
  return result;
}

void RunSegments(const RelaxOptions& options, ConvergenceMonitor* monitor,
                 ForceToleranceCallback* callback,
                 const std::function<SegmentResult(int max_iterations,
                                                   double max_seconds)>& solve,
                 RelaxSummary* summary) {
  double lowest_before_segment = std::numeric_limits<double>::infinity();
  SegmentResult last;
  for (int segment = 0;; ++segment) {
    const double seconds_left =
        options.max_wall_seconds - monitor->ElapsedSeconds();
    if (seconds_left <= 0.0) {
      last.termination_type = ceres::NO_CONVERGENCE;
      last.message = "Maximum solver time reached.";
      break;
    }
    last = solve(static_cast<int>(options.max_iterations - summary->iterations),
                 seconds_left);
    summary->iterations += last.iterations;
    summary->evaluations += last.evaluations;
    summary->gradient_evaluations += last.gradient_evaluations;
    summary->preprocessor_seconds += last.preprocessor_seconds;
    summary->evaluation_seconds += last.evaluation_seconds;
    summary->line_search_seconds += last.line_search_seconds;
    summary->minimizer_other_seconds += last.minimizer_other_seconds;
    summary->postprocessor_seconds += last.postprocessor_seconds;

    const bool stalled = !callback->met() &&
                         !callback->function_tolerance_met() &&
                         last.termination_type != ceres::NO_CONVERGENCE;
    // Nodes that sank to their weight floors: hang new floors (the next
    // segment's re-reference) and go on.
    if (stalled && last.weight_floor_reached && last.iterations > 0) {
      continue;
    }
    // The max force fluctuates from iteration to iteration; a segment counts
    // as progress if it reached a lower force than any earlier segment.
    const double lowest = callback->lowest_max_force();
    if (!stalled || segment >= options.max_restarts ||
        !(lowest < lowest_before_segment)) {
      break;
    }
    lowest_before_segment = lowest;
    ++summary->restarts;
  }

  summary->termination_message =
      std::string(ceres::TerminationTypeToString(last.termination_type)) +
      ": " + last.message;
  if (summary->restarts > 0) {
    summary->termination_message +=
        " (after " + std::to_string(summary->restarts) + " restarts)";
  }
  // Ceres ends a healthy run with NO_CONVERGENCE at its iteration or its
  // time limit only; every segment was handed the iterations left, so the
  // iteration cap is the one reached if the count is used up. Any other end
  // before the criteria is a stall.
  const bool at_limit = last.termination_type == ceres::NO_CONVERGENCE;
  summary->termination =
      StopTest(callback->met(), callback->function_tolerance_met(),
               at_limit && summary->iterations >= options.max_iterations,
               [at_limit] { return at_limit; })
          .value_or(Termination::kStalled);
}

}  // namespace gelnet
