// The Hessian of the spring energy over the free displacements, as a sparse
// symmetric matrix with a fixed pattern (internal to the relax layer): the
// preconditioner of preconditioned_lbfgs and the Newton matrix of newton.
#ifndef GELNET_RELAX_KERNELS_SPRING_HESSIAN_H_
#define GELNET_RELAX_KERNELS_SPRING_HESSIAN_H_

#include <cstdint>
#include <vector>

#include "network/network.h"
#include "relax/kernels/spring_law.h"

namespace gelnet {

// The upper triangle of the Hessian in compressed-column form over the
// parameters of FusedEnergy (D = network.dimension, 2 or 3, per free node, in
// node order), with a pattern fixed by the network: one D x D block per free
// node and one per pair of free nodes joined by a spring. Assemble() refills
// the values only, so a symbolic factorisation of the pattern stays valid.
//
// Every spring contributes its D x D block K of the spring law
// (spring_law.h, SpringHessianOf, SpringHessian3dOf):
// d2E/dx_a2 = d2E/dx_b2 = K and
// d2E/dx_a dx_b = -K, with HessianKind kFull (indefinite in general: Newton)
// or kClipped (geometric stiffness clipped at 0, positive semi-definite: the
// preconditioner); K = k I at l = 0 in both.
class SpringHessian {
 public:
  explicit SpringHessian(const Network& network);

  int dimension() const { return dimension_; }
  int64_t size() const { return dimension_ * num_free_; }
  int64_t nonzeros() const { return static_cast<int64_t>(values_.size()); }
  // Column pointers (size() + 1), row indices and values of the upper
  // triangle, rows ascending within a column.
  const std::vector<int64_t>& column_begin() const { return column_begin_; }
  const std::vector<int64_t>& row_index() const { return row_index_; }
  const std::vector<double>& values() const { return values_; }

  // Fills the values at the free displacements x (FusedEnergy's
  // parameters), then adds relative_shift times the mean diagonal entry to
  // every diagonal entry. transverse_floor: the floor f of kClipped's
  // geometric factor (spring_law.h).
  // If shifted is not null (one flag per free node), only the flagged nodes
  // get relative_shift and the others unshifted_relative_shift.
  void Assemble(const double* x, HessianKind kind, double relative_shift,
                double transverse_floor = 0.0,
                const std::vector<uint8_t>* shifted = nullptr,
                double unshifted_relative_shift = 0.0);

  // Adds `shift` (absolute) to every diagonal entry.
  void AddToDiagonal(double shift);

  // y = A v with the assembled values (A symmetric, stored as its upper
  // triangle): for every stored entry a_ij (i <= j) y_i += a_ij v_j and, off
  // the diagonal, y_j += a_ij v_i. With kFull this is the exact Hessian-vector
  // product of the spring energy at the assembled point. Single-threaded.
  void Multiply(const double* v, double* y) const;

  // The mean diagonal entry of the last Assemble() before its shift.
  double mean_diagonal() const { return mean_diagonal_; }

 private:
  struct Spring {
    int32_t a, b;  // parameter-node indices, -1 for a fixed end
    double d[3];   // reference bond vector from a to b (d[2] = 0 in 2D)
    double rest_length, stiffness;
    // Value index of the (0, 0) entry of the off-diagonal block (rows of the
    // lower node, columns of the higher), -1 without one; its (r, c) entry
    // lies at offdiagonal + (column_begin_[D high + c] - column_begin_[D
    // high]) + r.
    int64_t offdiagonal;
  };

  template <int D>
  void AssembleSprings(const double* x, HessianKind kind,
                       double transverse_floor);
  // The value index of entry (r, c), r <= c, of free node n's diagonal
  // block: the diagonal (c, c) closes column D n + c.
  int64_t DiagonalEntry(int64_t n, int r, int c) const {
    return column_begin_[dimension_ * n + c + 1] - 1 - (c - r);
  }

  int dimension_ = 2;
  int64_t num_free_ = 0;
  std::vector<Spring> springs_;
  std::vector<int64_t> column_begin_;
  std::vector<int64_t> row_index_;
  std::vector<double> values_;
  double mean_diagonal_ = 0.0;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_SPRING_HESSIAN_H_
