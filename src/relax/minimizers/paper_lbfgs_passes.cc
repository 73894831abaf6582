#include "relax/minimizers/paper_lbfgs_passes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "relax/kernels/thread_pool.h"

// The block kernels are written once in GCC/Clang vector extensions (four
// doubles per `Lanes`, the lanes of every partial sum fixed by the code) and
// compiled for the baseline instruction set and, on x86, for AVX2, chosen
// at run time. Both do the same operations in the same order on every lane,
// and the file is compiled with -ffp-contract=off (src/relax/CMakeLists.txt),
// so they give the same bits.
#if !defined(GELNET_PORTABLE_KERNELS) && \
    (defined(__x86_64__) || defined(__i386__))
#define GELNET_LBFGS_X86 1
#include <immintrin.h>
#endif

#define GELNET_ALWAYS_INLINE __attribute__((always_inline)) inline

namespace gelnet {
namespace {

constexpr int kLanes = LbfgsPasses::kLanes;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using LaneBits = int64_t __attribute__((vector_size(kLanes * sizeof(double))));

// Unaligned loads and stores (by pointer: a 32-byte vector passed by value
// would change the ABI between the baseline and the AVX2 code).
GELNET_ALWAYS_INLINE void Load(const double* p, Lanes* v) {
  std::memcpy(v, p, sizeof(*v));
}
GELNET_ALWAYS_INLINE void Store(double* p, const Lanes& v) {
  std::memcpy(p, &v, sizeof(v));
}

// The block sum of the four lanes, added pairwise.
GELNET_ALWAYS_INLINE double LaneSum(const Lanes& v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}
GELNET_ALWAYS_INLINE double LaneMax(const Lanes& v) {
  return std::max(std::max(v[0], v[1]), std::max(v[2], v[3]));
}
// m = max(m, |v|) lane by lane; a NaN v leaves m (as std::max(m, |v|)).
GELNET_ALWAYS_INLINE void MaxAbs(const Lanes& v, Lanes* m) {
  const LaneBits magnitude = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
  LaneBits bits;
  std::memcpy(&bits, &v, sizeof(bits));
  bits &= magnitude;
  Lanes a;
  std::memcpy(&a, &bits, sizeof(a));
  *m = a > *m ? a : *m;
}
GELNET_ALWAYS_INLINE double MaxAbs(double v, double m) {
  const double a = std::fabs(v);
  return a > m ? a : m;
}

// Non-temporal stores (x86: SSE2's movntpd, 16-byte aligned) for the
// vectors a pass writes and no later pass reads before they have left the
// cache anyway: they save reading each line before it is written. Fence()
// orders them before the pass's end.
GELNET_ALWAYS_INLINE bool StreamAligned(const double* p) {
#if defined(GELNET_LBFGS_X86)
  return (reinterpret_cast<uintptr_t>(p) & 15) == 0;
#else
  (void)p;
  return false;
#endif
}
inline void Fence() {
#if defined(GELNET_LBFGS_X86)
  _mm_sfence();
#endif
}

// d = q and x = x0 + a0 q over one block.
GELNET_ALWAYS_INLINE void WriteDirectionAndPoint(const double* __restrict q,
                                                 const double* __restrict x0,
                                                 double a0, int64_t length,
                                                 double* __restrict d,
                                                 double* __restrict x) {
  int64_t i = 0;
#if defined(GELNET_LBFGS_X86)
  if (StreamAligned(d) && StreamAligned(x)) {
    const __m128d a = _mm_set1_pd(a0);
    for (; i + 2 <= length; i += 2) {
      const __m128d qi = _mm_loadu_pd(q + i);
      _mm_stream_pd(d + i, qi);
      _mm_stream_pd(x + i, _mm_add_pd(_mm_loadu_pd(x0 + i), _mm_mul_pd(a, qi)));
    }
  }
#endif
  for (; i < length; ++i) {
    d[i] = q[i];
    x[i] = x0[i] + a0 * q[i];
  }
}

// The passes' block kernels, on [begin, begin + length) (a multiple of kLanes
// except in the last block, whose remainder goes to the lanes i mod kLanes).

struct DirectionArgs {
  int pairs;
  const double* const* gradients;
  const double* const* directions;
  double c_g;
  const double* c_d;
  const double* c_y;
  const double* x0;
  double a0;
  double* d;
  double* x;
};

// q = c_g g + sum_j (c_d[j] d_j + c_y[j] (g_{j+1} - g_j)) in the scratch
// block q, then d = q, x = x0 + a0 q and sums[0] = q'g.
GELNET_ALWAYS_INLINE void DirectionBlock(const DirectionArgs& a, int64_t begin,
                                         int64_t length, double* __restrict q,
                                         double* sums) {
  const double* __restrict g = a.gradients[a.pairs] + begin;
  for (int64_t i = 0; i < length; ++i) q[i] = a.c_g * g[i];
  for (int j = 0; j < a.pairs; ++j) {
    const double* __restrict dj = a.directions[j] + begin;
    const double* __restrict g_start = a.gradients[j] + begin;
    const double* __restrict g_end = a.gradients[j + 1] + begin;
    const double cd = a.c_d[j];
    const double cy = a.c_y[j];
    for (int64_t i = 0; i < length; ++i) {
      q[i] += cd * dj[i] + cy * (g_end[i] - g_start[i]);
    }
  }
  WriteDirectionAndPoint(q, a.x0 + begin, a.a0, length, a.d + begin,
                         a.x + begin);
  Lanes dg = {0.0, 0.0, 0.0, 0.0};
  int64_t i = 0;
  for (; i + kLanes <= length; i += kLanes) {
    Lanes qi, gi;
    Load(q + i, &qi);
    Load(g + i, &gi);
    dg += qi * gi;
  }
  for (; i < length; ++i) dg[i % kLanes] += q[i] * g[i];
  sums[0] = LaneSum(dg);
}

// x = x0 + a d.
GELNET_ALWAYS_INLINE void TrialBlock(const double* x0, double step,
                                     const double* d, double* x, int64_t begin,
                                     int64_t length) {
  const double* __restrict x0b = x0 + begin;
  const double* __restrict db = d + begin;
  double* __restrict xb = x + begin;
  int64_t i = 0;
#if defined(GELNET_LBFGS_X86)
  if (StreamAligned(xb)) {
    const __m128d a = _mm_set1_pd(step);
    for (; i + 2 <= length; i += 2) {
      _mm_stream_pd(xb + i, _mm_add_pd(_mm_loadu_pd(x0b + i),
                                       _mm_mul_pd(a, _mm_loadu_pd(db + i))));
    }
  }
#endif
  for (; i < length; ++i) xb[i] = x0b[i] + step * db[i];
}

struct AfterTrialArgs {
  const double* g;
  const double* d;
  int survivors;
  const double* const* gradients;
  const double* const* directions;
};

// y = g - g0 (into the scratch block) with sums[0..4] = g'd, d'y, y'y, g'y,
// g'g and max |g| in one loop; then, over the same block (now in cache), for
// each survivor j with y_j = g_{j+1} - g_j, sums[5 + 4 j ...] = d_j'y,
// y_j'y, g'd_j, g'y_j.
GELNET_ALWAYS_INLINE void AfterTrialBlock(const AfterTrialArgs& a,
                                          int64_t begin, int64_t length,
                                          double* __restrict y, double* sums,
                                          double* max_abs) {
  const double* __restrict g = a.g + begin;
  const double* __restrict g0 = a.gradients[a.survivors] + begin;
  const double* __restrict d = a.d + begin;
  {
    Lanes gd = {0.0, 0.0, 0.0, 0.0}, dy = gd, yy = gd, gy = gd, gg = gd,
          largest = gd;
    int64_t i = 0;
    for (; i + kLanes <= length; i += kLanes) {
      Lanes gi, g0i, di;
      Load(g + i, &gi);
      Load(g0 + i, &g0i);
      Load(d + i, &di);
      const Lanes yi = gi - g0i;
      Store(y + i, yi);
      gd += gi * di;
      dy += di * yi;
      yy += yi * yi;
      gy += gi * yi;
      gg += gi * gi;
      MaxAbs(gi, &largest);
    }
    for (; i < length; ++i) {
      const int k = static_cast<int>(i % kLanes);
      const double yi = g[i] - g0[i];
      y[i] = yi;
      gd[k] += g[i] * d[i];
      dy[k] += d[i] * yi;
      yy[k] += yi * yi;
      gy[k] += g[i] * yi;
      gg[k] += g[i] * g[i];
      largest[k] = MaxAbs(g[i], largest[k]);
    }
    sums[0] = LaneSum(gd);
    sums[1] = LaneSum(dy);
    sums[2] = LaneSum(yy);
    sums[3] = LaneSum(gy);
    sums[4] = LaneSum(gg);
    *max_abs = LaneMax(largest);
  }
  for (int j = 0; j < a.survivors; ++j) {
    const double* __restrict dj = a.directions[j] + begin;
    const double* __restrict g_start = a.gradients[j] + begin;
    const double* __restrict g_end = a.gradients[j + 1] + begin;
    Lanes dj_y = {0.0, 0.0, 0.0, 0.0}, yj_y = dj_y, g_dj = dj_y, g_yj = dj_y;
    int64_t i = 0;
    for (; i + kLanes <= length; i += kLanes) {
      Lanes gi, yi, dji, g_endi, g_starti;
      Load(g + i, &gi);
      Load(y + i, &yi);
      Load(dj + i, &dji);
      Load(g_end + i, &g_endi);
      Load(g_start + i, &g_starti);
      const Lanes yji = g_endi - g_starti;
      dj_y += dji * yi;
      yj_y += yji * yi;
      g_dj += gi * dji;
      g_yj += gi * yji;
    }
    for (; i < length; ++i) {
      const int k = static_cast<int>(i % kLanes);
      const double yji = g_end[i] - g_start[i];
      dj_y[k] += dj[i] * y[i];
      yj_y[k] += yji * y[i];
      g_dj[k] += g[i] * dj[i];
      g_yj[k] += g[i] * yji;
    }
    double* pair_sums = sums + 5 + 4 * j;
    pair_sums[0] = LaneSum(dj_y);
    pair_sums[1] = LaneSum(yj_y);
    pair_sums[2] = LaneSum(g_dj);
    pair_sums[3] = LaneSum(g_yj);
  }
}

struct DotsArgs {
  int count;
  const double* const* a;
  const double* const* b;
  const double* m;
};

// sums[k] = a_k'b_k, and max |m| if m is not null.
GELNET_ALWAYS_INLINE void DotsBlock(const DotsArgs& a, int64_t begin,
                                    int64_t length, double* sums,
                                    double* max_abs) {
  for (int k = 0; k < a.count; ++k) {
    const double* __restrict ak = a.a[k] + begin;
    const double* __restrict bk = a.b[k] + begin;
    Lanes ab = {0.0, 0.0, 0.0, 0.0};
    int64_t i = 0;
    for (; i + kLanes <= length; i += kLanes) {
      Lanes ai, bi;
      Load(ak + i, &ai);
      Load(bk + i, &bi);
      ab += ai * bi;
    }
    for (; i < length; ++i) ab[i % kLanes] += ak[i] * bk[i];
    sums[k] = LaneSum(ab);
  }
  if (a.m != nullptr) {
    const double* __restrict m = a.m + begin;
    Lanes largest = {0.0, 0.0, 0.0, 0.0};
    int64_t i = 0;
    for (; i + kLanes <= length; i += kLanes) {
      Lanes mi;
      Load(m + i, &mi);
      MaxAbs(mi, &largest);
    }
    for (; i < length; ++i) {
      largest[i % kLanes] = MaxAbs(m[i], largest[i % kLanes]);
    }
    *max_abs = LaneMax(largest);
  }
}

#define GELNET_LBFGS_KERNELS(NAME, ATTRIBUTES)                                 \
  ATTRIBUTES void Direction##NAME(const DirectionArgs& a, int64_t begin,       \
                                  int64_t length, double* q, double* sums) {   \
    DirectionBlock(a, begin, length, q, sums);                                 \
  }                                                                            \
  ATTRIBUTES void Trial##NAME(const double* x0, double step, const double* d,  \
                              double* x, int64_t begin, int64_t length) {      \
    TrialBlock(x0, step, d, x, begin, length);                                 \
  }                                                                            \
  ATTRIBUTES void AfterTrial##NAME(const AfterTrialArgs& a, int64_t begin,     \
                                   int64_t length, double* y, double* sums,    \
                                   double* max_abs) {                          \
    AfterTrialBlock(a, begin, length, y, sums, max_abs);                       \
  }                                                                            \
  ATTRIBUTES void Dots##NAME(const DotsArgs& a, int64_t begin, int64_t length, \
                             double* sums, double* max_abs) {                  \
    DotsBlock(a, begin, length, sums, max_abs);                                \
  }

