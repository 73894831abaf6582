// `gelnet collect`: the shared files of an output directory (runs.csv, the
// ensembles and the top-level tables), built from the tasks found complete
// on disk, so that any number of processes may have run the tasks.
#ifndef GELNET_EXPERIMENT_COLLECT_H_
#define GELNET_EXPERIMENT_COLLECT_H_

#include <functional>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/tasks.h"
#include "io/analysis_files.h"

namespace gelnet {

enum class CollectScope {
  // OUT/runs.csv only: cheap, after every task.
  kRunsTable,
  // runs.csv, OUT/cC/ensemble/ and hurst_table.csv, saturation.csv,
  // crossover.csv.
  kEverything,
};

struct CollectReport {
  int tasks = 0;
  int complete = 0;
  // Tasks without a summary.yaml, in index order, and those of them that
  // another process is running now.
  std::vector<ExperimentTask> missing;
  std::vector<ExperimentTask> running;
  // Messages for damaged summary.yaml files (counted as missing: a run
  // redoes those tasks).
  std::vector<std::string> corrupt;

  bool IsComplete() const { return missing.empty(); }
};

// The lock that serialises writers of the shared files of out_dir.
std::string SharedFilesLockPath(const std::string& out_dir);

// The sampling of every network surface of `config`: lx samples_per_unit
// points 1 / samples_per_unit apart (analysis/surface.h); in 3D that of a
// row of h(x, y), lx samples_per_unit_3d points 1 / samples_per_unit_3d
// apart.
SurfaceGrid NetworkSurfaceGrid(const ExperimentConfig& config);

// 3D: the sampling of a column of h(x, y), floor(ly sqrt(3)/2
// samples_per_unit_3d) points 1 / samples_per_unit_3d apart
// (SurfaceFromTriangles).
SurfaceGrid NetworkSurfaceGridY(const ExperimentConfig& config);

// Writes, under the lock of SharedFilesLockPath and each file atomically:
// OUT/runs.csv (one row per complete task, in index order) and, for
// kEverything with config.analysis.enabled, OUT/cC/ensemble/ of every
// concentration with at least one complete task and the top-level tables
// over those concentrations (their `realizations` column counts the tasks
// used). In 3D (network.dimension 3) each task's x analysis
// (TASK/width.csv, correlation.csv: the mean over its rows) is one
// realisation of OUT/cC/ensemble/ and the top-level tables, and its y
// analysis (TASK/y/) one of OUT/y/cC/ensemble/ and OUT/y/'s tables. Throws
// std::runtime_error naming a file that cannot be read.
CollectReport CollectExperiment(const ExperimentConfig& config,
                                const std::string& out_dir, CollectScope scope);

// For every concentration with tasks in complete_by_concentration (task
// indices, one list per concentration of config): the ensemble
// (AnalyzeEnsemble) of read(task) over its tasks, written to
// OUT/cC/ensemble/. Returns the rows of the top-level tables.
std::vector<ConcentrationSummary> WriteEnsembles(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::vector<std::vector<int>>& complete_by_concentration,
    const std::function<NetworkAnalysis(int task)>& read);

// 3D: the ensembles of the surface h(x, y) of the tasks in
// complete_by_concentration, from their files under out_dir: along x
// (TASK/width.csv, correlation.csv, surface.csv) to OUT/cC/ensemble/ and
// OUT/'s top-level tables, along y (TASK/y/) to OUT/y/cC/ensemble/ and
// OUT/y/'s tables.
void WriteSurfaceImageEnsembles(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::vector<ExperimentTask>& tasks,
    const std::vector<std::vector<int>>& complete_by_concentration);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_COLLECT_H_
