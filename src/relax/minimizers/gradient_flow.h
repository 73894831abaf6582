// gradient_flow: the overdamped dynamics of the network integrated by
// backward Euler with adaptive steps (internal to the relax layer).
//
// Every free coordinate moves against its force with unit friction,
//   dx/dt = -grad E(x),
// the continuous limit of plain gradient descent and of the first steps of
// plain L-BFGS from the lattice start, which share its metric (one friction
// per coordinate). Where the energy has flat valleys (the floppy parts of a
// network with vacancies) the end point of a relaxation depends on the path,
// and this one is defined by the dynamics, not by the minimiser. Each step
//   x_{n+1} = argmin_x  E(x) + |x - x_n|^2 / (2 h_n)
// is a strongly convex subproblem near x_n, solved by Ceres' L-BFGS in the
// coordinates of the Cholesky factor of P = H_clipped(x_n) + I / h_n (the
// floor of PreconditionerOptions on every spring). P only speeds the solve:
// the step's end point is fixed by the subproblem, whatever P is. Backward
// Euler is stable for any h, so h follows the slow motion: the local error
//   LTE_n = h_n^2 / (h_n + h_{n-1}) max_i |v_n,i - v_{n-1},i|,
//   v_n = (x_n - x_{n-1}) / h_n,  v_0 = -grad E(x_0),
// is kept near GradientFlowOptions::error_tolerance, so h grows by orders of
// magnitude while the network drifts along a valley or settles into a
// minimum, and shrinks where the path turns.
#ifndef GELNET_RELAX_MINIMIZERS_GRADIENT_FLOW_H_
#define GELNET_RELAX_MINIMIZERS_GRADIENT_FLOW_H_

#include <vector>

#include "network/network.h"
#include "relax/convergence.h"
#include "relax/relaxer.h"

namespace gelnet {

void RelaxWithGradientFlow(const Network& network, const RelaxOptions& options,
                           ConvergenceMonitor* monitor, std::vector<double>* u,
                           RelaxSummary* summary);

}  // namespace gelnet

#endif  // GELNET_RELAX_MINIMIZERS_GRADIENT_FLOW_H_