GELNET_LBFGS_KERNELS(Baseline, )
#if defined(GELNET_LBFGS_X86)
GELNET_LBFGS_KERNELS(Avx2, __attribute__((target("avx2"))))
#endif
#undef GELNET_LBFGS_KERNELS

}  // namespace

// The block kernels of one instruction set.
struct LbfgsPasses::Kernels {
  void (*direction)(const DirectionArgs&, int64_t, int64_t, double*, double*);
  void (*trial)(const double*, double, const double*, double*, int64_t,
                int64_t);
  void (*after_trial)(const AfterTrialArgs&, int64_t, int64_t, double*, double*,
                      double*);
  void (*dots)(const DotsArgs&, int64_t, int64_t, double*, double*);
};

const LbfgsPasses::Kernels& LbfgsPasses::ChooseKernels(bool baseline_only) {
  static constexpr Kernels kBaseline = {DirectionBaseline, TrialBaseline,
                                        AfterTrialBaseline, DotsBaseline};
#if defined(GELNET_LBFGS_X86)
  static constexpr Kernels kAvx2 = {DirectionAvx2, TrialAvx2, AfterTrialAvx2,
                                    DotsAvx2};
  if (!baseline_only && __builtin_cpu_supports("avx2")) return kAvx2;
#endif
  (void)baseline_only;
  return kBaseline;
}

