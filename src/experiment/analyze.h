// `gelnet analyze`: the analysis without relaxation, for a user's height
// profile or for the stored networks of an earlier run.
#ifndef GELNET_EXPERIMENT_ANALYZE_H_
#define GELNET_EXPERIMENT_ANALYZE_H_

#include <ostream>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/profile.h"

namespace gelnet {

// Bad input to `gelnet analyze` (CLI exit status 2): names the file, the
// line where there is one, and what is wrong.
class AnalyzeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a CSV with header columns `x` and `h` (others ignored), equally
// spaced x (to 1e-6 of the spacing), at least 16 points, no NaN or inf; the
// profile is taken as periodic with period M dx. Throws AnalyzeInputError.
HeightProfile ReadProfileCsv(const std::string& path);

// Analyses the profile in `path` and writes surface.csv, width.csv,
// correlation.csv, hurst.csv, hurst_table.csv, saturation.csv and
// crossover.csv into out_dir (vacancy_concentration is NaN there).
ProfileAnalysis AnalyzeProfileFile(const std::string& path,
                                   const std::string& out_dir,
                                   const ScalingOptions& options);

// Re-analyses every OUT/cC/rRRR/network.h5 of the run in run_dir (its
// config.yaml gives the concentrations and analysis options; `overrides` are
// "analysis.key=value" strings applied on top) and writes the analysis files,
// ensembles and top-level tables into out_dir (run_dir itself if empty),
// and out_dir/analyze.yaml (AnalyzeRecordYaml). When out_dir is another
// directory it also gets config.yaml (the run's, with the overrides applied:
// the settings its tables were computed with) and a copy of runs.csv.
// Returns the number of networks analysed.
// The record of a re-analysis: source run directory, the overrides, the
// numbers of networks analysed and of tasks without a network.h5, and the
// gelnet version and commit.
std::string AnalyzeRecordYaml(const std::string& run_dir,
                              const std::vector<std::string>& overrides,
                              int networks_analysed, int networks_missing);

int AnalyzeRunDirectory(const std::string& run_dir, std::string out_dir,
                        const std::vector<std::string>& overrides,
                        std::ostream* log);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_ANALYZE_H_
