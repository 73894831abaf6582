// Runs every (vacancy concentration, realisation) task of an experiment and
// writes its results (docs/model.md, "Lattice", "Springs", "Vacancies and
// cluster removal", "Relaxation"; the files are listed in docs/outputs.md).
#ifndef GELNET_EXPERIMENT_RUNNER_H_
#define GELNET_EXPERIMENT_RUNNER_H_

#include <ostream>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/tasks.h"
#include "io/summary_file.h"
#include "network/network.h"

namespace gelnet {

struct RunOptions {
  // Output directory; created if missing.
  std::string out_dir;
  // Recompute tasks that already have a summary.yaml instead of skipping them.
  bool overwrite = false;
  // Where progress goes; nullptr for silence.
  std::ostream* log = nullptr;
  // The task indices to run (ExperimentTasks; ParseTaskSelection); empty for
  // all of them.
  std::vector<int> tasks;
  // Sees every iteration of every relaxation (Relax()'s IterationObserver)
  // and may stop it: the task is then left unfinished, without its
  // summary.yaml (a later run redoes it, from its checkpoint if
  // relax.checkpoint_seconds wrote one), and RunExperiment throws
  // RunInterrupted. None by default (the CLI sets none).
  IterationObserver observer;
};

// A run stopped by RunOptions::observer: the tasks before the current one
// are complete, the current one is not.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run refused before anything was written (e.g. OUT holds another
// experiment). The CLI maps it to exit status 2, like a ConfigError.
class RunSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunReport {
  // Tasks selected, of them done earlier (skipped), being run by another
  // process (busy, skipped), and converged (this run's or earlier).
  int tasks = 0;
  int skipped = 0;
  int busy = 0;
  int converged = 0;
  std::vector<RealizationResult> results;
};

// Relaxed x, y of every node (2 per node; 3D: x, y, z, 3 per node):
// reference plus displacement u.
std::vector<double> RelaxedPositions(const Network& network,
                                     const std::vector<double>& u);

// Checks that the concentrations have distinct directories and that OUT
// holds no other experiment (OUT/config.yaml, compared with the display
// settings and relax.checkpoint_seconds aside, unless overwrite), then
// creates OUT and writes OUT/config.yaml, under OUT's lock. Throws
// RunSetupError, before writing anything, if a check fails.
void PrepareRunDirectory(const ExperimentConfig& config,
                         const std::string& out_dir, bool overwrite);

// Writes OUT/config.yaml (the resolved configuration), then for each
// selected task OUT/cC/rRRR/network.h5 (if config.output.network), the
// analysis CSVs (if config.analysis.enabled) and summary.yaml, and after each
// task OUT/runs.csv (CollectExperiment, kRunsTable); a full run (no
// options.tasks) also writes, after each concentration, OUT/cC/ensemble/ and
// the top-level tables (kEverything), while a run of selected tasks leaves
// those to `gelnet collect`. A 3D network (network.dimension 3) writes, in
// place of the 2D analysis, surface.npy and surface.gwy (h(x, y),
// ExtractSurface3d) and, with analysis enabled, its image analysis along x
// in the task directory and along y in its y/ (WriteSurfaceImageAnalysis;
// docs/outputs.md, "3D runs"). A task whose summary.yaml exists is skipped
// (resume) unless options.overwrite; a task whose lock another process holds
// is skipped as busy. Processes may run tasks of one OUT at once: each task
// writes only its own directory under its lock, and the shared files are
// written under OUT's lock. Throws RunSetupError if OUT/config.yaml exists and
// describes a different experiment, or a selected task does not exist.
RunReport RunExperiment(const ExperimentConfig& config,
                        const RunOptions& options);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_RUNNER_H_
