#include "relax/minimizers/gradient.h"

#include "ceres/first_order_function.h"
#include "ceres/gradient_problem.h"
#include "ceres/gradient_problem_solver.h"
#include "relax/kernels/fused_energy.h"
#include "relax/minimizers/ceres_common.h"

namespace gelnet {
namespace {

// f(x) = E(x) - E_ref and its gradient, E from the fused kernel.
class ReferencedFusedEnergy final : public ceres::FirstOrderFunction {
 public:
  explicit ReferencedFusedEnergy(const FusedEnergy* energy) : energy_(energy) {}

  bool Evaluate(const double* parameters, double* cost,
                double* gradient) const override {
    *cost = energy_->Evaluate(parameters, gradient).Minus(reference_);
    return true;
  }
  int NumParameters() const override {
    return static_cast<int>(energy_->num_parameters());
  }

  // Makes E(x) the reference; returns it.
  double ResetReference(const double* x) {
    reference_ = energy_->Evaluate(x, nullptr);
    return reference_.Result();
  }

 private:
  const FusedEnergy* energy_;
  CompensatedSum reference_;
};

ceres::LineSearchDirectionType Direction(MinimizerType type) {
  switch (type) {
    case MinimizerType::kSteepestDescent:
      return ceres::STEEPEST_DESCENT;
    case MinimizerType::kNonlinearCg:
      return ceres::NONLINEAR_CONJUGATE_GRADIENT;
    default:
      break;
  }
  return ceres::LBFGS;
}

}  // namespace

void RelaxWithGradientProblem(const Network& network,
                              const RelaxOptions& options,
                              ConvergenceMonitor* monitor,
                              std::vector<double>* u, RelaxSummary* summary) {
  const FusedEnergy energy(network, options.threads);
  std::vector<double> x(energy.num_parameters());
  energy.ToParameters(*u, x.data());
  // The problem owns the function; keep a pointer to reset its reference.
  auto* function = new ReferencedFusedEnergy(&energy);
  ceres::GradientProblem problem(function);

  ceres::GradientProblemSolver::Options solver_options;
  SetLineSearchOptions(options, Direction(options.minimizer), &solver_options);
  ForceToleranceCallback callback(monitor);
  solver_options.callbacks.push_back(&callback);
  // x is current in the callbacks (update_state_every_iteration).
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    energy.FromParameters(x.data(), &checkpoint->displacement);
    checkpoint->evaluations = callback.evaluations();
    checkpoint->restarts = summary->restarts;
  });

  RunSegments(
      options, monitor, &callback,
      [&](int max_iterations, double max_seconds) {
        callback.StartSegment(summary->iterations, summary->evaluations,
                              function->ResetReference(x.data()));
        solver_options.max_num_iterations = max_iterations;
        solver_options.max_solver_time_in_seconds = max_seconds;
        return SolveGradientSegment(solver_options, problem, x.data());
      },
      summary);
  energy.FromParameters(x.data(), u);
}

}  // namespace gelnet
