#include "relax/kernels/fused_energy.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "relax/kernels/gravity_law.h"
#include "relax/kernels/spring_law.h"
#include "relax/kernels/thread_pool.h"

namespace gelnet {
namespace {

// Reference bond vectors by orientation (BondDirection).
constexpr double kDirectionX[3] = {1.0, 0.5, -0.5};
constexpr double kDirectionY[3] = {0.0, kRowHeight, kRowHeight};

}  // namespace

FusedEnergy::FusedEnergy(const Network& network, int threads)
    : pool_(std::make_unique<ThreadPool>(std::max(1, threads))) {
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
    double dx, dy;
    ReferenceBondVector(network.spring_direction[s], &dx, &dy);
    if (a >= 0 && b >= 0) {
      a_.push_back(a);
      b_.push_back(b);
      direction_.push_back(static_cast<uint8_t>(network.spring_direction[s]));
      rest_length_.push_back(network.rest_length[s]);
      stiffness_.push_back(network.stiffness[s]);
    } else if (a >= 0 || b >= 0) {
      const double sign = b >= 0 ? 1.0 : -1.0;
      single_node_.push_back(b >= 0 ? b : a);
      single_dx_.push_back(sign * dx);
      single_dy_.push_back(sign * dy);
      single_rest_length_.push_back(network.rest_length[s]);
      single_stiffness_.push_back(network.stiffness[s]);
    } else {
      double gx, gy;
      fixed.Add(EvaluateSpring(dx, dy, network.rest_length[s],
                               network.stiffness[s], &gx, &gy));
    }
  }
  fixed_energy_ = fixed.Result();
  gravity_ = network.gravity;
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
      thread_gradient_[t].assign(2 * int64_t{high + 1 - low}, 0.0);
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
  for (size_t n = 0; n < free_index_.size(); ++n) {
    if (free_index_[n] < 0) continue;
    x[2 * free_index_[n]] = u[2 * n];
    x[2 * free_index_[n] + 1] = u[2 * n + 1];
  }
}

void FusedEnergy::FromParameters(const double* x,
                                 std::vector<double>* u) const {
  u->assign(2 * free_index_.size(), 0.0);
  for (size_t n = 0; n < free_index_.size(); ++n) {
    if (free_index_[n] < 0) continue;
    (*u)[2 * n] = x[2 * free_index_[n]];
    (*u)[2 * n + 1] = x[2 * free_index_[n] + 1];
  }
}

CompensatedSum FusedEnergy::Evaluate(const double* x, double* gradient) const {
  const int t_count = pool_->size();
  pool_->Run([&](int t) {
    double* overlap = nullptr;
    if (gradient != nullptr) {
      // The thread's own nodes start from the weight's gradient (0, g).
      if (gravity_ == 0.0) {
        std::memset(
            gradient + 2 * int64_t{node_begin_[t]}, 0,
            sizeof(double) * 2 * int64_t{node_begin_[t + 1] - node_begin_[t]});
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
        overlap = thread_gradient_[t].data() - 2 * int64_t{overlap_begin_[t]};
      }
    }
    CompensatedSum energy;
    energy.Add(
        SpringRange(x, overlap, chunk_begin_[t], chunk_direct_begin_[t]));
    energy.Add(
        SpringRange(x, gradient, chunk_direct_begin_[t], chunk_begin_[t + 1]));
    if (t == 0) {
      // The few springs with one fixed end.
      for (size_t s = 0; s < single_node_.size(); ++s) {
        const int64_t i = 2 * int64_t{single_node_[s]};
        double gx, gy;
        energy.Add(EvaluateSpring(
            single_dx_[s] + x[i], single_dy_[s] + x[i + 1],
            single_rest_length_[s], single_stiffness_[s], &gx, &gy));
        if (gradient == nullptr) continue;
        gradient[i] += gx;
        gradient[i + 1] += gy;
      }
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
      const int64_t offset = 2 * int64_t{overlap_begin_[t]};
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
      const int64_t ia = 2 * int64_t{a[s]};
      const int64_t ib = 2 * int64_t{b[s]};
      const double dx = kDirectionX[direction[s]] + x[ib] - x[ia];
      const double dy = kDirectionY[direction[s]] + x[ib + 1] - x[ia + 1];
      const double length = SpringLength(dx, dy);
      const double stretch = SpringStretch(length, rest_length[s]);
      const double tension = SpringTension(stiffness[s], stretch);
      block_energy += TwiceSpringEnergy(tension, stretch);
      if (g == nullptr) continue;
      const double scale = LengthGradientScale(tension, length);
      const double gx = scale * dx;
      const double gy = scale * dy;
      g[ib] += gx;
      g[ib + 1] += gy;
      g[ia] -= gx;
      g[ia + 1] -= gy;
    }
    energy.Add(0.5 * block_energy);
  }
  return energy;
}

}  // namespace gelnet
