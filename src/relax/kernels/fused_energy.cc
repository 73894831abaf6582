#include "relax/kernels/fused_energy.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_law.h"
#include "relax/kernels/thread_pool.h"

namespace gelnet {
namespace {

// Reference bond vectors by orientation (BondDirection), component c of
// orientation o at [c][o]: the FCC vectors of lattice.h, whose first three
// are the triangular lattice's with z = 0.
struct DirectionTable {
  double component[3][6];
};

DirectionTable MakeDirectionTable() {
  DirectionTable table;
  for (int o = 0; o < 6; ++o) {
    ReferenceBondVector(static_cast<BondDirection>(o), &table.component[0][o],
                        &table.component[1][o], &table.component[2][o]);
  }
  return table;
}

const DirectionTable kDirection = MakeDirectionTable();

// l = |d| in D dimensions.
inline double LengthOf(const double (&d)[2]) {
  return SpringLength(d[0], d[1]);
}
inline double LengthOf(const double (&d)[3]) {
  return SpringLength(d[0], d[1], d[2]);
}

// EvaluateSpring (energy.h) of bond vector d in D dimensions.
inline double EvaluateSpringAt(const double (&d)[2], double rest_length,
                               double stiffness, double (&gradient)[2]) {
  return EvaluateSpring(d[0], d[1], rest_length, stiffness, &gradient[0],
                        &gradient[1]);
}
inline double EvaluateSpringAt(const double (&d)[3], double rest_length,
                               double stiffness, double (&gradient)[3]) {
  return EvaluateSpring(d[0], d[1], d[2], rest_length, stiffness, &gradient[0],
                        &gradient[1], &gradient[2]);
}

}  // namespace

FusedEnergy::FusedEnergy(const Network& network, int threads)
    : dimension_(network.dimension == 3 ? 3 : 2),
      pool_(std::make_unique<ThreadPool>(std::max(1, threads))) {
  free_index_.assign(network.num_nodes(), -1);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) {
      free_index_[n] = static_cast<int32_t>(num_free_++);
    }
  }
  CompensatedSum fixed;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int32_t a = free_index_[network.spring_a[s]];
    const int32_t b = free_index_[network.spring_b[s]];
    double d[3], unused[3];
    ReferenceBondVector(network.spring_direction[s], &d[0], &d[1], &d[2]);
    if (a >= 0 && b >= 0) {
      a_.push_back(a);
      b_.push_back(b);
      direction_.push_back(static_cast<uint8_t>(network.spring_direction[s]));
      rest_length_.push_back(network.rest_length[s]);
      stiffness_.push_back(network.stiffness[s]);
    } else if (a >= 0 || b >= 0) {
      const double sign = b >= 0 ? 1.0 : -1.0;
      single_node_.push_back(b >= 0 ? b : a);
      single_dx_.push_back(sign * d[0]);
      single_dy_.push_back(sign * d[1]);
      if (dimension_ == 3) single_dz_.push_back(sign * d[2]);
      single_rest_length_.push_back(network.rest_length[s]);
      single_stiffness_.push_back(network.stiffness[s]);
    } else if (dimension_ == 3) {
      fixed.Add(EvaluateSpring(d[0], d[1], d[2], network.rest_length[s],
                               network.stiffness[s], &unused[0], &unused[1],
                               &unused[2]));
    } else {
      fixed.Add(EvaluateSpring(d[0], d[1], network.rest_length[s],
                               network.stiffness[s], &unused[0], &unused[1]));
    }
  }
  fixed_energy_ = fixed.Result();
  gravity_ = dimension_ == 3 ? 0.0 : network.gravity;
  if (gravity_ != 0.0) {
    CompensatedSum weight;
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (free_index_[n] >= 0) {
        weight.Add(WeightEnergy(gravity_, network.ReferenceY(n)));
      }
    }
    weight_reference_energy_ = weight.Result();
  }
  PartitionAmongThreads();
}

