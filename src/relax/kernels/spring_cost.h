// The Ceres residuals of the reference relaxation: one residual block per
// spring, and with gravity one per free node. Internal to the relax layer.
#ifndef GELNET_RELAX_KERNELS_SPRING_COST_H_
#define GELNET_RELAX_KERNELS_SPRING_COST_H_

#include <atomic>

#include "ceres/sized_cost_function.h"
#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_law.h"

namespace gelnet {

// |d| for a bond vector of kDimension (2 or 3) components.
template <int kDimension>
inline double SpringLengthOf(const double* d) {
  static_assert(kDimension == 2 || kDimension == 3, "2D or 3D");
  if constexpr (kDimension == 2) {
    return SpringLength(d[0], d[1]);
  } else {
    return SpringLength(d[0], d[1], d[2]);
  }
}

// The residual form of the spring law (spring_law.h). A spring between two
// free nodes a and b, parameterised by their displacements u_a, u_b
// (kDimension each, 2 or 3):
//   d = D + u_b - u_a,   r = sqrt(k) (|d| - l0),   so (1/2) r^2 = E_spring,
//   dr/du_b = sqrt(k) d / |d| = -dr/du_a.
// D is the exact reference bond vector (with its image shift). At |d| = 0 the
// Jacobian is zero (no direction; a valid subgradient), never NaN.
template <int kDimension>
class BasicSpringCost final
    : public ceres::SizedCostFunction<1, kDimension, kDimension> {
 public:
  // Cost functions are not copyable; gelnet keeps them in one array,
  // default-constructed and then Set().
  BasicSpringCost() = default;
  // Set(D_x, D_y[, D_z], l0, k).
  template <typename... Values>
  void Set(Values... values) {
    static_assert(sizeof...(Values) == kDimension + 2,
                  "Set(the kDimension components of D, l0, k)");
    const double v[] = {static_cast<double>(values)...};
    for (int c = 0; c < kDimension; ++c) reference_[c] = v[c];
    rest_length_ = v[kDimension];
    sqrt_stiffness_ = SpringResidualScale(v[kDimension + 1]);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u_a = parameters[0];
    const double* u_b = parameters[1];
    double d[kDimension];
    for (int c = 0; c < kDimension; ++c) d[c] = reference_[c] + u_b[c] - u_a[c];
    const double length = SpringLengthOf<kDimension>(d);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    if (jacobians[0] != nullptr) {
      for (int c = 0; c < kDimension; ++c) jacobians[0][c] = -scale * d[c];
    }
    if (jacobians[1] != nullptr) {
      for (int c = 0; c < kDimension; ++c) jacobians[1][c] = scale * d[c];
    }
    return true;
  }

 private:
  double reference_[kDimension] = {};
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

// A spring with one fixed end, parameterised by the free end's displacement u
// (kDimension, 2 or 3):
//   d = D' + u,   r = sqrt(k) (|d| - l0),   dr/du = sqrt(k) d / |d|,
// where D' is the reference vector pointing from the fixed end to the free
// one (D if b is free, -D if a is free).
template <int kDimension>
class BasicFixedEndSpringCost final
    : public ceres::SizedCostFunction<1, kDimension> {
 public:
  // Cost functions are not copyable; gelnet keeps them in one array,
  // default-constructed and then Set().
  BasicFixedEndSpringCost() = default;
  // Set(D'_x, D'_y[, D'_z], l0, k).
  template <typename... Values>
  void Set(Values... values) {
    static_assert(sizeof...(Values) == kDimension + 2,
                  "Set(the kDimension components of D', l0, k)");
    const double v[] = {static_cast<double>(values)...};
    for (int c = 0; c < kDimension; ++c) reference_[c] = v[c];
    rest_length_ = v[kDimension];
    sqrt_stiffness_ = SpringResidualScale(v[kDimension + 1]);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u = parameters[0];
    double d[kDimension];
    for (int c = 0; c < kDimension; ++c) d[c] = reference_[c] + u[c];
    const double length = SpringLengthOf<kDimension>(d);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    for (int c = 0; c < kDimension; ++c) jacobians[0][c] = scale * d[c];
    return true;
  }

 private:
  double reference_[kDimension] = {};
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

using SpringCost = BasicSpringCost<2>;
using FixedEndSpringCost = BasicFixedEndSpringCost<2>;
using SpringCost3d = BasicSpringCost<3>;
using FixedEndSpringCost3d = BasicFixedEndSpringCost<3>;

// The weight of a free node (gravity_law.h) as a least-squares residual,
// parameterised by the node's displacement u:
//   h = (u_y - u_ref) + M,   r = sqrt(2 g h),   dr/du = (0, g / r),
// so that r^2 / 2 = g (u_y - u_ref) + g M: the weight energy g (Y + u_y) up
// to the constant g (Y + u_ref - M), and the gradient J' r = (0, g) is the
// weight's exactly (to one rounding). A linear energy is no square of a
// linear residual, and its gradient has a sign a square root of it cannot
// change, so the residual needs the floor u_ref - M below the node: h > 0.
// SpringProblem sets u_ref to the node's displacement at every re-reference
// (each restart segment) and M to the network's height, so a node may sink
// by M within one segment; a point below that is reported as not
// evaluable (Evaluate returns false, and the floor flag is raised), which
// makes Ceres' line search shorten the step and its trust region shrink,
// and the next segment moves the floor down with the node (SpringProblem::
// FinishSegment). The constant is removed where energies are
// reported: SpringProblem's loss subtracts each residual's r_ref^2 and its
// reference energy adds the exact weight g (Y + u_ref) instead.
//
// Precision: r^2 is rounded relative to 2 g h, so every cost evaluation
// carries about eps 2 g (M + |u_y - u_ref|) of rounding per free node,
// against eps k (l - l0)^2, about 0.1 eps, per spring (three per node) of a
// relaxed frustrated network. Under weak gravity, a sag small against the
// height M (g M of order 0.1 to 1), the two are of the same order; only on
// networks whose springs are nearly unstressed does the weight's rounding
// set the floor of the resolvable energy change. Trust region: the
// Gauss-Newton model gains the curvature J'J = g^2 / r^2 = g / (2h)
// (g / (2M) at the segment's start) on each node's y, which E_g does not
// have; it changes the model's steps, not the cost, gradient and minima
// they are judged by.
class WeightCost final : public ceres::SizedCostFunction<1, 2> {
 public:
  // Cost functions are not copyable; gelnet keeps them in one array,
  // default-constructed and then Set().
  WeightCost() = default;
  // floor_reached (may be null) is set whenever a point at or below the
  // floor is asked for; it is shared by every weight residual of a problem
  // (an atomic: Ceres evaluates residual blocks on several threads).
  void Set(double gravity, double margin, std::atomic<bool>* floor_reached) {
    gravity_ = gravity;
    margin_ = margin;
    floor_reached_ = floor_reached;
  }
  // The displacement u_ref the floor hangs from (M below it).
  void set_reference(double reference_uy) { reference_uy_ = reference_uy; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double height = (parameters[0][1] - reference_uy_) + margin_;
    // Below the floor (or at it, r = 0 and no Jacobian): not evaluable.
    const double residual = WeightResidual(gravity_, height);
    if (!(residual > 0.0)) {
      if (floor_reached_ != nullptr) {
        floor_reached_->store(true, std::memory_order_relaxed);
      }
      return false;
    }
    residuals[0] = residual;
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    jacobians[0][0] = 0.0;
    jacobians[0][1] = WeightJacobian(gravity_, residual);
    return true;
  }

 private:
  double gravity_ = 0.0;
  double margin_ = 1.0;
  double reference_uy_ = 0.0;
  std::atomic<bool>* floor_reached_ = nullptr;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_SPRING_COST_H_
