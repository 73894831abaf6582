// Placeholder while being written.
#include "relax/trust_region_relaxer.h"

#include <stdexcept>

namespace gelnet {
void RelaxWithTrustRegion(const Network&, const RelaxOptions&,
                          ConvergenceMonitor*, std::vector<double>*,
                          RelaxSummary*) {
  throw std::logic_error("not implemented yet");
}
}  // namespace gelnet
