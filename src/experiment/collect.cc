#include "experiment/collect.h"

#include <cmath>
#include <utility>

#include "analysis/analysis.h"
#include "experiment/tip_sweep.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/summary_file.h"

namespace gelnet {

std::string SharedFilesLockPath(const std::string& out_dir) {
  return JoinPath(out_dir, ".lock");
}

SurfaceGrid NetworkSurfaceGrid(const ExperimentConfig& config) {
  const int samples_per_unit = config.network.dimension == 3
                                   ? config.analysis.surface.samples_per_unit_3d
                                   : config.analysis.surface.samples_per_unit;
  SurfaceGrid grid;
  grid.dx = 1.0 / samples_per_unit;
  grid.samples = config.network.lx * samples_per_unit;
  return grid;
}

SurfaceGrid NetworkSurfaceGridY(const ExperimentConfig& config) {
  const int samples_per_unit = config.analysis.surface.samples_per_unit_3d;
  SurfaceGrid grid;
  grid.dx = 1.0 / samples_per_unit;
  grid.samples = static_cast<int>(
      std::floor(config.network.ly * kRowHeight * samples_per_unit));
  return grid;
}

CollectReport CollectExperiment(const ExperimentConfig& config,
                                const std::string& out_dir,
                                CollectScope scope) {
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  CollectReport report;
  report.tasks = static_cast<int>(tasks.size());
  const FileLock lock = FileLock::Acquire(SharedFilesLockPath(out_dir));

  std::vector<RealizationResult> results;
  std::vector<std::vector<int>> complete_by_concentration(
      config.vacancy_concentrations.size());
  for (const ExperimentTask& task : tasks) {
    const std::string summary_path = TaskSummaryPath(out_dir, task);
    if (!PathExists(summary_path)) {
      report.missing.push_back(task);
      if (TaskStateIn(out_dir, task) == TaskState::kRunning) {
        report.running.push_back(task);
      }
      continue;
    }
    try {
      results.push_back(ParseSummaryYaml(ReadFile(summary_path), summary_path));
    } catch (const CorruptFileError& e) {
      report.missing.push_back(task);
      report.corrupt.push_back(e.what());
      continue;
    }
    complete_by_concentration[task.concentration_index].push_back(task.index);
    ++report.complete;
  }
  WriteFileAtomically(JoinPath(out_dir, "runs.csv"), RunsCsv(results));
  if (scope == CollectScope::kRunsTable || !config.analysis.enabled) {
    return report;
  }

  // The surface's sampling, for tasks whose surface.csv was not kept.
  const SurfaceGrid grid = NetworkSurfaceGrid(config);
  if (config.network.dimension == 3) {
    WriteSurfaceImageEnsembles(config, out_dir, tasks,
                               complete_by_concentration);
    CollectTipSweep(config, out_dir, out_dir, tasks, complete_by_concentration);
    return report;
  }
  const std::vector<ConcentrationSummary> rows =
      WriteEnsembles(config, out_dir, complete_by_concentration, [&](int task) {
        return ReadNetworkAnalysis(JoinPath(out_dir, tasks[task].directory),
                                   /*has_surface=*/!config.network.periodic_y,
                                   &grid);
      });
  // None with network.periodic_y (no surface, WriteTopLevelTables).
  if (!rows.empty()) {
    WriteTopLevelTables(out_dir, config.analysis.scaling.q, rows);
  }
  CollectTipSweep(config, out_dir, out_dir, tasks, complete_by_concentration);
  return report;
}

void WriteSurfaceImageEnsembles(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::vector<ExperimentTask>& tasks,
    const std::vector<std::vector<int>>& complete_by_concentration) {
  const SurfaceGrid grid_x = NetworkSurfaceGrid(config);
  const SurfaceGrid grid_y = NetworkSurfaceGridY(config);
  // Each task's analysis along x (its directory), and along y (its y/).
  auto read_axis = [&](int task, const std::string& axis,
                       const SurfaceGrid* grid) {
    NetworkAnalysis analysis;
    analysis.surface = ReadProfileAnalysis(
        JoinPath(JoinPath(out_dir, tasks[task].directory), axis), grid);
    return analysis;
  };
  const std::vector<ConcentrationSummary> rows_x =
      WriteEnsembles(config, out_dir, complete_by_concentration,
                     [&](int task) { return read_axis(task, "", &grid_x); });
  const std::vector<ConcentrationSummary> rows_y =
      WriteEnsembles(config, JoinPath(out_dir, "y"), complete_by_concentration,
                     [&](int task) { return read_axis(task, "y", &grid_y); });
  if (rows_x.empty()) return;
  WriteTopLevelTables(out_dir, config.analysis.scaling.q, rows_x);
  WriteTopLevelTables(JoinPath(out_dir, "y"), config.analysis.scaling.q,
                      rows_y);
}

std::vector<ConcentrationSummary> WriteEnsembles(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::vector<std::vector<int>>& complete_by_concentration,
    const std::function<NetworkAnalysis(int task)>& read) {
  std::vector<ConcentrationSummary> rows;
  for (size_t ci = 0; ci < complete_by_concentration.size(); ++ci) {
    if (complete_by_concentration[ci].empty()) continue;
    std::vector<NetworkAnalysis> analyses;
    for (const int task : complete_by_concentration[ci]) {
      analyses.push_back(read(task));
    }
    ConcentrationSummary row;
    row.vacancy_concentration = config.vacancy_concentrations[ci];
    row.ensemble = AnalyzeEnsemble(analyses, config.analysis.scaling);
    const std::string ensemble_dir = JoinPath(
        JoinPath(out_dir, ConcentrationDirectory(row.vacancy_concentration)),
        "ensemble");
    MakeDirectories(ensemble_dir);
    WriteEnsembleAnalysis(ensemble_dir, row.ensemble);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace gelnet
