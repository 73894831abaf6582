#include "relax/minimizers/more_thuente.h"

#include <algorithm>
#include <cmath>

namespace gelnet {

const char* MoreThuenteStatusToString(MoreThuenteStatus status) {
  switch (status) {
    case MoreThuenteStatus::kConverged:
      return "strong Wolfe conditions hold";
    case MoreThuenteStatus::kInvalidInput:
      return "not a descent direction";
    case MoreThuenteStatus::kIntervalTooSmall:
      return "interval of uncertainty below xtol";
    case MoreThuenteStatus::kMaxEvaluations:
      return "20 evaluations without a Wolfe step";
    case MoreThuenteStatus::kAtMinStep:
      return "step at its lower bound";
    case MoreThuenteStatus::kAtMaxStep:
      return "step at its upper bound";
    case MoreThuenteStatus::kRoundingErrors:
      return "rounding errors prevent progress";
    case MoreThuenteStatus::kBudgetExhausted:
      return "evaluation budget exhausted";
  }
  return "unknown";
}

// The four cases of More and Thuente (1994), Section 4, with theta, gamma the
// cubic interpolating (stx, fx, dx) and (stp, fp, dp):
//
//   theta = 3 (fx - fp) / (stp - stx) + dx + dp
//   gamma = sqrt(theta^2 - dx dp)   (signed towards the minimiser)
//   cubic step   stpc = stx + r (stp - stx), r = (gamma - dx + theta) /
//                                                 (2 gamma - dx + dp)
//   quadratic    stpq = stx + dx / ((fx - fp) / (stp - stx) + dx) / 2
//                       (stp - stx)   (case 1), secant steps otherwise.
bool MoreThuenteStep(double* stx, double* fx, double* dx, double* sty,
                     double* fy, double* dy, double* stp, double fp, double dp,
                     bool* bracketed, double min_step, double max_step) {
  if ((*bracketed &&
       (*stp <= std::min(*stx, *sty) || *stp >= std::max(*stx, *sty))) ||
      *dx * (*stp - *stx) >= 0.0 || max_step < min_step) {
    return false;
  }
  const double sgnd = dp * (*dx / std::fabs(*dx));
  double stpf = 0.0;
  bool bound = false;

  if (fp > *fx) {
    // Case 1: a higher value; the minimum is bracketed. The cubic step if
    // it is closer to stx than the quadratic step, else their mean.
    bound = true;
    const double theta = 3.0 * (*fx - fp) / (*stp - *stx) + *dx + dp;
    const double s =
        std::max({std::fabs(theta), std::fabs(*dx), std::fabs(dp)});
    double gamma =
        s * std::sqrt((theta / s) * (theta / s) - (*dx / s) * (dp / s));
    if (*stp < *stx) gamma = -gamma;
    const double p = (gamma - *dx) + theta;
    const double q = ((gamma - *dx) + gamma) + dp;
    const double r = p / q;
    const double stpc = *stx + r * (*stp - *stx);
    const double stpq =
        *stx +
        ((*dx / ((*fx - fp) / (*stp - *stx) + *dx)) / 2.0) * (*stp - *stx);
    stpf = std::fabs(stpc - *stx) < std::fabs(stpq - *stx)
               ? stpc
               : stpc + (stpq - stpc) / 2.0;
    *bracketed = true;
  } else if (sgnd < 0.0) {
    // Case 2: a lower value and derivatives of opposite sign; bracketed. The
    // cubic step if it is farther from stp than the secant step, else the
    // secant step.
    bound = false;
    const double theta = 3.0 * (*fx - fp) / (*stp - *stx) + *dx + dp;
    const double s =
        std::max({std::fabs(theta), std::fabs(*dx), std::fabs(dp)});
    double gamma =
        s * std::sqrt((theta / s) * (theta / s) - (*dx / s) * (dp / s));
    if (*stp > *stx) gamma = -gamma;
    const double p = (gamma - dp) + theta;
    const double q = ((gamma - dp) + gamma) + *dx;
    const double r = p / q;
    const double stpc = *stp + r * (*stx - *stp);
    const double stpq = *stp + (dp / (dp - *dx)) * (*stx - *stp);
    stpf = std::fabs(stpc - *stp) > std::fabs(stpq - *stp) ? stpc : stpq;
    *bracketed = true;
  } else if (std::fabs(dp) < std::fabs(*dx)) {
    // Case 3: a lower value, derivatives of the same sign, |phi'| falling.
    // The cubic step only if the cubic tends to infinity in the direction of
    // the step or its minimum lies beyond stp; otherwise a bound.
    bound = true;
    const double theta = 3.0 * (*fx - fp) / (*stp - *stx) + *dx + dp;
    const double s =
        std::max({std::fabs(theta), std::fabs(*dx), std::fabs(dp)});
    double gamma = s * std::sqrt(std::max(0.0, (theta / s) * (theta / s) -
                                                   (*dx / s) * (dp / s)));
    if (*stp > *stx) gamma = -gamma;
    const double p = (gamma - dp) + theta;
    const double q = (gamma + (*dx - dp)) + gamma;
    const double r = p / q;
    double stpc;
    if (r < 0.0 && gamma != 0.0) {
      stpc = *stp + r * (*stx - *stp);
    } else if (*stp > *stx) {
      stpc = max_step;
    } else {
      stpc = min_step;
    }
    const double stpq = *stp + (dp / (dp - *dx)) * (*stx - *stp);
    if (*bracketed) {
      stpf = std::fabs(*stp - stpc) < std::fabs(*stp - stpq) ? stpc : stpq;
    } else {
      stpf = std::fabs(*stp - stpc) > std::fabs(*stp - stpq) ? stpc : stpq;
    }
  } else {
    // Case 4: a lower value, derivatives of the same sign, |phi'| not
    // falling. Bracketed: the cubic step between stp and sty; otherwise a
    // bound.
    bound = false;
    if (*bracketed) {
      const double theta = 3.0 * (fp - *fy) / (*sty - *stp) + *dy + dp;
      const double s =
          std::max({std::fabs(theta), std::fabs(*dy), std::fabs(dp)});
      double gamma =
          s * std::sqrt((theta / s) * (theta / s) - (*dy / s) * (dp / s));
      if (*stp > *sty) gamma = -gamma;
      const double p = (gamma - dp) + theta;
      const double q = ((gamma - dp) + gamma) + *dy;
      const double r = p / q;
      stpf = *stp + r * (*sty - *stp);
    } else if (*stp > *stx) {
      stpf = max_step;
    } else {
      stpf = min_step;
    }
  }

  // The interval update does not depend on the new step.
  if (fp > *fx) {
    *sty = *stp;
    *fy = fp;
    *dy = dp;
  } else {
    if (sgnd < 0.0) {
      *sty = *stx;
      *fy = *fx;
      *dy = *dx;
    }
    *stx = *stp;
    *fx = fp;
    *dx = dp;
  }

  stpf = std::max(min_step, std::min(max_step, stpf));
  *stp = stpf;
  if (*bracketed && bound) {
    const double limit = *stx + 0.66 * (*sty - *stx);
    *stp = *sty > *stx ? std::min(limit, *stp) : std::max(limit, *stp);
  }
  return true;
}

// MCSRCH without its reverse communication: phi is called directly.
MoreThuenteResult MoreThuenteSearch(const LineFunction& phi, double value0,
                                    double derivative0, double initial_step,
                                    const MoreThuenteOptions& options) {
  MoreThuenteResult result;
  const double ftol = options.ftol, gtol = options.gtol, xtol = options.xtol;
  const double stpmin = options.min_step, stpmax = options.max_step;
  double stp = initial_step;
  if (stp <= 0.0 || ftol < 0.0 || gtol < 0.0 || xtol < 0.0 || stpmin < 0.0 ||
      stpmax < stpmin || options.max_evaluations <= 0 || !(derivative0 < 0.0)) {
    return result;
  }

  bool bracketed = false;
  bool stage1 = true;
  bool step_ok = true;  // MCSTEP's INFOC != 0
  const double finit = value0;
  const double dginit = derivative0;
  const double dgtest = ftol * dginit;
  double width = stpmax - stpmin;
  double width1 = width / 0.5;
  // (stx, fx, dgx): the best step so far; (sty, fy, dgy): the other end.
  double stx = 0.0, fx = finit, dgx = dginit;
  double sty = 0.0, fy = finit, dgy = dginit;
  double stmin = 0.0, stmax = 0.0;
  constexpr double kExtrapolation = 4.0;

  for (;;) {
    if (bracketed) {
      stmin = std::min(stx, sty);
      stmax = std::max(stx, sty);
    } else {
      stmin = stx;
      stmax = stp + kExtrapolation * (stp - stx);
    }
    stp = std::max(stp, stpmin);
    stp = std::min(stp, stpmax);
    // On an unusual termination, end at the best step found.
    if ((bracketed && (stp <= stmin || stp >= stmax)) ||
        result.evaluations >= options.max_evaluations - 1 || !step_ok ||
        (bracketed && stmax - stmin <= xtol * stmax)) {
      stp = stx;
    }

    double f = 0.0, dg = 0.0;
    if (!phi(stp, &f, &dg)) {
      result.status = MoreThuenteStatus::kBudgetExhausted;
      return result;
    }
    ++result.evaluations;
    result.step = stp;
    result.value = f;
    result.derivative = dg;
    const double ftest1 = finit + stp * dgtest;

    // Later tests override earlier ones, as in MCSRCH.
    bool done = false;
    if ((bracketed && (stp <= stmin || stp >= stmax)) || !step_ok) {
      result.status = MoreThuenteStatus::kRoundingErrors;
      done = true;
    }
    if (stp == stpmax && f <= ftest1 && dg <= dgtest) {
      result.status = MoreThuenteStatus::kAtMaxStep;
      done = true;
    }
    if (stp == stpmin && (f > ftest1 || dg >= dgtest)) {
      result.status = MoreThuenteStatus::kAtMinStep;
      done = true;
    }
    if (result.evaluations >= options.max_evaluations) {
      result.status = MoreThuenteStatus::kMaxEvaluations;
      done = true;
    }
    if (bracketed && stmax - stmin <= xtol * stmax) {
      result.status = MoreThuenteStatus::kIntervalTooSmall;
      done = true;
    }
    if (f <= ftest1 && std::fabs(dg) <= gtol * (-dginit)) {
      result.status = MoreThuenteStatus::kConverged;
      done = true;
    }
    if (done) return result;

    // Stage 1 seeks a step where the modified function
    // psi(a) = phi(a) - phi(0) - ftol a phi'(0) is <= 0 with psi' >= 0.
    if (stage1 && f <= ftest1 && dg >= std::min(ftol, gtol) * dginit) {
      stage1 = false;
    }
    if (stage1 && f <= fx && f > ftest1) {
      // Interpolate psi, not phi, while a lower value without sufficient
      // decrease has been found.
      double fm = f - stp * dgtest;
      double fxm = fx - stx * dgtest;
      double fym = fy - sty * dgtest;
      double dgm = dg - dgtest;
      double dgxm = dgx - dgtest;
      double dgym = dgy - dgtest;
      step_ok = MoreThuenteStep(&stx, &fxm, &dgxm, &sty, &fym, &dgym, &stp, fm,
                                dgm, &bracketed, stmin, stmax);
      fx = fxm + stx * dgtest;
      fy = fym + sty * dgtest;
      dgx = dgxm + dgtest;
      dgy = dgym + dgtest;
    } else {
      step_ok = MoreThuenteStep(&stx, &fx, &dgx, &sty, &fy, &dgy, &stp, f, dg,
                                &bracketed, stmin, stmax);
    }
    // Force a sufficient decrease of the interval.
    if (bracketed) {
      if (std::fabs(sty - stx) >= 0.66 * width1) stp = stx + 0.5 * (sty - stx);
      width1 = width;
      width = std::fabs(sty - stx);
    }
  }
}

}  // namespace gelnet
