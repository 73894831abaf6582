#include "experiment/runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "analysis/analysis.h"
#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "experiment/tip_sweep.h"
#include "io/analysis_files.h"
#include "io/checkpoint_file.h"
#include "io/files.h"
#include "io/gwyddion.h"
#include "io/image_file.h"
#include "io/network_file.h"
#include "network/network.h"
#include "relax/kernels/energy.h"
#include "relax/relaxer.h"
#include "util/clock.h"

namespace gelnet {
namespace {

void Log(std::ostream* log, const std::string& line) {
  if (log != nullptr) *log << line << std::endl;
}

// The index of q in the configured orders, or -1.
int QIndex(const ExperimentConfig& config, double q) {
  const std::vector<double>& orders = config.analysis.scaling.q;
  for (size_t i = 0; i < orders.size(); ++i) {
    if (orders[i] == q) return static_cast<int>(i);
  }
  return -1;
}

// The checkpoint of one task: the one a killed run left, if it can be
// used, and the sink that writes new ones.
class TaskCheckpoint {
 public:
  TaskCheckpoint(std::string path, uint64_t identity, std::string header,
                 std::ostream* log)
      : path_(std::move(path)),
        identity_(identity),
        header_(std::move(header)),
        log_(log) {}

  // The checkpoint to continue, or nullptr: none, or one that is damaged,
  // of another task, minimiser or size (reported and deleted), or any with
  // overwrite.
  const RelaxCheckpoint* Resume(MinimizerType minimizer, size_t displacements,
                                bool overwrite) {
    if (!PathExists(path_)) return nullptr;
    if (overwrite) {
      Remove();
      return nullptr;
    }
    try {
      resume_ = ReadCheckpointFile(path_, identity_);
      if (resume_.minimizer != minimizer ||
          resume_.displacement.size() != displacements) {
        throw std::runtime_error(path_ +
                                 ": checkpoint of another minimiser or "
                                 "network");
      }
    } catch (const std::exception& e) {
      Log(log_, header_ + ": checkpoint not used (" + e.what() +
                    "); the relaxation starts again");
      Remove();
      return nullptr;
    }
    char line[256];
    std::snprintf(line, sizeof(line),
                  "%s: resuming from %s (iteration %lld, %.1f s of "
                  "relaxation before)",
                  header_.c_str(), path_.c_str(),
                  static_cast<long long>(resume_.iterations),
                  resume_.wall_seconds);
    Log(log_, line);
    return &resume_;
  }

  // Writes each checkpoint; a failure is reported once and does not end
  // the relaxation.
  CheckpointSink Sink() {
    return [this](const RelaxCheckpoint& checkpoint) {
      try {
        WriteCheckpointFile(path_, identity_, checkpoint);
      } catch (const std::exception& e) {
        if (!failed_) {
          Log(log_, header_ + ": checkpoint not written (" + e.what() +
                        "); the relaxation goes on");
        }
        failed_ = true;
      }
    };
  }

  void Remove() const {
    std::remove(path_.c_str());
    std::remove(TemporaryPath(path_).c_str());
  }

 private:
  std::string path_;
  uint64_t identity_;
  std::string header_;
  std::ostream* log_;
  RelaxCheckpoint resume_;
  bool failed_ = false;
};

}  // namespace

std::vector<double> RelaxedPositions(const Network& network,
                                     const std::vector<double>& u) {
  if (network.dimension == 3) {
    std::vector<double> position(3 * network.num_nodes());
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      position[3 * n] = network.ReferenceX(n) + u[3 * n];
      position[3 * n + 1] = network.ReferenceY(n) + u[3 * n + 1];
      position[3 * n + 2] = network.ReferenceZ(n) + u[3 * n + 2];
    }
    return position;
  }
  std::vector<double> position(2 * network.num_nodes());
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    NodePosition(network, n, u.data(), &position[2 * n], &position[2 * n + 1]);
  }
  return position;
}

