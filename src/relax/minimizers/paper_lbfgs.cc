#include "relax/minimizers/paper_lbfgs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "relax/kernels/fused_energy.h"
#include "relax/kernels/thread_pool.h"
#include "relax/minimizers/more_thuente.h"
#include "relax/minimizers/paper_lbfgs_passes.h"
#include "util/clock.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gelnet {
namespace {

std::string Sentence(const char* format, double a, double b) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

// Zero-filled doubles on 2 MiB-aligned memory that Linux is asked to back
// with transparent huge pages (madvise; Debian's default THP mode only gives
// them to regions that ask): the passes stream about 16 vectors of 8 n bytes,
// and 4 KiB pages would cost a TLB miss every 512 doubles of each.
class LargeArray {
 public:
  explicit LargeArray(size_t size) {
    constexpr size_t kAlignment = size_t{2} << 20;
    const size_t bytes =
        std::max(kAlignment, (size * sizeof(double) + kAlignment - 1) /
                                 kAlignment * kAlignment);
    data_ = static_cast<double*>(std::aligned_alloc(kAlignment, bytes));
    if (data_ == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(data_, bytes, MADV_HUGEPAGE);  // a hint: ignored if refused
#endif
    std::fill(data_, data_ + size, 0.0);
  }
  ~LargeArray() { std::free(data_); }
  LargeArray(const LargeArray&) = delete;
  LargeArray& operator=(const LargeArray&) = delete;
  double* data() const { return data_; }

 private:
  double* data_ = nullptr;
};

// The checkpoint state's layout (state_integers[0]); layout 1, up to commit
// dc7ccd1, held x, g, the m s and y slots and rho, with the integers n, m,
// pairs, newest, fresh; a resume converts it.
constexpr int64_t kStateLayout = 2;

// The L-BFGS memory at iterate k: the pairs e = k - pairs .. k - 1,
// (s_e, y_e) = (step_e d_e, g_{e+1} - g_e), held as the directions d_e (m + 1
// slots, pair e in slot e mod (m + 1)) and the gradients g_e of the iterates
// (m + 2 slots, iterate e in slot e mod (m + 2)); y is never stored. The
// slots past the stored ones take the current search's direction and trial
// gradient, so a rejected trial overwrites nothing stored. By direction
// slot, the dot products the two-loop recursion needs:
//   dy[a][b] = d_a'y_b (a no newer than b),  yy[a][b] = y_a'y_b,
//   gd[a] = g'd_a,  gy[a] = g'y_a,  gg = g'g  for the current gradient g.
// Each is one dot product of vectors, taken when the later of the two was
// made, never a difference of dot products.
struct LbfgsMemory {
  explicit LbfgsMemory(int m)
      : memory(m),
        pair_slots(m + 1),
        gradient_slots(m + 2),
        step(pair_slots, 0.0),
        dy(static_cast<size_t>(pair_slots) * pair_slots, 0.0),
        yy(dy.size(), 0.0),
        gd(pair_slots, 0.0),
        gy(pair_slots, 0.0) {}
  // The direction slot of stored pair j (0 the oldest).
  int PairSlot(int j) const {
    return static_cast<int>((k - pairs + j) % pair_slots);
  }
  // The gradient slot of iterate k + offset.
  int GradientSlot(int64_t offset) const {
    return static_cast<int>((k + offset) % gradient_slots);
  }
  double& DY(int a, int b) {
    return dy[static_cast<size_t>(a) * pair_slots + b];
  }
  double& YY(int a, int b) {
    return yy[static_cast<size_t>(a) * pair_slots + b];
  }
  // The pairs that stay when one more is stored: the newest pairs, all of
  // them while fewer than m are stored, else all but the oldest.
  int Survivors() const { return std::min(pairs, memory - 1); }

