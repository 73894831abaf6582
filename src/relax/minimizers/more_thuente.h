// The line search of More and Thuente (ACM Trans. Math. Software 20, 286
// (1994)), as in MINPACK's MCSRCH/MCSTEP and in the L-BFGS code of Liu and
// Nocedal (Math. Program. 45, 503 (1989)), which the paper ran.
//
// Along a descent direction d from x, phi(a) = f(x + a d). The search looks
// for a step a satisfying the strong Wolfe conditions
//
//   phi(a) <= phi(0) + ftol a phi'(0)        (sufficient decrease)
//   |phi'(a)| <= gtol |phi'(0)|              (curvature)
//
// keeping an interval of uncertainty [stx, sty] that contains such a step,
// and choosing each trial step by safeguarded cubic and quadratic
// interpolation (MoreThuenteStep). Internal to the relax layer.
#ifndef GELNET_RELAX_MINIMIZERS_MORE_THUENTE_H_
#define GELNET_RELAX_MINIMIZERS_MORE_THUENTE_H_

#include <functional>

namespace gelnet {

// The constants of Liu and Nocedal's LBFGS routine (its common block LB3 and
// its call of MCSRCH).
struct MoreThuenteOptions {
  double ftol = 1e-4;
  double gtol = 0.9;
  // Relative width of the interval of uncertainty at which the search ends.
  double xtol = 1e-16;
  double min_step = 1e-20;
  double max_step = 1e20;
  // Evaluations of phi per search.
  int max_evaluations = 20;
};

// MCSRCH's INFO, the reason a search ended.
enum class MoreThuenteStatus {
  // 1: both Wolfe conditions hold.
  kConverged,
  // 0: the direction is not a descent direction, or the input is invalid;
  // phi was not evaluated.
  kInvalidInput,
  // 2: the interval of uncertainty is narrower than xtol.
  kIntervalTooSmall,
  // 3: max_evaluations reached.
  kMaxEvaluations,
  // 4, 5: the step is at min_step / max_step.
  kAtMinStep,
  kAtMaxStep,
  // 6: rounding errors prevent progress.
  kRoundingErrors,
  // phi declined to be evaluated (an evaluation budget outside the search).
  kBudgetExhausted,
};

const char* MoreThuenteStatusToString(MoreThuenteStatus status);

struct MoreThuenteResult {
  MoreThuenteStatus status = MoreThuenteStatus::kInvalidInput;
  // The last step at which phi was evaluated (the search always ends right
  // after an evaluation, except with kInvalidInput and kBudgetExhausted),
  // with phi and phi' there.
  double step = 0.0;
  double value = 0.0;
  double derivative = 0.0;
  int evaluations = 0;
};

// Evaluates phi(a) and phi'(a); returns false to stop the search before the
// evaluation (then the result is kBudgetExhausted and `step` is meaningless).
using LineFunction =
    std::function<bool(double step, double* value, double* derivative)>;

// Searches from phi(0) = value0, phi'(0) = derivative0 < 0 with first trial
// step `initial_step` > 0.
MoreThuenteResult MoreThuenteSearch(const LineFunction& phi, double value0,
                                    double derivative0, double initial_step,
                                    const MoreThuenteOptions& options = {});

// MCSTEP: one safeguarded step and update of the interval of uncertainty.
// (stx, fx, dx) is the step with the least value so far, (sty, fy, dy) the
// other end of the interval, (stp, fp, dp) the current trial; on return stp
// is the next trial step. Returns false (nothing changed) on inconsistent
// input. Exposed for tests.
bool MoreThuenteStep(double* stx, double* fx, double* dx, double* sty,
                     double* fy, double* dy, double* stp, double fp, double dp,
                     bool* bracketed, double min_step, double max_step);

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_MORE_THUENTE_H_
