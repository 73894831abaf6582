#include "experiment/tasks.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "io/files.h"

namespace gelnet {

std::string ConcentrationDirectory(double vacancy_concentration) {
  char name[32];
  std::snprintf(name, sizeof(name), "c%.3f", vacancy_concentration);
  return name;
}

std::string RealizationDirectory(int realization) {
  char name[32];
  std::snprintf(name, sizeof(name), "r%03d", realization);
  return name;
}

std::vector<ExperimentTask> ExperimentTasks(const ExperimentConfig& config) {
  std::vector<ExperimentTask> tasks;
  for (size_t ci = 0; ci < config.vacancy_concentrations.size(); ++ci) {
    const double c = config.vacancy_concentrations[ci];
    for (int r = 0; r < config.RealizationsAt(ci); ++r) {
      ExperimentTask task;
      task.index = static_cast<int>(tasks.size());
      task.concentration_index = static_cast<int>(ci);
      task.vacancy_concentration = c;
      task.realization = r;
      task.seed = RealizationSeed(config, c, r);
      task.directory =
          JoinPath(ConcentrationDirectory(c), RealizationDirectory(r));
      tasks.push_back(task);
    }
  }
  return tasks;
}

namespace {

// A whole-field non-negative integer, or -1.
long ParseIndex(const std::string& field) {
  if (field.empty() ||
      field.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  errno = 0;
  const long value = std::strtol(field.c_str(), nullptr, 10);
  return errno == 0 ? value : -1;
}

}  // namespace

std::vector<int> ParseTaskSelection(const std::string& text, int num_tasks) {
  const std::string allowed =
      num_tasks > 0 ? "0.." + std::to_string(num_tasks - 1)
                    : std::string("none (the experiment has no tasks)");
  auto fail = [&](const std::string& field, const std::string& why) {
    throw TaskSelectionError("--tasks '" + text + "': '" + field + "' " + why +
                             "; allowed task indices: " + allowed +
                             " (e.g. --tasks 3,7-12)");
  };
  std::vector<int> selected;
  std::stringstream fields(text);
  std::string field;
  bool any = false;
  while (std::getline(fields, field, ',')) {
    any = true;
    const size_t dash = field.find('-');
    const long first = ParseIndex(field.substr(0, dash));
    const long last =
        dash == std::string::npos ? first : ParseIndex(field.substr(dash + 1));
    if (first < 0 || last < 0) fail(field, "is not an index or a range A-B");
    if (last < first) fail(field, "is a descending range");
    if (last >= num_tasks) fail(field, "is out of range");
    for (long i = first; i <= last; ++i)
      selected.push_back(static_cast<int>(i));
  }
  if (!any || text.back() == ',') fail(text, "names no task");
  std::sort(selected.begin(), selected.end());
  selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
  return selected;
}

const char* TaskStateToString(TaskState state) {
  switch (state) {
    case TaskState::kPending:
      return "pending";
    case TaskState::kRunning:
      return "running";
    case TaskState::kDone:
      return "done";
  }
  return "unknown";
}

std::string TaskSummaryPath(const std::string& out_dir,
                            const ExperimentTask& task) {
  return JoinPath(JoinPath(out_dir, task.directory), "summary.yaml");
}

std::string TaskLockPath(const std::string& out_dir,
                         const ExperimentTask& task) {
  return JoinPath(JoinPath(out_dir, task.directory), ".lock");
}

TaskState TaskStateIn(const std::string& out_dir, const ExperimentTask& task) {
  if (PathExists(TaskSummaryPath(out_dir, task))) return TaskState::kDone;
  return FileLock::IsHeld(TaskLockPath(out_dir, task)) ? TaskState::kRunning
                                                       : TaskState::kPending;
}

std::string TasksCsv(const std::vector<ExperimentTask>& tasks,
                     const std::string& out_dir) {
  std::ostringstream csv;
  csv << "index,vacancy_concentration,realization,seed,directory,state\n";
  const bool exists = !out_dir.empty() && PathExists(out_dir);
  for (const ExperimentTask& task : tasks) {
    csv << task.index << ',' << ShortestRoundTrip(task.vacancy_concentration)
        << ',' << task.realization << ',' << task.seed << ','
        << JoinPath(out_dir, task.directory) << ','
        << TaskStateToString(exists ? TaskStateIn(out_dir, task)
                                    : TaskState::kPending)
        << '\n';
  }
  return csv.str();
}

uint64_t CheckpointIdentity(const ExperimentConfig& config, uint64_t seed) {
  const std::string resolved = ResolvedConfigYaml(ResultDefiningConfig(config));
  return Fnv1a64(&seed, sizeof(seed),
                 Fnv1a64(resolved.data(), resolved.size()));
}

}  // namespace gelnet
