#include "relax/lbfgs_relaxer.h"

#include <limits>
#include <memory>

#include "ceres/ceres.h"
#include "relax/energy.h"
#include "relax/spring_cost.h"

namespace gelnet {
namespace {

// Stops Ceres when the shared force criterion holds. For Euclidean parameters
// Ceres' gradient_max_norm is max_i |dE/du_i| over the free coordinates.
// Iterations and energies are reported to the monitor as totals over the
// segments of a restarted run.
class ForceToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit ForceToleranceCallback(ConvergenceMonitor* monitor)
      : monitor_(monitor) {}

  // A new ceres::Solve starts after `iterations` earlier iterations, with the
  // energy referenced so that E = Ceres cost + reference_energy.
  void StartSegment(int64_t iterations, double reference_energy) {
    iteration_offset_ = iterations;
    reference_energy_ = reference_energy;
  }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    lowest_max_force_ =
        std::min(lowest_max_force_, iteration.gradient_max_norm);
    if (monitor_->Observe(iteration_offset_ + iteration.iteration,
                          iteration.cost + reference_energy_,
                          iteration.gradient_max_norm)) {
      met_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

  bool met() const { return met_; }
  // The lowest max force seen so far, over all segments.
  double lowest_max_force() const { return lowest_max_force_; }

 private:
  ConvergenceMonitor* monitor_;
  int64_t iteration_offset_ = 0;
  double reference_energy_ = 0.0;
  double lowest_max_force_ = std::numeric_limits<double>::infinity();
  bool met_ = false;
};

// The loss of residual block i, rho(s) = s - s_ref with s = r_i^2, so that
// Ceres' cost (1/2) rho = (1/2)(r_i^2 - r_i,ref^2) is the spring energy
// relative to a reference configuration. rho' = 1 and rho'' = 0: gradients and
// the Gauss-Newton model are exactly those of the plain residual.
class ReferencedEnergyLoss final : public ceres::LossFunction {
 public:
  void set_reference(double squared_residual) { reference_ = squared_residual; }
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = s - reference_;
    rho[1] = 1.0;
    rho[2] = 0.0;
  }