void PrepareRunDirectory(const ExperimentConfig& config,
                         const std::string& out_dir, bool overwrite) {
  for (size_t i = 0; i < config.vacancy_concentrations.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (ConcentrationDirectory(config.vacancy_concentrations[i]) ==
          ConcentrationDirectory(config.vacancy_concentrations[k])) {
        throw RunSetupError(
            "vacancy concentrations " +
            std::to_string(config.vacancy_concentrations[k]) + " and " +
            std::to_string(config.vacancy_concentrations[i]) +
            " share the output directory " +
            ConcentrationDirectory(config.vacancy_concentrations[i]) +
            " (three decimals)");
      }
    }
  }
  const std::string resolved = ResolvedConfigYaml(config);
  const std::string config_path = JoinPath(out_dir, "config.yaml");
  auto check_previous_config = [&] {
    if (!PathExists(config_path) || overwrite) return;
    const ExperimentConfig previous =
        ParseExperimentConfig(ReadFile(config_path), config_path);
    // Settings that change no result may differ between resumed runs.
    if (ResolvedConfigYaml(ResultDefiningConfig(previous)) !=
        ResolvedConfigYaml(ResultDefiningConfig(config))) {
      throw RunSetupError(
          out_dir +
          " already holds results of a different configuration (see " +
          config_path +
          "); choose another --out, or pass --overwrite to recompute");
    }
  };
  // Refuse before creating anything, then again under the lock (another
  // process may have written config.yaml in between).
  check_previous_config();
  MakeDirectories(out_dir);
  {
    const FileLock lock = FileLock::Acquire(SharedFilesLockPath(out_dir));
    check_previous_config();
    WriteFileAtomically(config_path, resolved);
  }
}

