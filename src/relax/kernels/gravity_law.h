// The one weight law of gelnet (docs/model.md, "Weak gravity"): the energy,
// gradient and Ceres residual of the weight g of one free node, as inline
// evaluators that every kernel calls (NetworkEnergy and GravityEnergy in
// energy.h, the fused loop, the Ceres WeightCost of spring_cost.h). Internal
// to the relax layer.
//
// A free node with reference height Y and displacement (u_x, u_y), so at
// height y = Y + u_y, carries the weight g >= 0 (NetworkOptions::gravity):
//
//   energy     E_g = g y = g Y + g u_y
//   gradient   dE_g/du_x = 0,   dE_g/du_y = g
//   Hessian    0 (E_g is linear: the spring Hessian is the whole Hessian)
//   residual   r = sqrt(2 g h),  h = (u_y - u_ref) + M > 0,
//              so r^2 / 2 = g h = E_g - g (Y + u_ref - M): the weight up to
//              a constant; dr/du_y = g / r              (the Ceres Jacobian).
//
// Fixed nodes carry no weight term. With g = 0 the kernels skip the law
// entirely, so that every result is bit for bit that of the model without
// gravity.
//
// Rounding. The kernels split E_g into the constant g Y, summed once per
// network, and g u_y, evaluated by WeightEnergy() at every evaluation: only
// the second varies, and its rounding is relative to |u_y|, not to the
// height y, so the energy differences the line searches compare keep the
// precision of the spring terms. The residual form rounds r^2 relative to
// g h (spring_cost.h, WeightCost, says why that is small enough).
#ifndef GELNET_RELAX_KERNELS_GRAVITY_LAW_H_
#define GELNET_RELAX_KERNELS_GRAVITY_LAW_H_

#include <cmath>

namespace gelnet {

// g times a height (or a height change): g Y, or g u_y.
inline double WeightEnergy(double gravity, double height) {
  return gravity * height;
}

// r = sqrt(2 g h) for a height h > 0 above the residual's floor.
inline double WeightResidual(double gravity, double height_above_floor) {
  return std::sqrt(2.0 * gravity * height_above_floor);
}

// dr/du_y = g / r (r > 0): the Ceres Jacobian, so that J' r = g.
inline double WeightJacobian(double gravity, double residual) {
  return gravity / residual;
}

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_GRAVITY_LAW_H_
