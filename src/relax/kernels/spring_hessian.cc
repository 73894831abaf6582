#include "relax/kernels/spring_hessian.h"

#include <algorithm>

namespace gelnet {
namespace {

// The spring law's D x D block K = d2E/dd2 at bond vector d (spring_law.h),
// as the upper triangle k[r][c], r <= c.
template <int D>
void SpringBlock(const double* d, double rest_length, double stiffness,
                 HessianKind kind, double transverse_floor, double k[3][3]);

template <>
void SpringBlock<2>(const double* d, double rest_length, double stiffness,
                    HessianKind kind, double transverse_floor, double k[3][3]) {
  const SpringHessianBlock block =
      SpringHessianOf(d[0], d[1], SpringLength(d[0], d[1]), rest_length,
                      stiffness, kind, transverse_floor);
  k[0][0] = block.xx;
  k[0][1] = block.xy;
  k[1][1] = block.yy;
}

template <>
void SpringBlock<3>(const double* d, double rest_length, double stiffness,
                    HessianKind kind, double transverse_floor, double k[3][3]) {
  const SpringHessianBlock3d block =
      SpringHessian3dOf(d[0], d[1], d[2], SpringLength(d[0], d[1], d[2]),
                        rest_length, stiffness, kind, transverse_floor);
  k[0][0] = block.xx;
  k[0][1] = block.xy;
  k[0][2] = block.xz;
  k[1][1] = block.yy;
  k[1][2] = block.yz;
  k[2][2] = block.zz;
}

}  // namespace

SpringHessian::SpringHessian(const Network& network)
    : dimension_(network.dimension == 3 ? 3 : 2) {
  const int64_t dim = dimension_;
  std::vector<int32_t> free_index(network.num_nodes(), -1);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n])
      free_index[n] = static_cast<int32_t>(num_free_++);
  }
  // Lower neighbours (m < n) of every free node, sorted and unique.
  std::vector<std::vector<int32_t>> lower(num_free_);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    Spring spring;
    spring.a = free_index[network.spring_a[s]];
    spring.b = free_index[network.spring_b[s]];
    if (spring.a < 0 && spring.b < 0) continue;  // no free end: constant
    if (dim == 3) {
      ReferenceBondVector(network.spring_direction[s], &spring.d[0],
                          &spring.d[1], &spring.d[2]);
    } else {
      ReferenceBondVector(network.spring_direction[s], &spring.d[0],
                          &spring.d[1]);
      spring.d[2] = 0.0;
    }
    spring.rest_length = network.rest_length[s];
    spring.stiffness = network.stiffness[s];
    spring.offdiagonal = -1;
    if (spring.a >= 0 && spring.b >= 0) {
      const int32_t low = std::min(spring.a, spring.b);
      const int32_t high = std::max(spring.a, spring.b);
      if (low != high) lower[high].push_back(low);
    }
    springs_.push_back(spring);
  }
  for (auto& list : lower) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // Column D n + c (c = 0 .. D-1): rows D m .. D m + D-1 of every lower
  // neighbour m, then D n .. D n + c.
  column_begin_.assign(dim * num_free_ + 1, 0);
  for (int64_t n = 0; n < num_free_; ++n) {
    const int64_t degree = static_cast<int64_t>(lower[n].size());
    for (int64_t c = 0; c < dim; ++c) {
      column_begin_[dim * n + c + 1] =
          column_begin_[dim * n + c] + dim * degree + c + 1;
    }
  }
  row_index_.resize(column_begin_.back());
  values_.assign(column_begin_.back(), 0.0);
  for (int64_t n = 0; n < num_free_; ++n) {
    for (int64_t c = 0; c < dim; ++c) {
      int64_t p = column_begin_[dim * n + c];
      for (const int32_t m : lower[n]) {
        for (int64_t r = 0; r < dim; ++r) row_index_[p++] = dim * m + r;
      }
      for (int64_t r = 0; r <= c; ++r) row_index_[p++] = dim * n + r;
    }
  }
  for (Spring& spring : springs_) {
    if (spring.a < 0 || spring.b < 0 || spring.a == spring.b) continue;
    const int32_t low = std::min(spring.a, spring.b);
    const int32_t high = std::max(spring.a, spring.b);
    const auto& list = lower[high];
    const int64_t rank =
        std::lower_bound(list.begin(), list.end(), low) - list.begin();
    spring.offdiagonal = column_begin_[dim * high] + dim * rank;
  }
}

