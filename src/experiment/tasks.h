// The tasks of an experiment: one (vacancy concentration, realisation) each,
// numbered 0..N-1 in the order a full run takes them, each with its own seed
// and output directory. The unit of `gelnet run --tasks`, `gelnet tasks`,
// `gelnet collect` and a Slurm array element.
#ifndef GELNET_EXPERIMENT_TASKS_H_
#define GELNET_EXPERIMENT_TASKS_H_

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace gelnet {

struct ExperimentTask {
  // 0-based position in the full run: concentrations in config order, the
  // realisations of each in turn.
  int index = 0;
  int concentration_index = 0;
  double vacancy_concentration = 0.0;
  int realization = 0;
  // RealizationSeed(config, c, r): what builds the network.
  uint64_t seed = 0;
  // Relative to the output directory, e.g. "c0.300/r001".
  std::string directory;
};

// "c0.400": the directory of concentration c (three decimals).
std::string ConcentrationDirectory(double vacancy_concentration);
// "r000": the directory of realisation r.
std::string RealizationDirectory(int realization);

// Every task of `config`, in index order.
std::vector<ExperimentTask> ExperimentTasks(const ExperimentConfig& config);

// A --tasks list that does not parse or names a task that does not exist
// (CLI exit status 2).
class TaskSelectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "3", "3,7-12", "0-4,9": the sorted, distinct task indices. Each must be in
// 0..num_tasks-1 and each range ascending; throws TaskSelectionError naming
// the bad field and the allowed range otherwise.
std::vector<int> ParseTaskSelection(const std::string& text, int num_tasks);

// Where a task stands in an output directory: done (its summary.yaml
// exists), running (another process holds its lock) or pending.
enum class TaskState { kPending, kRunning, kDone };
const char* TaskStateToString(TaskState state);

// The summary.yaml and lock file of `task` under out_dir.
std::string TaskSummaryPath(const std::string& out_dir,
                            const ExperimentTask& task);
std::string TaskLockPath(const std::string& out_dir,
                         const ExperimentTask& task);

TaskState TaskStateIn(const std::string& out_dir, const ExperimentTask& task);

// What a task's checkpoint must belong to: the realisation seed and the
// resolved configuration (the display settings and relax.checkpoint_seconds
// aside, which may change between runs), as a 64-bit FNV-1a hash
// (io/checkpoint_file.h refuses a checkpoint of another identity).
uint64_t CheckpointIdentity(const ExperimentConfig& config, uint64_t seed);

// `gelnet tasks`: a header line and one row per task: index,
// vacancy_concentration, realization, seed, directory (out_dir joined), and
// state when out_dir exists ("pending" for all otherwise).
std::string TasksCsv(const std::vector<ExperimentTask>& tasks,
                     const std::string& out_dir);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_TASKS_H_