  int memory;
  int pair_slots;
  int gradient_slots;
  int64_t k = 0;
  int pairs = 0;
  std::vector<double> step, dy, yy, gd, gy;
  double gg = 0.0;
};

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
// The recursion is taken in dot products (LbfgsMemory): with s_i = t_i d_i,
// q = -g - sum_{j done} a_j y_j and r = gamma q + sum_{i done} tau_i d_i,
//   a_i = (-g'd_i - sum_{j newer} a_j d_i'y_j) / d_i'y_i,
//   gamma = t_n d_n'y_n / y_n'y_n  (n the newest),
//   b_i = (gamma (-g'y_i - sum_j a_j y_i'y_j) + sum_{k older} tau_k d_k'y_i)
//         / (t_i d_i'y_i),  tau_i = (a_i - b_i) t_i,
//   d = -gamma g - sum_j gamma a_j y_j + sum_i tau_i d_i,
// the same algebra as the vector recursion (s_i'y_j is needed only for i no
// newer than j). Then one pass over memory forms d and the first trial point
// (LbfgsPasses::Direction), and one pass after each evaluation takes
// phi' = g'd and, in case the trial is accepted, the new pair's dot products
// with the pairs that stay (LbfgsPasses::AfterTrial).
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
  ThreadPool pool(options.threads);
  const int64_t n = energy.num_parameters();
  const int memory = options.paper.memory;
  LbfgsPasses passes(&pool, n, memory);
  LbfgsMemory lbfgs(memory);
  const size_t nn = static_cast<size_t>(n);
  // Every vector in one array, each on a 64-byte boundary: the current
  // iterate and the trial point (swapped, not copied, when a trial is
  // accepted), the direction slots and the gradient slots.
  const size_t stride = (nn + 7) / 8 * 8;
  const LargeArray store(
      static_cast<size_t>(2 + lbfgs.pair_slots + lbfgs.gradient_slots) *
      stride);
  double* x = store.data();
  double* x_trial = x + stride;
  const auto direction = [&](int slot) {
    return store.data() + static_cast<size_t>(2 + slot) * stride;
  };
  const auto gradient = [&](int slot) {
    return store.data() +
           static_cast<size_t>(2 + lbfgs.pair_slots + slot) * stride;
  };
  energy.ToParameters(*u, x);
  summary->preprocessor_seconds = SecondsSince(start);

  const Clock::time_point loop_start = Clock::now();
  double evaluation_seconds = 0.0;
  int64_t evaluations = 0;
  auto evaluate = [&](const double* at, double* g) {
    const Clock::time_point t0 = Clock::now();
    const CompensatedSum e = energy.Evaluate(at, g);
    evaluation_seconds += SecondsSince(t0);
    ++evaluations;
    return e;
  };
  // The cap counts the evaluations of earlier sessions of a resumed run.
  const int64_t max_evaluations = options.paper.max_evaluations;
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

  // The checkpoint state (layout kStateLayout), the pairs in their order
  // j = 0 (oldest) .. m-1, those past `pairs` zero:
  //   x, g                        2 n
  //   d_0 .. d_{m-1}              m n   (s_j = step_j d_j)
  //   g_0 .. g_{m-1}              m n   (the gradient where pair j starts:
  //                                      y_j = g_{j+1} - g_j, g_pairs = g)
  //   step_j                      m
  //   d_j'y_k, y_j'y_k            2 m^2 (row j, column k; d_j'y_k is
  //                                      used, and stored, for j <= k only)
  //   g'd_j, g'y_j, g'g           2 m + 1
  //   the reference energy's two parts, the max force, the lowest max force
  //   and the lowest before the current segment   5
  // and the integers kStateLayout, n, m, pairs. With it a resumed run
  // continues bit for bit as the uninterrupted one (the slots a vector sits
  // in change nothing).
  const size_t m = static_cast<size_t>(memory);
  const size_t state_size = (2 + 2 * m) * nn + m + 2 * m * m + 2 * m + 6;
  monitor->set_checkpoint_capture([&](RelaxCheckpoint* checkpoint) {
    energy.FromParameters(x, &checkpoint->displacement);
    checkpoint->evaluations = evaluations;
    checkpoint->restarts = summary->restarts;
    std::vector<double>& state = checkpoint->state;
    state.assign(state_size, 0.0);
    double* out = state.data();
    const double* g = gradient(lbfgs.GradientSlot(0));
    std::copy(x, x + nn, out);
    std::copy(g, g + nn, out + nn);
    out += 2 * nn;
    for (int j = 0; j < lbfgs.pairs; ++j) {
      const double* d = direction(lbfgs.PairSlot(j));
      const double* g_start = gradient(lbfgs.GradientSlot(j - lbfgs.pairs));
      std::copy(d, d + nn, out + j * nn);
      std::copy(g_start, g_start + nn, out + (m + j) * nn);
    }
    out += 2 * m * nn;
    for (int j = 0; j < lbfgs.pairs; ++j) {
      const int a = lbfgs.PairSlot(j);
      out[j] = lbfgs.step[a];
      for (int k = 0; k < lbfgs.pairs; ++k) {
        const int b = lbfgs.PairSlot(k);
        out[m + j * m + k] = k >= j ? lbfgs.DY(a, b) : 0.0;
        out[m + m * m + j * m + k] = lbfgs.YY(a, b);
      }
      out[m + 2 * m * m + j] = lbfgs.gd[a];
      out[2 * m + 2 * m * m + j] = lbfgs.gy[a];
    }
    out += 3 * m + 2 * m * m;
    *out++ = lbfgs.gg;
    *out++ = reference.sum();
    *out++ = reference.compensation();
    *out++ = max_force;
    *out++ = lowest_max_force;
    *out++ = lowest_before_segment;
    checkpoint->state_integers = {kStateLayout, n, memory, lbfgs.pairs};
  });

