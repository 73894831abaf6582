#include "relax/minimizers/paper_lbfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "relax/kernels/fused_energy.h"
#include "relax/minimizers/more_thuente.h"
#include "util/clock.h"

namespace gelnet {
namespace {

// a'b with four partial sums in a fixed order (deterministic).
double Dot(const double* a, const double* b, int64_t n) {
  double partial[4] = {0.0, 0.0, 0.0, 0.0};
  int64_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int k = 0; k < 4; ++k) partial[k] += a[i + k] * b[i + k];
  }
  for (; i < n; ++i) partial[0] += a[i] * b[i];
  return (partial[0] + partial[1]) + (partial[2] + partial[3]);
}

double MaxAbs(const std::vector<double>& v) {
  double largest = 0.0;
  for (double value : v) largest = std::max(largest, std::fabs(value));
  return largest;
}

std::string Sentence(const char* format, double a, double b) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

}  // namespace

// Liu and Nocedal's LBFGS, with x the free displacements, g = dE/dx and
// (s_i, y_i) = (x_{i+1} - x_i, g_{i+1} - g_i), rho_i = 1 / y_i's_i, the
// newest m pairs kept:
//
//   k = 0: d = -g,  first trial step 1 / |g|_2
//   k > 0: two-loop recursion for d = -H g,
//            q = -g;  for i newest..oldest: a_i = rho_i s_i'q, q -= a_i y_i
//            q *= s'y / y'y  (newest pair)
//            for i oldest..newest: b = rho_i y_i'q, q += (a_i - b) s_i
//          d = q, first trial step 1
//   More-Thuente search along d (ftol 1e-4, gtol 0.9, at most 20
//   evaluations); on success s = a d, y = g_new - g.
//
// Energies handed to the line search are E(x) - E(x_k), both compensated
// sums (CompensatedSum::Minus), so that the sufficient-decrease test sees
// changes far below the rounding of the total. A failed line search
// (Liu-Nocedal's IFLAG = -1) clears the memory and starts again from the
// best point, as the other minimisers restart (RelaxOptions::max_restarts);
// the evaluation cap is checked before every evaluation, and a search cut
// off by it leaves the last accepted iterate.
void RelaxWithPaperLbfgs(const Network& network, const RelaxOptions& options,
                         ConvergenceMonitor* monitor, std::vector<double>* u,
                         RelaxSummary* summary) {
  const Clock::time_point start = Clock::now();
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  const int memory = options.paper.memory;
  const int64_t max_evaluations = options.paper.max_evaluations;
  std::vector<double> x(n), g(n), x0(n), g0(n), d(n);
  std::vector<double> s(static_cast<size_t>(memory) * n);
  std::vector<double> y(static_cast<size_t>(memory) * n);
  std::vector<double> rho(memory), alpha(memory);
  energy.ToParameters(*u, x.data());
  summary->preprocessor_seconds = SecondsSince(start);

  const Clock::time_point loop_start = Clock::now();
  double evaluation_seconds = 0.0;
  int64_t evaluations = 0;
  auto evaluate = [&](const double* at, double* gradient) {
    const Clock::time_point t0 = Clock::now();
    const CompensatedSum e = energy.Evaluate(at, gradient);
    evaluation_seconds += SecondsSince(t0);
    ++evaluations;
    return e;
  };
  // The cap counts the evaluations of earlier sessions of a resumed run.
  const int64_t evaluations_before = monitor->resumed_from() != nullptr
                                         ? monitor->resumed_from()->evaluations
                                         : 0;
  const auto budget_left = [&]() {
    return max_evaluations <= 0 ||
           evaluations_before + evaluations < max_evaluations;
  };

  double max_force = 0.0;
  const auto report_evaluation_cap = [&]() {
    summary->termination = Termination::kMaxEvaluations;
    summary->termination_message = Sentence(
        "paper_lbfgs reached the evaluation limit of %.0f with max force "
        "%.3e.",
        static_cast<double>(max_evaluations), max_force);
  };

  CompensatedSum reference;
  double lowest_max_force = 0.0;
  double lowest_before_segment = std::numeric_limits<double>::infinity();
  int64_t iteration = 0;
  int pairs = 0;    // pairs stored, <= memory
  int newest = -1;  // slot of the newest pair
  bool fresh = true;

  // The checkpoint state: x, g, s, y, rho, then the reference energy's two
  // parts, the max force, the lowest max force and the lowest before the
  // current segment; integers n, m, pairs, newest, fresh. With it a resumed
  // run continues bit for bit as the uninterrupted one.
  const size_t state_size = static_cast<size_t>(2 * n) + 2 * s.size() +
                            static_cast<size_t>(memory) + 5;
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    energy.FromParameters(x.data(), &checkpoint->displacement);
    checkpoint->evaluations = evaluations;
    checkpoint->restarts = summary->restarts;
    std::vector<double>& state = checkpoint->state;
    state.clear();
    state.reserve(state_size);
    state.insert(state.end(), x.begin(), x.end());
    state.insert(state.end(), g.begin(), g.end());
    state.insert(state.end(), s.begin(), s.end());
    state.insert(state.end(), y.begin(), y.end());
    state.insert(state.end(), rho.begin(), rho.end());
    state.insert(state.end(),
                 {reference.sum(), reference.compensation(), max_force,
                  lowest_max_force, lowest_before_segment});
    checkpoint->state_integers = {n, memory, pairs, newest, fresh ? 1 : 0};
  });

  bool converged = false;
  const RelaxCheckpoint* resume = monitor->resumed_from();
  if (resume != nullptr && !resume->state.empty()) {
    const std::vector<int64_t>& integers = resume->state_integers;
    if (resume->state.size() != state_size || integers.size() != 5 ||
        integers[0] != n || integers[1] != memory) {
      throw std::invalid_argument(
          "paper_lbfgs: the checkpoint's state is of another network size or "
          "relax.paper_lbfgs_memory");
    }
    const double* state = resume->state.data();
    auto take = [&state](std::vector<double>* into) {
      std::copy(state, state + into->size(), into->begin());
      state += into->size();
    };
    take(&x);
    take(&g);
    take(&s);
    take(&y);
    take(&rho);
    reference = CompensatedSum::FromParts(state[0], state[1]);
    max_force = state[2];
    lowest_max_force = state[3];
    lowest_before_segment = state[4];
    pairs = static_cast<int>(integers[2]);
    newest = static_cast<int>(integers[3]);
    fresh = integers[4] != 0;
    converged = monitor->Observe(0, reference.Result(), max_force);
  } else {
    reference = evaluate(x.data(), g.data());
    max_force = MaxAbs(g);
    converged = monitor->Observe(0, reference.Result(), max_force);
    lowest_max_force = max_force;
  }
  while (!converged) {
    if (monitor->function_tolerance_met()) {
      summary->termination = Termination::kFunctionTolerance;
      summary->termination_message = Sentence(
          "paper_lbfgs met the function tolerance %g with max force "
          "%.3e.",
          options.function_tolerance, max_force);
      break;
    }
    if (iteration >= options.max_iterations) {
      summary->termination = Termination::kMaxIterations;
      summary->termination_message = Sentence(
          "paper_lbfgs reached the iteration limit of %.0f with max force "
          "%.3e.",
          static_cast<double>(options.max_iterations), max_force);
      break;
    }
    if (monitor->ElapsedSeconds() >= options.max_wall_seconds) {
      summary->termination = Termination::kMaxWallSeconds;
      summary->termination_message = Sentence(
          "paper_lbfgs reached the wall-clock limit of %g s with max force "
          "%.3e.",
          options.max_wall_seconds, max_force);
      break;
    }
    if (!budget_left()) {
      report_evaluation_cap();
      break;
    }

    double initial_step = 1.0;
    for (int64_t i = 0; i < n; ++i) d[i] = -g[i];
    if (fresh) {
      initial_step = 1.0 / std::sqrt(Dot(g.data(), g.data(), n));
    } else {
      int slot = newest;
      for (int k = 0; k < pairs; ++k) {
        const double* si = &s[static_cast<size_t>(slot) * n];
        const double* yi = &y[static_cast<size_t>(slot) * n];
        alpha[slot] = rho[slot] * Dot(si, d.data(), n);
        for (int64_t i = 0; i < n; ++i) d[i] -= alpha[slot] * yi[i];
        slot = slot == 0 ? memory - 1 : slot - 1;
      }
      const double* ys = &y[static_cast<size_t>(newest) * n];
      const double scale = 1.0 / (rho[newest] * Dot(ys, ys, n));
      for (int64_t i = 0; i < n; ++i) d[i] *= scale;
      for (int k = 0; k < pairs; ++k) {
        slot = slot == memory - 1 ? 0 : slot + 1;
        const double* si = &s[static_cast<size_t>(slot) * n];
        const double* yi = &y[static_cast<size_t>(slot) * n];
        const double beta = rho[slot] * Dot(yi, d.data(), n);
        for (int64_t i = 0; i < n; ++i) d[i] += (alpha[slot] - beta) * si[i];
      }
    }

    x0 = x;
    g0 = g;
    CompensatedSum trial_energy = reference;
    const LineFunction phi = [&](double step, double* value,
                                 double* derivative) {
      if (!budget_left()) return false;
      for (int64_t i = 0; i < n; ++i) x[i] = x0[i] + step * d[i];
      trial_energy = evaluate(x.data(), g.data());
      *value = trial_energy.Minus(reference);
      *derivative = Dot(g.data(), d.data(), n);
      return true;
    };
    const MoreThuenteResult search =
        MoreThuenteSearch(phi, 0.0, Dot(g0.data(), d.data(), n), initial_step);

    if (search.status == MoreThuenteStatus::kBudgetExhausted) {
      x = x0;
      g = g0;
      report_evaluation_cap();
      break;
    }
    if (search.status != MoreThuenteStatus::kConverged) {
      // Keep the point the search ended at only if it is not higher.
      if (search.evaluations == 0 || !(search.value <= 0.0)) {
        x = x0;
        g = g0;
      } else {
        reference = trial_energy;
        max_force = MaxAbs(g);
        lowest_max_force = std::min(lowest_max_force, max_force);
      }
      if (summary->restarts < options.max_restarts &&
          lowest_max_force < lowest_before_segment) {
        lowest_before_segment = lowest_max_force;
        ++summary->restarts;
        pairs = 0;
        newest = -1;
        fresh = true;
        continue;
      }
      summary->termination = Termination::kStalled;
      summary->termination_message =
          std::string("paper_lbfgs stalled: More-Thuente line search: ") +
          MoreThuenteStatusToString(search.status) +
          Sentence(" (max force %.3e, %.0f restarts).", max_force,
                   summary->restarts);
      break;
    }

    // Accepted: store s = a d and y = g - g0.
    ++iteration;
    newest = newest == memory - 1 ? 0 : newest + 1;
    pairs = std::min(pairs + 1, memory);
    double* s_new = &s[static_cast<size_t>(newest) * n];
    double* y_new = &y[static_cast<size_t>(newest) * n];
    for (int64_t i = 0; i < n; ++i) {
      s_new[i] = search.step * d[i];
      y_new[i] = g[i] - g0[i];
    }
    rho[newest] = 1.0 / Dot(y_new, s_new, n);
    fresh = false;
    reference = trial_energy;
    max_force = MaxAbs(g);
    lowest_max_force = std::min(lowest_max_force, max_force);
    converged = monitor->Observe(iteration, reference.Result(), max_force);
  }

  if (converged) {
    summary->termination = Termination::kForceTolerance;
    summary->termination_message =
        Sentence("paper_lbfgs met the force tolerance: max force %.3e < %.1e.",
                 max_force, options.force_tolerance);
  }
  summary->iterations = iteration;
  summary->evaluations = evaluations;
  summary->gradient_evaluations = evaluations;
  summary->evaluation_seconds = evaluation_seconds;
  summary->minimizer_other_seconds =
      SecondsSince(loop_start) - evaluation_seconds;
  energy.FromParameters(x.data(), u);
}

}  // namespace gelnet
