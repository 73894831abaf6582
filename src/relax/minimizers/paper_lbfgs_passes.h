// The vector work of paper_lbfgs as a few threaded passes over memory, each
// one doing what the two-loop recursion and the line search would do in many
// (paper_lbfgs.cc writes the recursion in dot products, so that it needs the
// vectors only to form the direction and to take the new pair's dot
// products). Internal to the relax layer.
//
// The differences y_j = g_{j+1} - g_j are never stored: the passes read the
// gradients g_j of the iterates and subtract as they go, which gives the same
// bits as a stored y_j and saves writing one vector per evaluation.
//
// Every sum is deterministic and independent of the thread count and of the
// instruction set: the vectors are cut into fixed blocks of kBlock entries,
// each block's sum is taken in a fixed order (kLanes interleaved partial
// sums, added pairwise), and the block sums are added in block order after
// the pass. Threads take contiguous ranges of whole blocks.
#ifndef GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_PASSES_H_
#define GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_PASSES_H_

#include <cstdint>
#include <vector>

namespace gelnet {

class ThreadPool;

class LbfgsPasses {
 public:
  static constexpr int64_t kBlock = 2048;
  static constexpr int kLanes = 4;

  // Vectors of n entries; passes with at most max_pairs stored pairs. The
  // pool (not owned) runs the threads' shares. The kernels are compiled for
  // the baseline instruction set and for AVX2 (chosen if the CPU has it,
  // unless baseline_only); both give the same bits.
  LbfgsPasses(ThreadPool* pool, int64_t n, int max_pairs,
              bool baseline_only = false);

  // The direction and the first trial point, with pairs j = 0 .. pairs-1,
  // d_j = directions[j], y_j = gradients[j + 1] - gradients[j] and
  // g = gradients[pairs]:
  //
  //   d = c_g g + sum_j (c_d[j] d_j + c_y[j] y_j)    (j in order)
  //   x = x0 + a0 d
  //   returns d'g.
  //
  // d and x are written with non-temporal stores where the CPU has them.
  double Direction(int pairs, const double* const* gradients,
                   const double* const* directions, double c_g,
                   const double* c_d, const double* c_y, const double* x0,
                   double a0, double* d, double* x);

  // A trial point:  x = x0 + a d.
  void Trial(const double* x0, double a, const double* d, double* x);

  // After the evaluation at a trial point, with g its gradient, d the
  // direction, g0 = gradients[survivors] the gradient at the start of the
  // search and y = g - g0: the line search's phi' = g'd, and every dot
  // product the new pair (s, y) = (a d, y) and the next direction need if
  // the trial is accepted. With the `survivors` pairs that stay, d_j =
  // directions[j] and y_j = gradients[j + 1] - gradients[j]:
  //
  //   out[0..4] = g'd, d'y, y'y, g'y, g'g
  //   out[5 + 4 j + (0..3)] = d_j'y, y_j'y, g'd_j, g'y_j
  //   *max_abs = max_i |g_i|
  void AfterTrial(const double* g, const double* d, int survivors,
                  const double* const* gradients,
                  const double* const* directions, double* out,
                  double* max_abs);

  // out[k] = a_k'b_k for k < count, and *max_abs = max_i |m_i| if m is not
  // null (the first gradient, and a resume).
  void Dots(int count, const double* const* a, const double* const* b,
            double* out, const double* m, double* max_abs);

  int64_t size() const { return n_; }
  bool uses_avx2() const { return uses_avx2_; }

 private:
  struct Kernels;
  static const Kernels& ChooseKernels(bool baseline_only);

  int64_t num_blocks() const { return (n_ + kBlock - 1) / kBlock; }
  // Runs body(thread, block, begin, length, sums) for every block, threads
  // taking contiguous ranges of blocks; each block's `width` sums go to
  // partial_[block * width ...]; then out[k] = their sum in block order.
  template <typename Body>
  void RunBlocks(int width, double* out, Body body);
  // max of block_max_.
  double BlockMax() const;

  ThreadPool* pool_;
  int64_t n_;
  const Kernels* kernels_;
  bool uses_avx2_;
  std::vector<double> partial_;
  // Each block's max |g| (AfterTrial, Dots).
  std::vector<double> block_max_;
  // One kBlock scratch per thread (the direction's block before it is
  // written, the trial difference y in AfterTrial).
  std::vector<std::vector<double>> scratch_;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_PASSES_H_
