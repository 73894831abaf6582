#include "relax/minimizers/newton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "relax/kernels/fused_energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/linalg/sparse_cholesky.h"
#include "util/clock.h"

namespace gelnet {
namespace {

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (const double value : v) m = std::max(m, std::fabs(value));
  return m;
}

}  // namespace

void RelaxWithNewton(const Network& network, const RelaxOptions& options,
                     ConvergenceMonitor* monitor, std::vector<double>* u,
                     RelaxSummary* summary) {
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  std::vector<double> x(n), g(n), p(n), trial(n), trial_g(n);
  energy.ToParameters(*u, x.data());
  SpringHessian hessian(network);
  auto start = Clock::now();
  SparseCholesky factor(hessian, options.preconditioned.ordering,
                        FactorPrecision::kDouble, options.threads);
  double linear_seconds = SecondsSince(start);

  auto evaluate = [&](const std::vector<double>& at,
                      std::vector<double>* grad) {
    const auto t0 = Clock::now();
    const CompensatedSum e = energy.Evaluate(at.data(), grad->data());
    summary->evaluation_seconds += SecondsSince(t0);
    ++summary->evaluations;
    ++summary->gradient_evaluations;
    return e;
  };

  CompensatedSum e = evaluate(x, &g);
  double tau = 0.0;
  int64_t iteration = 0;
  for (;;) {
    const bool converged = monitor->Observe(iteration, e.Result(), MaxAbs(g));
    if (const std::optional<Termination> stop =
            monitor->StopTest(converged, iteration, options)) {
      summary->termination = *stop;
      summary->termination_message = StopMessage(*stop);
      break;
    }
    // Modified Newton: the smallest tried shift that factorises.
    start = Clock::now();
    tau = tau < 1e-8 ? 0.0 : tau / 4.0;
    bool factorized = false;
    for (int attempt = 0; attempt < 40 && !factorized; ++attempt) {
      hessian.Assemble(x.data(), HessianKind::kFull, tau);
      ++summary->factorizations;
      factorized = factor.Factorize(hessian);
      if (!factorized) tau = std::max(4.0 * tau, 1e-3);
    }
    if (!factorized) {
      linear_seconds += SecondsSince(start);
      summary->termination = Termination::kStalled;
      summary->termination_message = "no shift made the Hessian factorisable";
      break;
    }
    factor.Solve(g.data(), p.data());
    linear_seconds += SecondsSince(start);
    const double largest = MaxAbs(p);
    const double scale = largest > options.newton.max_step
                             ? options.newton.max_step / largest
                             : 1.0;
    double slope = 0.0;
    for (int64_t i = 0; i < n; ++i) {
      p[i] *= -scale;
      slope += g[i] * p[i];
    }
    bool accepted = false;
    double step = 1.0;
    CompensatedSum trial_e;
    for (int halving = 0; halving < 40; ++halving, step *= 0.5) {
      for (int64_t i = 0; i < n; ++i) trial[i] = x[i] + step * p[i];
      trial_e = evaluate(trial, &trial_g);
      const double decrease = trial_e.Minus(e);
      if (decrease <= options.line_search.sufficient_decrease * step * slope &&
          std::isfinite(decrease)) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      summary->termination = Termination::kStalled;
      summary->termination_message =
          "the line search found no decrease along the Newton direction";
      break;
    }
    x.swap(trial);
    g.swap(trial_g);
    e = trial_e;
    ++iteration;
  }
  summary->iterations = iteration;
  summary->linear_solver_seconds = linear_seconds;
  summary->factor_nonzeros = factor.factor_nonzeros();
  summary->minimizer_other_seconds =
      std::max(0.0, monitor->ElapsedSeconds() - summary->evaluation_seconds -
                        linear_seconds);
  char note[160];
  std::snprintf(note, sizeof(note),
                " [%d factorisations, nnz(L) %lld, factorisation %.2f s]",
                summary->factorizations,
                static_cast<long long>(summary->factor_nonzeros),
                linear_seconds);
  summary->termination_message += note;
  energy.FromParameters(x.data(), u);
}

}  // namespace gelnet
