// Measured height images (AFM scans): the usual corrections, then the same
// scaling analysis as for a model surface, row by row along the fast scan
// axis, with correlations that use only the pairs inside the scan.
#ifndef GELNET_ANALYSIS_IMAGE_H_
#define GELNET_ANALYSIS_IMAGE_H_

#include <string>
#include <vector>

#include "analysis/profile.h"
#include "util/option_table.h"

namespace gelnet {

// The YAML keys analysis.image.*.
struct ImageOptions {
  // A least-squares plane over the whole image is subtracted first.
  bool subtract_plane = false;
  // Then a least-squares polynomial of this order is subtracted from every
  // row (0: the row's mean, 1: a line, ...); -1 leaves the rows as they are.
  // Requires -1 <= order <= 9.
  int row_level_order = 1;

  bool IsValid(std::string* error) const;
};

const std::vector<OptionDescriptor<ImageOptions>>& ImageOptionTable();

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_IMAGE_H_
