#include "relax/minimizers/fire.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "relax/kernels/fused_energy.h"
#include "util/clock.h"

namespace gelnet {
namespace {

std::string Sentence(const char* format, double a, double b) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

}  // namespace

// FIRE 2.0, Guenole et al., Comput. Mater. Sci. 175, 109584 (2020),
// Algorithm 2, with semi-implicit (symplectic) Euler integration, unit masses
// and the "initialdelay" variant. x are the free displacements, F = -dE/dx.
//
//   alpha = alpha_start, dt = dt_start, v = 0, N+ = N- = 0, F = F(x)
//   for i = 1, 2, ...:
//     P = F . v
//     if P > 0:
//       N+ += 1, N- = 0
//       if N+ > N_delay:  dt = min(dt f_inc, dt_max),  alpha *= f_alpha
//     else:
//       N+ = 0, N- += 1
//       if N- > N-_max: stop ("stalled")
//       if i >= N_delay (initialdelay: no reduction in the first steps):
//         if dt f_dec >= dt_min: dt *= f_dec
//         alpha = alpha_start
//       x -= 0.5 dt' v      (half-step correction: back to the middle of
//                            the last step; dt' the time step that step used)
//       v = 0
//     v += dt F                                   (semi-implicit Euler ...)
//     v = (1 - alpha) v + alpha |v| F / |F|       (mixing, after the update)
//     s = dt v;  if max_i |s_i| > max_step: s *= max_step / max_i |s_i|
//     x += s                                      (... with the new v)
//     F = F(x)  (one energy + gradient evaluation per step)
//     stop if max_i |F_i| < force_tolerance, or at the iteration / time cap
//
// The step limit shortens the effective time step dt' = dt |s| / |dt v| of
// that step only; dt itself is unchanged. The half-step correction uses dt'
// of the step that produced v (as LAMMPS' min_style fire does), i.e. it
// undoes half of the displacement actually made. |v + dt F|^2 is formed from
// |v|^2, F.v and |F|^2 (all non-negative terms whenever P > 0; v is exactly
// dt F otherwise), so a step takes one pass over the gradient after the
// evaluation and one over v and x.
void RelaxWithFire(const Network& network, const RelaxOptions& options,
                   ConvergenceMonitor* monitor, std::vector<double>* u,
                   RelaxSummary* summary) {
  const Clock::time_point start = Clock::now();
  const FusedEnergy energy(network, options.threads);
  const int64_t n = energy.num_parameters();
  // Allocated once: no heap allocation inside the loop.
  std::vector<double> x(n), v(n, 0.0), gradient(n);
  energy.ToParameters(*u, x.data());
  summary->preprocessor_seconds = SecondsSince(start);

  const Clock::time_point loop_start = Clock::now();
  double evaluation_seconds = 0.0;
  int64_t evaluations = 0;
  // E(x) and g = dE/dx; returns E and sets the max |g_i|, P = F.v and
  // |F|^2. Four partial sums per quantity break the add-latency chains (a
  // fixed order, so the result is deterministic).
  double max_force = 0.0, power = 0.0, force_squared = 0.0;
  auto evaluate = [&]() {
    const Clock::time_point t0 = Clock::now();
    const double e = energy.Evaluate(x.data(), gradient.data()).Result();
    evaluation_seconds += SecondsSince(t0);
    ++evaluations;
    double fmax[4] = {0.0, 0.0, 0.0, 0.0};
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    double ff[4] = {0.0, 0.0, 0.0, 0.0};
    const double* g = gradient.data();
    const double* vel = v.data();
    int64_t i = 0;
    for (; i + 4 <= n; i += 4) {
      for (int k = 0; k < 4; ++k) {
        fmax[k] = std::max(fmax[k], std::fabs(g[i + k]));
        p[k] -= g[i + k] * vel[i + k];
        ff[k] += g[i + k] * g[i + k];
      }
    }
    for (; i < n; ++i) {
      fmax[0] = std::max(fmax[0], std::fabs(g[i]));
      p[0] -= g[i] * vel[i];
      ff[0] += g[i] * g[i];
    }
    max_force =
        std::max(std::max(fmax[0], fmax[1]), std::max(fmax[2], fmax[3]));
    power = (p[0] + p[1]) + (p[2] + p[3]);
    force_squared = (ff[0] + ff[1]) + (ff[2] + ff[3]);
    return e;
  };

  double dt = options.fire.dt_start;
  double alpha = options.fire.alpha_start;
  // Effective time step of the last step taken (after the step limit).
  double dt_last = 0.0;
  // |v|^2, kept up to date by the integration pass.
  double v_squared = 0.0;
  int64_t n_positive = 0;
  int64_t n_negative = 0;
  int64_t iteration = 0;
  // (Evaluate before Observe reads max_force: argument order is unspecified.)
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    energy.FromParameters(x.data(), &checkpoint->displacement);
    checkpoint->evaluations = evaluations;
  });
  double e = evaluate();
  bool converged = monitor->Observe(0, e, max_force);

  for (;;) {
    if (const std::optional<Termination> stop =
            monitor->StopTest(converged, iteration, options)) {
      summary->termination = *stop;
      summary->termination_message =
          StopSentence("FIRE", *stop, options, max_force);
      break;
    }
    ++iteration;

    if (power > 0.0) {
      ++n_positive;
      n_negative = 0;
      if (n_positive > options.fire.n_delay) {
        dt = std::min(dt * options.fire.f_inc, options.fire.dt_max);
        alpha *= options.fire.f_alpha;
      }
    } else {
      n_positive = 0;
      ++n_negative;
      if (n_negative > options.fire.n_negative_max) {
        --iteration;  // no step taken
        summary->termination = Termination::kStalled;
        summary->termination_message = Sentence(
            "FIRE stalled: more than %.0f consecutive steps with F.v <= 0, "
            "max force %.3e.",
            static_cast<double>(options.fire.n_negative_max), max_force);
        break;
      }
      if (iteration >= options.fire.n_delay) {
        if (dt * options.fire.f_dec >= options.fire.dt_min) {
          dt *= options.fire.f_dec;
        }
        alpha = options.fire.alpha_start;
      }
      const double back = 0.5 * dt_last;
      for (int64_t i = 0; i < n; ++i) {
        x[i] -= back * v[i];
        v[i] = 0.0;
      }
      power = 0.0;
      v_squared = 0.0;
    }

    // v <- v + dt F, then v <- (1 - alpha) v + alpha |v| F/|F|.
    const double new_v_squared =
        v_squared + 2.0 * dt * power + dt * dt * force_squared;
    const double mix =
        force_squared > 0.0
            ? alpha * std::sqrt(std::max(new_v_squared, 0.0) / force_squared)
            : 0.0;
    const double keep = 1.0 - alpha;
    // One pass: new v, x += dt v, max |v_i| and |v|^2; if the step limit
    // applies (rare: large forces early on), x is corrected afterwards.
    double v_max[2] = {0.0, 0.0};
    double vv[2] = {0.0, 0.0};
    {
      const double* g = gradient.data();
      double* vel = v.data();
      double* pos = x.data();
      int64_t i = 0;
      for (; i + 2 <= n; i += 2) {
        for (int k = 0; k < 2; ++k) {
          const double vi =
              keep * (vel[i + k] - dt * g[i + k]) - mix * g[i + k];
          vel[i + k] = vi;
          pos[i + k] += dt * vi;
          v_max[k] = std::max(v_max[k], std::fabs(vi));
          vv[k] += vi * vi;
        }
      }
      for (; i < n; ++i) {
        const double vi = keep * (vel[i] - dt * g[i]) - mix * g[i];
        vel[i] = vi;
        pos[i] += dt * vi;
        v_max[0] = std::max(v_max[0], std::fabs(vi));
        vv[0] += vi * vi;
      }
    }
    v_squared = vv[0] + vv[1];
    const double v_largest = std::max(v_max[0], v_max[1]);
    double dt_step = dt;
    if (dt * v_largest > options.fire.max_step) {
      dt_step = options.fire.max_step / v_largest;
      const double correction = dt_step - dt;
      for (int64_t i = 0; i < n; ++i) x[i] += correction * v[i];
    }
    dt_last = dt_step;

    e = evaluate();
    converged = monitor->Observe(iteration, e, max_force);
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
