// `gelnet synthetic`: the synthetic surfaces of paper Fig. 8(a). Self-affine
// profiles by Voss's successive random additions, joined by straight segments
// of unit length, analysed as they are and after inserting a finite density of
// vertical discontinuities.
#ifndef GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_
#define GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "analysis/scaling.h"

namespace gelnet {

struct SyntheticStudyOptions {
  // Hurst exponent of the Voss profiles. Requires 0 < H < 1.
  double hurst = 0.75;
  // 2^levels unit segments per profile (the period). Requires 4..24.
  int levels = 12;
  // Samples per unit segment. Requires what SurfaceOptions::samples_per_unit
  // requires (a multiple of 16, >= 16).
  int samples_per_unit = 64;
  // Vertical discontinuities per unit length, and the standard deviation of
  // the levels they separate. Require >= 0 and > 0.
  double jump_density = 0.1;
  double jump_size = 1.0;
  // Profiles averaged. Requires >= 1.
  int realizations = 10;
  uint64_t seed = 1;
  ScalingOptions scaling;

  bool IsValid(std::string* error) const;
};

// Writes OUT/self_affine/ and OUT/with_jumps/, each with the ensemble
// width.csv, correlation.csv and hurst.csv, and r000/ with the first
// realisation's surface.csv and its own analysis, and OUT/synthetic.yaml
// (SyntheticStudyYaml). Throws std::invalid_argument for invalid options.
// The record of a study: its options under the names of the `gelnet
// synthetic` flags (hurst, levels, samples-per-unit, jump-density, jump-size,
// realizations, seed, q), the number of jumps inserted over all
// realisations, and the gelnet version and commit.
std::string SyntheticStudyYaml(const SyntheticStudyOptions& options,
                               int jumps_inserted);

void RunSyntheticStudy(const SyntheticStudyOptions& options,
                       const std::string& out_dir, std::ostream* log);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_
