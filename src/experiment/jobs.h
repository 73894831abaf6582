// `gelnet run --jobs N`: the tasks of one experiment run N at a time on one
// machine, each in its own process (`gelnet run CONFIG --tasks I`, exactly
// what a Slurm array element runs), with one progress display for the whole
// experiment and `collect` at the end.
#ifndef GELNET_EXPERIMENT_JOBS_H_
#define GELNET_EXPERIMENT_JOBS_H_

#include <ostream>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace gelnet {

struct JobsOptions {
  // The gelnet executable the task processes run (/proc/self/exe).
  std::string executable;
  // What the processes are given: config file, --set overrides, --out.
  std::string config_path;
  std::vector<std::string> overrides;
  std::string out_dir;
  // Tasks run at once. Requires >= 1.
  int jobs = 2;
  // Only these task indices (empty: all).
  std::vector<int> tasks;
  // Seconds between status lines.
  double status_interval_seconds = 10.0;
  // Where the status lines go.
  std::ostream* log = nullptr;
};

struct JobsReport {
  int tasks = 0;             // selected
  int skipped = 0;           // done before this run
  int busy = 0;              // held by another process when their turn came
  int completed = 0;         // run here, exit status 0
  int failed = 0;            // run here, non-zero exit status
  bool complete = false;     // every task of the experiment done (collect)
  bool interrupted = false;  // stopped by SIGINT or SIGTERM
};

// Runs the selected tasks that are not done, `jobs` at a time. Each process
// writes its own output to OUT/cC/rRRR/run.log; the status line gives tasks
// done of total, each running task's iteration and max force (from its
// progress lines), the elapsed time and an estimate of the time left (the
// mean wall time of the tasks finished here, times the tasks left, over
// `jobs`). At the end it collects the shared files (CollectExperiment,
// kEverything). SIGINT and SIGTERM are passed on to the task processes (a
// task with relax.checkpoint_seconds continues from its checkpoint on the
// next run). Throws std::runtime_error if a process cannot be started.
JobsReport RunJobs(const ExperimentConfig& config, const JobsOptions& options);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_JOBS_H_
