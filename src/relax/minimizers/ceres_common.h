// Pieces shared by the minimisers built on Ceres (internal to the relax
// layer): the force-criterion callback, the mapping of RelaxOptions onto
// Ceres' line-search options, and the restart-with-re-referencing loop.
#ifndef GELNET_RELAX_MINIMIZERS_CERES_COMMON_H_
#define GELNET_RELAX_MINIMIZERS_CERES_COMMON_H_

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "ceres/first_order_function.h"
#include "ceres/gradient_problem.h"
#include "ceres/gradient_problem_solver.h"
#include "ceres/iteration_callback.h"
#include "ceres/types.h"
#include "relax/convergence.h"
#include "relax/relaxer.h"

namespace gelnet {

// Stops Ceres when the shared force criterion holds. For Euclidean parameters
// Ceres' gradient_max_norm is max_i |dE/du_i| over the free coordinates.
// Iterations and energies are reported to the monitor as totals over the
// segments of a restarted run.
class ForceToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit ForceToleranceCallback(ConvergenceMonitor* monitor)
      : monitor_(monitor) {}

  // A new ceres::Solve starts after `iterations` earlier iterations and
  // `evaluations` earlier energy evaluations (Ceres' counts of the solves
  // before), with the energy referenced so that E = Ceres cost +
  // reference_energy.
  void StartSegment(int64_t iterations, int64_t evaluations,
                    double reference_energy) {
    iteration_offset_ = iterations;
    evaluations_ = evaluations;
    reference_energy_ = reference_energy;
  }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    // Ceres evaluates once before iteration 0 and then only in the line
    // search, whose count each iteration reports.
    evaluations_ += iteration.iteration == 0
                        ? 1
                        : iteration.line_search_function_evaluations;
    lowest_max_force_ =
        std::min(lowest_max_force_, iteration.gradient_max_norm);
    const bool converged = monitor_->Observe(
        iteration_offset_ + iteration.iteration,
        iteration.cost + reference_energy_, iteration.gradient_max_norm,
        iteration.iteration == 0 || iteration.step_is_successful);
    // Ceres applies the iteration and time limits itself.
    const std::optional<Termination> stop =
        StopTest(converged, monitor_->function_tolerance_met(),
                 /*iterations_used_up=*/false, [] { return false; });
    if (!stop) return ceres::SOLVER_CONTINUE;
    met_ = *stop == Termination::kForceTolerance;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

  // The force criterion held.
  bool met() const { return met_; }
  // The run was ended by RelaxOptions::function_tolerance.
  bool function_tolerance_met() const {
    return monitor_->function_tolerance_met();
  }
  // The energy evaluations so far: those before the segment and those of
  // the segment, counted as they happen (Ceres' own counts arrive only when
  // a solve ends), for a checkpoint taken inside a segment. (A solve that
  // Ceres ends itself may evaluate once more after its last iteration; that
  // is in the next segment's `evaluations`. Trust-region iterations report
  // no line search and are not counted here: trust_region writes no
  // checkpoints.)
  int64_t evaluations() const { return evaluations_; }
  // The lowest max force seen so far, over all segments.
  double lowest_max_force() const { return lowest_max_force_; }

 private:
  ConvergenceMonitor* monitor_;
  int64_t iteration_offset_ = 0;
  double reference_energy_ = 0.0;
  double lowest_max_force_ = std::numeric_limits<double>::infinity();
  int64_t evaluations_ = 0;
  bool met_ = false;
};

inline ceres::LineSearchType ToCeres(LineSearchType type) {
  return type == LineSearchType::kArmijo ? ceres::ARMIJO : ceres::WOLFE;
}

inline ceres::LineSearchInterpolationType ToCeres(
    LineSearchInterpolation type) {
  switch (type) {
    case LineSearchInterpolation::kQuadratic:
      return ceres::QUADRATIC;
    case LineSearchInterpolation::kBisection:
      return ceres::BISECTION;
    case LineSearchInterpolation::kCubic:
      break;
  }
  return ceres::CUBIC;
}