// Every spring adds K to the diagonal blocks of its free ends and -K to
// their off-diagonal block (spring_law.h):
//   d2E/dx_a2 += K,  d2E/dx_b2 += K,  d2E/dx_a dx_b += -K,
// K at d = D + x_b - x_a, rounded as (D + x_b) - x_a.
template <int D>
void SpringHessian::AssembleSprings(const double* x, HessianKind kind,
                                    double transverse_floor) {
  double* v = values_.data();
  for (const Spring& spring : springs_) {
    double d[D];
    for (int c = 0; c < D; ++c) d[c] = spring.d[c];
    if (spring.b >= 0) {
      for (int c = 0; c < D; ++c) d[c] += x[D * int64_t{spring.b} + c];
    }
    if (spring.a >= 0) {
      for (int c = 0; c < D; ++c) d[c] -= x[D * int64_t{spring.a} + c];
    }
    double k[3][3];
    SpringBlock<D>(d, spring.rest_length, spring.stiffness, kind,
                   transverse_floor, k);
    for (const int32_t node : {spring.a, spring.b}) {
      if (node < 0) continue;
      for (int c = 0; c < D; ++c) {
        for (int r = 0; r <= c; ++r) v[DiagonalEntry(node, r, c)] += k[r][c];
      }
    }
    if (spring.offdiagonal >= 0) {
      // Rows of the lower node, columns of the higher: the block is -K.
      const int64_t first = D * int64_t{std::max(spring.a, spring.b)};
      for (int c = 0; c < D; ++c) {
        const int64_t p = spring.offdiagonal + column_begin_[first + c] -
                          column_begin_[first];
        for (int r = 0; r < D; ++r) {
          v[p + r] -= r <= c ? k[r][c] : k[c][r];
        }
      }
    }
  }
}

void SpringHessian::Assemble(const double* x, HessianKind kind,
                             double relative_shift, double transverse_floor,
                             const std::vector<uint8_t>* shifted,
                             double unshifted_relative_shift) {
  std::fill(values_.begin(), values_.end(), 0.0);
  if (dimension_ == 3) {
    AssembleSprings<3>(x, kind, transverse_floor);
  } else {
    AssembleSprings<2>(x, kind, transverse_floor);
  }
  double* v = values_.data();
  // The trace summed node by node, each node's diagonal first.
  double trace = 0.0;
  for (int64_t n = 0; n < num_free_; ++n) {
    double node_trace = v[DiagonalEntry(n, 0, 0)];
    for (int c = 1; c < dimension_; ++c)
      node_trace += v[DiagonalEntry(n, c, c)];
    trace += node_trace;
  }
  mean_diagonal_ = num_free_ > 0 ? trace / static_cast<double>(size()) : 0.0;
  const double shift = relative_shift * mean_diagonal_;
  const double unshifted = unshifted_relative_shift * mean_diagonal_;
  if (shift != 0.0 || (shifted != nullptr && unshifted != 0.0)) {
    for (int64_t n = 0; n < num_free_; ++n) {
      const double s =
          shifted == nullptr || (*shifted)[n] != 0 ? shift : unshifted;
      for (int c = 0; c < dimension_; ++c) v[DiagonalEntry(n, c, c)] += s;
    }
  }
}

// y = A v, A = U + U' - diag(U) for the stored upper triangle U.
void SpringHessian::Multiply(const double* v, double* y) const {
  const int64_t n = size();
  std::fill(y, y + n, 0.0);
  const int64_t* begin = column_begin_.data();
  const int64_t* row = row_index_.data();
  const double* a = values_.data();
  for (int64_t j = 0; j < n; ++j) {
    const double vj = v[j];
    double yj = 0.0;
    const int64_t last = begin[j + 1] - 1;  // rows ascend: the diagonal
    for (int64_t p = begin[j]; p < last; ++p) {
      const int64_t i = row[p];
      y[i] += a[p] * vj;
      yj += a[p] * v[i];
    }
    y[j] += yj + a[last] * vj;
  }
}

void SpringHessian::AddToDiagonal(double shift) {
  for (int64_t n = 0; n < num_free_; ++n) {
    for (int c = 0; c < dimension_; ++c) {
      values_[DiagonalEntry(n, c, c)] += shift;
    }
  }
}

}  // namespace gelnet
