#include "relax/supernodal_kernels.h"

#include <immintrin.h>

namespace gelnet {
namespace {

// Plain loops the compiler vectorises: axpy updates in the forward solve
// (four columns per pass, so the update vector is read and written once per
// four columns of L), dot products with `omp simd` reductions in the
// backward solve (-fopenmp-simd; no threads, no fast-math).
template <typename T, typename B>
__attribute__((always_inline)) inline void Forward(const B* __restrict block, int64_t rows, int64_t columns,
                    T* __restrict y, T* __restrict update) {
  for (int64_t c = 0; c < columns; ++c) {
    const B* column = block + c * rows;
    const T value = y[c] / static_cast<T>(column[c]);
    y[c] = value;
    for (int64_t r = c + 1; r < columns; ++r) {
      y[r] -= static_cast<T>(column[r]) * value;
    }
  }
  const int64_t below = rows - columns;
  if (below == 0) return;
  for (int64_t r = 0; r < below; ++r) update[r] = 0;
  const B* l21 = block + columns;
  int64_t c = 0;
  for (; c + 4 <= columns; c += 4) {
    const B* a0 = l21 + c * rows;
    const B* a1 = a0 + rows;
    const B* a2 = a1 + rows;
    const B* a3 = a2 + rows;
    const T y0 = y[c], y1 = y[c + 1], y2 = y[c + 2], y3 = y[c + 3];
#pragma omp simd
    for (int64_t r = 0; r < below; ++r) {
      update[r] += static_cast<T>(a0[r]) * y0 + static_cast<T>(a1[r]) * y1 +
                   static_cast<T>(a2[r]) * y2 + static_cast<T>(a3[r]) * y3;
    }
  }
  for (; c < columns; ++c) {
    const B* a = l21 + c * rows;
    const T yc = y[c];
#pragma omp simd
    for (int64_t r = 0; r < below; ++r) update[r] += static_cast<T>(a[r]) * yc;
  }
}

template <typename T, typename B>
__attribute__((always_inline)) inline void Backward(const B* __restrict block, int64_t rows, int64_t columns,
                     T* __restrict y, const T* __restrict below_values) {
  const int64_t below = rows - columns;
  const B* l21 = block + columns;
  if (below > 0) {
    for (int64_t c = 0; c < columns; ++c) {
      const B* a = l21 + c * rows;
      T sum = 0;
#pragma omp simd reduction(+ : sum)
      for (int64_t r = 0; r < below; ++r) {
        sum += static_cast<T>(a[r]) * below_values[r];
      }
      y[c] -= sum;
    }
  }
  for (int64_t c = columns - 1; c >= 0; --c) {
    const B* column = block + c * rows;
    T sum = 0;
#pragma omp simd reduction(+ : sum)
    for (int64_t r = c + 1; r < columns; ++r) {
      sum += static_cast<T>(column[r]) * y[r];
    }
    y[c] = (y[c] - sum) / static_cast<T>(column[c]);
  }
}

}  // namespace

namespace {

// Each kernel exists for AVX2 + FMA and for the baseline instruction set;
// the first is used when the running CPU has them. (GCC's target_clones with
// arch=haswell tests the CPU model, not its features, and picked the
// baseline on newer Xeons.)
bool HasAvx2Fma() {
  static const bool has =
      __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

#define GELNET_KERNELS(T)                                                    \
  __attribute__((target("avx2,fma"))) void ForwardAvx2(                      \
      const T* block, int64_t rows, int64_t columns, T* y, T* update) {      \
    Forward(block, rows, columns, y, update);                                \
  }                                                                          \
  void ForwardBaseline(const T* block, int64_t rows, int64_t columns, T* y,  \
                       T* update) {                                          \
    Forward(block, rows, columns, y, update);                                \
  }                                                                          \
  __attribute__((target("avx2,fma"))) void BackwardAvx2(                     \
      const T* block, int64_t rows, int64_t columns, T* y, const T* below) { \
    Backward(block, rows, columns, y, below);                                \
  }                                                                          \
  void BackwardBaseline(const T* block, int64_t rows, int64_t columns, T* y, \
                        const T* below) {                                    \
    Backward(block, rows, columns, y, below);                                \
  }

GELNET_KERNELS(float)
GELNET_KERNELS(double)
#undef GELNET_KERNELS

}  // namespace

void SupernodeForward(const float* block, int64_t rows, int64_t columns,
                      float* y, float* update) {
  HasAvx2Fma() ? ForwardAvx2(block, rows, columns, y, update)
               : ForwardBaseline(block, rows, columns, y, update);
}
void SupernodeForward(const double* block, int64_t rows, int64_t columns,
                      double* y, double* update) {
  HasAvx2Fma() ? ForwardAvx2(block, rows, columns, y, update)
               : ForwardBaseline(block, rows, columns, y, update);
}
void SupernodeBackward(const float* block, int64_t rows, int64_t columns,
                       float* y, const float* below) {
  HasAvx2Fma() ? BackwardAvx2(block, rows, columns, y, below)
               : BackwardBaseline(block, rows, columns, y, below);
}
void SupernodeBackward(const double* block, int64_t rows, int64_t columns,
                       double* y, const double* below) {
  HasAvx2Fma() ? BackwardAvx2(block, rows, columns, y, below)
               : BackwardBaseline(block, rows, columns, y, below);
}

}  // namespace gelnet

namespace gelnet {
namespace {

// Half-precision storage: F16C converts 8 halves to floats per instruction.
// GCC 12 converts _Float16 in software without AVX512-FP16, so the fast
// path is written with intrinsics and chosen at run time.
#define GELNET_F16C __attribute__((target("avx2,fma,f16c")))

GELNET_F16C inline float HalfToFloat(uint16_t h) { return _cvtsh_ss(h); }

GELNET_F16C inline __m256 Load8(const uint16_t* p) {
  return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

GELNET_F16C inline float HorizontalSum(__m256 v) {
  __m128 low = _mm256_castps256_ps128(v);
  __m128 high = _mm256_extractf128_ps(v, 1);
  low = _mm_add_ps(low, high);
  low = _mm_add_ps(low, _mm_movehl_ps(low, low));
  low = _mm_add_ss(low, _mm_shuffle_ps(low, low, 1));
  return _mm_cvtss_f32(low);
}

GELNET_F16C void ForwardHalfF16c(const uint16_t* block, int64_t rows,
                                 int64_t columns, float* y, float* update) {
  for (int64_t c = 0; c < columns; ++c) {
    const uint16_t* column = block + c * rows;
    const float value = y[c] / HalfToFloat(column[c]);
    y[c] = value;
    for (int64_t r = c + 1; r < columns; ++r) {
      y[r] -= HalfToFloat(column[r]) * value;
    }
  }
  const int64_t below = rows - columns;
  if (below == 0) return;
  for (int64_t r = 0; r < below; ++r) update[r] = 0.0f;
  const uint16_t* l21 = block + columns;
  int64_t c = 0;
  for (; c + 4 <= columns; c += 4) {
    const uint16_t* a0 = l21 + c * rows;
    const uint16_t* a1 = a0 + rows;
    const uint16_t* a2 = a1 + rows;
    const uint16_t* a3 = a2 + rows;
    const __m256 y0 = _mm256_set1_ps(y[c]), y1 = _mm256_set1_ps(y[c + 1]),
                 y2 = _mm256_set1_ps(y[c + 2]), y3 = _mm256_set1_ps(y[c + 3]);
    int64_t r = 0;
    for (; r + 8 <= below; r += 8) {
      __m256 u = _mm256_loadu_ps(update + r);
      u = _mm256_fmadd_ps(Load8(a0 + r), y0, u);
      u = _mm256_fmadd_ps(Load8(a1 + r), y1, u);
      u = _mm256_fmadd_ps(Load8(a2 + r), y2, u);
      u = _mm256_fmadd_ps(Load8(a3 + r), y3, u);
      _mm256_storeu_ps(update + r, u);
    }
    for (; r < below; ++r) {
      update[r] += HalfToFloat(a0[r]) * y[c] + HalfToFloat(a1[r]) * y[c + 1] +
                   HalfToFloat(a2[r]) * y[c + 2] + HalfToFloat(a3[r]) * y[c + 3];
    }
  }
  for (; c < columns; ++c) {
    const uint16_t* a = l21 + c * rows;
    const __m256 yc = _mm256_set1_ps(y[c]);
    int64_t r = 0;
    for (; r + 8 <= below; r += 8) {
      _mm256_storeu_ps(update + r, _mm256_fmadd_ps(Load8(a + r), yc,
                                                   _mm256_loadu_ps(update + r)));
    }
    for (; r < below; ++r) update[r] += HalfToFloat(a[r]) * y[c];
  }
}

GELNET_F16C void BackwardHalfF16c(const uint16_t* block, int64_t rows,
                                  int64_t columns, float* y,
                                  const float* below_values) {
  const int64_t below = rows - columns;
  const uint16_t* l21 = block + columns;
  for (int64_t c = 0; c < columns && below > 0; ++c) {
    const uint16_t* a = l21 + c * rows;
    __m256 sum8 = _mm256_setzero_ps();
    int64_t r = 0;
    for (; r + 8 <= below; r += 8) {
      sum8 = _mm256_fmadd_ps(Load8(a + r), _mm256_loadu_ps(below_values + r),
                             sum8);
    }
    float sum = HorizontalSum(sum8);
    for (; r < below; ++r) sum += HalfToFloat(a[r]) * below_values[r];
    y[c] -= sum;
  }
  for (int64_t c = columns - 1; c >= 0; --c) {
    const uint16_t* column = block + c * rows;
    float sum = 0.0f;
    for (int64_t r = c + 1; r < columns; ++r) {
      sum += HalfToFloat(column[r]) * y[r];
    }
    y[c] = (y[c] - sum) / HalfToFloat(column[c]);
  }
}

bool HasF16c() {
  static const bool has = __builtin_cpu_supports("avx2") &&
                          __builtin_cpu_supports("fma") &&
                          __builtin_cpu_supports("f16c");
  return has;
}

}  // namespace

void SupernodeForward(const uint16_t* block, int64_t rows, int64_t columns,
                      float* y, float* update) {
  if (HasF16c()) {
    ForwardHalfF16c(block, rows, columns, y, update);
  } else {
    Forward(reinterpret_cast<const _Float16*>(block), rows, columns, y,
            update);
  }
}
void SupernodeBackward(const uint16_t* block, int64_t rows, int64_t columns,
                       float* y, const float* below) {
  if (HasF16c()) {
    BackwardHalfF16c(block, rows, columns, y, below);
  } else {
    Backward(reinterpret_cast<const _Float16*>(block), rows, columns, y,
             below);
  }
}

void ToHalf(const double* values, int64_t count, uint16_t* half) {
  auto* out = reinterpret_cast<_Float16*>(half);
  for (int64_t i = 0; i < count; ++i) out[i] = static_cast<_Float16>(values[i]);
}

}  // namespace gelnet
