#include "relax/linalg/sparse_cholesky.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "cholmod.h"
#include "relax/kernels/thread_pool.h"
#include "relax/linalg/supernodal_kernels.h"
#include "util/clock.h"

namespace gelnet {

struct SparseCholesky::Cholmod {
  cholmod_common common;
  cholmod_sparse* matrix = nullptr;
  cholmod_factor* factor = nullptr;
  // CholmodSolve2's right-hand side, results and workspace.
  cholmod_dense* rhs = nullptr;
  cholmod_dense* first = nullptr;
  cholmod_dense* second = nullptr;
  cholmod_dense* y_workspace = nullptr;
  cholmod_dense* e_workspace = nullptr;
  Cholmod() { cholmod_l_start(&common); }
  ~Cholmod() {
    for (cholmod_dense** dense :
         {&rhs, &first, &second, &y_workspace, &e_workspace}) {
      if (*dense != nullptr) cholmod_l_free_dense(dense, &common);
    }
    if (factor != nullptr) cholmod_l_free_factor(&factor, &common);
    if (matrix != nullptr) cholmod_l_free_sparse(&matrix, &common);
    cholmod_l_finish(&common);
  }
};

namespace {

using Index = SuiteSparse_long;

}  // namespace

SparseCholesky::SparseCholesky(const SpringHessian& matrix,
                               FactorOrdering ordering,
                               FactorPrecision precision, int threads)
    : cholmod_(std::make_unique<Cholmod>()),
      precision_(precision),
      size_(matrix.size()) {
  const auto start = Clock::now();
  cholmod_common& c = cholmod_->common;
  c.supernodal = CHOLMOD_SUPERNODAL;
  c.final_asis = 1;
  c.postorder = 1;
  c.nmethods = 1;
  c.method[0].ordering =
      ordering == FactorOrdering::kAmd ? CHOLMOD_AMD : CHOLMOD_METIS;
  c.print = 0;
  cholmod_->matrix = cholmod_l_allocate_sparse(size_, size_, matrix.nonzeros(),
                                               /*sorted=*/1, /*packed=*/1,
                                               /*stype=*/1, CHOLMOD_REAL, &c);
  if (cholmod_->matrix == nullptr) {
    throw std::runtime_error("CHOLMOD could not allocate the Hessian");
  }
  auto* p = static_cast<Index*>(cholmod_->matrix->p);
  auto* i = static_cast<Index*>(cholmod_->matrix->i);
  for (int64_t j = 0; j <= size_; ++j) p[j] = matrix.column_begin()[j];
  for (int64_t k = 0; k < matrix.nonzeros(); ++k) i[k] = matrix.row_index()[k];
  std::memcpy(cholmod_->matrix->x, matrix.values().data(),
              sizeof(double) * matrix.nonzeros());
  cholmod_->factor = cholmod_l_analyze(cholmod_->matrix, &c);
  if (cholmod_->factor == nullptr || c.status < CHOLMOD_OK) {
    throw std::runtime_error("CHOLMOD analysis failed, status " +
                             std::to_string(c.status));
  }
  factor_nonzeros_ = static_cast<int64_t>(c.lnz);
  const cholmod_factor* f = cholmod_->factor;
  const auto* pi = static_cast<const Index*>(f->pi);
  for (size_t k = 0; k < f->nsuper; ++k) {
    max_supernode_rows_ =
        std::max<int64_t>(max_supernode_rows_, pi[k + 1] - pi[k]);
  }
  work_double_.assign(size_, 0.0);
  outside_double_.assign(size_, 0.0);
  if (precision_ == FactorPrecision::kDouble) {
    inverse_diagonal_double_.assign(size_, 0.0);
  } else {
    work_float_.assign(size_, 0.0f);
    outside_float_.assign(size_, 0.0f);
    inverse_diagonal_float_.assign(size_, 0.0f);
  }
  if (threads >= 2) pool_ = std::make_unique<ThreadPool>(2);
  analysis_seconds_ = SecondsSince(start);
}

SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::Factorize(const SpringHessian& matrix) {
  cholmod_common& c = cholmod_->common;
  std::memcpy(cholmod_->matrix->x, matrix.values().data(),
              sizeof(double) * matrix.nonzeros());
  cholmod_l_factorize(cholmod_->matrix, cholmod_->factor, &c);
  if (c.status == CHOLMOD_NOT_POSDEF || c.status < CHOLMOD_OK) return false;
  const cholmod_factor* f = cholmod_->factor;
  if (!f->is_super || !f->is_ll) {
    throw std::runtime_error("CHOLMOD did not return a supernodal LL' factor");
  }
  stored_values_ = static_cast<int64_t>(f->xsize);
  const double* x = static_cast<const double*>(f->x);
  // The kernels may read kSupernodePadding values past the last block.
  if (precision_ == FactorPrecision::kSingle) {
    values_float_.resize(f->xsize + kSupernodePadding, 0.0f);
    for (size_t k = 0; k < f->xsize; ++k) {
      values_float_[k] = static_cast<float>(x[k]);
    }
  } else if (precision_ == FactorPrecision::kHalf) {
    values_half_.resize(f->xsize + kSupernodePadding, 0);
    ToHalf(x, f->xsize, values_half_.data());
  }
  // 1 / L_jj of the stored (rounded) diagonal.
  const auto* super = static_cast<const Index*>(f->super);
  const auto* pi = static_cast<const Index*>(f->pi);
  const auto* px = static_cast<const Index*>(f->px);
  for (size_t k = 0; k < f->nsuper; ++k) {
    const Index rows = pi[k + 1] - pi[k];
    for (Index j = super[k]; j < super[k + 1]; ++j) {
      const Index at = px[k] + (j - super[k]) * (rows + 1);
      if (precision_ == FactorPrecision::kDouble) {
        inverse_diagonal_double_[j] = 1.0 / x[at];
      } else if (precision_ == FactorPrecision::kSingle) {
        inverse_diagonal_float_[j] = 1.0f / values_float_[at];
      } else {
        inverse_diagonal_float_[j] = 1.0f / HalfToFloat(values_half_[at]);
      }
    }
  }
  if (pool_ != nullptr && split_.empty()) PlanSplit();
  return true;
}

// The supernodal elimination tree is postordered: every subtree is a
// contiguous range of supernodes ending at its root. Find, from the heaviest
// root down, the first supernode whose children's subtrees can be cut into
// two contiguous groups of similar work.
void SparseCholesky::PlanSplit() {
  const cholmod_factor* f = cholmod_->factor;
  const int64_t nsuper = static_cast<int64_t>(f->nsuper);
  const auto* super = static_cast<const Index*>(f->super);
  const auto* pi = static_cast<const Index*>(f->pi);
  const auto* s = static_cast<const Index*>(f->s);
  std::vector<int64_t> column_super(size_);
  for (int64_t k = 0; k < nsuper; ++k) {
    for (Index j = super[k]; j < super[k + 1]; ++j) column_super[j] = k;
  }
  std::vector<int64_t> parent(nsuper, -1), first(nsuper), work(nsuper, 0);
  for (int64_t k = 0; k < nsuper; ++k) first[k] = k;
  for (int64_t k = 0; k < nsuper; ++k) {
    const int64_t columns = super[k + 1] - super[k];
    const int64_t rows = pi[k + 1] - pi[k];
    work[k] += rows * columns;
    if (rows > columns) parent[k] = column_super[s[pi[k] + columns]];
  }
  // Subtree work and first supernode, children before parents.
  std::vector<int64_t> subtree(work);
  for (int64_t k = 0; k < nsuper; ++k) {
    if (parent[k] >= 0) {
      subtree[parent[k]] += subtree[k];
      first[parent[k]] = std::min(first[parent[k]], first[k]);
    }
  }
  int64_t total = 0;
  for (int64_t k = 0; k < nsuper; ++k) total += work[k];
  int64_t root = -1;
  for (int64_t k = 0; k < nsuper; ++k) {
    if (parent[k] < 0 && (root < 0 || subtree[k] > subtree[root])) root = k;
  }
  std::vector<std::vector<int64_t>> children(nsuper);
  for (int64_t k = 0; k < nsuper; ++k) {
    if (parent[k] >= 0) children[parent[k]].push_back(k);
  }
  while (root >= 0) {
    const auto& kids = children[root];
    if (kids.empty()) return;
    if (kids.size() >= 2) {
      // Kids are in increasing postorder; their subtrees tile
      // [first[root], root). Cut between two kids.
      int64_t best_cut = -1, best_imbalance = -1, left = 0;
      const int64_t all = subtree[root] - work[root];
      for (size_t i = 0; i + 1 < kids.size(); ++i) {
        left += subtree[kids[i]];
        const int64_t imbalance = std::abs(all - 2 * left);
        if (best_cut < 0 || imbalance < best_imbalance) {
          best_cut = kids[i] + 1;
          best_imbalance = imbalance;
        }
      }
      if (all < total / 4) return;      // too little left to share
      if (best_imbalance <= all / 2) {  // the smaller group >= 1/4
        split_ = {first[root], best_cut, root};
        break;
      }
    }
    // Descend into the heaviest child.
    int64_t heaviest = kids[0];
    for (const int64_t k : kids) {
      if (subtree[k] > subtree[heaviest]) heaviest = k;
    }
    root = heaviest;
  }
  if (split_.empty()) return;
  split_work_ = {0.0, 0.0, 0.0};
  for (int64_t k = 0; k < nsuper; ++k) {
    const int part = k >= split_[0] && k < split_[1]   ? 0
                     : k >= split_[1] && k < split_[2] ? 1
                                                       : 2;
    split_work_[part] += static_cast<double>(work[k]) / total;
  }
  // Rows not in the two groups' column ranges.
  for (int64_t j = 0; j < size_; ++j) {
    if (j < super[split_[0]] || j >= super[split_[2]]) top_rows_.push_back(j);
  }
}

// One supernode k holds columns j0 .. j0 + nc - 1 of L as a dense
// column-major nr x nc block: rows s[pi[k]] .. (the first nc are j0 ..), the
// diagonal block L11 on top of the off-diagonal rows L21. Its rows are
// gathered into w = [w1; w2] for the dense kernels of
// relax/supernodal_kernels.h. Forward: w1 = L11^-1 b1, w2 = -L21 w1, added
// into b at the rows of L21; backward: w1 = L11^-T (b1 - L21' y2), y2
// gathered from the rows of L21.
template <typename Storage, typename Scalar>
void SparseCholesky::Forward(const Storage* values, const Scalar* inverse,
                             Scalar* work, int64_t begin, int64_t end,
                             Scalar* outside) {
  const cholmod_factor* f = cholmod_->factor;
  const auto* super = static_cast<const Index*>(f->super);
  const auto* pi = static_cast<const Index*>(f->pi);
  const auto* px = static_cast<const Index*>(f->px);
  const auto* s = static_cast<const Index*>(f->s);
  const Index low = super[begin], high = super[end];
  std::vector<Scalar> w(max_supernode_rows_ + kSupernodePadding);
  for (int64_t k = begin; k < end; ++k) {
    const Index j0 = super[k];
    const Index columns = super[k + 1] - j0;
    const Index rows = pi[k + 1] - pi[k];
    std::copy(work + j0, work + j0 + columns, w.begin());
    std::fill(w.begin() + columns, w.begin() + rows, Scalar(0));
    SupernodeForward(values + px[k], inverse + j0, rows, columns, w.data());
    std::copy(w.begin(), w.begin() + columns, work + j0);
    const Index* target = s + pi[k];
    if (outside == nullptr) {
      for (Index r = columns; r < rows; ++r) work[target[r]] += w[r];
    } else {
      for (Index r = columns; r < rows; ++r) {
        const Index i = target[r];
        if (i >= low && i < high) {
          work[i] += w[r];
        } else {
          outside[i] += w[r];
        }
      }
    }
  }
}

template <typename Storage, typename Scalar>
void SparseCholesky::Backward(const Storage* values, const Scalar* inverse,
                              Scalar* work, int64_t begin, int64_t end) {
  const cholmod_factor* f = cholmod_->factor;
  const auto* super = static_cast<const Index*>(f->super);
  const auto* pi = static_cast<const Index*>(f->pi);
  const auto* px = static_cast<const Index*>(f->px);
  const auto* s = static_cast<const Index*>(f->s);
  std::vector<Scalar> w(max_supernode_rows_ + kSupernodePadding);
  for (int64_t k = end - 1; k >= begin; --k) {
    const Index j0 = super[k];
    const Index columns = super[k + 1] - j0;
    const Index rows = pi[k + 1] - pi[k];
    const Index* source = s + pi[k];
    std::copy(work + j0, work + j0 + columns, w.begin());
    for (Index r = columns; r < rows; ++r) w[r] = work[source[r]];
    SupernodeBackward(values + px[k], inverse + j0, rows, columns, w.data());
    std::copy(w.begin(), w.begin() + columns, work + j0);
  }
}

template <typename Scalar>
const Scalar* SparseCholesky::InverseDiagonal() const {
  if constexpr (std::is_same_v<Scalar, float>) {
    return inverse_diagonal_float_.data();
  } else {
    return inverse_diagonal_double_.data();
  }
}

template <typename Storage, typename Scalar>
void SparseCholesky::ForwardAll(const Storage* values,
                                std::vector<Scalar>* work_vector) {
  Scalar* work = work_vector->data();
  const Scalar* inverse = InverseDiagonal<Scalar>();
  const int64_t nsuper = static_cast<int64_t>(cholmod_->factor->nsuper);
  if (split_.empty()) {
    Forward(values, inverse, work, 0, nsuper, static_cast<Scalar*>(nullptr));
    return;
  }
  Scalar* outside = nullptr;
  if constexpr (std::is_same_v<Scalar, float>) {
    outside = outside_float_.data();
  } else {
    outside = outside_double_.data();
  }
  pool_->Run([&](int t) {
    if (t == 0) {
      Forward(values, inverse, work, split_[0], split_[1],
              static_cast<Scalar*>(nullptr));
    } else {
      Forward(values, inverse, work, split_[1], split_[2], outside);
    }
  });
  for (const int64_t i : top_rows_) {
    work[i] += outside[i];
    outside[i] = 0;
  }
  // Supernodes outside both groups, in order: those before the groups
  // (other trees) and the common ancestors after them.
  Forward(values, inverse, work, 0, split_[0], static_cast<Scalar*>(nullptr));
  Forward(values, inverse, work, split_[2], nsuper,
          static_cast<Scalar*>(nullptr));
}

template <typename Storage, typename Scalar>
void SparseCholesky::BackwardAll(const Storage* values,
                                 std::vector<Scalar>* work_vector) {
  Scalar* work = work_vector->data();
  const Scalar* inverse = InverseDiagonal<Scalar>();
  const int64_t nsuper = static_cast<int64_t>(cholmod_->factor->nsuper);
  if (split_.empty()) {
    Backward(values, inverse, work, 0, nsuper);
    return;
  }
  Backward(values, inverse, work, split_[2], nsuper);
  Backward(values, inverse, work, 0, split_[0]);
  pool_->Run([&](int t) {
    if (t == 0) {
      Backward(values, inverse, work, split_[0], split_[1]);
    } else {
      Backward(values, inverse, work, split_[1], split_[2]);
    }
  });
}

double SparseCholesky::SplitPass(
    const std::function<double(int64_t, int64_t)>& pass) {
  if (pool_ == nullptr) return pass(0, size_);
  double result[2];
  pool_->Run([&](int t) {
    result[t] = t == 0 ? pass(0, size_ / 2) : pass(size_ / 2, size_);
  });
  return std::max(result[0], result[1]);
}

void SparseCholesky::SolveL(const double* b, double* y, double* max_abs_b) {
  const auto* perm = static_cast<const Index*>(cholmod_->factor->Perm);
  // The gather w = P b (and the max of |b|, over the same entries since P
  // is a permutation), then the forward solve in place, then y = w.
  auto gather = [&](auto* work) {
    const double largest = SplitPass([&](int64_t begin, int64_t end) {
      double m = 0.0;
      for (int64_t k = begin; k < end; ++k) {
        const double value = b[perm[k]];
        m = std::max(m, std::fabs(value));
        (*work)[k] = static_cast<std::decay_t<decltype((*work)[k])>>(value);
      }
      return m;
    });
    if (max_abs_b != nullptr) *max_abs_b = largest;
  };
  auto store = [&](const auto& work) {
    SplitPass([&](int64_t begin, int64_t end) {
      for (int64_t k = begin; k < end; ++k) y[k] = work[k];
      return 0.0;
    });
  };
  if (precision_ != FactorPrecision::kDouble) {
    gather(&work_float_);
    if (precision_ == FactorPrecision::kHalf) {
      ForwardAll(values_half_.data(), &work_float_);
    } else {
      ForwardAll(values_float_.data(), &work_float_);
    }
    store(work_float_);
  } else {
    gather(&work_double_);
    ForwardAll(static_cast<const double*>(cholmod_->factor->x), &work_double_);
    store(work_double_);
  }
}

void SparseCholesky::SolveLt(const double* y, double* x, const double* base) {
  const auto* perm = static_cast<const Index*>(cholmod_->factor->Perm);
  // w = y, the backward solve in place, then the scatter x = base + P' w.
  auto load = [&](auto* work) {
    SplitPass([&](int64_t begin, int64_t end) {
      for (int64_t k = begin; k < end; ++k) {
        (*work)[k] = static_cast<std::decay_t<decltype((*work)[k])>>(y[k]);
      }
      return 0.0;
    });
  };
  auto scatter = [&](const auto& work) {
    SplitPass([&](int64_t begin, int64_t end) {
      if (base == nullptr) {
        for (int64_t k = begin; k < end; ++k) x[perm[k]] = work[k];
      } else {
        for (int64_t k = begin; k < end; ++k) {
          x[perm[k]] = base[perm[k]] + work[k];
        }
      }
      return 0.0;
    });
  };
  if (precision_ != FactorPrecision::kDouble) {
    load(&work_float_);
    if (precision_ == FactorPrecision::kHalf) {
      BackwardAll(values_half_.data(), &work_float_);
    } else {
      BackwardAll(values_float_.data(), &work_float_);
    }
    scatter(work_float_);
  } else {
    load(&work_double_);
    BackwardAll(static_cast<const double*>(cholmod_->factor->x), &work_double_);
    scatter(work_double_);
  }
}

void SparseCholesky::Solve(const double* b, double* x) {
  std::vector<double> y(size_);
  SolveL(b, y.data());
  SolveLt(y.data(), x);
}

SparseCholesky::FactorCopy SparseCholesky::CopyFactor() const {
  const cholmod_factor* f = cholmod_->factor;
  const auto* super = static_cast<const Index*>(f->super);
  const auto* pi = static_cast<const Index*>(f->pi);
  const auto* px = static_cast<const Index*>(f->px);
  const auto* s = static_cast<const Index*>(f->s);
  const auto* perm = static_cast<const Index*>(f->Perm);
  const double* x = static_cast<const double*>(f->x);
  FactorCopy copy;
  copy.column_begin.push_back(0);
  for (size_t k = 0; k < f->nsuper; ++k) {
    const Index rows = pi[k + 1] - pi[k];
    for (Index c = 0; c < super[k + 1] - super[k]; ++c) {
      for (Index r = c; r < rows; ++r) {
        const Index at = px[k] + c * rows + r;
        copy.row_index.push_back(s[pi[k] + r]);
        copy.exact.push_back(x[at]);
        copy.stored.push_back(precision_ == FactorPrecision::kDouble ? x[at]
                              : precision_ == FactorPrecision::kSingle
                                  ? values_float_[at]
                                  : HalfToFloat(values_half_[at]));
      }
      copy.column_begin.push_back(static_cast<int64_t>(copy.row_index.size()));
    }
  }
  copy.permutation.assign(perm, perm + size_);
  return copy;
}

void SparseCholesky::CholmodSolve(int system, const double* b, double* x) {
  cholmod_common& c = cholmod_->common;
  cholmod_dense* rhs =
      cholmod_l_allocate_dense(size_, 1, size_, CHOLMOD_REAL, &c);
  std::memcpy(rhs->x, b, sizeof(double) * size_);
  auto apply = [&](int cholmod_system, cholmod_dense* in) {
    cholmod_dense* out =
        cholmod_l_solve(cholmod_system, cholmod_->factor, in, &c);
    cholmod_l_free_dense(&in, &c);
    return out;
  };
  cholmod_dense* result = nullptr;
  switch (system) {
    case kSystemL:
      result = apply(CHOLMOD_L, apply(CHOLMOD_P, rhs));
      break;
    case kSystemLt:
      result = apply(CHOLMOD_Pt, apply(CHOLMOD_Lt, rhs));
      break;
    default:
      result = apply(CHOLMOD_A, rhs);
      break;
  }
  std::memcpy(x, result->x, sizeof(double) * size_);
  cholmod_l_free_dense(&result, &c);
}

void SparseCholesky::CholmodSolve2(int system, const double* b, double* x) {
  cholmod_common& c = cholmod_->common;
  Cholmod& h = *cholmod_;
  if (h.rhs == nullptr) {
    h.rhs = cholmod_l_allocate_dense(size_, 1, size_, CHOLMOD_REAL, &c);
    if (h.rhs == nullptr) {
      throw std::runtime_error("CHOLMOD could not allocate a vector");
    }
  }
  std::memcpy(h.rhs->x, b, sizeof(double) * size_);
  auto solve = [&](int cholmod_system, cholmod_dense* in, cholmod_dense** out) {
    if (!cholmod_l_solve2(cholmod_system, h.factor, in, nullptr, out, nullptr,
                          &h.y_workspace, &h.e_workspace, &c)) {
      throw std::runtime_error("cholmod_solve2 failed, status " +
                               std::to_string(c.status));
    }
    return *out;
  };
  const cholmod_dense* result = nullptr;
  switch (system) {
    case kSystemL:
      result = solve(CHOLMOD_L, solve(CHOLMOD_P, h.rhs, &h.first), &h.second);
      break;
    case kSystemLt:
      result = solve(CHOLMOD_Pt, solve(CHOLMOD_Lt, h.rhs, &h.first), &h.second);
      break;
    default:
      result = solve(CHOLMOD_A, h.rhs, &h.second);
      break;
  }
  std::memcpy(x, result->x, sizeof(double) * size_);
}

}  // namespace gelnet
