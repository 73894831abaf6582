// newton_trust_region: trust-region Newton with the exact spring Hessian and
// Steihaug-Toint truncated conjugate gradients (internal to the relax layer).
//
// Where a spring at its rest length holds a node only transversally the
// energy is quartic in the node's displacement: the clipped Hessian (and
// Gauss-Newton) give that direction no curvature, a shifted one a constant
// curvature, and both turn the step there into a gradient step, which
// converges sublinearly. The exact Hessian has the term k (1 - l0/l) that
// carries that curvature, so a Newton step shrinks a quartic displacement by
// a fixed factor (2/3). It is indefinite wherever springs are compressed;
// the trust region handles that by following negative curvature to the
// boundary instead of shifting the whole matrix until it factorises (newton).
#ifndef GELNET_RELAX_MINIMIZERS_NEWTON_TRUST_REGION_H_
#define GELNET_RELAX_MINIMIZERS_NEWTON_TRUST_REGION_H_

#include <vector>

#include "network/network.h"
#include "relax/convergence.h"
#include "relax/relaxer.h"

namespace gelnet {

// Each iteration at x, with g = grad E(x), H the exact Hessian (relax/
// kernels/spring_hessian.h, kFull) and P the clipped-Hessian preconditioner
// of preconditioned_lbfgs (relax/linalg/preconditioner.h: the network's
// floor and shift, re-factorised every NewtonTrustRegionOptions::
// refactorize_every accepted steps):
//   p  = argmin g'p + p'H p / 2  over ||p||_P <= radius, approximately, by
//        SolveTrustRegionSubproblem (relax/linalg/steihaug_cg.h), then
//        scaled down so that no coordinate moves more than
//        NewtonOptions::max_step;
//   rho = (E(x) - E(x + p)) / -m(p), the actual over the predicted decrease
//        (where -m(p) < 1e-12 |E| the energy difference is below its
//        rounding, and the decrease is taken as -(g + g(x + p))'p / 2,
//        exact for a quadratic, and the step must also lower the max force);
//   accept x + p if rho > accept_ratio; radius = ||p||_P / 4 if rho < 1/4,
//        2 radius if rho > 3/4 and the step reached the boundary.
// Iterations are the accepted steps (each one observed by the monitor); a
// run that rejects 40 steps in a row has met the rounding of E and ends as
// stalled.
void RelaxWithNewtonTrustRegion(const Network& network,
                                const RelaxOptions& options,
                                ConvergenceMonitor* monitor,
                                std::vector<double>* u, RelaxSummary* summary);

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_NEWTON_TRUST_REGION_H_