void FusedEnergy::PartitionAmongThreads() {
  const int t_count = pool_->size();
  const int64_t springs = static_cast<int64_t>(a_.size());
  chunk_begin_.assign(t_count + 1, 0);
  for (int t = 0; t <= t_count; ++t) chunk_begin_[t] = springs * t / t_count;
  chunk_direct_begin_.assign(t_count, 0);
  node_begin_.assign(t_count + 1, 0);
  overlap_begin_.assign(t_count, 0);
  overlap_end_.assign(t_count, 0);
  thread_gradient_.assign(t_count, {});
  thread_energy_.assign(t_count, CompensatedSum());
  // Thread 0 writes straight into the gradient; so does thread t for every
  // spring from chunk_direct_begin_[t] on, whose nodes all lie above every
  // node touched by threads 0 .. t-1. The few springs at the start of a
  // chunk that share nodes with earlier chunks go to a small private buffer
  // that is added after the pass, in thread order.
  int32_t max_node_so_far = -1;
  for (const int32_t node : single_node_)
    max_node_so_far = std::max(max_node_so_far, node);
  for (int t = 0; t < t_count; ++t) {
    const int64_t begin = chunk_begin_[t];
    const int64_t end = chunk_begin_[t + 1];
    int64_t direct = begin;
    if (t > 0) {
      for (int64_t s = end - 1; s >= begin; --s) {
        if (std::min(a_[s], b_[s]) <= max_node_so_far) {
          direct = s + 1;
          break;
        }
      }
    }
    chunk_direct_begin_[t] = direct;
    node_begin_[t] = max_node_so_far + 1;
    if (t == 0) node_begin_[t] = 0;
    int32_t low = std::numeric_limits<int32_t>::max(), high = -1;
    for (int64_t s = begin; s < direct; ++s) {
      low = std::min({low, a_[s], b_[s]});
      high = std::max({high, a_[s], b_[s]});
    }
    if (high >= low) {
      overlap_begin_[t] = low;
      overlap_end_[t] = high + 1;
      thread_gradient_[t].assign(dimension_ * int64_t{high + 1 - low}, 0.0);
    }
    for (int64_t s = begin; s < end; ++s)
      max_node_so_far = std::max({max_node_so_far, a_[s], b_[s]});
  }
  node_begin_[t_count] = static_cast<int32_t>(num_free_);
  // A thread's direct springs stay inside its zeroed node range
  // [node_begin_[t], node_begin_[t+1]).
  for (int t = 1; t <= t_count; ++t)
    node_begin_[t] = std::max(node_begin_[t], node_begin_[t - 1]);
}

FusedEnergy::~FusedEnergy() = default;

int FusedEnergy::threads() const { return pool_->size(); }

void FusedEnergy::ToParameters(const std::vector<double>& u, double* x) const {
  const int64_t dim = dimension_;
  for (size_t n = 0; n < free_index_.size(); ++n) {
    if (free_index_[n] < 0) continue;
    for (int64_t c = 0; c < dim; ++c) {
      x[dim * free_index_[n] + c] = u[dim * n + c];
    }
  }
}

void FusedEnergy::FromParameters(const double* x,
                                 std::vector<double>* u) const {
  const int64_t dim = dimension_;
  u->assign(dim * free_index_.size(), 0.0);
  for (size_t n = 0; n < free_index_.size(); ++n) {
    if (free_index_[n] < 0) continue;
    for (int64_t c = 0; c < dim; ++c) {
      (*u)[dim * n + c] = x[dim * free_index_[n] + c];
    }
  }
}

CompensatedSum FusedEnergy::Evaluate(const double* x, double* gradient) const {
  const int t_count = pool_->size();
  const int64_t dim = dimension_;
  pool_->Run([&](int t) {
    double* overlap = nullptr;
    if (gradient != nullptr) {
      // The thread's own nodes start from the weight's gradient (0, g).
      if (gravity_ == 0.0) {
        std::memset(gradient + dim * int64_t{node_begin_[t]}, 0,
                    sizeof(double) * dim *
                        int64_t{node_begin_[t + 1] - node_begin_[t]});
      } else {
        for (int64_t i = node_begin_[t]; i < node_begin_[t + 1]; ++i) {
          gradient[2 * i] = 0.0;
          gradient[2 * i + 1] = gravity_;
        }
      }
      if (!thread_gradient_[t].empty()) {
        std::memset(thread_gradient_[t].data(), 0,
                    sizeof(double) * thread_gradient_[t].size());
        // Indexed by parameter, valid over [overlap_begin_, overlap_end_).
        overlap = thread_gradient_[t].data() - dim * int64_t{overlap_begin_[t]};
      }
    }
    CompensatedSum energy;
    const int64_t begin = chunk_begin_[t], direct = chunk_direct_begin_[t],
                  end = chunk_begin_[t + 1];
    if (dim == 3) {
      energy.Add(SpringRange<3>(x, overlap, begin, direct));
      energy.Add(SpringRange<3>(x, gradient, direct, end));
      if (t == 0) SingleSprings<3>(x, gradient, &energy);
    } else {
      energy.Add(SpringRange<2>(x, overlap, begin, direct));
      energy.Add(SpringRange<2>(x, gradient, direct, end));
      if (t == 0) SingleSprings<2>(x, gradient, &energy);
    }
    if (gravity_ != 0.0) {
      energy.Add(WeightRange(x, node_begin_[t], node_begin_[t + 1]));
    }
    thread_energy_[t] = energy;
  });
  if (gradient != nullptr) {
    // The overlap buffers, in thread order (deterministic).
    for (int t = 1; t < t_count; ++t) {
      const double* source = thread_gradient_[t].data();
      const int64_t offset = dim * int64_t{overlap_begin_[t]};
      for (size_t i = 0; i < thread_gradient_[t].size(); ++i)
        gradient[offset + i] += source[i];
    }
  }
  CompensatedSum total;
  total.Add(fixed_energy_);
  if (gravity_ != 0.0) total.Add(weight_reference_energy_);
  for (int t = 0; t < t_count; ++t) total.Add(thread_energy_[t]);
  return total;
}

