#include "relax/minimizers/gradient_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "ceres/gradient_problem.h"
#include "ceres/gradient_problem_solver.h"
#include "relax/kernels/fused_energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/linalg/sparse_cholesky.h"
#include "relax/minimizers/ceres_common.h"
#include "util/clock.h"

namespace gelnet {
namespace {

// A step's subproblem in the coordinates of P's Cholesky factor: with anchor
// a = x_n, weight w = 1 / h_n and M = P_perm' L^-T,
//   x(z) = a + M z,
//   f(z) = E(x(z)) - E(a) + (w / 2) |x(z) - a|^2,
//   grad_z f = M' (grad E(x) + w (x - a)).
// Remembers, for the last point evaluated with a gradient, the true max
// force max_i |dE/dx_i|, the subproblem's max_i |df/dx_i| and E(x) - E(a).
class ProximalEnergy {
 public:
  ProximalEnergy(const FusedEnergy* energy, SparseCholesky* factor)
      : energy_(energy),
        factor_(factor),
        anchor_(energy->num_parameters()),
        x_(energy->num_parameters()),
        gradient_x_(energy->num_parameters()),
        last_z_(energy->num_parameters()) {}

  int64_t num_parameters() const { return energy_->num_parameters(); }

  // Makes x the anchor (z = 0) with weight w; returns E(x).
  double SetAnchor(const double* x, double weight) {
    std::memcpy(anchor_.data(), x, sizeof(double) * num_parameters());
    weight_ = weight;
    reference_ = energy_->Evaluate(x, nullptr);
    has_last_ = false;
    return reference_.Result();
  }

  void ToDisplacements(const double* z, double* x) const {
    const auto start = Clock::now();
    factor_->SolveLt(z, x, anchor_.data());
    solve_seconds_ += SecondsSince(start);
  }

  void Evaluate(const double* z, double* cost, double* gradient) const {
    ToDisplacements(z, x_.data());
    const CompensatedSum energy = energy_->Evaluate(
        x_.data(), gradient != nullptr ? gradient_x_.data() : nullptr);
    const int64_t n = num_parameters();
    double distance_squared = 0.0;
    double force = 0.0, residual = 0.0;
    for (int64_t i = 0; i < n; ++i) {
      const double d = x_[i] - anchor_[i];
      distance_squared += d * d;
      if (gradient != nullptr) {
        force = std::max(force, std::fabs(gradient_x_[i]));
        gradient_x_[i] += weight_ * d;
        residual = std::max(residual, std::fabs(gradient_x_[i]));
      }
    }
    const double energy_change = energy.Minus(reference_);
    *cost = energy_change + 0.5 * weight_ * distance_squared;
    if (gradient == nullptr) return;
    const auto start = Clock::now();
    factor_->SolveL(gradient_x_.data(), gradient);
    solve_seconds_ += SecondsSince(start);
    std::memcpy(last_z_.data(), z, sizeof(double) * n);
    last_force_ = force;
    last_residual_ = residual;
    last_energy_change_ = energy_change;
    has_last_ = true;
  }

  // The true max force, the subproblem's max force and E(x) - E(a) at z.
  void StateAt(const double* z, double* force, double* residual,
               double* energy_change) const {
    if (!has_last_ || std::memcmp(z, last_z_.data(),
                                  sizeof(double) * num_parameters()) != 0) {
      std::vector<double> gradient(num_parameters());
      double cost;
      Evaluate(z, &cost, gradient.data());
    }
    *force = last_force_;
    *residual = last_residual_;
    *energy_change = last_energy_change_;
  }

  double EnergyChangeAt(const double* z) const {
    double force, residual, energy_change;
    StateAt(z, &force, &residual, &energy_change);
    return energy_change;
  }

  double solve_seconds() const { return solve_seconds_; }

 private:
  const FusedEnergy* energy_;
  SparseCholesky* factor_;
  std::vector<double> anchor_;
  double weight_ = 1.0;
  CompensatedSum reference_;
  mutable std::vector<double> x_, gradient_x_, last_z_;
  mutable bool has_last_ = false;
  mutable double last_force_ = 0.0, last_residual_ = 0.0;
  mutable double last_energy_change_ = 0.0;
  mutable double solve_seconds_ = 0.0;
};

// Reports the true energy and max force of every subproblem iteration to the
// shared force criterion, and ends the subproblem once its own max force is
// below the step's target. Requires update_state_every_iteration.
class StepCallback final : public ceres::IterationCallback {
 public:
  StepCallback(ForceToleranceCallback* force_callback,
               const ProximalEnergy* function, const double* z)
      : force_callback_(force_callback), function_(function), z_(z) {}

