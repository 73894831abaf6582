// The Ceres residuals of the reference relaxation: one residual block per
// spring, and with gravity one per free node. Internal to the relax layer.
#ifndef GELNET_RELAX_KERNELS_SPRING_COST_H_
#define GELNET_RELAX_KERNELS_SPRING_COST_H_

#include <atomic>

#include "ceres/sized_cost_function.h"
#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_law.h"

namespace gelnet {

// The residual form of the spring law (spring_law.h). A spring between two
// free nodes a and b, parameterised by their displacements u_a, u_b (2 each):
//   d = D + u_b - u_a,   r = sqrt(k) (|d| - l0),   so (1/2) r^2 = E_spring,
//   dr/du_b = sqrt(k) d / |d| = -dr/du_a.
// D is the exact reference bond vector (with its image shift). At |d| = 0 the
// Jacobian is zero (no direction; a valid subgradient), never NaN.
class SpringCost final : public ceres::SizedCostFunction<1, 2, 2> {
 public:
  // Cost functions are not copyable; gelnet keeps them in one array,
  // default-constructed and then Set().
  SpringCost() = default;
  void Set(double reference_dx, double reference_dy, double rest_length,
           double stiffness) {
    reference_dx_ = reference_dx;
    reference_dy_ = reference_dy;
    rest_length_ = rest_length;
    sqrt_stiffness_ = SpringResidualScale(stiffness);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u_a = parameters[0];
    const double* u_b = parameters[1];
    const double dx = reference_dx_ + u_b[0] - u_a[0];
    const double dy = reference_dy_ + u_b[1] - u_a[1];
    const double length = SpringLength(dx, dy);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    if (jacobians[0] != nullptr) {
      jacobians[0][0] = -scale * dx;
      jacobians[0][1] = -scale * dy;
    }
    if (jacobians[1] != nullptr) {
      jacobians[1][0] = scale * dx;
      jacobians[1][1] = scale * dy;
    }
    return true;
  }

 private:
  double reference_dx_ = 0.0;
  double reference_dy_ = 0.0;
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

// A spring with one fixed end, parameterised by the free end's displacement u:
//   d = D' + u,   r = sqrt(k) (|d| - l0),   dr/du = sqrt(k) d / |d|,
// where D' is the reference vector pointing from the fixed end to the free
// one (D if b is free, -D if a is free).
class FixedEndSpringCost final : public ceres::SizedCostFunction<1, 2> {
 public:
  // Cost functions are not copyable; gelnet keeps them in one array,
  // default-constructed and then Set().
  FixedEndSpringCost() = default;
  void Set(double reference_dx, double reference_dy, double rest_length,
           double stiffness) {
    reference_dx_ = reference_dx;
    reference_dy_ = reference_dy;
    rest_length_ = rest_length;
    sqrt_stiffness_ = SpringResidualScale(stiffness);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u = parameters[0];
    const double dx = reference_dx_ + u[0];
    const double dy = reference_dy_ + u[1];
    const double length = SpringLength(dx, dy);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    jacobians[0][0] = scale * dx;
    jacobians[0][1] = scale * dy;
    return true;
  }

 private:
  double reference_dx_ = 0.0;
  double reference_dy_ = 0.0;
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

// The 3D spring between two free nodes, parameterised by their
// displacements u_a, u_b (3 each):
//   d = D + u_b - u_a,   r = sqrt(k) (|d| - l0),   so (1/2) r^2 = E_spring,
//   dr/du_b = sqrt(k) d / |d| = -dr/du_a;
// zero Jacobian at |d| = 0.
class SpringCost3d final : public ceres::SizedCostFunction<1, 3, 3> {
 public:
  SpringCost3d() = default;
  void Set(double reference_dx, double reference_dy, double reference_dz,
           double rest_length, double stiffness) {
    reference_[0] = reference_dx;
    reference_[1] = reference_dy;
    reference_[2] = reference_dz;
    rest_length_ = rest_length;
    sqrt_stiffness_ = SpringResidualScale(stiffness);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u_a = parameters[0];
    const double* u_b = parameters[1];
    double d[3];
    for (int c = 0; c < 3; ++c) d[c] = reference_[c] + u_b[c] - u_a[c];
    const double length = SpringLength(d[0], d[1], d[2]);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    for (int c = 0; c < 3; ++c) {
      if (jacobians[0] != nullptr) jacobians[0][c] = -scale * d[c];
      if (jacobians[1] != nullptr) jacobians[1][c] = scale * d[c];
    }
    return true;
  }

 private:
  double reference_[3] = {0.0, 0.0, 0.0};
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

// The 3D spring with one fixed end, parameterised by the free end's
// displacement u (3):
//   d = D' + u,   r = sqrt(k) (|d| - l0),   dr/du = sqrt(k) d / |d|,
// D' the reference vector from the fixed end to the free one.
class FixedEndSpringCost3d final : public ceres::SizedCostFunction<1, 3> {
 public:
  FixedEndSpringCost3d() = default;
  void Set(double reference_dx, double reference_dy, double reference_dz,
           double rest_length, double stiffness) {
    reference_[0] = reference_dx;
    reference_[1] = reference_dy;
    reference_[2] = reference_dz;
    rest_length_ = rest_length;
    sqrt_stiffness_ = SpringResidualScale(stiffness);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u = parameters[0];
    double d[3];
    for (int c = 0; c < 3; ++c) d[c] = reference_[c] + u[c];
    const double length = SpringLength(d[0], d[1], d[2]);
    const double stretch = SpringStretch(length, rest_length_);
    residuals[0] = SpringResidual(sqrt_stiffness_, stretch);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const double scale = LengthGradientScale(sqrt_stiffness_, length);
    for (int c = 0; c < 3; ++c) jacobians[0][c] = scale * d[c];
    return true;
  }

 private:
  double reference_[3] = {0.0, 0.0, 0.0};
  double rest_length_ = 0.0;
  double sqrt_stiffness_ = 0.0;
};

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
