#include "experiment/jobs.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "experiment/collect.h"
#include "experiment/runner.h"
#include "experiment/tasks.h"
#include "io/files.h"
#include "util/clock.h"

namespace gelnet {
namespace {

volatile sig_atomic_t g_stop_signal = 0;

void OnStopSignal(int signal) { g_stop_signal = signal; }

std::string Duration(double seconds) {
  char text[32];
  const long total = static_cast<long>(seconds + 0.5);
  if (total >= 3600) {
    std::snprintf(text, sizeof(text), "%ldh%02ldm", total / 3600,
                  (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(text, sizeof(text), "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof(text), "%lds", total);
  }
  return text;
}

// One task process.
struct Job {
  ExperimentTask task;
  pid_t pid = -1;
  int output = -1;  // read end of its stdout and stderr
  std::ofstream log;
  std::string partial_line;
  Clock::time_point start;
  // From its last progress line ("  iter N  E/spring ...  max force F").
  long long iteration = -1;
  double max_force = 0.0;
  bool busy = false;  // it found the task locked by another process
};

// Reads what the process wrote, appends it to its run.log and picks the
// iteration and max force out of its progress lines.
void Drain(Job* job) {
  char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(job->output, buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return;
    job->log.write(buffer, got);
    job->log.flush();
    job->partial_line.append(buffer, static_cast<size_t>(got));
    size_t end;
    while ((end = job->partial_line.find('\n')) != std::string::npos) {
      const std::string line = job->partial_line.substr(0, end);
      job->partial_line.erase(0, end + 1);
      long long iteration;
      const char* iter = std::strstr(line.c_str(), "iter ");
      const char* force = std::strstr(line.c_str(), "max force ");
      if (iter != nullptr && force != nullptr &&
          std::sscanf(iter, "iter %lld", &iteration) == 1) {
        job->iteration = iteration;
        job->max_force = std::strtod(force + 10, nullptr);
      }
      if (line.find(": being run by ") != std::string::npos) job->busy = true;
    }
  }
}

// Starts `executable run CONFIG --out OUT --tasks I [--set ...]` with its
// output into a pipe.
void Start(const JobsOptions& options, Job* job) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe: ") +
                             std::strerror(errno));
  }
  std::vector<std::string> arguments = {options.executable,
                                        "run",
                                        options.config_path,
                                        "--out",
                                        options.out_dir,
                                        "--tasks",
                                        std::to_string(job->task.index)};
  for (const std::string& override : options.overrides) {
    arguments.push_back("--set");
    arguments.push_back(override);
  }
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_ends[0]);
    ::close(pipe_ends[1]);
    throw std::runtime_error(std::string("cannot start a task process: ") +
                             std::strerror(errno));
  }
  if (pid == 0) {
    ::dup2(pipe_ends[1], STDOUT_FILENO);
    ::dup2(pipe_ends[1], STDERR_FILENO);
    ::close(pipe_ends[0]);
    ::close(pipe_ends[1]);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "gelnet --jobs: cannot run %s: %s\n", argv[0],
                 std::strerror(errno));
    ::_exit(127);
  }
  ::close(pipe_ends[1]);
  ::fcntl(pipe_ends[0], F_SETFL, ::fcntl(pipe_ends[0], F_GETFL) | O_NONBLOCK);
  job->pid = pid;
  job->output = pipe_ends[0];
  job->start = Clock::now();
}

}  // namespace

