#include "relax/minimizers/spring_problem.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "relax/kernels/energy.h"

namespace gelnet {
namespace {

// The reference bond vector D of `direction`, kDimension (2 or 3)
// components.
template <int kDimension>
void ReferenceBond(BondDirection direction, double* d) {
  if constexpr (kDimension == 2) {
    ReferenceBondVector(direction, &d[0], &d[1]);
  } else {
    ReferenceBondVector(direction, &d[0], &d[1], &d[2]);
  }
}

// cost->Set(sign D_x, sign D_y[, sign D_z], l0, k).
template <typename Cost, size_t... c>
void SetSpringCost(Cost* cost, double sign, const double* d, double rest_length,
                   double stiffness, std::index_sequence<c...>) {
  cost->Set(sign * d[c]..., rest_length, stiffness);
}

}  // namespace

double SpringProblem::WeightMargin(const Network& network) {
  return std::max(1.0, (network.ly - 1) * kRowHeight);
}

SpringProblem::SpringProblem(const Network& network, std::vector<double>* u)
    : network_(network), u_(u) {
  int64_t num_two_free = 0;
  int64_t num_one_free = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int free_ends = (network.node_fixed[network.spring_a[s]] ? 0 : 1) +
                          (network.node_fixed[network.spring_b[s]] ? 0 : 1);
    num_two_free += free_ends == 2;
    num_one_free += free_ends == 1;
  }
  if (network.gravity != 0.0) {
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (!network.node_fixed[n]) weight_nodes_.push_back(n);
    }
  }
  const int64_t num_weights = static_cast<int64_t>(weight_nodes_.size());
  const bool three_d = network.dimension == 3;
  const int64_t dimension = three_d ? 3 : 2;
  spring_costs_ = std::make_unique<SpringCost[]>(three_d ? 0 : num_two_free);
  fixed_end_costs_ =
      std::make_unique<FixedEndSpringCost[]>(three_d ? 0 : num_one_free);
  spring_costs_3d_ =
      std::make_unique<SpringCost3d[]>(three_d ? num_two_free : 0);
  fixed_end_costs_3d_ =
      std::make_unique<FixedEndSpringCost3d[]>(three_d ? num_one_free : 0);
  weight_costs_ = std::make_unique<WeightCost[]>(num_weights);
  references_ = std::make_unique<ReferencedEnergyLoss[]>(
      num_two_free + num_one_free + num_weights);
  blocks_.reserve(num_two_free + num_one_free + num_weights);
  fixed_energy_ = FixedSpringEnergy(network);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.disable_all_safety_checks = true;
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  double* displacement = u->data();
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) {
      problem_->AddParameterBlock(displacement + dimension * n,
                                  static_cast<int>(dimension));
    }
  }
  if (three_d) {
    AddSpringBlocks<3>(spring_costs_3d_.get(), fixed_end_costs_3d_.get(),
                       displacement);
  } else {
    AddSpringBlocks<2>(spring_costs_.get(), fixed_end_costs_.get(),
                       displacement);
  }
  num_spring_blocks_ = blocks_.size();
  const double margin = WeightMargin(network);
  for (int64_t i = 0; i < num_weights; ++i) {
    double* node = displacement + 2 * weight_nodes_[i];
    WeightCost* cost = &weight_costs_[i];
    cost->Set(network.gravity, margin, &weight_floor_reached_);
    problem_->AddResidualBlock(cost, &references_[blocks_.size()], node);
    blocks_.push_back({cost, {node, nullptr}});
  }
}

void SpringProblem::AttachTo(ceres::Solver::Options* solver_options) {
  if (weight_nodes_.empty()) return;
  keeper_ = std::make_unique<IterateKeeper>(u_);
  solver_options->update_state_every_iteration = true;
  solver_options->callbacks.push_back(keeper_.get());
}

void SpringProblem::FinishSegment(SegmentResult* result) {
  if (weight_nodes_.empty()) return;
  const bool usable = result->termination_type == ceres::CONVERGENCE ||
                      result->termination_type == ceres::NO_CONVERGENCE ||
                      result->termination_type == ceres::USER_SUCCESS;
  // Copied, not swapped: the parameter blocks point into *u's storage.
  if (!usable && keeper_->iterate().size() == u_->size()) {
    std::copy(keeper_->iterate().begin(), keeper_->iterate().end(),
              u_->begin());
  }
  keeper_->iterate().clear();
  result->weight_floor_reached = weight_floor_reached_.exchange(false);
}

template <int kDimension>
void SpringProblem::AddSpringBlocks(
    BasicSpringCost<kDimension>* spring_costs,
    BasicFixedEndSpringCost<kDimension>* fixed_end_costs,
    double* displacement) {
  const Network& network = network_;
  int64_t next_spring_cost = 0;
  int64_t next_fixed_end_cost = 0;
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    const bool a_free = !network.node_fixed[a];
    const bool b_free = !network.node_fixed[b];
    double d[kDimension];
    ReferenceBond<kDimension>(network.spring_direction[s], d);
    ReferencedEnergyLoss* loss = &references_[blocks_.size()];
    if (a_free && b_free) {
      BasicSpringCost<kDimension>* cost = &spring_costs[next_spring_cost++];
      SetSpringCost(cost, 1.0, d, network.rest_length[s], network.stiffness[s],
                    std::make_index_sequence<kDimension>());
      problem_->AddResidualBlock(cost, loss, displacement + kDimension * a,
                                 displacement + kDimension * b);
      blocks_.push_back(
          {cost,
           {displacement + kDimension * a, displacement + kDimension * b}});
    } else if (a_free || b_free) {
      // Orient the reference vector from the fixed end to the free one.
      const double sign = b_free ? 1.0 : -1.0;
      double* free_end = displacement + kDimension * (b_free ? b : a);
      BasicFixedEndSpringCost<kDimension>* cost =
          &fixed_end_costs[next_fixed_end_cost++];
      SetSpringCost(cost, sign, d, network.rest_length[s], network.stiffness[s],
                    std::make_index_sequence<kDimension>());
      problem_->AddResidualBlock(cost, loss, free_end);
      blocks_.push_back({cost, {free_end, nullptr}});
    }
  }
}

double SpringProblem::ResetReference() {
  CompensatedSum reference_energy;
  reference_energy.Add(fixed_energy_);
  for (size_t i = 0; i < num_spring_blocks_; ++i) {
    double residual;
    blocks_[i].cost->Evaluate(blocks_[i].parameters, &residual, nullptr);
    references_[i].set_reference(residual * residual);
    reference_energy.Add(0.5 * residual * residual);
  }
  if (weight_nodes_.empty()) return reference_energy.Result();
  // The weight residuals: floors hung M below the current heights (r^2 = 2 g
  // M here), their constant removed by the loss; the energy is the exact
  // weight, not (1/2) r^2.
  for (size_t w = 0; w < weight_nodes_.size(); ++w) {
    const size_t i = num_spring_blocks_ + w;
    weight_costs_[w].set_reference((*u_)[2 * weight_nodes_[w] + 1]);
    double residual;
    blocks_[i].cost->Evaluate(blocks_[i].parameters, &residual, nullptr);
    references_[i].set_reference(residual * residual);
  }
  reference_energy.Add(GravityEnergy(network_, *u_));
  return reference_energy.Result();
}

}  // namespace gelnet
