// Placeholder while being written.
#include "relax/fire_relaxer.h"

#include <stdexcept>

namespace gelnet {
void RelaxWithFire(const Network&, const RelaxOptions&, ConvergenceMonitor*,
                   std::vector<double>*, RelaxSummary*) {
  throw std::logic_error("not implemented yet");
}
}  // namespace gelnet