JobsReport RunJobs(const ExperimentConfig& config, const JobsOptions& options) {
  if (options.jobs < 1) {
    throw RunSetupError("--jobs must be at least 1, got " +
                        std::to_string(options.jobs));
  }
  PrepareRunDirectory(config, options.out_dir, /*overwrite=*/false);
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  std::vector<int> selected = options.tasks;
  if (selected.empty()) {
    for (const ExperimentTask& task : tasks) selected.push_back(task.index);
  }
  JobsReport report;
  report.tasks = static_cast<int>(selected.size());
  std::vector<ExperimentTask> pending;
  for (const int index : selected) {
    if (TaskStateIn(options.out_dir, tasks[index]) == TaskState::kDone) {
      ++report.skipped;
    } else {
      pending.push_back(tasks[index]);
    }
  }
  auto say = [&options](const std::string& line) {
    if (options.log != nullptr) *options.log << line << std::endl;
  };
  say("gelnet run --jobs " + std::to_string(options.jobs) + ": " +
      std::to_string(pending.size()) + " of " + std::to_string(report.tasks) +
      " tasks to run (" + std::to_string(report.skipped) +
      " done earlier); each task's output goes to its run.log");

  struct sigaction action = {};
  action.sa_handler = OnStopSignal;
  struct sigaction old_int, old_term;
  g_stop_signal = 0;
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);

  const Clock::time_point start = Clock::now();
  Clock::time_point last_status = start;
  std::map<pid_t, Job> running;
  size_t next = 0;
  double finished_seconds = 0.0;
  int finished_here = 0;
  bool stopping = false;
  auto status = [&]() {
    char line[256];
    const int done = report.skipped + report.completed;
    std::string text = "[jobs] " + std::to_string(done) + "/" +
                       std::to_string(report.tasks) + " done";
    if (report.failed > 0)
      text += ", " + std::to_string(report.failed) + " failed";
    for (const auto& [pid, job] : running) {
      std::snprintf(line, sizeof(line), " | %d c=%.3f r=%03d ", job.task.index,
                    job.task.vacancy_concentration, job.task.realization);
      text += line;
      if (job.iteration >= 0) {
        std::snprintf(line, sizeof(line), "iter %lld force %.2e ",
                      job.iteration, job.max_force);
        text += line;
      }
      text += Duration(SecondsSince(job.start));
    }
    const double elapsed = SecondsSince(start);
    text += " | elapsed " + Duration(elapsed);
    const size_t left = pending.size() - next + running.size();
    if (finished_here > 0 && left > 0) {
      const double per_task = finished_seconds / finished_here;
      const double parallel =
          std::min<double>(options.jobs, static_cast<double>(left));
      text += ", left ~" + Duration(per_task * left / parallel);
    }
    say(text);
  };

  while ((!stopping && next < pending.size()) || !running.empty()) {
    if (g_stop_signal != 0 && !stopping) {
      stopping = true;
      say("gelnet run --jobs: signal " + std::to_string(g_stop_signal) +
          ", stopping the " + std::to_string(running.size()) +
          " running task(s); rerun the same command to continue");
      for (const auto& [pid, job] : running) ::kill(pid, SIGTERM);
    }
    while (!stopping && next < pending.size() &&
           static_cast<int>(running.size()) < options.jobs) {
      Job job;
      job.task = pending[next++];
      const std::string task_dir =
          JoinPath(options.out_dir, job.task.directory);
      MakeDirectories(task_dir);
      job.log.open(JoinPath(task_dir, "run.log"), std::ios::app);
      Start(options, &job);
      const pid_t pid = job.pid;
      running.emplace(pid, std::move(job));
    }
    std::vector<pollfd> fds;
    for (const auto& [pid, job] : running) {
      fds.push_back({job.output, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 200);
    for (auto& [pid, job] : running) Drain(&job);
    for (auto it = running.begin(); it != running.end();) {
      int wait_status = 0;
      const pid_t ended = ::waitpid(it->first, &wait_status, WNOHANG);
      if (ended != it->first) {
        ++it;
        continue;
      }
      Job& job = it->second;
      Drain(&job);
      ::close(job.output);
      const double seconds = SecondsSince(job.start);
      char line[256];
      const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
      if (ok && job.busy) {
        ++report.busy;
        std::snprintf(line, sizeof(line),
                      "task %d (c=%.3f r=%03d): being run by another process, "
                      "skipped",
                      job.task.index, job.task.vacancy_concentration,
                      job.task.realization);
      } else if (ok) {
        ++report.completed;
        ++finished_here;
        finished_seconds += seconds;
        std::snprintf(line, sizeof(line), "task %d (c=%.3f r=%03d): done in %s",
                      job.task.index, job.task.vacancy_concentration,
                      job.task.realization, Duration(seconds).c_str());
      } else if (stopping) {
        std::snprintf(line, sizeof(line),
                      "task %d (c=%.3f r=%03d): stopped after %s",
                      job.task.index, job.task.vacancy_concentration,
                      job.task.realization, Duration(seconds).c_str());
      } else {
        ++report.failed;
        std::snprintf(
            line, sizeof(line),
            "task %d (c=%.3f r=%03d): FAILED (%s %d) after %s; see %s/run.log",
            job.task.index, job.task.vacancy_concentration,
            job.task.realization,
            WIFEXITED(wait_status) ? "exit status" : "signal",
            WIFEXITED(wait_status) ? WEXITSTATUS(wait_status)
                                   : WTERMSIG(wait_status),
            Duration(seconds).c_str(),
            JoinPath(options.out_dir, job.task.directory).c_str());
      }
      say(line);
      it = running.erase(it);
    }
    if (SecondsSince(last_status) >= options.status_interval_seconds &&
        !running.empty()) {
      status();
      last_status = Clock::now();
    }
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);

  report.interrupted = stopping;
  const CollectReport collected =
      CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  report.complete = collected.IsComplete();
  say("gelnet run --jobs: " + std::to_string(report.completed) +
      " tasks run in " + Duration(SecondsSince(start)) + ", " +
      std::to_string(report.failed) + " failed; " +
      std::to_string(collected.complete) + " of " +
      std::to_string(collected.tasks) + " tasks of the experiment done");
  return report;
}

}  // namespace gelnet