CompensatedSum FusedEnergy::WeightRange(const double* x, int64_t begin,
                                        int64_t end) const {
  // E = sum_n g x_n,y, in plain block sums added with compensation, as the
  // springs' (the terms are small: displacements, not heights).
  CompensatedSum energy;
  constexpr int64_t kBlock = 256;
  for (int64_t block = begin; block < end; block += kBlock) {
    const int64_t block_end = std::min(end, block + kBlock);
    double block_energy = 0.0;
    for (int64_t i = block; i < block_end; ++i) {
      block_energy += WeightEnergy(gravity_, x[2 * i + 1]);
    }
    energy.Add(block_energy);
  }
  return energy;
}

// The springs with one fixed end (the few between layer or row 0 and 1):
// d = D_s + x_n from the fixed end, E_s and dE/dx_n = k (|d| - l0) d/|d| by
// EvaluateSpring, one compensated term per spring.
template <int D>
void FusedEnergy::SingleSprings(const double* x, double* g,
                                CompensatedSum* energy) const {
  const std::vector<double>* reference[3] = {&single_dx_, &single_dy_,
                                             &single_dz_};
  for (size_t s = 0; s < single_node_.size(); ++s) {
    const int64_t i = D * int64_t{single_node_[s]};
    double d[D], gradient[D];
    for (int c = 0; c < D; ++c) d[c] = (*reference[c])[s] + x[i + c];
    energy->Add(EvaluateSpringAt(d, single_rest_length_[s],
                                 single_stiffness_[s], gradient));
    if (g == nullptr) continue;
    for (int c = 0; c < D; ++c) g[i + c] += gradient[c];
  }
}

// The springs between two free nodes [begin, end), in D dimensions:
//   d = (D_s + x_b) - x_a,  l = |d|,  T = k (l - l0),
//   2 E_s = T (l - l0),  dE/dx_b = -dE/dx_a = (T / l) d.
template <int D>
CompensatedSum FusedEnergy::SpringRange(const double* x, double* g,
                                        int64_t begin, int64_t end) const {
  CompensatedSum energy;
  const int32_t* a = a_.data();
  const int32_t* b = b_.data();
  const uint8_t* direction = direction_.data();
  const double* rest_length = rest_length_.data();
  const double* stiffness = stiffness_.data();
  // Energies are summed plainly within blocks of kBlock springs (a block
  // sum of small positive terms carries a relative error of at most
  // kBlock eps) and the block sums with compensation: the accuracy of a
  // compensated sum at a fraction of its cost in the inner loop. The loop
  // sums 2 E_s and halves each block sum (spring_law.h).
  constexpr int64_t kBlock = 256;
  for (int64_t block = begin; block < end; block += kBlock) {
    const int64_t block_end = std::min(end, block + kBlock);
    double block_energy = 0.0;
    for (int64_t s = block; s < block_end; ++s) {
      const int64_t ia = D * int64_t{a[s]};
      const int64_t ib = D * int64_t{b[s]};
      double d[D];
      for (int c = 0; c < D; ++c) {
        d[c] = kDirection.component[c][direction[s]] + x[ib + c] - x[ia + c];
      }
      const double length = LengthOf(d);
      const double stretch = SpringStretch(length, rest_length[s]);
      const double tension = SpringTension(stiffness[s], stretch);
      block_energy += TwiceSpringEnergy(tension, stretch);
      if (g == nullptr) continue;
      const double scale = LengthGradientScale(tension, length);
      double gradient[D];
      for (int c = 0; c < D; ++c) gradient[c] = scale * d[c];
      for (int c = 0; c < D; ++c) g[ib + c] += gradient[c];
      for (int c = 0; c < D; ++c) g[ia + c] -= gradient[c];
    }
    energy.Add(0.5 * block_energy);
  }
  return energy;
}

}  // namespace gelnet