 private:
  double reference_ = 0.0;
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
  // The cost and loss functions live in contiguous arrays owned here rather
  // than as millions of separate heap objects owned by the Problem.
  int64_t num_two_free = 0;
  int64_t num_one_free = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int free_ends = (network.node_fixed[network.spring_a[s]] ? 0 : 1) +
                          (network.node_fixed[network.spring_b[s]] ? 0 : 1);
    num_two_free += free_ends == 2;
    num_one_free += free_ends == 1;
  }
  const int64_t num_residuals = num_two_free + num_one_free;
  auto spring_costs = std::make_unique<SpringCost[]>(num_two_free);
  auto fixed_end_costs = std::make_unique<FixedEndSpringCost[]>(num_one_free);
  auto references = std::make_unique<ReferencedEnergyLoss[]>(num_residuals);
  // Per residual block: its cost function and parameter blocks, to evaluate
  // the reference residuals.
  struct Block {
    const ceres::CostFunction* cost;
    const double* parameters[2];
  };
  std::vector<Block> blocks;
  blocks.reserve(num_residuals);
  int64_t next_spring_cost = 0;
  int64_t next_fixed_end_cost = 0;

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.disable_all_safety_checks = true;
  ceres::Problem problem(problem_options);
  double* displacement = u->data();
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) {
      problem.AddParameterBlock(displacement + 2 * n, 2);
    }
  }
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    const bool a_free = !network.node_fixed[a];
    const bool b_free = !network.node_fixed[b];
    double dx, dy;
    ReferenceBondVector(network.spring_direction[s], &dx, &dy);
    ReferencedEnergyLoss* loss = &references[blocks.size()];
    if (a_free && b_free) {
      SpringCost* cost = &spring_costs[next_spring_cost++];
      cost->Set(dx, dy, network.rest_length[s], network.stiffness[s]);
      problem.AddResidualBlock(cost, loss, displacement + 2 * a,
                               displacement + 2 * b);
      blocks.push_back({cost, {displacement + 2 * a, displacement + 2 * b}});
    } else if (a_free || b_free) {
      // Orient the reference vector from the fixed end to the free one.
      const double sign = b_free ? 1.0 : -1.0;
      double* free_end = displacement + 2 * (b_free ? b : a);
      FixedEndSpringCost* cost = &fixed_end_costs[next_fixed_end_cost++];
      cost->Set(sign * dx, sign * dy, network.rest_length[s],
                network.stiffness[s]);
      problem.AddResidualBlock(cost, loss, free_end);
      blocks.push_back({cost, {free_end, nullptr}});
    }
    // Springs with two fixed ends are constant: FixedSpringEnergy.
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
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  // The force criterion is the callback's; Ceres' own gradient test is off.
  solver_options.gradient_tolerance = 0.0;
  solver_options.num_threads = options.threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  const double fixed_energy = FixedSpringEnergy(network);
  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);

  // Each segment re-references the energy at its starting point: residual
  // block i contributes (1/2)(r_i^2 - r_i,ref^2), which is tiny near the
  // reference, so Ceres' plain summation of millions of terms no longer drowns
  // the energy changes the line search must resolve. The constant
  // (1/2) sum r_i,ref^2 is summed by gelnet with compensation.
  double lowest_before_segment = std::numeric_limits<double>::infinity();
  ceres::Solver::Summary ceres_summary;
  for (int segment = 0;; ++segment) {
    CompensatedSum reference_energy;
    reference_energy.Add(fixed_energy);
    for (size_t i = 0; i < blocks.size(); ++i) {
      double residual;
      blocks[i].cost->Evaluate(blocks[i].parameters, &residual, nullptr);
      references[i].set_reference(residual * residual);
      reference_energy.Add(0.5 * residual * residual);
    }
    callback.StartSegment(summary->iterations, reference_energy.Result());
    solver_options.max_num_iterations =
        static_cast<int>(options.max_iterations - summary->iterations);
    solver_options.max_solver_time_in_seconds =
        options.max_wall_seconds - monitor->ElapsedSeconds();
    if (solver_options.max_solver_time_in_seconds <= 0.0) break;

    std::string error;
    if (!solver_options.IsValid(&error)) {
      throw std::invalid_argument("Ceres rejected the relax options: " + error);
    }
    ceres::Solve(solver_options, &problem, &ceres_summary);

    if (!ceres_summary.iterations.empty()) {
      summary->iterations += ceres_summary.iterations.back().iteration;
    }
    // Ceres counts cost-only and cost+gradient evaluations separately.
    summary->evaluations += ceres_summary.num_residual_evaluations +
                            ceres_summary.num_jacobian_evaluations;
    summary->gradient_evaluations += ceres_summary.num_jacobian_evaluations;
    summary->preprocessor_seconds += ceres_summary.preprocessor_time_in_seconds;
    const double evaluation_seconds =
        ceres_summary.residual_evaluation_time_in_seconds +
        ceres_summary.jacobian_evaluation_time_in_seconds;
    summary->evaluation_seconds += evaluation_seconds;
    summary->line_search_seconds +=
        ceres_summary.line_search_polynomial_minimization_time_in_seconds;
    summary->minimizer_other_seconds +=
        ceres_summary.minimizer_time_in_seconds - evaluation_seconds -
        ceres_summary.line_search_polynomial_minimization_time_in_seconds;
    summary->postprocessor_seconds +=
        ceres_summary.postprocessor_time_in_seconds;

    const bool stalled = !callback.met() && ceres_summary.termination_type !=
                                                ceres::NO_CONVERGENCE;
    // The max force fluctuates from iteration to iteration; a segment counts
    // as progress if it reached a lower force than any earlier segment.
    const double lowest = callback.lowest_max_force();
    if (!stalled || segment >= options.max_restarts ||
        !(lowest < lowest_before_segment)) {
      break;
    }
    lowest_before_segment = lowest;
    ++summary->restarts;
  }

  summary->termination_message = std::string(ceres::TerminationTypeToString(
                                     ceres_summary.termination_type)) +
                                 ": " + ceres_summary.message;
  if (summary->restarts > 0) {
    summary->termination_message +=
        " (after " + std::to_string(summary->restarts) + " restarts)";
  }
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
}

}  // namespace gelnet
