#include "relax/minimizers/preconditioned_lbfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "ceres/gradient_problem.h"
#include "ceres/gradient_problem_solver.h"
#include "relax/linalg/sparse_cholesky.h"
#include "relax/minimizers/ceres_common.h"
#include "relax/minimizers/gradient.h"
#include "util/clock.h"

namespace gelnet {
namespace {

// Reports the TRUE max force (of grad_x E, not grad_z f) to the shared
// force-criterion callback, and ends a segment when the refresh rule asks
// for a new preconditioner:
//  - the max force falls below the next of PreconditionerOptions::
//    refresh_forces;
//  - the max force has not halved for refresh_stall_iterations iterations
//    (of the network's PerNetwork settings: with_vacancies on networks with
//    vacancies).
// Requires Ceres' update_state_every_iteration, so that *z is the current
// point when the callback runs.
class RefreshCallback final : public ceres::IterationCallback {
 public:
  RefreshCallback(ForceToleranceCallback* force_callback,
                  const PreconditionedEnergy* function, const double* z,
                  const PreconditionerOptions& options,
                  const PreconditionerOptions::PerNetwork& per_network)
      : force_callback_(force_callback),
        function_(function),
        z_(z),
        thresholds_(options.refresh_forces),
        stall_iterations_(per_network.refresh_stall_iterations) {
    std::sort(thresholds_.begin(), thresholds_.end(), std::greater<double>());
  }