LbfgsPasses::LbfgsPasses(ThreadPool* pool, int64_t n, int max_pairs,
                         bool baseline_only)
    : pool_(pool),
      n_(n),
      kernels_(&ChooseKernels(baseline_only)),
      uses_avx2_(kernels_ != &ChooseKernels(true)),
      partial_(static_cast<size_t>(num_blocks()) * (5 + 4 * max_pairs)),
      block_max_(static_cast<size_t>(num_blocks())),
      scratch_(static_cast<size_t>(pool->size()),
               std::vector<double>(static_cast<size_t>(kBlock))) {}

template <typename Body>
void LbfgsPasses::RunBlocks(int width, double* out, Body body) {
  const int64_t blocks = num_blocks();
  const size_t needed = static_cast<size_t>(blocks) * width;
  if (partial_.size() < needed) partial_.resize(needed);
  const int threads = pool_->size();
  pool_->Run([&](int t) {
    const int64_t first = blocks * t / threads;
    const int64_t last = blocks * (t + 1) / threads;
    for (int64_t block = first; block < last; ++block) {
      const int64_t begin = block * kBlock;
      body(t, block, begin, std::min(kBlock, n_ - begin),
           partial_.data() + static_cast<size_t>(block) * width);
    }
    Fence();
  });
  for (int k = 0; k < width; ++k) {
    double sum = 0.0;
    for (int64_t block = 0; block < blocks; ++block) {
      sum += partial_[static_cast<size_t>(block) * width + k];
    }
    out[k] = sum;
  }
}

