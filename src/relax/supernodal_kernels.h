// The dense kernels of the supernodal triangular solves (internal to the
// relax layer), in single and double precision. Each is compiled twice, for
// AVX2 + FMA and for the baseline instruction set, and the best one for the
// running CPU is picked once at load time (GCC target_clones).
//
// A supernode is a dense column-major rows x columns block with leading
// dimension rows: the lower-triangular diagonal block L11 (columns x
// columns) on top of L21 ((rows - columns) x columns).
#ifndef GELNET_RELAX_SUPERNODAL_KERNELS_H_
#define GELNET_RELAX_SUPERNODAL_KERNELS_H_

#include <cstdint>

namespace gelnet {

// y <- L11^-1 y, then update = L21 y (rows - columns entries, overwritten).
void SupernodeForward(const float* block, int64_t rows, int64_t columns,
                      float* y, float* update);
void SupernodeForward(const double* block, int64_t rows, int64_t columns,
                      double* y, double* update);

// y <- L11^-T (y - L21' below), below the rows - columns gathered entries.
void SupernodeBackward(const float* block, int64_t rows, int64_t columns,
                       float* y, const float* below);
void SupernodeBackward(const double* block, int64_t rows, int64_t columns,
                       double* y, const double* below);

// IEEE half precision storage (binary16, held as uint16_t), float arithmetic.
void SupernodeForward(const uint16_t* block, int64_t rows, int64_t columns,
                      float* y, float* update);
void SupernodeBackward(const uint16_t* block, int64_t rows, int64_t columns,
                       float* y, const float* below);
// Rounds doubles to binary16 (to nearest; beyond 65504 to infinity).
void ToHalf(const double* values, int64_t count, uint16_t* half);

}  // namespace gelnet

#endif  // GELNET_RELAX_SUPERNODAL_KERNELS_H_
