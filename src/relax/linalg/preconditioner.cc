#include "relax/linalg/preconditioner.h"

#include <chrono>
#include <cmath>

#include "network/rigidity.h"
#include "relax/linalg/sparse_cholesky.h"
#include "util/clock.h"

namespace gelnet {

CholeskyPreconditioner::CholeskyPreconditioner(const Network& network,
                                               const RelaxOptions& options)
    : hessian_(network),
      shift_(options.preconditioned.ForNetwork(network).shift),
      transverse_floor_(
          options.preconditioned.ForNetwork(network).transverse_stiffness),
      initial_shift_(options.preconditioned.ForNetwork(network).initial_shift),
      options_(options) {
  // The pebble game (network/rigidity.h) finds the parts not rigid with a
  // substrate: the fixed nodes as one immovable body, a finite framework's
  // three rigid motions. A network periodic in y has no substrate, only one
  // pinned node, and the game knows neither the periodic images (which
  // forbid the rotation it would count as floppy) nor the torus, so there
  // the floppy scope acts as `all`: every free node gets the shift. So it
  // does in 3D: the pebble game is the 2D one (two degrees of freedom per
  // node, Laman's count), not a 3D rigidity analysis.
  if (options.preconditioned.ForNetwork(network).shift_scope ==
          ShiftScope::kFloppy &&
      !network.periodic_y && network.dimension != 3) {
    const auto start = Clock::now();
    const RigidityAnalysis rigidity = AnalyzeRigidity(network);
    floppy_.reserve(network.num_free_nodes());
    for (int64_t v = 0; v < network.num_nodes(); ++v) {
      if (network.node_fixed[v]) continue;
      floppy_.push_back(rigidity.rigid_with_substrate[v] ? 0 : 1);
    }
    floppy_nodes_ = network.num_free_nodes() - rigidity.rigid_free_nodes;
    rigid_shift_ = options.preconditioned.intact.shift;
    rigidity_seconds_ = SecondsSince(start);
  }
  const auto start = Clock::now();
  factor_ = std::make_unique<SparseCholesky>(
      hessian_, options.preconditioned.ordering,
      options.preconditioned.precision, options.threads);
  factorization_seconds_ += SecondsSince(start);
}

CholeskyPreconditioner::~CholeskyPreconditioner() = default;

bool CholeskyPreconditioner::Refresh(const double* x) {
  const auto start = Clock::now();
  bool ok = false;
  if (options_.preconditioned.refresh_full_hessian && factorizations_ > 0) {
    hessian_.Assemble(x, HessianKind::kFull, shift_);
    ++factorizations_;
    ok = factor_->Factorize(hessian_);
    if (ok) ++full_factorizations_;
  }
  // The first factorisation may have a shift of its own (initial_shift).
  const bool first = factorizations_ == 0 && initial_shift_ > 0.0;
  for (int attempt = 0; attempt < 6 && !ok; ++attempt) {
    hessian_.Assemble(x, HessianKind::kClipped, first ? initial_shift_ : shift_,
                      transverse_floor_, floppy_.empty() ? nullptr : &floppy_,
                      rigid_shift_);
    ++factorizations_;
    ok = factor_->Factorize(hessian_);
    if (!ok) {
      shift_ *= 100.0;
      initial_shift_ *= 100.0;
      rigid_shift_ *= 100.0;
    }
  }
  factorization_seconds_ += SecondsSince(start);
  return ok;
}

void CholeskyPreconditioner::MapStep(const double* z, const double* base,
                                     double* x) {
  factor_->SolveLt(z, x, base);
}

void CholeskyPreconditioner::MapGradient(const double* g, double* gz,
                                         double* max_abs_g) {
  factor_->SolveL(g, gz, max_abs_g);
}

int64_t CholeskyPreconditioner::factor_nonzeros() const {
  return factor_->factor_nonzeros();
}

JacobiPreconditioner::JacobiPreconditioner(const Network& network,
                                           const RelaxOptions& options)
    : hessian_(network),
      shift_(options.preconditioned.ForNetwork(network).shift),
      transverse_floor_(
          options.preconditioned.ForNetwork(network).transverse_stiffness) {}

bool JacobiPreconditioner::Refresh(const double* x) {
  const auto start = Clock::now();
  hessian_.Assemble(x, HessianKind::kClipped, shift_, transverse_floor_);
  ++factorizations_;
  scale_.resize(hessian_.size());
  bool ok = true;
  for (int64_t j = 0; j < hessian_.size(); ++j) {
    // Rows ascend within a column: the diagonal entry is the last.
    const double diagonal =
        hessian_.values()[hessian_.column_begin()[j + 1] - 1];
    ok = ok && diagonal > 0.0;
    scale_[j] = diagonal > 0.0 ? 1.0 / std::sqrt(diagonal) : 1.0;
  }
  factorization_seconds_ += SecondsSince(start);
  return ok;
}

void JacobiPreconditioner::MapStep(const double* z, const double* base,
                                   double* x) {
  for (size_t j = 0; j < scale_.size(); ++j) {
    x[j] = (base != nullptr ? base[j] : 0.0) + scale_[j] * z[j];
  }
}

void JacobiPreconditioner::MapGradient(const double* g, double* gz,
                                       double* max_abs_g) {
  double largest = 0.0;
  for (size_t j = 0; j < scale_.size(); ++j) {
    gz[j] = scale_[j] * g[j];
    largest = std::max(largest, std::fabs(g[j]));
  }
  if (max_abs_g != nullptr) *max_abs_g = largest;
}

std::unique_ptr<Preconditioner> MakePreconditioner(
    const Network& network, const RelaxOptions& options) {
  if (options.preconditioned.type == PreconditionerType::kJacobi) {
    return std::make_unique<JacobiPreconditioner>(network, options);
  }
  return std::make_unique<CholeskyPreconditioner>(network, options);
}

}  // namespace gelnet
