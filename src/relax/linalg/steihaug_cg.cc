#include "relax/linalg/steihaug_cg.h"

#include <algorithm>
#include <cmath>

namespace gelnet {
namespace {

double Dot(int64_t n, const double* a, const double* b) {
  double sum = 0.0;
  for (int64_t i = 0; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

// tau > 0 with ||p + tau d||_P = radius, from pp = p'Pp, pd = p'Pd,
// dd = d'Pd: dd tau^2 + 2 pd tau + (pp - radius^2) = 0, pp <= radius^2. The
// root written without cancellation (pd may have either sign).
double BoundaryStep(double pp, double pd, double dd, double radius) {
  const double c = pp - radius * radius;  // <= 0
  const double disc = std::sqrt(std::max(0.0, pd * pd - dd * c));
  if (pd <= 0.0) return (disc - pd) / dd;
  return -c / (pd + disc);
}

}  // namespace

const char* SteihaugExitToString(SteihaugExit exit) {
  switch (exit) {
    case SteihaugExit::kConverged:
      return "converged";
    case SteihaugExit::kNegativeCurvature:
      return "negative_curvature";
    case SteihaugExit::kBoundary:
      return "boundary";
    case SteihaugExit::kMaxIterations:
      return "max_iterations";
    case SteihaugExit::kZeroGradient:
      return "zero_gradient";
  }
  return "unknown";
}

SteihaugResult SolveTrustRegionSubproblem(int64_t n, const double* g,
                                          const LinearOperator& hessian,
                                          const LinearOperator& precondition,
                                          double radius,
                                          const SteihaugOptions& options,
                                          double* p) {
  SteihaugResult result;
  std::vector<double> r(g, g + n), z(n), d(n), ad(n);
  std::fill(p, p + n, 0.0);
  precondition(r.data(), z.data());
  ++result.preconditioner_applications;
  double rz = Dot(n, r.data(), z.data());
  result.gradient_norm = std::sqrt(std::max(0.0, rz));
  if (!(rz > 0.0)) return result;  // g = 0: p = 0, m = 0
  const double tolerance = options.relative_tolerance * result.gradient_norm;
  for (int64_t i = 0; i < n; ++i) d[i] = -z[i];
  double pp = 0.0, pd = 0.0, dd = rz;
  result.exit = SteihaugExit::kMaxIterations;
  for (;;) {
    hessian(d.data(), ad.data());
    ++result.products;
    const double curvature = Dot(n, d.data(), ad.data());
    if (!(curvature > 0.0)) {
      // Non-positive curvature along d: the model falls without bound along
      // it; go to the boundary.
      const double tau = BoundaryStep(pp, pd, dd, radius);
      for (int64_t i = 0; i < n; ++i) {
        p[i] += tau * d[i];
        r[i] += tau * ad[i];
      }
      pp = radius * radius;
      result.exit = SteihaugExit::kNegativeCurvature;
      break;
    }
    const double alpha = rz / curvature;
    const double pp_next = pp + 2.0 * alpha * pd + alpha * alpha * dd;
    if (pp_next >= radius * radius) {
      const double tau = BoundaryStep(pp, pd, dd, radius);
      for (int64_t i = 0; i < n; ++i) {
        p[i] += tau * d[i];
        r[i] += tau * ad[i];
      }
      pp = radius * radius;
      result.exit = SteihaugExit::kBoundary;
      break;
    }
    for (int64_t i = 0; i < n; ++i) {
      p[i] += alpha * d[i];
      r[i] += alpha * ad[i];
    }
    pp = pp_next;
    precondition(r.data(), z.data());
    ++result.preconditioner_applications;
    const double rz_next = Dot(n, r.data(), z.data());
    if (std::sqrt(std::max(0.0, rz_next)) <= tolerance) {
      result.exit = SteihaugExit::kConverged;
      break;
    }
    if (result.products >= options.max_iterations) break;
    const double beta = rz_next / rz;
    pd = beta * (pd + alpha * dd);
    dd = rz_next + beta * beta * dd;
    for (int64_t i = 0; i < n; ++i) d[i] = -z[i] + beta * d[i];
    rz = rz_next;
  }
  // r = g + A p throughout, so p'A p = p'(r - g).
  result.gradient_dot_step = Dot(n, g, p);
  result.curvature = Dot(n, p, r.data()) - result.gradient_dot_step;
  result.model_value = result.gradient_dot_step + 0.5 * result.curvature;
  result.step_norm = std::sqrt(std::max(0.0, pp));
  return result;
}

}  // namespace gelnet