  bool converged = false;
  const RelaxCheckpoint* resume = monitor->resumed_from();
  if (resume != nullptr && !resume->state.empty()) {
    const std::vector<int64_t>& integers = resume->state_integers;
    const std::vector<double>& state = resume->state;
    // Layout 1 (up to dc7ccd1): x, g, m s slots, m y slots, rho, the five
    // scalars; integers n, m, pairs, newest, fresh.
    const size_t layout1_size = (2 + 2 * m) * nn + m + 5;
    const bool layout2 = integers.size() == 4 && integers[0] == kStateLayout &&
                         state.size() == state_size;
    const bool layout1 = integers.size() == 5 && state.size() == layout1_size;
    const int64_t state_n = layout2 ? integers[1] : layout1 ? integers[0] : -1;
    const int64_t state_m = layout2 ? integers[2] : layout1 ? integers[1] : -1;
    const int64_t state_pairs = layout2   ? integers[3]
                                : layout1 ? (integers[4] != 0 ? 0 : integers[2])
                                          : -1;
    if (state_n != n || state_m != memory || state_pairs < 0 ||
        state_pairs > memory ||
        (layout1 && state_pairs > 0 &&
         (integers[3] < 0 || integers[3] >= memory))) {
      throw std::invalid_argument(
          "paper_lbfgs: the checkpoint's state is of another network size or "
          "relax.paper_lbfgs_memory");
    }
    // The pairs go to slots 0 .. pairs-1, the current gradient to slot
    // `pairs`.
    lbfgs.pairs = static_cast<int>(state_pairs);
    lbfgs.k = lbfgs.pairs;
    const double* in = state.data();
    double* g = gradient(lbfgs.GradientSlot(0));
    std::copy(in, in + nn, x);
    std::copy(in + nn, in + 2 * nn, g);
    in += 2 * nn;
    if (layout2) {
      for (int j = 0; j < lbfgs.pairs; ++j) {
        std::copy(in + j * nn, in + (j + 1) * nn, direction(j));
        std::copy(in + (m + j) * nn, in + (m + j + 1) * nn, gradient(j));
      }
      in += 2 * m * nn;
      for (int j = 0; j < lbfgs.pairs; ++j) {
        lbfgs.step[j] = in[j];
        for (int k = 0; k < lbfgs.pairs; ++k) {
          lbfgs.DY(j, k) = in[m + j * m + k];
          lbfgs.YY(j, k) = in[m + m * m + j * m + k];
        }
        lbfgs.gd[j] = in[m + 2 * m * m + j];
        lbfgs.gy[j] = in[2 * m + 2 * m * m + j];
      }
      in += 3 * m + 2 * m * m;
      lbfgs.gg = *in++;
    } else {
      // Converted: s_j becomes d_j with step 1, the gradients where the
      // pairs start are rebuilt backwards, g_j = g_{j+1} - y_j, and the dot
      // products are taken from the stored vectors (rho is recomputed from
      // them). The run continues the same algorithm with this build's
      // rounding, not bit for bit as the earlier build would have.
      const int newest = static_cast<int>(integers[3]);
      std::vector<const double*> y(m);
      for (int j = 0; j < lbfgs.pairs; ++j) {
        const int old_slot = (newest - (lbfgs.pairs - 1 - j) + memory) % memory;
        std::copy(in + old_slot * nn, in + (old_slot + 1) * nn, direction(j));
        y[j] = in + (m + old_slot) * nn;
        lbfgs.step[j] = 1.0;
      }
      for (int j = lbfgs.pairs - 1; j >= 0; --j) {
        const double* g_end = gradient(j + 1);
        double* g_start = gradient(j);
        for (size_t i = 0; i < nn; ++i) g_start[i] = g_end[i] - y[j][i];
      }
      std::vector<const double*> a, b;
      for (int j = 0; j < lbfgs.pairs; ++j) {
        for (int k = 0; k < lbfgs.pairs; ++k) {
          a.insert(a.end(), {direction(j), y[j]});
          b.insert(b.end(), {y[k], y[k]});
        }
        a.insert(a.end(), {g, g});
        b.insert(b.end(), {direction(j), y[j]});
      }
      a.push_back(g);
      b.push_back(g);
      std::vector<double> dots(a.size());
      passes.Dots(static_cast<int>(a.size()), a.data(), b.data(), dots.data(),
                  nullptr, nullptr);
      const double* dot = dots.data();
      for (int j = 0; j < lbfgs.pairs; ++j) {
        for (int k = 0; k < lbfgs.pairs; ++k) {
          lbfgs.DY(j, k) = *dot++;
          lbfgs.YY(j, k) = *dot++;
        }
        lbfgs.gd[j] = *dot++;
        lbfgs.gy[j] = *dot++;
      }
      lbfgs.gg = *dot;
      in += 2 * m * nn + m;
    }
    reference = CompensatedSum::FromParts(in[0], in[1]);
    max_force = in[2];
    lowest_max_force = in[3];
    lowest_before_segment = in[4];
    converged = monitor->Observe(0, reference.Result(), max_force);
  } else {
    double* g = gradient(lbfgs.GradientSlot(0));
    reference = evaluate(x, g);
    const double* const gp = g;
    passes.Dots(1, &gp, &gp, &lbfgs.gg, g, &max_force);
    converged = monitor->Observe(0, reference.Result(), max_force);
    lowest_max_force = max_force;
  }