  void StartStep(double target) {
    target_ = target;
    solved_ = false;
  }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    double force, residual, energy_change;
    function_->StateAt(z_, &force, &residual, &energy_change);
    ceres::IterationSummary true_state = iteration;
    true_state.cost = energy_change;
    true_state.gradient_max_norm = force;
    const ceres::CallbackReturnType result = (*force_callback_)(true_state);
    if (result != ceres::SOLVER_CONTINUE) return result;
    if (residual <= target_) {
      solved_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

  bool solved() const { return solved_; }

 private:
  ForceToleranceCallback* force_callback_;
  const ProximalEnergy* function_;
  const double* z_;
  double target_ = 0.0;
  bool solved_ = false;
};

// P = H_clipped(x) + w I (+ the floor of PreconditionerOptions on every
// spring), re-factorised when w has moved by more than a factor
// kRefactorWeightRatio since the last factorisation or the last step's
// subproblem took more than kRefactorIterations iterations.
constexpr double kRefactorWeightRatio = 2.0;
constexpr int64_t kRefactorIterations = 30;
// The run has stalled (at the precision floor) when this many steps in a
// row, accepted or repeated, have neither lowered the lowest max force nor
// the energy by more than kStallEnergy of it (the max force of a flow need
// not fall while it drifts along a valley; its energy always does).
constexpr int kStallSteps = 100;
constexpr double kStallEnergy = 1e-13;

}  // namespace

void RelaxWithGradientFlow(const Network& network, const RelaxOptions& options,
                           ConvergenceMonitor* monitor, std::vector<double>* u,
                           RelaxSummary* summary) {
  const GradientFlowOptions& flow = options.flow;
  const double floor =
      options.preconditioned.ForNetwork(network).transverse_stiffness;
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  std::vector<double> x(n), z(n, 0.0), x_new(n), velocity(n), gradient(n);
  energy.ToParameters(*u, x.data());
  // v_0 = -grad E(x_0), the flow's velocity at the start.
  energy.Evaluate(x.data(), gradient.data());
  for (int64_t i = 0; i < n; ++i) velocity[i] = -gradient[i];

  SpringHessian hessian(network);
  const auto analysis_start = Clock::now();
  SparseCholesky factor(hessian, options.preconditioned.ordering,
                        options.preconditioned.precision, options.threads);
  double factorization_seconds = SecondsSince(analysis_start);
  ProximalEnergy function(&energy, &factor);
  ceres::GradientProblem problem(
      new CeresFirstOrderFunction<ProximalEnergy>(&function));

  ceres::GradientProblemSolver::Options solver_options;
  SetLineSearchOptions(options, ceres::LBFGS, &solver_options);
  solver_options.max_lbfgs_rank = options.preconditioned.lbfgs_rank;
  solver_options.update_state_every_iteration = true;
  ForceToleranceCallback force_callback(monitor);
  StepCallback callback(&force_callback, &function, z.data());
  solver_options.callbacks.push_back(&callback);
  std::vector<double> x_checkpoint(n);
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    function.ToDisplacements(z.data(), x_checkpoint.data());
    energy.FromParameters(x_checkpoint.data(), &checkpoint->displacement);
    checkpoint->evaluations = force_callback.evaluations();
    checkpoint->restarts = summary->restarts;
  });

  double h = flow.initial_time_step;
  double previous_h = h;
  double factored_weight = -1.0;
  int64_t last_step_iterations = 0;
  double lowest_force = std::numeric_limits<double>::infinity();
  int steps_without_progress = 0;

  // Factorises P for weight w at x; false if no shift makes it positive
  // definite.
  const auto factorize = [&](double weight) {
    const auto start = Clock::now();
    hessian.Assemble(x.data(), HessianKind::kClipped, 0.0, floor);
    hessian.AddToDiagonal(weight);
    bool ok = false;
    double extra = 1e-6 * hessian.mean_diagonal();
    for (int attempt = 0; attempt < 6 && !ok; ++attempt) {
      ++summary->factorizations;
      ok = factor.Factorize(hessian);
      if (!ok) {
        hessian.AddToDiagonal(extra);
        extra *= 100.0;
      }
    }
    factorization_seconds += SecondsSince(start);
    factored_weight = weight;
    return ok;
  };