namespace {

// What a task records before anything is built: its seeds, size and the
// settings that enter summary.yaml.
RealizationResult DescribeTask(const ExperimentConfig& config,
                               const ExperimentTask& task) {
  RealizationResult result;
  result.experiment_seed = config.seed;
  result.seed = task.seed;
  result.vacancy_concentration = task.vacancy_concentration;
  result.realization = task.realization;
  result.lx = config.network.lx;
  result.ly = config.network.ly;
  result.dimension = config.network.dimension;
  result.lz = config.network.dimension == 3 ? config.network.lz : 1;
  result.threads = config.relax.threads;
  result.lbfgs_rank = config.relax.line_search.lbfgs_rank;
  return result;
}

// Stage 1, the network: built from the task's seed (network layer), its
// counts recorded in *result.
Network BuildTaskNetwork(const ExperimentConfig& config,
                         const ExperimentTask& task, RealizationResult* result,
                         const std::string& header, std::ostream* log) {
  NetworkOptions network_options = config.network;
  network_options.vacancy_concentration = task.vacancy_concentration;
  const auto build_start = Clock::now();
  Network network = BuildNetwork(network_options, task.seed);
  result->network_build_seconds = SecondsSince(build_start);
  result->vacancies = network.vacancies;
  result->discarded_nodes = network.discarded_nodes;
  result->nodes = network.num_nodes();
  result->free_nodes = network.num_free_nodes();
  result->springs = network.num_springs();
  result->gravity = network.gravity;
  char counts[256];
  std::snprintf(counts, sizeof(counts),
                "%s: seed %llu, %lld vacancies, %lld nodes discarded, "
                "%lld nodes, %lld springs",
                header.c_str(), static_cast<unsigned long long>(result->seed),
                static_cast<long long>(result->vacancies),
                static_cast<long long>(result->discarded_nodes),
                static_cast<long long>(result->nodes),
                static_cast<long long>(result->springs));
  Log(log, counts);
  return network;
}

// Stage 2, the relaxation (relax layer), continued from the task's
// checkpoint when a killed run left a usable one; returns the displacements.
std::vector<double> RelaxTask(const ExperimentConfig& config,
                              const Network& network, bool overwrite,
                              RealizationResult* result,
                              const std::string& header, std::ostream* log,
                              TaskCheckpoint* checkpoint,
                              const IterationObserver& observer) {
  const RelaxCheckpoint* resume =
      checkpoint->Resume(config.relax.minimizer,
                         static_cast<size_t>(network.dimension) *
                             static_cast<size_t>(network.num_nodes()),
                         overwrite);
  const ProgressSink progress = [log](const std::string& line) {
    Log(log, line);
  };
  std::vector<double> displacement;
  result->relax =
      Relax(network, config.relax, &displacement, progress, resume,
            config.relax.checkpoint_seconds > 0.0 ? checkpoint->Sink()
                                                  : CheckpointSink(),
            observer);
  Log(log, header + ": " + result->relax.BriefReport());
  if (result->relax.termination == Termination::kInterrupted) {
    throw RunInterrupted(header + ": " + result->relax.termination_message +
                         "; the task is left unfinished");
  }
  return displacement;
}

// The first files of stage 4 in either dimension: network.h5 (if
// output.network) and trace.csv.
void WriteNetworkAndTrace(const ExperimentConfig& config,
                          const Network& network,
                          const std::vector<double>& displacement,
                          const std::string& task_dir,
                          const RealizationResult& result) {
  if (config.output.network) {
    WriteNetworkFile(JoinPath(task_dir, "network.h5"), network, displacement);
  }
  WriteFileAtomically(JoinPath(task_dir, "trace.csv"),
                      TraceCsv(result.relax.trace));
}

// Stages 3 and 4 of a 3D network: network.h5, trace.csv, the surface h(x, y)
// (surface.npy, surface.gwy), its image analysis along x and y
// (WriteSurfaceImageAnalysis) and tip sweep, and summary.yaml last.
void AnalyzeAndWriteTask3d(const ExperimentConfig& config,
                           const Network& network,
                           const std::vector<double>& displacement,
                           const std::string& task_dir,
                           const std::string& summary_path,
                           const RealizationResult& result,
                           const std::string& header, std::ostream* log) {
  WriteNetworkAndTrace(config, network, displacement, task_dir, result);
  const auto start = Clock::now();
  const HeightImage surface =
      ExtractSurface3d(network, RelaxedPositions(network, displacement),
                       config.analysis.surface.samples_per_unit_3d);
  WriteNpy(JoinPath(task_dir, "surface.npy"), surface);
  // In lattice units: no SI unit.
  WriteGwyddionFile(JoinPath(task_dir, "surface.gwy"), surface,
                    "gelnet h(x, y)", "", "");
  if (config.analysis.enabled) {
    const SurfaceImageAnalysis analysis =
        AnalyzeSurfaceImage(surface, config.analysis);
    WriteSurfaceImageAnalysis(task_dir, analysis, config.analysis.scaling.q,
                              result.vacancy_concentration);
    WriteTaskTipSweepImage(task_dir, surface, config,
                           result.vacancy_concentration);
    const int q2 = QIndex(config, 2.0);
    char line[200];
    std::snprintf(
        line, sizeof(line),
        "%s: surface %d x %d, analysed in %.2f s, w_sat %.4g, H_2(2^-3.5) "
        "x %.4f y %.4f",
        header.c_str(), surface.nx, surface.ny, SecondsSince(start),
        analysis.x.width_saturation,
        q2 >= 0 ? HurstAt(analysis.x.hurst, q2, kTableLength) : std::nan(""),
        q2 >= 0 ? HurstAt(analysis.y.hurst, q2, kTableLength) : std::nan(""));
    Log(log, line);
  }
  WriteFileAtomically(summary_path, SummaryYaml(result));
}

// Stages 3 and 4, the analysis (analysis layer) and the files (io layer):
// network.h5, trace.csv, the analysis CSVs and tip sweep, and summary.yaml
// last, whose presence marks the task complete.
void AnalyzeAndWriteTask(const ExperimentConfig& config, const Network& network,
                         const std::vector<double>& displacement,
                         const std::string& task_dir,
                         const std::string& summary_path,
                         const RealizationResult& result,
                         const std::string& header, std::ostream* log) {
  WriteNetworkAndTrace(config, network, displacement, task_dir, result);
  if (config.analysis.enabled) {
    const NetworkAnalysis analysis = AnalyzeNetwork(
        network, RelaxedPositions(network, displacement), config.analysis);
    WriteNetworkAnalysis(task_dir, analysis);
    if (analysis.has_surface) {
      WriteTaskTipSweep(task_dir, analysis.extracted_surface, config);
    }
    const int q2 = QIndex(config, 2.0);
    char line[160];
    if (analysis.has_surface) {
      std::snprintf(line, sizeof(line),
                    "%s: analysed in %.2f s, w_sat %.4g, H_2(2^-3.5) %.4f",
                    header.c_str(), analysis.seconds,
                    analysis.surface.width_saturation,
                    q2 >= 0 ? HurstAt(analysis.surface.hurst, q2, kTableLength)
                            : std::nan(""));
    } else {
      std::snprintf(line, sizeof(line),
                    "%s: analysed in %.2f s (periodic bulk: no surface)",
                    header.c_str(), analysis.seconds);
    }
    Log(log, line);
  }
  WriteFileAtomically(summary_path, SummaryYaml(result));
}

}  // namespace

