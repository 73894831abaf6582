// `gelnet compare`: every minimiser on the same networks, side by side.
#ifndef GELNET_EXPERIMENT_COMPARE_H_
#define GELNET_EXPERIMENT_COMPARE_H_

#include <ostream>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "relax/relaxer.h"

namespace gelnet {

// One row of the comparison: a minimiser at one concentration, averaged over
// the realisations (which are the same networks for every minimiser).
struct ComparisonRow {
  MinimizerType minimizer = MinimizerType::kLbfgs;
  double vacancy_concentration = 0.0;
  int realizations = 0;
  int converged = 0;
  double iterations = 0.0;    // mean
  double evaluations = 0.0;   // mean
  double wall_seconds = 0.0;  // mean
  double ms_per_iteration = 0.0;
  double energy_per_spring = 0.0;        // mean
  double energy_per_spring_error = 0.0;  // standard error
  double max_force = 0.0;                // largest over realisations
  double width_saturation = 0.0;         // ensemble w_sat
  std::vector<double> hurst;  // ensemble H_q at L = 2^-3.5, per analysis q
};

// Runs `config` once per minimiser into OUT/<minimizer>/ (resumable like
// gelnet run), then writes OUT/comparison.csv and returns the rows (in the
// order minimisers x concentrations). Needs config.analysis.enabled for the
// structural columns (they are NaN otherwise).
std::vector<ComparisonRow> RunComparison(
    const ExperimentConfig& config,
    const std::vector<MinimizerType>& minimizers, const std::string& out_dir,
    bool overwrite, std::ostream* log);

// The rows as the table printed by gelnet compare.
std::string ComparisonTable(const std::vector<ComparisonRow>& rows,
                            const std::vector<double>& q);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_COMPARE_H_
