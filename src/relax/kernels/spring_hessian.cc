#include "relax/kernels/spring_hessian.h"

#include <algorithm>

namespace gelnet {

SpringHessian::SpringHessian(const Network& network) {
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
    ReferenceBondVector(network.spring_direction[s], &spring.dx, &spring.dy);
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
  // Column 2n: rows 2m, 2m+1 of every lower neighbour m, then 2n.
  // Column 2n+1: the same rows, then 2n and 2n+1.
  column_begin_.assign(2 * num_free_ + 1, 0);
  column_length_.assign(num_free_, 0);
  diagonal00_.assign(num_free_, 0);
  diagonal01_.assign(num_free_, 0);
  for (int64_t n = 0; n < num_free_; ++n) {
    const int64_t degree = static_cast<int64_t>(lower[n].size());
    column_length_[n] = 2 * degree + 1;
    column_begin_[2 * n + 1] = column_begin_[2 * n] + 2 * degree + 1;
    column_begin_[2 * n + 2] = column_begin_[2 * n + 1] + 2 * degree + 2;
  }
  row_index_.resize(column_begin_.back());
  values_.assign(column_begin_.back(), 0.0);
  for (int64_t n = 0; n < num_free_; ++n) {
    for (int e = 0; e < 2; ++e) {
      int64_t p = column_begin_[2 * n + e];
      for (const int32_t m : lower[n]) {
        row_index_[p++] = 2 * int64_t{m};
        row_index_[p++] = 2 * int64_t{m} + 1;
      }
      row_index_[p++] = 2 * n;
      if (e == 1) row_index_[p++] = 2 * n + 1;
    }
    diagonal00_[n] = column_begin_[2 * n + 1] - 1;
    diagonal01_[n] = column_begin_[2 * n + 2] - 2;
  }
  for (Spring& spring : springs_) {
    if (spring.a < 0 || spring.b < 0 || spring.a == spring.b) continue;
    const int32_t low = std::min(spring.a, spring.b);
    const int32_t high = std::max(spring.a, spring.b);
    const auto& list = lower[high];
    const int64_t rank =
        std::lower_bound(list.begin(), list.end(), low) - list.begin();
    spring.offdiagonal = column_begin_[2 * int64_t{high}] + 2 * rank;
  }
}

void SpringHessian::Assemble(const double* x, HessianKind kind,
                             double relative_shift, double transverse_floor,
                             const std::vector<uint8_t>* shifted,
                             double unshifted_relative_shift) {
  std::fill(values_.begin(), values_.end(), 0.0);
  double* v = values_.data();
  for (const Spring& spring : springs_) {
    double dx = spring.dx, dy = spring.dy;
    if (spring.b >= 0) {
      dx += x[2 * int64_t{spring.b}];
      dy += x[2 * int64_t{spring.b} + 1];
    }
    if (spring.a >= 0) {
      dx -= x[2 * int64_t{spring.a}];
      dy -= x[2 * int64_t{spring.a} + 1];
    }
    const double length = SpringLength(dx, dy);
    const SpringHessianBlock block =
        SpringHessianOf(dx, dy, length, spring.rest_length, spring.stiffness,
                        kind, transverse_floor);
    const double kxx = block.xx, kxy = block.xy, kyy = block.yy;
    for (const int32_t node : {spring.a, spring.b}) {
      if (node < 0) continue;
      v[diagonal00_[node]] += kxx;
      v[diagonal01_[node]] += kxy;
      v[diagonal01_[node] + 1] += kyy;
    }
    if (spring.offdiagonal >= 0) {
      // Rows of the lower node, columns of the higher: the block is -K.
      const int64_t p = spring.offdiagonal;
      const int64_t q = p + column_length_[std::max(spring.a, spring.b)];
      v[p] -= kxx;
      v[p + 1] -= kxy;
      v[q] -= kxy;
      v[q + 1] -= kyy;
    }
  }
  double trace = 0.0;
  for (int64_t n = 0; n < num_free_; ++n) {
    trace += v[diagonal00_[n]] + v[diagonal01_[n] + 1];
  }
  mean_diagonal_ = num_free_ > 0 ? trace / (2.0 * num_free_) : 0.0;
  const double shift = relative_shift * mean_diagonal_;
  const double unshifted = unshifted_relative_shift * mean_diagonal_;
  if (shift != 0.0 || (shifted != nullptr && unshifted != 0.0)) {
    for (int64_t n = 0; n < num_free_; ++n) {
      const double s =
          shifted == nullptr || (*shifted)[n] != 0 ? shift : unshifted;
      v[diagonal00_[n]] += s;
      v[diagonal01_[n] + 1] += s;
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
    values_[diagonal00_[n]] += shift;
    values_[diagonal01_[n] + 1] += shift;
  }
}

}  // namespace gelnet
