#include "relax/lbfgs_relaxer.h"

#include <memory>

#include "ceres/ceres.h"
#include "relax/spring_cost.h"

namespace gelnet {
namespace {

// Stops Ceres when the shared force criterion holds. For Euclidean parameters
// Ceres' gradient_max_norm is max_i |dE/du_i| over the free coordinates.
class ForceToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit ForceToleranceCallback(ConvergenceMonitor* monitor)
      : monitor_(monitor) {}

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    if (monitor_->Observe(iteration.iteration, iteration.cost,
                          iteration.gradient_max_norm)) {
      met_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

  bool met() const { return met_; }

 private:
  ConvergenceMonitor* monitor_;
  bool met_ = false;
};

ceres::LineSearchType ToCeres(LineSearchType type) {
  return type == LineSearchType::kArmijo ? ceres::ARMIJO : ceres::WOLFE;
}

ceres::LineSearchInterpolationType ToCeres(LineSearchInterpolation type) {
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

}  // namespace

void RelaxWithCeresProblem(const Network& network, const RelaxOptions& options,
                           ConvergenceMonitor* monitor, std::vector<double>* u,
                           RelaxSummary* summary) {
  // The cost functions live in two contiguous arrays owned here rather than as
  // millions of separate heap objects owned by the Problem.
  int64_t num_two_free = 0;
  int64_t num_one_free = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int free_ends = (network.node_fixed[network.spring_a[s]] ? 0 : 1) +
                          (network.node_fixed[network.spring_b[s]] ? 0 : 1);
    num_two_free += free_ends == 2;
    num_one_free += free_ends == 1;
  }
  auto spring_costs = std::make_unique<SpringCost[]>(num_two_free);
  auto fixed_end_costs = std::make_unique<FixedEndSpringCost[]>(num_one_free);
  int64_t next_spring_cost = 0;
  int64_t next_fixed_end_cost = 0;

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.disable_all_safety_checks = true;
  ceres::Problem problem(problem_options);
  double* displacement = u->data();
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) problem.AddParameterBlock(displacement + 2 * n, 2);
  }
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    const bool a_free = !network.node_fixed[a];
    const bool b_free = !network.node_fixed[b];
    double dx, dy;
    ReferenceBondVector(network.spring_direction[s], &dx, &dy);
    if (a_free && b_free) {
      SpringCost* cost = &spring_costs[next_spring_cost++];
      cost->Set(dx, dy, network.rest_length[s], network.stiffness[s]);
      problem.AddResidualBlock(cost, nullptr,
                               displacement + 2 * a, displacement + 2 * b);
    } else if (b_free) {
      FixedEndSpringCost* cost = &fixed_end_costs[next_fixed_end_cost++];
      cost->Set(dx, dy, network.rest_length[s], network.stiffness[s]);
      problem.AddResidualBlock(cost, nullptr,
                               displacement + 2 * b);
    } else if (a_free) {
      FixedEndSpringCost* cost = &fixed_end_costs[next_fixed_end_cost++];
      cost->Set(-dx, -dy, network.rest_length[s], network.stiffness[s]);
      problem.AddResidualBlock(cost, nullptr,
                               displacement + 2 * a);
    }
    // Springs with two fixed ends are constant: the monitor's energy offset.
  }

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::LINE_SEARCH;
  solver_options.line_search_direction_type = ceres::LBFGS;
  solver_options.max_lbfgs_rank = options.lbfgs_rank;
  solver_options.use_approximate_eigenvalue_bfgs_scaling =
      options.approximate_eigenvalue_scaling;
  solver_options.line_search_type = ToCeres(options.line_search);
  solver_options.line_search_interpolation_type =
      ToCeres(options.line_search_interpolation);
  solver_options.line_search_sufficient_function_decrease =
      options.sufficient_decrease;
  solver_options.line_search_sufficient_curvature_decrease =
      options.sufficient_curvature_decrease;
  solver_options.max_line_search_step_contraction =
      options.max_step_contraction;
  solver_options.min_line_search_step_contraction =
      options.min_step_contraction;
  solver_options.max_line_search_step_expansion = options.max_step_expansion;
  solver_options.min_line_search_step_size = options.min_step_size;
  solver_options.max_num_line_search_step_size_iterations =
      options.max_line_search_iterations;
  solver_options.max_num_line_search_direction_restarts =
      options.max_direction_restarts;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.max_solver_time_in_seconds = options.max_wall_seconds;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  // The force criterion is the callback's; Ceres' own gradient test is off.
  solver_options.gradient_tolerance = 0.0;
  solver_options.num_threads = options.threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);

  std::string error;
  if (!solver_options.IsValid(&error)) {
    throw std::invalid_argument("Ceres rejected the relax options: " + error);
  }

  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, &problem, &ceres_summary);

  summary->iterations =
      ceres_summary.iterations.empty()
          ? 0
          : ceres_summary.iterations.back().iteration;
  // Ceres counts cost-only and cost+gradient evaluations separately.
  summary->evaluations = ceres_summary.num_residual_evaluations +
                         ceres_summary.num_jacobian_evaluations;
  summary->gradient_evaluations = ceres_summary.num_jacobian_evaluations;
  summary->termination_message =
      std::string(ceres::TerminationTypeToString(ceres_summary.termination_type)) +
      ": " + ceres_summary.message;
  if (callback.met()) {
    summary->termination = "force_tolerance";
  } else if (ceres_summary.termination_type == ceres::NO_CONVERGENCE &&
             ceres_summary.message.find("time") != std::string::npos) {
    summary->termination = "max_wall_seconds";
  } else if (ceres_summary.termination_type == ceres::NO_CONVERGENCE) {
    summary->termination = "max_iterations";
  } else {
    summary->termination = "stalled";
  }
  summary->preprocessor_seconds = ceres_summary.preprocessor_time_in_seconds;
  summary->evaluation_seconds =
      ceres_summary.residual_evaluation_time_in_seconds +
      ceres_summary.jacobian_evaluation_time_in_seconds;
  summary->line_search_seconds =
      ceres_summary.line_search_polynomial_minimization_time_in_seconds;
  summary->minimizer_other_seconds = ceres_summary.minimizer_time_in_seconds -
                                     summary->evaluation_seconds -
                                     summary->line_search_seconds;
  summary->postprocessor_seconds = ceres_summary.postprocessor_time_in_seconds;
}

}  // namespace gelnet
