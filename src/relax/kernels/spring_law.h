// The one spring law of gelnet: the energy, gradient, Hessian and Ceres
// residual of one harmonic spring, as tiny inline evaluators (after
// HOOMD-blue's EvaluatorBondHarmonic) that every kernel calls: the Ceres
// costs (spring_cost.h), EvaluateSpring (energy.h), the fused loop
// (fused_energy.cc) and the Hessian (spring_hessian.cc). Internal to the
// relax layer.
//
// A spring with bond vector d = D + u_b - u_a (D the exact reference vector,
// u the node displacements), length l = |d|, rest length l0 and stiffness k:
//
//   energy     E = (k/2) (l - l0)^2
//   tension    T = dE/dl = k (l - l0)
//   gradient   g = dE/dd = T d / l = k (1 - l0/l) d,  dE/du_b = g = -dE/du_a
//   Hessian    K = d2E/dd2 = k [ d d'/l^2 + (1 - l0/l) (I - d d'/l^2) ]
//                  (d2E/du_a2 = d2E/du_b2 = K, d2E/du_a du_b = -K); the second
//                  term, the geometric stiffness, is negative for a compressed
//                  spring (l < l0), so K is then indefinite. The clipped K
//                  replaces (1 - l0/l) by max(0, 1 - l0/l): positive
//                  semi-definite.
//   residual   r = sqrt(k) (l - l0), so E = r^2 / 2,
//              dr/dd = sqrt(k) d / l                      (the Ceres Jacobian).
//
// Every gradient of a function f(l) of the length alone is f'(l) d / l: one
// scale times d (LengthGradientScale). At l = 0 the spring has no direction:
// that scale, hence the gradient and the Jacobian, is zero (a valid
// subgradient), never NaN, and K = k I (finite) in both Hessian kinds.
//
// Rounding. The kernels evaluate these formulas in the operation order of the
// functions below and nowhere else, so they agree bit for bit on the same d:
//   length   sqrt(dx dx + dy dy), stretch l - l0;
//   gradient ((k stretch) / l) d, Jacobian (sqrt(k) / l) d (never the
//            algebraically equal k (1 - l0/l) d);
//   energy   ((k/2) stretch) stretch; the fused loop sums
//            TwiceSpringEnergy() = (k stretch) stretch over a block and halves
//            the block sum once, which equals the sum of SpringEnergy() terms
//            exactly except where a product underflows (halving is exact).
// At l = 0 the fused loop and the Ceres costs multiply d by the zero scale,
// EvaluateSpring() writes zeros (SpringGradient()): the same gradient except
// for the sign of a -0 component of d, and for a NaN d (NaN there, zeros
// here), so each keeps its own.
// How d itself is rounded is up to the caller: the fused loop, the Hessian
// and the Ceres costs form (D + u_b) - u_a, SpringVector() (energy.h)
// D + (u_b - u_a); the two may differ in the last bit.
//
// There is no single-precision path (the float kernels of linalg/ are
// triangular solves, not springs), so the law is written for double.
#ifndef GELNET_RELAX_KERNELS_SPRING_LAW_H_
#define GELNET_RELAX_KERNELS_SPRING_LAW_H_

#include <algorithm>
#include <cmath>

