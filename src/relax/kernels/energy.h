// gelnet's own evaluation of the spring energy and its gradient, used to
// report initial and final energies and forces independently of the
// minimiser, and as the kernel behind every minimiser that is not the Ceres
// residual path.
#ifndef GELNET_RELAX_KERNELS_ENERGY_H_
#define GELNET_RELAX_KERNELS_ENERGY_H_

#include <cmath>
#include <cstdint>
#include <vector>

#include "network/network.h"
#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_law.h"

namespace gelnet {

// Neumaier's improved Kahan summation: the rounding error of every addition
// is carried in a separate compensation term, so the sum of n terms is
// accurate to about one rounding of the result rather than n of them.
class CompensatedSum {
 public:
  void Add(double value) {
    const double total = sum_ + value;
    if (std::fabs(sum_) >= std::fabs(value)) {
      compensation_ += (sum_ - total) + value;
    } else {
      compensation_ += (value - total) + sum_;
    }
    sum_ = total;
  }
  // Adds another compensated sum (its sum and its compensation).
  void Add(const CompensatedSum& other) {
    Add(other.sum_);
    compensation_ += other.compensation_;
  }
  double Result() const { return sum_ + compensation_; }
  // The two parts, and a sum rebuilt from them (checkpoints).
  double sum() const { return sum_; }
  double compensation() const { return compensation_; }
  static CompensatedSum FromParts(double sum, double compensation) {
    CompensatedSum result;
    result.sum_ = sum;
    result.compensation_ = compensation;
    return result;
  }
  // this - reference, accurate to about one rounding of the difference
  // rather than of the sums (their leading parts cancel exactly when close).
  double Minus(const CompensatedSum& reference) const {
    return (sum_ - reference.sum_) + (compensation_ - reference.compensation_);
  }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

// One harmonic spring with bond vector d = (dx, dy), l = |d|, by the spring
// law (spring_law.h):
//   E = (1/2) k (l - l0)^2,   dE/dd = k (l - l0) d / l,
// the gradient zero at l = 0 (a valid subgradient), never NaN.
inline double EvaluateSpring(double dx, double dy, double rest_length,
                             double stiffness, double* gradient_x,
                             double* gradient_y) {
  const double length = SpringLength(dx, dy);
  const double stretch = SpringStretch(length, rest_length);
  SpringGradient(dx, dy, SpringTension(stiffness, stretch), length, gradient_x,
                 gradient_y);
  return SpringEnergy(stiffness, stretch);
}

// The same spring in 3D, d = (dx, dy, dz):
//   E = (1/2) k (l - l0)^2,   dE/dd = k (l - l0) d / l,   l = |d|.
inline double EvaluateSpring(double dx, double dy, double dz,
                             double rest_length, double stiffness,
                             double* gradient_x, double* gradient_y,
                             double* gradient_z) {
  const double length = SpringLength(dx, dy, dz);
  const double stretch = SpringStretch(length, rest_length);
  SpringGradient(dx, dy, dz, SpringTension(stiffness, stretch), length,
                 gradient_x, gradient_y, gradient_z);
  return SpringEnergy(stiffness, stretch);
}

// The bond vector of spring s for node displacements u (2 per node):
//   d_s = D_s + u_b - u_a,
// D_s the exact reference vector of the spring's orientation. Forming d from
// displacements avoids subtracting absolute coordinates of size lx. Rounded
// as D_s + (u_b - u_a), where the fused loop, the Hessian and the Ceres costs
// round (D_s + u_b) - u_a: the two may differ in the last bit.
inline void SpringVector(const Network& network, int64_t s, const double* u,
                         double* dx, double* dy) {
  ReferenceBondVector(network.spring_direction[s], dx, dy);
  const int64_t a = network.spring_a[s];
  const int64_t b = network.spring_b[s];
  *dx += u[2 * b] - u[2 * a];
  *dy += u[2 * b + 1] - u[2 * a + 1];
}

// The same in 3D, u with 3 per node: d_s = D_s + u_b - u_a, D_s of the FCC
// orientation (lattice.h).
inline void SpringVector(const Network& network, int64_t s, const double* u,
                         double* dx, double* dy, double* dz) {
  ReferenceBondVector(network.spring_direction[s], dx, dy, dz);
  const int64_t a = network.spring_a[s];
  const int64_t b = network.spring_b[s];
  *dx += u[3 * b] - u[3 * a];
  *dy += u[3 * b + 1] - u[3 * a + 1];
  *dz += u[3 * b + 2] - u[3 * a + 2];
}

// Relaxed position of node n: reference position plus displacement.
inline void NodePosition(const Network& network, int64_t n, const double* u,
                         double* x, double* y) {
  *x = network.ReferenceX(n) + u[2 * n];
  *y = network.ReferenceY(n) + u[2 * n + 1];
}

// E(u) = sum_s (1/2) k_s (|d_s| - l0_s)^2 over every spring
//        + g sum_{free n} (Y_n + u_n,y)         (the weight, gravity_law.h),
// summed with compensation (the weight terms only if g = network.gravity is
// not 0). If gradient is not null it is resized to 2 num_nodes and receives
// dE/du: the springs' gradient plus g on the y component of every free node,
// zeros on fixed nodes. In 3D (network.dimension 3) u and the gradient have
// 3 components per node and there is no weight.
double NetworkEnergy(const Network& network, const std::vector<double>& u,
                     std::vector<double>* gradient);

// The weight part of NetworkEnergy: E_g(u) = g sum_{free n} (Y_n + u_n,y),
// summed with compensation as g Y_n and g u_n,y (gravity_law.h); 0 without
// gravity.
double GravityEnergy(const Network& network, const std::vector<double>& u);

// max |dE/du_i| over the coordinates of free nodes (network.dimension per
// node).
double MaxFreeForce(const Network& network,
                    const std::vector<double>& gradient);

// The energy of the springs whose two ends are fixed: a constant that no
// minimiser can change (row-0 in-row springs, length 1 for ever).
double FixedSpringEnergy(const Network& network);

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_ENERGY_H_