  void StartSegment(double reference_energy) {
    reference_energy_ = reference_energy;
    refresh_requested_ = false;
  }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& iteration) override {
    const double force = function_->MaxForceAt(z_);
    ceres::IterationSummary true_force = iteration;
    true_force.gradient_max_norm = force;
    last_energy_ = iteration.cost + reference_energy_;
    last_force_ = force;
    const ceres::CallbackReturnType result = (*force_callback_)(true_force);
    if (result != ceres::SOLVER_CONTINUE) return result;
    // Thresholds already passed at the start of a segment do not count.
    bool refresh = false;
    while (next_threshold_ < thresholds_.size() &&
           force < thresholds_[next_threshold_]) {
      ++next_threshold_;
      refresh = iteration.iteration > 0;
    }
    if (iteration.iteration == 0 || force < 0.5 * mark_force_) {
      mark_force_ = force;
      mark_iteration_ = iteration.iteration;
    }
    if (stall_iterations_ > 0 &&
        iteration.iteration - mark_iteration_ >= stall_iterations_) {
      refresh = true;
    }
    if (!refresh) return ceres::SOLVER_CONTINUE;
    refresh_requested_ = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

  bool refresh_requested() const { return refresh_requested_; }
  double last_energy() const { return last_energy_; }
  double last_force() const { return last_force_; }

 private:
  ForceToleranceCallback* force_callback_;
  const PreconditionedEnergy* function_;
  const double* z_;
  std::vector<double> thresholds_;
  int stall_iterations_;
  size_t next_threshold_ = 0;
  double reference_energy_ = 0.0;
  double mark_force_ = 0.0;
  int64_t mark_iteration_ = 0;
  double last_energy_ = 0.0;
  double last_force_ = 0.0;
  bool refresh_requested_ = false;
};

}  // namespace

// ---------------------------------------------------------------------------

// ---------------------------------------------------------------------------

PreconditionedEnergy::PreconditionedEnergy(const FusedEnergy* energy,
                                           Preconditioner* preconditioner)
    : energy_(energy),
      preconditioner_(preconditioner),
      base_(energy->num_parameters(), 0.0),
      x_(energy->num_parameters()),
      gradient_x_(energy->num_parameters()),
      last_z_(energy->num_parameters()) {}

void PreconditionedEnergy::ToDisplacements(const double* z, double* x) const {
  const auto start = Clock::now();
  preconditioner_->MapStep(z, base_.data(), x);
  solve_seconds_ += SecondsSince(start);
}

void PreconditionedEnergy::Evaluate(const double* z, double* cost,
                                    double* gradient) const {
  ToDisplacements(z, x_.data());
  const CompensatedSum energy = energy_->Evaluate(
      x_.data(), gradient != nullptr ? gradient_x_.data() : nullptr);
  *cost = energy.Minus(reference_);
  if (gradient == nullptr) return;
  const auto start = Clock::now();
  preconditioner_->MapGradient(gradient_x_.data(), gradient, &last_max_force_);
  solve_seconds_ += SecondsSince(start);
  std::memcpy(last_z_.data(), z, sizeof(double) * num_parameters());
}

double PreconditionedEnergy::Rebase(const double* x) {
  std::memcpy(base_.data(), x, sizeof(double) * num_parameters());
  reference_ = energy_->Evaluate(x, nullptr);
  last_max_force_ = -1.0;
  return reference_.Result();
}

double PreconditionedEnergy::MaxForceAt(const double* z) const {
  if (last_max_force_ < 0.0 ||
      std::memcmp(z, last_z_.data(), sizeof(double) * num_parameters()) != 0) {
    std::vector<double> gradient(num_parameters());
    double cost;
    Evaluate(z, &cost, gradient.data());
  }
  return last_max_force_;
}

// ---------------------------------------------------------------------------

void RelaxWithPreconditionedLbfgs(const Network& network,
                                  const RelaxOptions& options,
                                  ConvergenceMonitor* monitor,
                                  std::vector<double>* u,
                                  RelaxSummary* summary) {
  RelaxWithPreconditionedLbfgs(network, options, monitor, u, summary,
                               MakePreconditioner);
}

void RelaxWithPreconditionedLbfgs(
    const Network& network, const RelaxOptions& options,
    ConvergenceMonitor* monitor, std::vector<double>* u, RelaxSummary* summary,
    const PreconditionerFactory& make_preconditioner) {
  // The shift (read by the preconditioner), stall rule and warm-up of this
  // network: intact or with_vacancies, chosen once here.
  const PreconditionerOptions::PerNetwork& per_network =
      options.preconditioned.ForNetwork(network);
  // Checkpoints carry {phase, warm-up iterations} in state_integers
  // ({kInWarmUp, 0}; or {kPreconditioned, the warm-up's
  // iterations}), so that a run killed in the warm-up finishes it when
  // resumed and one killed after it reports its length. A checkpoint
  // without them (written before they were) counts as after the warm-up.
  enum Phase : int64_t { kInWarmUp = 0, kPreconditioned = 1 };
  const RelaxCheckpoint* resumed = monitor->resumed_from();
  // Iterations the warm-up did in earlier sessions, and whether it goes on.
  int64_t warmup_done = 0;
  bool in_warmup =
      options.preconditioned.warmup_force > options.force_tolerance ||
      per_network.warmup_iterations > 0;
  if (resumed != nullptr) {
    const std::vector<int64_t>& state = resumed->state_integers;
    if (state.size() == 2 && state[0] == kInWarmUp) {
      warmup_done = resumed->iterations;
    } else {
      in_warmup = false;
      if (state.size() == 2) summary->warmup_iterations = state[1];
    }
  }
  if (in_warmup && per_network.warmup_iterations > 0 &&
      warmup_done >= per_network.warmup_iterations) {
    // Its iteration budget was used up before the checkpoint.
    in_warmup = false;
    summary->warmup_iterations = per_network.warmup_iterations;
  }
  if (in_warmup) {
    // Plain L-BFGS first, with the same monitor (clock, trace, progress).
    RelaxOptions warmup = options;
    warmup.minimizer = MinimizerType::kFusedLbfgs;
    warmup.force_tolerance =
        std::max(options.preconditioned.warmup_force, options.force_tolerance);
    if (per_network.warmup_iterations > 0) {
      // options.max_iterations already excludes the earlier sessions'.
      warmup.max_iterations = static_cast<int>(std::min<int64_t>(
          options.max_iterations, per_network.warmup_iterations - warmup_done));
    }
    // RunSegments adds its counts and times to *summary; the preconditioned
    // segments below add theirs and overwrite the termination.
    monitor->set_force_tolerance(warmup.force_tolerance);
    monitor->set_checkpoint_outer_state({kInWarmUp, 0});
    RelaxWithGradientProblem(network, warmup, monitor, u, summary);
    monitor->set_force_tolerance(options.force_tolerance);
    summary->warmup_iterations = warmup_done + summary->iterations;
    if (summary->termination == Termination::kForceTolerance &&
        warmup.force_tolerance <= options.force_tolerance) {
      monitor->set_checkpoint_outer_state({});
      summary->termination_message += " [converged in the plain warm-up]";
      return;
    }
    // Stopped on request in the warm-up: no factorisation for nothing.
    if (monitor->stop_requested()) {
      monitor->set_checkpoint_outer_state({});
      return;
    }
  }
  monitor->set_checkpoint_outer_state(
      {kPreconditioned, summary->warmup_iterations});
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  std::vector<double> x(n), z(n, 0.0);
  energy.ToParameters(*u, x.data());
  const std::unique_ptr<Preconditioner> preconditioner =
      make_preconditioner(network, options);
  PreconditionedEnergy function(&energy, preconditioner.get());
  // The problem owns its (thin) function.
  ceres::GradientProblem problem(
      new CeresFirstOrderFunction<PreconditionedEnergy>(&function));

  ceres::GradientProblemSolver::Options solver_options;
  SetLineSearchOptions(options, ceres::LBFGS, &solver_options);
  solver_options.max_lbfgs_rank = options.preconditioned.lbfgs_rank;
  solver_options.update_state_every_iteration = true;
  ForceToleranceCallback force_callback(monitor);
  RefreshCallback callback(&force_callback, &function, z.data(),
                           options.preconditioned, per_network);
  solver_options.callbacks.push_back(&callback);
  // z is current in the callbacks; x = x_base + M z.
  std::vector<double> x_checkpoint(n);
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    function.ToDisplacements(z.data(), x_checkpoint.data());
    energy.FromParameters(x_checkpoint.data(), &checkpoint->displacement);
    checkpoint->evaluations = force_callback.evaluations();
    checkpoint->restarts = summary->restarts;
  });

  // A factorisation that failed is tried again by the next segment (a
  // restart); a later success leaves no trace of the failure but the
  // segment's message.
  bool factorize = true;
  RunSegments(
      options, monitor, &force_callback,
      [&](int max_iterations, double max_seconds) {
        SegmentResult total;
        const double start = monitor->ElapsedSeconds();
        for (;;) {
          if (factorize) {
            if (!preconditioner->Refresh(x.data())) {
              total.termination_type = ceres::FAILURE;
              total.message =
                  "the preconditioner is not positive definite even with a "
                  "shift of 1e10 preconditioner_shift";
              return total;
            }
            factorize = false;
          }
          const double reference = function.Rebase(x.data());
          std::fill(z.begin(), z.end(), 0.0);
          force_callback.StartSegment(summary->iterations + total.iterations,
                                      summary->evaluations + total.evaluations,
                                      reference);
          callback.StartSegment(reference);
          const double seconds_left =
              max_seconds - (monitor->ElapsedSeconds() - start);
          if (seconds_left <= 0.0) {
            total.termination_type = ceres::NO_CONVERGENCE;
            total.message = "Maximum solver time reached.";
            return total;
          }
          solver_options.max_num_iterations =
              static_cast<int>(max_iterations - total.iterations);
          solver_options.max_solver_time_in_seconds = seconds_left;
          const SegmentResult part =
              SolveGradientSegment(solver_options, problem, z.data());
          function.ToDisplacements(z.data(), x.data());
          total.iterations += part.iterations;
          total.evaluations += part.evaluations;
          total.gradient_evaluations += part.gradient_evaluations;
          total.evaluation_seconds += part.evaluation_seconds;
          total.line_search_seconds += part.line_search_seconds;
          total.minimizer_other_seconds += part.minimizer_other_seconds;
          total.termination_type = part.termination_type;
          total.message = part.message;
          if (!callback.refresh_requested()) return total;
          RelaxSummary::Refresh refresh;
          refresh.iteration = summary->iterations + total.iterations;
          refresh.energy_before = energy.Evaluate(x.data(), nullptr).Result();
          refresh.max_force = callback.last_force();
          factorize = true;
          if (!preconditioner->Refresh(x.data())) {
            total.termination_type = ceres::FAILURE;
            total.message =
                "a refreshed preconditioner is not positive definite";
            return total;
          }
          factorize = false;
          // z = 0 at the new base: x, and so E, are unchanged.
          refresh.energy_after = function.Rebase(x.data());
          summary->refreshes.push_back(refresh);
        }
      },
      summary);
  energy.FromParameters(x.data(), u);
  monitor->set_checkpoint_outer_state({});
  summary->factorizations = preconditioner->factorizations();
  summary->full_factorizations = preconditioner->full_factorizations();
  summary->factor_nonzeros = preconditioner->factor_nonzeros();
  summary->linear_solver_seconds = preconditioner->factorization_seconds();
  summary->solve_seconds = function.solve_seconds();
  summary->floppy_nodes = preconditioner->floppy_nodes();
  summary->rigidity_seconds = preconditioner->rigidity_seconds();
  char note[256];
  std::snprintf(note, sizeof(note),
                " [%lld warm-up iterations, %s preconditioner: %d "
                "factorisations (%d of the full Hessian), nnz(L) %lld, "
                "factorisation %.2f s, triangular solves %.2f s]",
                static_cast<long long>(summary->warmup_iterations),
                PreconditionerTypeToString(options.preconditioned.type),
                summary->factorizations, preconditioner->full_factorizations(),
                static_cast<long long>(summary->factor_nonzeros),
                summary->linear_solver_seconds, summary->solve_seconds);
  summary->termination_message += note;
}

}  // namespace gelnet
