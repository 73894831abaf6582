// The residual-per-spring ceres::Problem of the reference path (internal to
// the relax layer), shared by the line-search and trust-region minimisers.
#ifndef GELNET_RELAX_MINIMIZERS_SPRING_PROBLEM_H_
#define GELNET_RELAX_MINIMIZERS_SPRING_PROBLEM_H_

#include <atomic>
#include <memory>
#include <vector>

#include "ceres/iteration_callback.h"
#include "ceres/loss_function.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "network/network.h"
#include "relax/kernels/spring_cost.h"
#include "relax/minimizers/ceres_common.h"

namespace gelnet {

// The loss of residual block i, rho(s) = s - s_ref with s = r_i^2, so that
// Ceres' cost (1/2) rho = (1/2)(r_i^2 - r_i,ref^2) is the spring energy
// relative to a reference configuration. rho' = 1 and rho'' = 0: gradients,
// Jacobians and the Gauss-Newton model are exactly those of the plain
// residual.
class ReferencedEnergyLoss final : public ceres::LossFunction {
 public:
  void set_reference(double squared_residual) { reference_ = squared_residual; }
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = s - reference_;
    rho[1] = 1.0;
    rho[2] = 0.0;
  }

 private:
  double reference_ = 0.0;
};

// One parameter block (2 doubles of *u) per free node and one residual block
// per spring with at least one free end: SpringCost between two free nodes,
// FixedEndSpringCost otherwise; springs with two fixed ends are a constant.
// With gravity (network.gravity > 0) also one WeightCost per free node, its
// floor the network's height M = max(1, (ly - 1) sqrt(3)/2) below the node's
// displacement at the last ResetReference() (spring_cost.h). Cost and loss
// objects live in contiguous arrays owned here. *u must outlive the problem
// and keep its size.
class SpringProblem {
 public:
  SpringProblem(const Network& network, std::vector<double>* u);
  SpringProblem(const SpringProblem&) = delete;
  SpringProblem& operator=(const SpringProblem&) = delete;

  ceres::Problem* problem() { return problem_.get(); }

  // Re-references every residual at the current *u (and hangs the weight
  // residuals' floors from it) and returns E_ref = (1/2) sum over the
  // springs' r_i,ref^2 + the fixed springs' energy + the exact weight
  // GravityEnergy(*u) (compensated), so that E = Ceres cost + E_ref.
  double ResetReference();

  // The height M by which a node may sink below its reference point within
  // one segment (WeightCost's margin).
  static double WeightMargin(const Network& network);

  // With gravity a segment that is still descending can end at the weight
  // floors: its line search finds only points below them and fails, and
  // Ceres then restores the parameters to the segment's start (the solution
  // of a FAILURE is not "usable"), which would lose the segment.
  // AttachTo() makes Ceres update *u at every iteration and keeps a copy of
  // the last iterate; FinishSegment(), after ceres::Solve, puts that iterate
  // back into *u if Ceres discarded the segment and records in
  // result->weight_floor_reached whether a floor was reached, so that
  // RunSegments continues from there with the floors hung lower. Without
  // gravity both do nothing.
  void AttachTo(ceres::Solver::Options* solver_options);
  void FinishSegment(SegmentResult* result);

 private:
  struct Block {
    const ceres::CostFunction* cost;
    const double* parameters[2];
  };
  // Adds a residual block per spring with a free end, in spring order, for
  // a network of kDimension (2 or 3) coordinates per node: the costs are
  // taken in order from `spring_costs` (two free ends) and
  // `fixed_end_costs` (one).
  template <int kDimension>
  void AddSpringBlocks(BasicSpringCost<kDimension>* spring_costs,
                       BasicFixedEndSpringCost<kDimension>* fixed_end_costs,
                       double* displacement);
  const Network& network_;
  std::unique_ptr<SpringCost[]> spring_costs_;
  std::unique_ptr<FixedEndSpringCost[]> fixed_end_costs_;
  // The same in 3D (network.dimension 3; the 2D arrays are then empty).
  std::unique_ptr<SpringCost3d[]> spring_costs_3d_;
  std::unique_ptr<FixedEndSpringCost3d[]> fixed_end_costs_3d_;
  // One per free node with gravity, in node order: blocks_[num_spring_blocks_
  // + i] is weight_costs_[i] of free node weight_nodes_[i].
  std::unique_ptr<WeightCost[]> weight_costs_;
  std::vector<int64_t> weight_nodes_;
  std::unique_ptr<ReferencedEnergyLoss[]> references_;
  std::vector<Block> blocks_;
  size_t num_spring_blocks_ = 0;
  std::vector<double>* u_;
  // Raised by a weight residual asked for a point below its floor.
  std::atomic<bool> weight_floor_reached_{false};
  // Copies *u at every iteration (AttachTo).
  class IterateKeeper final : public ceres::IterationCallback {
   public:
    explicit IterateKeeper(const std::vector<double>* u) : u_(u) {}
    ceres::CallbackReturnType operator()(
        const ceres::IterationSummary&) override {
      iterate_ = *u_;
      return ceres::SOLVER_CONTINUE;
    }
    std::vector<double>& iterate() { return iterate_; }

   private:
    const std::vector<double>* u_;
    std::vector<double> iterate_;
  };
  std::unique_ptr<IterateKeeper> keeper_;
  double fixed_energy_ = 0.0;
  // Declared last: destroyed first, before the objects it points to.
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_SPRING_PROBLEM_H_