namespace gelnet {

// l = |d|.
inline double SpringLength(double dx, double dy) {
  return std::sqrt(dx * dx + dy * dy);
}

// l - l0. A call of its own, after SpringLength(), so that a kernel loads l0
// after the square root: a load cannot move across sqrt's (never taken)
// errno call, and loaded before it l0 would hold one more register in the
// fused loop.
inline double SpringStretch(double length, double rest_length) {
  return length - rest_length;
}

// E = (k/2) (l - l0)^2, rounded as ((k/2) stretch) stretch.
inline double SpringEnergy(double stiffness, double stretch) {
  return 0.5 * stiffness * stretch * stretch;
}

// T = dE/dl = k (l - l0).
inline double SpringTension(double stiffness, double stretch) {
  return stiffness * stretch;
}

// 2E = T (l - l0) from the tension: the fused loop's per-spring term, halved
// once per block. Equals 2 SpringEnergy() exactly unless a product underflows.
inline double TwiceSpringEnergy(double tension, double stretch) {
  return tension * stretch;
}

// The scale s with d f(l)/dd = s d for a function f of the length alone,
// given f'(l): s = f'(l) / l, and s = 0 at l = 0 (no direction). With
// f'(l) = SpringTension() it gives the gradient g = s d, with
// f'(l) = sqrt(k) the Ceres Jacobian dr/dd = s d.
inline double LengthGradientScale(double length_derivative, double length) {
  return length > 0.0 ? length_derivative / length : 0.0;
}

// g = T d / l from the tension T = SpringTension(), zeros unless l > 0: the
// gradient of EvaluateSpring(). The fused loop forms LengthGradientScale(T, l)
// d instead, which differs only in the sign of a zero component and for a
// NaN d.
inline void SpringGradient(double dx, double dy, double tension, double length,
                           double* gradient_x, double* gradient_y) {
  if (length > 0.0) {
    const double scale = tension / length;
    *gradient_x = scale * dx;
    *gradient_y = scale * dy;
  } else {
    *gradient_x = 0.0;
    *gradient_y = 0.0;
  }
}

// sqrt(k): the residual's factor, computed once per spring by the Ceres costs.
inline double SpringResidualScale(double stiffness) {
  return std::sqrt(stiffness);
}

// r = sqrt(k) (l - l0).
inline double SpringResidual(double sqrt_stiffness, double stretch) {
  return sqrt_stiffness * stretch;
}

// kFull:    K as above (indefinite for a compressed spring: Newton).
// kClipped: the geometric factor 1 - l0/l replaced by max(f, 1 - l0/l) with
//           a floor f >= 0 (transverse_floor, 0 by default), so K is
//           positive semi-definite (the preconditioner); f > 0 gives every
//           spring a transverse stiffness of at least f k, which makes the
//           assembled matrix at least f times the network's graph Laplacian
//           (times I) and so positive definite on every network attached to
//           the substrate.
enum class HessianKind { kFull, kClipped };

// The symmetric 2 x 2 block K = d2E/dd2.
struct SpringHessianBlock {
  double xx, xy, yy;
};

// K at bond vector d of length l = SpringLength(d), written with the unit
// vector n = d / l and the geometric factor c = 1 - l0/l (clipped at 0 for
// kClipped) as
//   K = k [n n' + c (I - n n')] = k [c I + (1 - c) n n'];
// K = k I at l = 0.
inline SpringHessianBlock SpringHessianOf(double dx, double dy, double length,
                                          double rest_length, double stiffness,
                                          HessianKind kind,
                                          double transverse_floor = 0.0) {
  const double k = stiffness;
  SpringHessianBlock block{k, 0.0, k};
  if (length > 0.0) {
    const double nx = dx / length, ny = dy / length;
    double geometric = 1.0 - rest_length / length;
    if (kind == HessianKind::kClipped) {
      geometric = std::max(transverse_floor, geometric);
    }
    block.xx = k * (geometric + (1.0 - geometric) * nx * nx);
    block.xy = k * (1.0 - geometric) * nx * ny;
    block.yy = k * (geometric + (1.0 - geometric) * ny * ny);
  }
  return block;
}

// ---------------------------------------------------------------------------
// The same law in 3D (network.dimension 3): d = (dx, dy, dz). Only the
// length and the direction gain a component; stretch, energy, tension and
// residual are the functions above.

// l = |d| = sqrt(dx^2 + dy^2 + dz^2).
inline double SpringLength(double dx, double dy, double dz) {
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// dE/dd = T d / l, T = k (l - l0); zero at l = 0 (a valid subgradient).
inline void SpringGradient(double dx, double dy, double dz, double tension,
                           double length, double* gradient_x,
                           double* gradient_y, double* gradient_z) {
  if (length > 0.0) {
    const double scale = tension / length;
    *gradient_x = scale * dx;
    *gradient_y = scale * dy;
    *gradient_z = scale * dz;
  } else {
    *gradient_x = 0.0;
    *gradient_y = 0.0;
    *gradient_z = 0.0;
  }
}

// The symmetric 3 x 3 block d^2E/dd^2 of one spring in 3D.
struct SpringHessianBlock3d {
  double xx, xy, xz, yy, yz, zz;
};

// As SpringHessianOf in 3D:
//   d^2E/dd^2 = k [ g I + (1 - g) n n^T ],   g = 1 - l0/l,   n = d/l,
// g clipped to at least transverse_floor for kClipped; k I at l = 0.
inline SpringHessianBlock3d SpringHessian3dOf(double dx, double dy, double dz,
                                              double length, double rest_length,
                                              double stiffness,
                                              HessianKind kind,
                                              double transverse_floor = 0.0) {
  const double k = stiffness;
  SpringHessianBlock3d block{k, 0.0, 0.0, k, 0.0, k};
  if (length > 0.0) {
    const double nx = dx / length, ny = dy / length, nz = dz / length;
    double geometric = 1.0 - rest_length / length;
    if (kind == HessianKind::kClipped) {
      geometric = std::max(transverse_floor, geometric);
    }
    // Factored as in SpringHessianOf, so that in the plane z = 0 the xx, xy
    // and yy entries are the 2D block's bit for bit.
    block.xx = k * (geometric + (1.0 - geometric) * nx * nx);
    block.xy = k * (1.0 - geometric) * nx * ny;
    block.xz = k * (1.0 - geometric) * nx * nz;
    block.yy = k * (geometric + (1.0 - geometric) * ny * ny);
    block.yz = k * (1.0 - geometric) * ny * nz;
    block.zz = k * (geometric + (1.0 - geometric) * nz * nz);
  }
  return block;
}

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_SPRING_LAW_H_
