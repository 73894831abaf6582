// preconditioned_lbfgs: Ceres' L-BFGS in coordinates preconditioned by the
// clipped spring Hessian (internal to the relax layer).
//
// With P = M M' a symmetric positive definite approximation of the Hessian
// at x_base, the minimiser works in z with
//   x(z) = x_base + M z,   f(z) = E(x(z)) - E_ref,   grad_z f = M' grad_x E,
// in which the elastic problem's condition number is that of M' H M instead
// of H. For the Cholesky preconditioner, P_perm P P_perm' = L L' and
// M = P_perm' L^-T: two triangular solves per evaluation. Each refresh of P
// starts a new segment: x_base becomes the current point (z = 0, so the
// energy is unchanged), E_ref its energy, and the L-BFGS memory is cleared.
#ifndef GELNET_RELAX_PRECONDITIONED_RELAXER_H_
#define GELNET_RELAX_PRECONDITIONED_RELAXER_H_

#include <memory>
#include <vector>

#include "network/network.h"
#include "relax/convergence.h"
#include "relax/energy.h"
#include "relax/fused_energy.h"
#include "relax/relaxer.h"
#include "relax/spring_hessian.h"

namespace gelnet {

class SparseCholesky;

// The linear map M of the change of variables, rebuilt by Refresh().
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  // Rebuilds P at the free displacements x. Returns false if P could not be
  // made positive definite.
  virtual bool Refresh(const double* x) = 0;
  // x = base + M z (x = M z if base is null).
  virtual void MapStep(const double* z, const double* base, double* x) = 0;
  // gz = M' g, and *max_abs_g = max_i |g_i| if max_abs_g is not null.
  virtual void MapGradient(const double* g, double* gz,
                           double* max_abs_g = nullptr) = 0;
  virtual int64_t factor_nonzeros() const = 0;
  int factorizations() const { return factorizations_; }
  // Factorisations of the full (not clipped) Hessian that succeeded.
  int full_factorizations() const { return full_factorizations_; }
  double factorization_seconds() const { return factorization_seconds_; }

 protected:
  int factorizations_ = 0;
  int full_factorizations_ = 0;
  double factorization_seconds_ = 0.0;
};

// The options as they apply to `network`. On a network with vacancies the
// vacancy keys replace their counterparts: preconditioner_vacancy_shift,
// refresh_vacancy_stall_iterations and preconditioned_vacancy_warmup_iterations
// become preconditioner_shift, refresh_stall_iterations and
// preconditioned_warmup_iterations. Applying it twice changes nothing.
RelaxOptions ForNetwork(const Network& network, RelaxOptions options);

// P = clipped Hessian + shift, M = P_perm' L^-T by CHOLMOD (relax/
// sparse_cholesky.h). If the factorisation fails (P numerically singular),
// the shift is multiplied by 100 and the factorisation retried.
class CholeskyPreconditioner final : public Preconditioner {
 public:
  CholeskyPreconditioner(const Network& network, const RelaxOptions& options);
  ~CholeskyPreconditioner() override;
  bool Refresh(const double* x) override;
  void MapStep(const double* z, const double* base, double* x) override;
  void MapGradient(const double* g, double* gz,
                   double* max_abs_g = nullptr) override;
  int64_t factor_nonzeros() const override;
  SparseCholesky* factor() { return factor_.get(); }
  const SpringHessian& hessian() const { return hessian_; }

 private:
  SpringHessian hessian_;
  double shift_;
  RelaxOptions options_;
  std::unique_ptr<SparseCholesky> factor_;
};

// P = diag of the clipped Hessian (+ shift), M = P^-1/2.
class JacobiPreconditioner final : public Preconditioner {
 public:
  JacobiPreconditioner(const Network& network, const RelaxOptions& options);
  bool Refresh(const double* x) override;
  void MapStep(const double* z, const double* base, double* x) override;
  void MapGradient(const double* g, double* gz,
                   double* max_abs_g = nullptr) override;
  int64_t factor_nonzeros() const override { return 0; }

 private:
  SpringHessian hessian_;
  double shift_;
  std::vector<double> scale_;  // P^-1/2
};

std::unique_ptr<Preconditioner> MakePreconditioner(const Network& network,
                                                   const RelaxOptions& options);

// f(z) = E(x_base + M z) - E_ref and grad_z f = M' grad_x E, E from the
// fused kernel. Remembers the true max force of the last evaluation with a
// gradient and the z it was evaluated at.
class PreconditionedEnergy {
 public:
  PreconditionedEnergy(const FusedEnergy* energy,
                       Preconditioner* preconditioner);

  int64_t num_parameters() const { return energy_->num_parameters(); }
  // cost = E(x(z)) - E_ref; gradient (num_parameters) if not null.
  void Evaluate(const double* z, double* cost, double* gradient) const;
  // Makes x the base point (z = 0) and its energy the reference; returns
  // E(x).
  double Rebase(const double* x);
  // x(z).
  void ToDisplacements(const double* z, double* x) const;
  // max |dE/dx| over free coordinates at z (cached if z was the last point
  // evaluated with a gradient).
  double MaxForceAt(const double* z) const;
  double solve_seconds() const { return solve_seconds_; }

 private:
  const FusedEnergy* energy_;
  Preconditioner* preconditioner_;
  std::vector<double> base_;
  CompensatedSum reference_;
  mutable std::vector<double> x_, gradient_x_, last_z_;
  mutable double last_max_force_ = -1.0;
  mutable double solve_seconds_ = 0.0;
};

// Minimises with Ceres' LBFGS over PreconditionedEnergy, re-factorising P by
// the refresh rule of RelaxOptions (refresh_forces, refresh_stall_iterations)
// inside the restart loop of RunSegments.
void RelaxWithPreconditionedLbfgs(const Network& network,
                                  const RelaxOptions& options,
                                  ConvergenceMonitor* monitor,
                                  std::vector<double>* u,
                                  RelaxSummary* summary);

}  // namespace gelnet

#endif  // GELNET_RELAX_PRECONDITIONED_RELAXER_H_