  RunSegments(
      options, monitor, &force_callback,
      [&](int max_iterations, double max_seconds) {
        SegmentResult total;
        const double start = monitor->ElapsedSeconds();
        for (;;) {
          const double seconds_left =
              max_seconds - (monitor->ElapsedSeconds() - start);
          if (seconds_left <= 0.0 || total.iterations >= max_iterations) {
            total.termination_type = ceres::NO_CONVERGENCE;
            total.message = seconds_left <= 0.0
                                ? "Maximum solver time reached."
                                : "Maximum number of iterations reached.";
            return total;
          }
          const double weight = 1.0 / h;
          if (factored_weight < 0.0 ||
              factored_weight > kRefactorWeightRatio * weight ||
              weight > kRefactorWeightRatio * factored_weight ||
              last_step_iterations > kRefactorIterations) {
            if (!factorize(weight)) {
              total.termination_type = ceres::FAILURE;
              total.message =
                  "the clipped Hessian plus 1/h is not positive definite";
              return total;
            }
          }
          const double anchor_energy = function.SetAnchor(x.data(), weight);
          std::fill(z.begin(), z.end(), 0.0);
          force_callback.StartSegment(summary->iterations + total.iterations,
                                      summary->evaluations + total.evaluations,
                                      anchor_energy);
          callback.StartStep(
              std::max(flow.subproblem_tolerance * flow.error_tolerance / h,
                       0.1 * options.force_tolerance));
          solver_options.max_num_iterations = static_cast<int>(
              std::min<int64_t>(flow.max_subproblem_iterations,
                                max_iterations - total.iterations));
          solver_options.max_solver_time_in_seconds = seconds_left;
          const SegmentResult part =
              SolveGradientSegment(solver_options, problem, z.data());
          total.iterations += part.iterations;
          total.evaluations += part.evaluations;
          total.gradient_evaluations += part.gradient_evaluations;
          total.evaluation_seconds += part.evaluation_seconds;
          total.line_search_seconds += part.line_search_seconds;
          total.minimizer_other_seconds += part.minimizer_other_seconds;
          last_step_iterations = part.iterations;
          function.ToDisplacements(z.data(), x_new.data());
          const double energy_drop = -function.EnergyChangeAt(z.data());
          if (force_callback.lowest_max_force() < lowest_force ||
              energy_drop > kStallEnergy * std::fabs(anchor_energy)) {
            lowest_force = force_callback.lowest_max_force();
            steps_without_progress = 0;
          } else if (++steps_without_progress >= kStallSteps) {
            x.swap(x_new);
            total.termination_type = ceres::FAILURE;
            total.message = "no step of the last " +
                            std::to_string(kStallSteps) +
                            " lowered the max force: " + part.message;
            return total;
          }
          if (force_callback.met() || force_callback.function_tolerance_met()) {
            x.swap(x_new);
            summary->flow_time += h;
            ++summary->flow_steps;
            total.termination_type = ceres::CONVERGENCE;
            total.message = part.message;
            return total;
          }
          if (!callback.solved()) {
            const bool out_of_budget =
                total.iterations >= max_iterations ||
                monitor->ElapsedSeconds() - start >= max_seconds;
            if (out_of_budget) {
              // Keep the partial step: it lowered the subproblem's f.
              x.swap(x_new);
              total.termination_type = ceres::NO_CONVERGENCE;
              total.message = part.message;
              return total;
            }
            // The subproblem did not reach its target (iteration cap or a
            // line search at the precision floor): a smaller step.
            ++summary->flow_rejected_steps;
            h *= 0.25;
            if (h < 1e-12 * flow.initial_time_step) {
              total.termination_type = ceres::FAILURE;
              total.message =
                  "the step's subproblem fails at every h: " + part.message;
              return total;
            }
            continue;
          }
          // LTE = h^2 / (h + h_prev) max |v_n - v_{n-1}|.
          double change = 0.0;
          for (int64_t i = 0; i < n; ++i) {
            const double v = (x_new[i] - x[i]) / h;
            change = std::max(change, std::fabs(v - velocity[i]));
          }
          const double local_error = h * h / (h + previous_h) * change;
          const double ratio =
              local_error > 0.0
                  ? 0.9 * std::sqrt(flow.error_tolerance / local_error)
                  : flow.max_step_growth;
          if (local_error > 2.0 * flow.error_tolerance) {
            ++summary->flow_rejected_steps;
            h *= std::max(0.2, ratio);
            continue;
          }
          for (int64_t i = 0; i < n; ++i) velocity[i] = (x_new[i] - x[i]) / h;
          x.swap(x_new);
          summary->flow_time += h;
          ++summary->flow_steps;
          previous_h = h;
          h *= std::min(flow.max_step_growth, std::max(0.2, ratio));
        }
      },
      summary);
  energy.FromParameters(x.data(), u);
  summary->factor_nonzeros = factor.factor_nonzeros();
  summary->linear_solver_seconds = factorization_seconds;
  summary->solve_seconds = function.solve_seconds();
  char note[256];
  std::snprintf(note, sizeof(note),
                " [%lld flow steps (%lld repeated), flow time %.3g, last h "
                "%.3g, %d factorisations, nnz(L) %lld]",
                static_cast<long long>(summary->flow_steps),
                static_cast<long long>(summary->flow_rejected_steps),
                summary->flow_time, previous_h, summary->factorizations,
                static_cast<long long>(summary->factor_nonzeros));
  summary->termination_message += note;
}

}  // namespace gelnet