// The run is one pass over the tasks, each task one way through the layers:
// config (experiment) -> task (its seed and directory) -> network ->
// relaxation -> analysis -> files, then the shared tables (collect).
RunReport RunExperiment(const ExperimentConfig& config,
                        const RunOptions& options) {
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  const int num_tasks = static_cast<int>(tasks.size());
  std::vector<int> selected = options.tasks;
  const bool full_run = selected.empty();
  if (full_run) {
    for (int i = 0; i < num_tasks; ++i) selected.push_back(i);
  }
  for (const int index : selected) {
    if (index < 0 || index >= num_tasks) {
      throw RunSetupError("task " + std::to_string(index) +
                          " does not exist; the experiment has tasks 0.." +
                          std::to_string(num_tasks - 1));
    }
  }

  PrepareRunDirectory(config, options.out_dir, options.overwrite);

  RunReport report;
  for (size_t position = 0; position < selected.size(); ++position) {
    const ExperimentTask& task = tasks[selected[position]];
    ++report.tasks;
    const std::string task_dir = JoinPath(options.out_dir, task.directory);
    const std::string summary_path = TaskSummaryPath(options.out_dir, task);
    const std::string lock_path = TaskLockPath(options.out_dir, task);
    char header[128];
    std::snprintf(header, sizeof(header), "[%d/%d] c=%.3f r=%03d",
                  task.index + 1, num_tasks, task.vacancy_concentration,
                  task.realization);
    // A full run writes a concentration's ensemble and the tables when it
    // has passed that concentration's last task.
    const bool last_of_concentration =
        position + 1 == selected.size() ||
        tasks[selected[position + 1]].concentration_index !=
            task.concentration_index;
    auto finish_task = [&] {
      if (full_run && last_of_concentration) {
        CollectExperiment(config, options.out_dir, CollectScope::kEverything);
      } else {
        CollectExperiment(config, options.out_dir, CollectScope::kRunsTable);
      }
    };
    // A valid summary.yaml means done; a damaged one is set aside
    // (summary.yaml.corrupt) and the task redone.
    RealizationResult done;
    auto is_done = [&]() -> bool {
      if (options.overwrite || !PathExists(summary_path)) return false;
      try {
        done = ParseSummaryYaml(ReadFile(summary_path), summary_path);
        return true;
      } catch (const CorruptFileError& e) {
        Log(options.log, std::string(header) + ": " + e.what() +
                             "; set aside as summary.yaml.corrupt, the task "
                             "is redone");
        RenameIntoPlace(summary_path, summary_path + ".corrupt");
        return false;
      }
    };
    auto skip_done = [&] {
      report.results.push_back(done);
      ++report.skipped;
      report.converged += done.relax.converged ? 1 : 0;
      Log(options.log, std::string(header) + ": done earlier, skipped (" +
                           summary_path + ")");
      if (full_run && last_of_concentration) finish_task();
    };
    if (is_done()) {
      skip_done();
      continue;
    }
    MakeDirectories(task_dir);
    FileLock task_lock = FileLock::TryAcquire(lock_path);
    if (!task_lock.held()) {
      ++report.busy;
      Log(options.log, std::string(header) + ": being run by " +
                           task_lock.holder() + " (" + lock_path +
                           "), skipped");
      continue;
    }
    // It may have finished between the check above and the lock.
    if (is_done()) {
      task_lock.Release();
      skip_done();
      continue;
    }

    RealizationResult result = DescribeTask(config, task);
    const Network network =
        BuildTaskNetwork(config, task, &result, header, options.log);
    TaskCheckpoint checkpoint(JoinPath(task_dir, "checkpoint.bin"),
                              CheckpointIdentity(config, task.seed), header,
                              options.log);
    const std::vector<double> displacement =
        RelaxTask(config, network, options.overwrite, &result, header,
                  options.log, &checkpoint, options.observer);
    if (network.dimension == 3) {
      AnalyzeAndWriteTask3d(config, network, displacement, task_dir,
                            summary_path, result, header, options.log);
    } else {
      AnalyzeAndWriteTask(config, network, displacement, task_dir, summary_path,
                          result, header, options.log);
    }
    checkpoint.Remove();  // the task is complete
    report.converged += result.relax.converged ? 1 : 0;
    report.results.push_back(result);
    task_lock.Release();
    finish_task();
  }
  // Concentrations whose last task was busy here still get their ensemble.
  if (full_run && report.busy > 0) {
    CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  }
  return report;
}

}  // namespace gelnet
