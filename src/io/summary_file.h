// summary.yaml of one realisation, and OUT/runs.csv, the table of all of them
// (io layer).
#ifndef GELNET_IO_SUMMARY_FILE_H_
#define GELNET_IO_SUMMARY_FILE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "relax/relaxer.h"

namespace gelnet {

// Everything recorded about one (concentration, realisation) task.
struct RealizationResult {
  uint64_t experiment_seed = 0;
  // The realisation's own seed (RealizationSeed), which built the network.
  uint64_t seed = 0;
  double vacancy_concentration = 0.0;
  int realization = 0;
  int lx = 0;
  int ly = 0;
  // network.dimension (2 or 3) and, in 3D, network.lz (1 in 2D).
  int dimension = 2;
  int lz = 1;
  int64_t vacancies = 0;
  int64_t discarded_nodes = 0;
  int64_t nodes = 0;
  int64_t free_nodes = 0;
  int64_t springs = 0;
  // network.gravity, the weight g of every free node (0: none).
  double gravity = 0.0;
  int threads = 0;
  int lbfgs_rank = 0;
  double network_build_seconds = 0.0;
  RelaxSummary relax;
};

// summary.yaml: the fields of RealizationResult flat at the top (relax fields
// unprefixed: minimizer, iterations, evaluations, initial_energy, energy,
// max_force, converged, termination, wall_seconds, ...) and the Ceres time
// split under `timing:`. With gravity also `gravity` (g) and
// `gravity_energy` (the part g sum_free y of `energy`), which a summary
// without them (gravity 0, or written before gravity existed) reads as 0.
// A 3D network adds `dimension: 3` and `lz` after ly; a summary without them
// is 2D (2D summaries are exactly what they were before the 3D model).
std::string SummaryYaml(const RealizationResult& result);

// Reads summary.yaml back (for resumed runs). Throws std::runtime_error naming
// `source` if a field is missing or malformed.
RealizationResult ParseSummaryYaml(const std::string& text,
                                   const std::string& source);

// trace.csv: iteration,seconds,energy,max_force (RelaxSummary::trace).
std::string TraceCsv(const std::vector<TracePoint>& trace);

// One header line and one row per result, comma-separated, for
// numpy.genfromtxt(path, delimiter=",", names=True, dtype=None).
std::string RunsCsv(const std::vector<RealizationResult>& results);

}  // namespace gelnet

#endif  // GELNET_IO_SUMMARY_FILE_H_