  std::vector<double> alpha(m), tau(m), c_d(m), c_y(m);
  // Direction's and AfterTrial's vectors: the directions of the stored
  // pairs and the gradients of their iterates, oldest first.
  std::vector<const double*> directions(m), gradients(m + 1);
  std::vector<double> trial_dots(5 + 4 * m);
  for (;;) {
    if (const std::optional<Termination> stop =
            monitor->StopTest(converged, iteration, options)) {
      summary->termination = *stop;
      summary->termination_message =
          StopSentence("paper_lbfgs", *stop, options, max_force);
      break;
    }
    if (!budget_left()) {
      report_evaluation_cap();
      break;
    }

    // The two-loop recursion in dot products (see above), then d and the
    // first trial point x + a0 d in one pass.
    const int stored = lbfgs.pairs;
    double initial_step = 1.0;
    double c_g = -1.0;
    if (stored == 0) {
      initial_step = 1.0 / std::sqrt(lbfgs.gg);
    } else {
      for (int i = stored - 1; i >= 0; --i) {
        const int a = lbfgs.PairSlot(i);
        double sq = -lbfgs.gd[a];
        for (int j = stored - 1; j > i; --j) {
          sq -= alpha[j] * lbfgs.DY(a, lbfgs.PairSlot(j));
        }
        alpha[i] = sq / lbfgs.DY(a, a);
      }
      const int newest = lbfgs.PairSlot(stored - 1);
      const double gamma = lbfgs.step[newest] * lbfgs.DY(newest, newest) /
                           lbfgs.YY(newest, newest);
      for (int i = 0; i < stored; ++i) {
        const int a = lbfgs.PairSlot(i);
        double yq = -lbfgs.gy[a];
        for (int j = stored - 1; j >= 0; --j) {
          yq -= alpha[j] * lbfgs.YY(a, lbfgs.PairSlot(j));
        }
        double yr = gamma * yq;
        for (int k = 0; k < i; ++k)
          yr += tau[k] * lbfgs.DY(lbfgs.PairSlot(k), a);
        const double beta = yr / (lbfgs.step[a] * lbfgs.DY(a, a));
        tau[i] = (alpha[i] - beta) * lbfgs.step[a];
      }
      c_g = -gamma;
      for (int i = 0; i < stored; ++i) {
        c_d[i] = tau[i];
        c_y[i] = -gamma * alpha[i];
      }
    }
    for (int j = 0; j < stored; ++j)
      directions[j] = direction(lbfgs.PairSlot(j));
    for (int j = 0; j <= stored; ++j) {
      gradients[j] = gradient(lbfgs.GradientSlot(j - stored));
    }
    double* g_trial = gradient(lbfgs.GradientSlot(1));
    const int new_slot = static_cast<int>(lbfgs.k % lbfgs.pair_slots);
    double* d = direction(new_slot);
    const double dg0 =
        passes.Direction(stored, gradients.data(), directions.data(), c_g,
                         c_d.data(), c_y.data(), x, initial_step, d, x_trial);
    // The step x_trial holds (it is x + a d for this a).
    double trial_step = initial_step;
    // AfterTrial's survivors: the newest pairs, and the gradients from the
    // first of them to g.
    const int survivors = lbfgs.Survivors();
    const double* const* survivor_directions =
        directions.data() + (stored - survivors);
    const double* const* survivor_gradients =
        gradients.data() + (stored - survivors);

    CompensatedSum trial_energy = reference;
    double trial_max_force = 0.0;
    const LineFunction phi = [&](double step, double* value,
                                 double* derivative) {
      if (!budget_left()) return false;
      if (step != trial_step) {
        passes.Trial(x, step, d, x_trial);
        trial_step = step;
      }
      trial_energy = evaluate(x_trial, g_trial);
      *value = trial_energy.Minus(reference);
      passes.AfterTrial(g_trial, d, survivors, survivor_gradients,
                        survivor_directions, trial_dots.data(),
                        &trial_max_force);
      *derivative = trial_dots[0];
      return true;
    };
    const MoreThuenteResult search =
        MoreThuenteSearch(phi, 0.0, dg0, initial_step);

    if (search.status == MoreThuenteStatus::kBudgetExhausted) {
      report_evaluation_cap();
      break;
    }
    if (search.status != MoreThuenteStatus::kConverged) {
      // Keep the point the search ended at only if it is not higher.
      if (search.evaluations > 0 && search.value <= 0.0) {
        std::swap(x, x_trial);
        ++lbfgs.k;
        lbfgs.gg = trial_dots[4];
        reference = trial_energy;
        max_force = trial_max_force;
        lowest_max_force = std::min(lowest_max_force, max_force);
      }
      if (summary->restarts < options.max_restarts &&
          lowest_max_force < lowest_before_segment) {
        lowest_before_segment = lowest_max_force;
        ++summary->restarts;
        lbfgs.pairs = 0;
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

    // Accepted: the new pair (s, y) = (a d, g_trial - g) in new_slot, with
    // its dot products with the pairs that stay, and g'd_j, g'y_j, g'g at
    // the new point.
    ++iteration;
    std::swap(x, x_trial);
    lbfgs.step[new_slot] = search.step;
    for (int j = 0; j < survivors; ++j) {
      const int b = lbfgs.PairSlot(stored - survivors + j);
      const double* dots = &trial_dots[5 + 4 * j];
      lbfgs.DY(b, new_slot) = dots[0];
      lbfgs.YY(b, new_slot) = dots[1];
      lbfgs.YY(new_slot, b) = dots[1];
      lbfgs.gd[b] = dots[2];
      lbfgs.gy[b] = dots[3];
    }
    lbfgs.gd[new_slot] = trial_dots[0];
    lbfgs.DY(new_slot, new_slot) = trial_dots[1];
    lbfgs.YY(new_slot, new_slot) = trial_dots[2];
    lbfgs.gy[new_slot] = trial_dots[3];
    lbfgs.gg = trial_dots[4];
    ++lbfgs.k;
    lbfgs.pairs = std::min(lbfgs.pairs + 1, memory);
    reference = trial_energy;
    max_force = trial_max_force;
    lowest_max_force = std::min(lowest_max_force, max_force);
    converged = monitor->Observe(iteration, reference.Result(), max_force);
  }

  summary->iterations = iteration;
  summary->evaluations = evaluations;
  summary->gradient_evaluations = evaluations;
  summary->evaluation_seconds = evaluation_seconds;
  summary->minimizer_other_seconds =
      SecondsSince(loop_start) - evaluation_seconds;
  energy.FromParameters(x, u);
}

}  // namespace gelnet