// Copies the line-search settings of `options` into Ceres options of either
// ceres::Solver::Options or ceres::GradientProblemSolver::Options (they share
// the field names). Ceres' gradient and function tests are off: the force
// criterion and the function tolerance are the callback's, on the total
// energy (Ceres' cost is re-referenced at every restart, so its relative
// function test would compare with the decrease since the restart, not E).
// Ceres' parameter test is set from the options.
template <typename CeresOptions>
void SetLineSearchOptions(const RelaxOptions& options,
                          ceres::LineSearchDirectionType direction,
                          CeresOptions* ceres_options) {
  ceres_options->line_search_direction_type = direction;
  ceres_options->nonlinear_conjugate_gradient_type =
      options.nonlinear_cg == NonlinearCgType::kPolakRibiere
          ? ceres::POLAK_RIBIERE
      : options.nonlinear_cg == NonlinearCgType::kHestenesStiefel
          ? ceres::HESTENES_STIEFEL
          : ceres::FLETCHER_REEVES;
  ceres_options->max_lbfgs_rank = options.line_search.lbfgs_rank;
  // With checkpoints the parameters must be current in the iteration
  // callbacks (a copy per iteration; no change in arithmetic).
  ceres_options->update_state_every_iteration =
      options.checkpoint_seconds > 0.0;
  ceres_options->use_approximate_eigenvalue_bfgs_scaling =
      options.line_search.approximate_eigenvalue_scaling;
  // Ceres requires WOLFE for (L-)BFGS; other directions may use either.
  ceres_options->line_search_type = ToCeres(options.line_search.type);
  ceres_options->line_search_interpolation_type =
      ToCeres(options.line_search.interpolation);
  ceres_options->line_search_sufficient_function_decrease =
      options.line_search.sufficient_decrease;
  ceres_options->line_search_sufficient_curvature_decrease =
      options.line_search.sufficient_curvature_decrease;
  ceres_options->max_line_search_step_contraction =
      options.line_search.max_step_contraction;
  ceres_options->min_line_search_step_contraction =
      options.line_search.min_step_contraction;
  ceres_options->max_line_search_step_expansion =
      options.line_search.max_step_expansion;
  ceres_options->min_line_search_step_size = options.line_search.min_step_size;
  ceres_options->max_num_line_search_step_size_iterations =
      options.line_search.max_iterations;
  ceres_options->max_num_line_search_direction_restarts =
      options.line_search.max_direction_restarts;
  ceres_options->function_tolerance = 0.0;
  ceres_options->parameter_tolerance = options.parameter_tolerance;
  ceres_options->gradient_tolerance = 0.0;
  ceres_options->logging_type = ceres::SILENT;
  ceres_options->minimizer_progress_to_stdout = false;
}

// The Ceres face of a function object with num_parameters() and
// Evaluate(z, cost, gradient) (gradient may be null): a non-finite cost is
// reported to Ceres as a failed evaluation.
template <typename Function>
class CeresFirstOrderFunction final : public ceres::FirstOrderFunction {
 public:
  explicit CeresFirstOrderFunction(const Function* function)
      : function_(function) {}
  bool Evaluate(const double* z, double* cost,
                double* gradient) const override {
    function_->Evaluate(z, cost, gradient);
    return std::isfinite(*cost);
  }
  int NumParameters() const override {
    return static_cast<int>(function_->num_parameters());
  }

 private:
  const Function* function_;
};

// What one ceres::Solve of a segment reports back to the restart loop.
struct SegmentResult {
  int64_t iterations = 0;
  int64_t evaluations = 0;
  int64_t gradient_evaluations = 0;
  double preprocessor_seconds = 0.0;
  double evaluation_seconds = 0.0;
  double line_search_seconds = 0.0;
  double minimizer_other_seconds = 0.0;
  double postprocessor_seconds = 0.0;
  double linear_solver_seconds = 0.0;
  ceres::TerminationType termination_type = ceres::FAILURE;
  std::string message;
  // The residual problem with gravity: a weight residual's floor was
  // reached in the segment (SpringProblem::FinishSegment).
  bool weight_floor_reached = false;
};

// One ceres::Solve of a GradientProblem from *x (throws std::invalid_argument
// naming Ceres' complaint if the options are invalid), as a SegmentResult.
SegmentResult SolveGradientSegment(
    const ceres::GradientProblemSolver::Options& solver_options,
    const ceres::GradientProblem& problem, double* x);

// Runs segments until the force criterion or the function tolerance holds,
// an iteration or time limit ends the run, or a stall (Ceres ended by itself
// before the criterion) does not lower the lowest max force seen: then up to
// options.max_restarts restarts. A stalled segment that reached a weight
// floor after at least one iteration is no stall but the end of the floors'
// reach: the next segment follows without counting as a restart.
// `solve(max_iterations, max_seconds)` re-references the energy, calls
// callback->StartSegment and ceres::Solve. Fills the minimiser fields of
// *summary.
void RunSegments(const RelaxOptions& options, ConvergenceMonitor* monitor,
                 ForceToleranceCallback* callback,
                 const std::function<SegmentResult(int max_iterations,
                                                   double max_seconds)>& solve,
                 RelaxSummary* summary);

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_CERES_COMMON_H_
