// The paper's minimiser: the L-BFGS code of Liu and Nocedal on the fused
// energy and gradient.
#ifndef GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_H_
#define GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_H_

#include <vector>

#include "network/network.h"
#include "relax/convergence.h"
#include "relax/relaxer.h"

namespace gelnet {

// Liu and Nocedal's LBFGS (Math. Program. 45, 503 (1989)): m correction
// pairs (RelaxOptions::paper.memory), initial inverse Hessian s'y / y'y of
// the newest pair, More-Thuente line search with their constants, first
// step 1 / |g| and unit steps after; ends at paper.max_evaluations
// energy-and-gradient evaluations at the latest. Fills the minimiser fields
// of *summary.
void RelaxWithPaperLbfgs(const Network& network, const RelaxOptions& options,
                         ConvergenceMonitor* monitor, std::vector<double>* u,
                         RelaxSummary* summary);

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_PAPER_LBFGS_H_
