#include "relax/minimizers/registry.h"

#include "relax/minimizers/fire.h"
#include "relax/minimizers/gradient.h"
#include "relax/minimizers/gradient_flow.h"
#include "relax/minimizers/lbfgs.h"
#include "relax/minimizers/newton.h"
#include "relax/minimizers/newton_trust_region.h"
#include "relax/minimizers/paper_lbfgs.h"
#include "relax/minimizers/preconditioned_lbfgs.h"
#include "relax/minimizers/trust_region.h"

namespace gelnet {

const std::vector<MinimizerEntry>& MinimizerTable() {
  // clang-format off
  static const auto* const kTable = new std::vector<MinimizerEntry>{
    {MinimizerType::kLbfgs, "lbfgs", RelaxWithCeresProblem,
     "Ceres Problem, one residual per spring, line-search L-BFGS (the reference)"},
    {MinimizerType::kFusedLbfgs, "fused_lbfgs", RelaxWithGradientProblem,
     "Ceres L-BFGS on one fused, threaded energy-and-gradient pass"},
    {MinimizerType::kSteepestDescent, "steepest_descent", RelaxWithGradientProblem,
     "Ceres steepest descent on the fused energy"},
    {MinimizerType::kNonlinearCg, "nonlinear_cg", RelaxWithGradientProblem,
     "Ceres nonlinear conjugate gradients on the fused energy"},
    {MinimizerType::kTrustRegion, "trust_region", RelaxWithTrustRegion,
     "Ceres trust region, sparse normal Cholesky by SuiteSparse CHOLMOD"},
    {MinimizerType::kFire, "fire", RelaxWithFire,
     "FIRE 2.0 damped dynamics on the fused energy"},
    {MinimizerType::kPreconditionedLbfgs, "preconditioned_lbfgs", RelaxWithPreconditionedLbfgs,
     "Ceres L-BFGS preconditioned by a Cholesky factor of the spring Hessian (the default)"},
    {MinimizerType::kNewton, "newton", RelaxWithNewton,
     "Newton steps on the shifted full Hessian with a backtracking line search"},
    {MinimizerType::kPaperLbfgs, "paper_lbfgs", RelaxWithPaperLbfgs,
     "the paper's protocol: Liu-Nocedal L-BFGS (m 5, More-Thuente line search), at most 3e4 evaluations"},
    {MinimizerType::kGradientFlow, "gradient_flow", RelaxWithGradientFlow,
     "backward Euler on the overdamped dynamics dx/dt = -dE/dx with adaptive steps, each a preconditioned proximal subproblem"},
    {MinimizerType::kNewtonTrustRegion, "newton_trust_region", RelaxWithNewtonTrustRegion,
     "trust-region Newton with the exact spring Hessian: Steihaug-Toint CG preconditioned by the clipped-Hessian Cholesky factor"},
  };
  // clang-format on
  return *kTable;
}

const MinimizerEntry* FindMinimizer(MinimizerType type) {
  for (const MinimizerEntry& entry : MinimizerTable()) {
    if (entry.type == type) return &entry;
  }
  return nullptr;
}

}  // namespace gelnet
