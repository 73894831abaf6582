// A height profile: the common input of the surface-scaling analysis, whether
// it comes from a relaxed network (ExtractSurface) or from a user's file (an
// AFM line scan, say).
#ifndef GELNET_ANALYSIS_PROFILE_H_
#define GELNET_ANALYSIS_PROFILE_H_

#include <cstddef>
#include <vector>

namespace gelnet {

// h[m] = h(x_m) at x_m = m dx, m = 0 .. M-1, periodic with period M dx.
struct HeightProfile {
  double dx = 1.0;
  std::vector<double> h;

  int size() const { return static_cast<int>(h.size()); }
  double period() const { return dx * static_cast<double>(h.size()); }
};

// A height image: z[iy * nx + ix] at x = ix dx (the fast scan axis, along a
// row) and y = iy dy. Not periodic.
struct HeightImage {
  int nx = 0;
  int ny = 0;
  double dx = 1.0;
  double dy = 1.0;
  std::vector<double> z;

  double at(int ix, int iy) const { return z[static_cast<size_t>(iy) * nx + ix]; }
  double& at(int ix, int iy) { return z[static_cast<size_t>(iy) * nx + ix]; }
};

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_PROFILE_H_
