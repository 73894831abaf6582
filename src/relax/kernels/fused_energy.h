// The fused evaluation: the energy and gradient of every spring in one tight,
// threaded pass over a structure-of-arrays spring list, with no per-spring
// virtual calls or heap objects. The kernel behind fused_lbfgs,
// steepest_descent, nonlinear_cg and fire.
#ifndef GELNET_RELAX_KERNELS_FUSED_ENERGY_H_
#define GELNET_RELAX_KERNELS_FUSED_ENERGY_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "network/network.h"
#include "relax/kernels/energy.h"

namespace gelnet {

class ThreadPool;

// The parameters x are the displacements of the free nodes, D =
// network.dimension (2 or 3) per free node in node order. For every spring,
//   d = D_s + x_b - x_a,  E_s = (1/2) k (|d| - l0)^2,
//   dE/dx_b = -dE/dx_a = k (|d| - l0) d/|d|
// (zero at |d| = 0), with x = 0 at fixed nodes and D_s the reference bond
// vector of the spring's orientation (lattice.h: the triangular lattice's in
// 2D, FCC's in 3D); in 2D with gravity g = network.gravity > 0, every free
// node n adds its weight (gravity_law.h)
//   E_n = g (Y_n + x_n,y),  dE/dx_n,y = g,
// the constant g sum Y_n summed once at construction (like the springs with
// two fixed ends) and g x_n,y over each thread's node range (3D has no
// weight, as NetworkEnergy). Springs between
// two free nodes are held as SoA arrays in lattice order (a, b, orientation,
// l0, k: 25 bytes each) and split into one contiguous chunk per thread; each
// thread sums its energies with compensation and writes its gradient straight
// into the output for the nodes only it touches; the springs at the start of a
// chunk that share nodes with earlier chunks (about one lattice row) go to a
// small private buffer added after the pass in thread order, so the result
// is deterministic for a given thread count and each evaluation touches the
// gradient once.
class FusedEnergy {
 public:
  FusedEnergy(const Network& network, int threads);
  ~FusedEnergy();
  FusedEnergy(const FusedEnergy&) = delete;
  FusedEnergy& operator=(const FusedEnergy&) = delete;

  int dimension() const { return dimension_; }
  int64_t num_parameters() const { return dimension_ * num_free_; }
  int threads() const;

  // Per-node displacements u (D per node, zeros at fixed nodes) <-> x.
  void ToParameters(const std::vector<double>& u, double* x) const;
  void FromParameters(const double* x, std::vector<double>* u) const;

  // E(x) summed with compensation (every spring, the two-fixed-end ones
  // included, and the free nodes' weight); gradient (num_parameters values)
  // if not null.
  CompensatedSum Evaluate(const double* x, double* gradient) const;

 private:
  void PartitionAmongThreads();
  // Energy of the two-free springs [begin, end); gradient added to g
  // (indexed by parameter) if not null.
  template <int D>
  CompensatedSum SpringRange(const double* x, double* g, int64_t begin,
                             int64_t end) const;
  // Adds the energy of the springs with one fixed end to *energy, one term
  // per spring, and their gradient to g if not null.
  template <int D>
  void SingleSprings(const double* x, double* g, CompensatedSum* energy) const;
  // g sum x_n,y over the free nodes [begin, end) (parameter-node indices).
  CompensatedSum WeightRange(const double* x, int64_t begin, int64_t end) const;

  int dimension_ = 2;
  int64_t num_free_ = 0;
  // Parameter-node index of every node, -1 for fixed nodes.
  std::vector<int32_t> free_index_;
  // Springs between two free nodes (SoA, lattice order).
  std::vector<int32_t> a_;
  std::vector<int32_t> b_;
  std::vector<uint8_t> direction_;
  std::vector<double> rest_length_;
  std::vector<double> stiffness_;
  // Springs with one fixed end, as (free node, reference vector from the
  // fixed end, l0, k): only the row 0 - row 1 springs (layer 0 - layer 1
  // in 3D).
  std::vector<int32_t> single_node_;
  std::vector<double> single_dx_, single_dy_, single_dz_, single_rest_length_,
      single_stiffness_;
  double fixed_energy_ = 0.0;
  // The weight g of every free node, and g sum_n Y_n over them.
  double gravity_ = 0.0;
  double weight_reference_energy_ = 0.0;
  std::unique_ptr<ThreadPool> pool_;
  // Chunk boundaries into the two-free spring arrays, one chunk per thread,
  // and within chunk t the first spring that writes straight to the output.
  std::vector<int64_t> chunk_begin_;
  std::vector<int64_t> chunk_direct_begin_;
  // Thread t zeroes and owns gradient nodes [node_begin_[t], node_begin_[t+1]).
  std::vector<int32_t> node_begin_;
  // Node range of thread t's overlap buffer.
  std::vector<int32_t> overlap_begin_, overlap_end_;
  // Overlap buffers (empty for thread 0).
  mutable std::vector<std::vector<double>> thread_gradient_;
  mutable std::vector<CompensatedSum> thread_energy_;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_KERNELS_FUSED_ENERGY_H_
