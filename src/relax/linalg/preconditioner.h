// The preconditioners of preconditioned_lbfgs (internal to the relax layer):
// a symmetric positive definite P = M M' approximating the spring Hessian,
// applied through the linear map M and its transpose.
#ifndef GELNET_RELAX_LINALG_PRECONDITIONER_H_
#define GELNET_RELAX_LINALG_PRECONDITIONER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "network/network.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/relaxer.h"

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
  // Free nodes the shift acts on with shift_scope floppy (-1 if no pebble
  // game ran), and the time of the pebble game.
  int64_t floppy_nodes() const { return floppy_nodes_; }
  double rigidity_seconds() const { return rigidity_seconds_; }
  int factorizations() const { return factorizations_; }
  // Factorisations of the full (not clipped) Hessian that succeeded.
  int full_factorizations() const { return full_factorizations_; }
  double factorization_seconds() const { return factorization_seconds_; }

 protected:
  int factorizations_ = 0;
  int full_factorizations_ = 0;
  double factorization_seconds_ = 0.0;
  int64_t floppy_nodes_ = -1;
  double rigidity_seconds_ = 0.0;
};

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
  double transverse_floor_;
  // PerNetwork::initial_shift: the shift of the first factorisation (0:
  // shift_).
  double initial_shift_;
  // shift_scope floppy: per free node 1 if it is in a floppy part (gets
  // shift_), 0 if rigid with the substrate (gets rigid_shift_).
  std::vector<uint8_t> floppy_;
  double rigid_shift_ = 0.0;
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
  double transverse_floor_;
  std::vector<double> scale_;  // P^-1/2
};

std::unique_ptr<Preconditioner> MakePreconditioner(const Network& network,
                                                   const RelaxOptions& options);

}  // namespace gelnet

#endif  // GELNET_RELAX_LINALG_PRECONDITIONER_H_
