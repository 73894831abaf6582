#include "relax/minimizers/newton_trust_region.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "relax/kernels/fused_energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/linalg/preconditioner.h"
#include "relax/linalg/sparse_cholesky.h"
#include "relax/linalg/steihaug_cg.h"
#include "relax/minimizers/gradient.h"
#include "util/clock.h"

namespace gelnet {
namespace {

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (const double value : v) m = std::max(m, std::fabs(value));
  return m;
}

double Dot(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

// Consecutive rejected steps after which the run ends as stalled: each one
// shrinks the radius by at least 4, so 40 of them take it down by 1e24.
constexpr int kMaxRejectionsInARow = 40;

}  // namespace

void RelaxWithNewtonTrustRegion(const Network& network,
                                const RelaxOptions& options,
                                ConvergenceMonitor* monitor,
                                std::vector<double>* u, RelaxSummary* summary) {
  const NewtonTrustRegionOptions& tr = options.newton_tr;
  int64_t warmup_iterations = 0;
  if (tr.warmup_force > options.force_tolerance) {
    // Plain L-BFGS first, on the same monitor (clock, trace, progress).
    RelaxOptions warmup = options;
    warmup.minimizer = MinimizerType::kFusedLbfgs;
    warmup.force_tolerance = tr.warmup_force;
    monitor->set_force_tolerance(warmup.force_tolerance);
    RelaxWithGradientProblem(network, warmup, monitor, u, summary);
    monitor->set_force_tolerance(options.force_tolerance);
    warmup_iterations = summary->iterations;
    summary->warmup_iterations = warmup_iterations;
    if (monitor->stop_requested() ||
        summary->termination == Termination::kMaxWallSeconds ||
        summary->termination == Termination::kMaxIterations) {
      return;
    }
  }
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  std::vector<double> x(n), g(n), p(n), trial(n), trial_g(n), z(n);
  energy.ToParameters(*u, x.data());
  SpringHessian hessian(network);
  CholeskyPreconditioner preconditioner(network, options);
  SparseCholesky* factor = preconditioner.factor();
  double solve_seconds = 0.0, hessian_seconds = 0.0;

  auto evaluate = [&](const std::vector<double>& at,
                      std::vector<double>* grad) {
    const auto t0 = Clock::now();
    const CompensatedSum e = energy.Evaluate(at.data(), grad->data());
    summary->evaluation_seconds += SecondsSince(t0);
    ++summary->evaluations;
    ++summary->gradient_evaluations;
    return e;
  };
  const LinearOperator multiply = [&](const double* v, double* y) {
    const auto t0 = Clock::now();
    hessian.Multiply(v, y);
    hessian_seconds += SecondsSince(t0);
    ++summary->hessian_vector_products;
  };
  const LinearOperator precondition = [&](const double* r, double* out) {
    const auto t0 = Clock::now();
    factor->Solve(r, out);
    solve_seconds += SecondsSince(t0);
  };

  CompensatedSum e = evaluate(x, &g);
  double radius = -1.0;  // set from the first preconditioned gradient
  int64_t iteration = warmup_iterations;
  int rejections_in_a_row = 0;
  int accepted_since_factorization = tr.refactorize_every;
  bool assembled = false;
  SteihaugExit last_exit = SteihaugExit::kZeroGradient;
  for (;;) {
    // A rejected step left the point as it was observed: it is not
    // observed again (nor can the function tolerance have come to hold).
    const bool converged = rejections_in_a_row == 0 &&
                           monitor->Observe(iteration, e.Result(), MaxAbs(g));
    if (const std::optional<Termination> stop =
            monitor->StopTest(converged, iteration, options)) {
      summary->termination = *stop;
      summary->termination_message = StopMessage(*stop);
      break;
    }
    if (accepted_since_factorization >= tr.refactorize_every) {
      if (!preconditioner.Refresh(x.data())) {
        summary->termination = Termination::kStalled;
        summary->termination_message =
            "the preconditioner is not positive definite even with a shift "
            "of 1e10 preconditioner_shift";
        break;
      }
      accepted_since_factorization = 0;
    }
    if (!assembled) {
      const auto t0 = Clock::now();
      hessian.Assemble(x.data(), HessianKind::kFull, 0.0);
      hessian_seconds += SecondsSince(t0);
      assembled = true;
    }
    if (radius < 0.0) {
      precondition(g.data(), z.data());
      radius = tr.initial_radius * std::sqrt(std::max(0.0, Dot(g, z)));
    }
    SteihaugOptions cg;
    cg.relative_tolerance = std::min(tr.cg_tolerance, std::sqrt(MaxAbs(g)));
    cg.max_iterations = tr.max_cg_iterations;
    const SteihaugResult step = SolveTrustRegionSubproblem(
        n, g.data(), multiply, precondition, radius, cg, p.data());
    last_exit = step.exit;
    // No coordinate moves more than max_step: the model along the scaled
    // step s p is s g'p + s^2 p'Hp / 2.
    const double largest = MaxAbs(p);
    const double scale = largest > options.newton.max_step
                             ? options.newton.max_step / largest
                             : 1.0;
    for (int64_t i = 0; i < n; ++i) {
      p[i] *= scale;
      trial[i] = x[i] + p[i];
    }
    const double predicted = -(scale * step.gradient_dot_step +
                               0.5 * scale * scale * step.curvature);
    const double step_norm = scale * step.step_norm;
    const CompensatedSum trial_e = evaluate(trial, &trial_g);
    double actual = -trial_e.Minus(e);
    // Below the rounding of E the decrease is the trapezoidal rule on the
    // gradients, and a step must lower the max force too: at the rounding
    // floor of the gradient the force stops falling, the steps are
    // rejected, and the run ends as stalled.
    const bool below_rounding = predicted < 1e-12 * std::fabs(e.Result());
    if (below_rounding) actual = -0.5 * (Dot(g, p) + Dot(trial_g, p));
    const double rho = predicted > 0.0 && std::isfinite(actual)
                           ? actual / predicted
                           : -std::numeric_limits<double>::infinity();
    const bool at_boundary =
        scale == 1.0 && (step.exit == SteihaugExit::kBoundary ||
                         step.exit == SteihaugExit::kNegativeCurvature);
    if (rho < 0.25) {
      radius = 0.25 * std::min(radius, step_norm > 0.0 ? step_norm : radius);
    } else if (rho > 0.75 && at_boundary) {
      radius = std::min(2.0 * radius, 1e300);
    }
    if (rho > tr.accept_ratio && std::isfinite(trial_e.Result()) &&
        (!below_rounding || MaxAbs(trial_g) < MaxAbs(g))) {
      x.swap(trial);
      g.swap(trial_g);
      e = trial_e;
      ++iteration;
      ++accepted_since_factorization;
      rejections_in_a_row = 0;
      assembled = false;
    } else {
      ++summary->rejected_steps;
      if (++rejections_in_a_row >= kMaxRejectionsInARow) {
        summary->termination = Termination::kStalled;
        char message[200];
        std::snprintf(message, sizeof(message),
                      "%d trust-region steps in a row were rejected (radius "
                      "%.3e, last ratio %.3e): the rounding of E",
                      kMaxRejectionsInARow, radius, rho);
        summary->termination_message = message;
        break;
      }
    }
  }
  summary->iterations = iteration;
  summary->factorizations = preconditioner.factorizations();
  summary->factor_nonzeros = preconditioner.factor_nonzeros();
  summary->linear_solver_seconds = preconditioner.factorization_seconds();
  summary->solve_seconds = solve_seconds;
  summary->floppy_nodes = preconditioner.floppy_nodes();
  summary->rigidity_seconds = preconditioner.rigidity_seconds();
  summary->minimizer_other_seconds =
      std::max(0.0, monitor->ElapsedSeconds() - summary->evaluation_seconds -
                        summary->linear_solver_seconds -
                        summary->rigidity_seconds - solve_seconds);
  char note[320];
  std::snprintf(
      note, sizeof(note),
      " [%lld rejected steps, %lld Hessian-vector products (%.2f s with "
      "assembly), %d factorisations, nnz(L) %lld, factorisation %.2f s, "
      "triangular solves %.2f s, last subproblem: %s]",
      static_cast<long long>(summary->rejected_steps),
      static_cast<long long>(summary->hessian_vector_products), hessian_seconds,
      summary->factorizations, static_cast<long long>(summary->factor_nonzeros),
      summary->linear_solver_seconds, solve_seconds,
      SteihaugExitToString(last_exit));
  summary->termination_message += note;
  energy.FromParameters(x.data(), u);
}

}  // namespace gelnet