double LbfgsPasses::BlockMax() const {
  double largest = 0.0;
  for (const double m : block_max_) largest = std::max(largest, m);
  return largest;
}

double LbfgsPasses::Direction(int pairs, const double* const* gradients,
                              const double* const* directions, double c_g,
                              const double* c_d, const double* c_y,
                              const double* x0, double a0, double* d,
                              double* x) {
  const DirectionArgs args = {pairs, gradients, directions, c_g, c_d,
                              c_y,   x0,        a0,         d,   x};
  const Kernels& kernels = *kernels_;
  double dg = 0.0;
  RunBlocks(1, &dg,
            [&](int t, int64_t, int64_t begin, int64_t length, double* sums) {
              kernels.direction(args, begin, length,
                                scratch_[static_cast<size_t>(t)].data(), sums);
            });
  return dg;
}

void LbfgsPasses::Trial(const double* x0, double a, const double* d,
                        double* x) {
  const Kernels& kernels = *kernels_;
  RunBlocks(0, nullptr,
            [&](int, int64_t, int64_t begin, int64_t length, double*) {
              kernels.trial(x0, a, d, x, begin, length);
            });
}

void LbfgsPasses::AfterTrial(const double* g, const double* d, int survivors,
                             const double* const* gradients,
                             const double* const* directions, double* out,
                             double* max_abs) {
  const AfterTrialArgs args = {g, d, survivors, gradients, directions};
  const Kernels& kernels = *kernels_;
  RunBlocks(
      5 + 4 * survivors, out,
      [&](int t, int64_t block, int64_t begin, int64_t length, double* sums) {
        kernels.after_trial(args, begin, length,
                            scratch_[static_cast<size_t>(t)].data(), sums,
                            &block_max_[static_cast<size_t>(block)]);
      });
  *max_abs = BlockMax();
}

void LbfgsPasses::Dots(int count, const double* const* a,
                       const double* const* b, double* out, const double* m,
                       double* max_abs) {
  const DotsArgs args = {count, a, b, m};
  const Kernels& kernels = *kernels_;
  RunBlocks(
      count, out,
      [&](int, int64_t block, int64_t begin, int64_t length, double* sums) {
        kernels.dots(args, begin, length, sums,
                     &block_max_[static_cast<size_t>(block)]);
      });
  if (m != nullptr) *max_abs = BlockMax();
}

}  // namespace gelnet
