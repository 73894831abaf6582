// `gelnet synthetic`: the synthetic surfaces of paper Fig. 8(a). Self-affine
// profiles by Voss's successive random additions, joined by straight segments
// of unit length, analysed as they are and after inserting a finite density of
// vertical discontinuities.
#ifndef GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_
#define GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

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

// `gelnet synthetic-image`: test images with a known exponent for the
// measured-data side (FractionalBrownianSurface, optionally with
// InsertSteps), written in any of the image formats gelnet analyze reads.
struct SyntheticImageOptions {
  // Pixels along a row and rows: powers of two >= 16 and >= 2.
  int nx = 256;
  int ny = 256;
  // Requires 0 < H < 1.
  double hurst = 0.5;
  // Terrace edges added (InsertSteps) and the standard deviation of their
  // rise, in units of the surface's standard deviation. Require >= 0.
  int steps = 0;
  double step_height = 1.0;
  // The pixel size written to .gwy and text files (dx = dy). Requires > 0.
  double pixel_size = 1.0;
  uint64_t seed = 1;

  // Within the bounds above; otherwise false with a message naming the flag.
  bool IsValid(std::string* error) const;
};

// Writes the same image to every path of `outputs` (format by extension:
// .gwy, .npy, .txt/.asc/.dat), and, if `expected_csv` is not empty, the
// generator's exact expected effective exponent along rows (steps == 0
// only): columns lag,L,H with L = sqrt(2) lag dx the midpoint of the lags
// lag and 2 lag (powers of two up to nx / 4), H = log(G(2 lag) / G(lag)) /
// (2 log 2) from FractionalBrownianStructureFunction, the same for every q.
// Throws std::invalid_argument for invalid options or an unknown extension.
void WriteSyntheticImages(const SyntheticImageOptions& options,
                          const std::vector<std::string>& outputs,
                          const std::string& expected_csv);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_SYNTHETIC_STUDY_H_
