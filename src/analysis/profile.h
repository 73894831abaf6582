// A height profile: the common input of the surface-scaling analysis, whether
// it comes from a relaxed network (ExtractSurface) or from a user's file (an
// AFM line scan, say).
#ifndef GELNET_ANALYSIS_PROFILE_H_
#define GELNET_ANALYSIS_PROFILE_H_

#include <vector>

namespace gelnet {

// h[m] = h(x_m) at x_m = m dx, m = 0 .. M-1, periodic with period M dx.
struct HeightProfile {
  double dx = 1.0;
  std::vector<double> h;

  int size() const { return static_cast<int>(h.size()); }
  double period() const { return dx * static_cast<double>(h.size()); }
};

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_PROFILE_H_
