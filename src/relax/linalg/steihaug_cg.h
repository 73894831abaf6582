// The trust-region subproblem of newton_trust_region by Steihaug-Toint
// truncated conjugate gradients (internal to the relax layer).
#ifndef GELNET_RELAX_LINALG_STEIHAUG_CG_H_
#define GELNET_RELAX_LINALG_STEIHAUG_CG_H_

#include <cstdint>
#include <functional>
#include <vector>

namespace gelnet {

// y = A v for the model's Hessian A (any symmetric matrix, indefinite too).
using LinearOperator = std::function<void(const double* v, double* y)>;

struct SteihaugOptions {
  // CG stops when ||r||_{P^-1} <= relative_tolerance ||g||_{P^-1}, r = g + A p
  // the model's gradient at p. Requires 0 < relative_tolerance < 1.
  double relative_tolerance = 0.1;
  // ... or after this many products with A. Requires >= 1.
  int max_iterations = 1000;
};

// Why SolveTrustRegionSubproblem stopped.
enum class SteihaugExit {
  kConverged,          // the residual test: an interior (inexact) Newton step
  kNegativeCurvature,  // d'A d <= 0: followed to the boundary
  kBoundary,           // the next CG iterate would leave the region
  kMaxIterations,      // the last CG iterate, inside the region
  kZeroGradient,       // g = 0 (in the P^-1 norm): p = 0
};

const char* SteihaugExitToString(SteihaugExit exit);

struct SteihaugResult {
  SteihaugExit exit = SteihaugExit::kZeroGradient;
  // Products with A (= CG iterations) and applications of P^-1.
  int products = 0;
  int preconditioner_applications = 0;
  // m(p) = g'p + p'A p / 2 at the returned p (<= 0), and its two terms.
  double model_value = 0.0;
  double gradient_dot_step = 0.0;  // g'p
  double curvature = 0.0;          // p'A p
  // ||p||_P = sqrt(p'P p), from the CG recurrences.
  double step_norm = 0.0;
  // ||g||_{P^-1} = sqrt(g'P^-1 g).
  double gradient_norm = 0.0;
};

// Approximately minimises the quadratic model
//   m(p) = g'p + (1/2) p'A p   subject to   ||p||_P = sqrt(p'P p) <= radius
// by preconditioned conjugate gradients from p = 0 (Steihaug 1983, Toint
// 1981; Conn, Gould and Toint, "Trust-Region Methods", Algorithm 7.5.1):
// with z = P^-1 r, d_0 = -z_0,
//   alpha = r'z / d'A d,  p += alpha d,  r += alpha A d,
//   beta = r'z (new) / r'z (old),  d = -z + beta d,
// where p'Pp, p'Pd and d'Pd follow from the recurrences
//   p'Pp += 2 alpha p'Pd + alpha^2 d'Pd,
//   p'Pd = beta (p'Pd + alpha d'Pd),  d'Pd = r'z + beta^2 d'Pd,
// so P itself is never applied, only P^-1. The P-norms of the iterates grow
// monotonically, so the first iterate outside the region, or a direction of
// non-positive curvature d'A d <= 0, ends the iteration at the boundary:
// p + tau d with ||p + tau d||_P = radius, tau > 0. The model decreases at
// every iteration, so m(p) <= m(Cauchy point) < 0 unless g = 0.
// `precondition(r, z)` computes z = P^-1 r for a symmetric positive definite
// P. p (size n) receives the step.
SteihaugResult SolveTrustRegionSubproblem(int64_t n, const double* g,
                                          const LinearOperator& hessian,
                                          const LinearOperator& precondition,
                                          double radius,
                                          const SteihaugOptions& options,
                                          double* p);

}  // namespace gelnet

#endif  // GELNET_RELAX_LINALG_STEIHAUG_CG_H_
