// The experiment layer from Python: gelnet run (RunExperiment, with the same
// tasks, resume and files as the CLI), compare, collect, and gelnet analyze
// of a run directory, an image file or a profile file.
#include <streambuf>
#include <string>
#include <vector>

#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "experiment/compare.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "experiment/tasks.h"
#include "python/common.h"
#include "relax/relaxer.h"

namespace gelnet {
namespace python {
namespace {

// An ostream buffer that hands every complete line to a Python callable
// (through PythonPoll, which takes the GIL); what follows the last newline
// is handed over by Finish().
class LineBuffer : public std::streambuf {
 public:
  LineBuffer(PythonPoll* poll, py::handle log) : poll_(poll), log_(log) {}
  void Finish() {
    if (!line_.empty()) Emit();
  }

 protected:
  int overflow(int ch) override {
    if (ch == traits_type::eof()) return traits_type::not_eof(ch);
    if (ch == '\n') {
      Emit();
    } else {
      line_ += static_cast<char>(ch);
    }
    return ch;
  }
  std::streamsize xsputn(const char* text, std::streamsize count) override {
    for (std::streamsize i = 0; i < count; ++i) overflow(text[i]);
    return count;
  }

 private:
  void Emit() {
    poll_->Line(log_, line_);
    line_.clear();
  }
  PythonPoll* poll_;
  py::handle log_;
  std::string line_;
};

// A log for the experiment layer: nullptr without a callable.
class PythonLog {
 public:
  PythonLog(PythonPoll* poll, py::handle log)
      : buffer_(poll, log), stream_(&buffer_), enabled_(!log.is_none()) {}
  std::ostream* stream() { return enabled_ ? &stream_ : nullptr; }
  void Finish() { buffer_.Finish(); }

 private:
  LineBuffer buffer_;
  std::ostream stream_;
  bool enabled_;
};

// Runs `work` with the GIL released, Ctrl-C observed by `poll`; a
// KeyboardInterrupt or an exception of the log callable is raised again.
template <typename Work>
auto Observed(PythonPoll* poll, PythonLog* log, Work&& work) {
  try {
    auto result = [&] {
      py::gil_scoped_release release;
      return work();
    }();
    log->Finish();
    if (poll->failed()) poll->Rethrow();
    return result;
  } catch (const RunInterrupted&) {
    log->Finish();
    if (poll->failed()) poll->Rethrow();
    PyErr_SetString(PyExc_KeyboardInterrupt, "the run was interrupted");
    throw py::error_already_set();
  }
}

py::dict TaskDict(const ExperimentTask& task) {
  py::dict row;
  row["index"] = task.index;
  row["vacancy_concentration"] = task.vacancy_concentration;
  row["realization"] = task.realization;
  row["seed"] = task.seed;
  row["directory"] = task.directory;
  return row;
}

}  // namespace

void RegisterExperiment(py::module_& m) {
  m.def(
      "run",
      [](const ExperimentConfig& config, const std::string& out,
         bool overwrite, const std::vector<int>& tasks, py::object log,
         double interval) {
        ConfigureProcessForRelaxation();
        PythonPoll poll(py::none(), interval, config.relax.force_tolerance);
        PythonLog python_log(&poll, log);
        RunOptions options;
        options.out_dir = out;
        options.overwrite = overwrite;
        options.log = python_log.stream();
        options.tasks = tasks;
        options.observer = [&poll](const TracePoint& point) {
          return poll.Observe(point.iteration, point.seconds, point.energy,
                              point.max_force);
        };
        const RunReport report = Observed(
            &poll, &python_log, [&] { return RunExperiment(config, options); });
        py::dict result;
        result["tasks"] = report.tasks;
        result["skipped"] = report.skipped;
        result["busy"] = report.busy;
        result["converged"] = report.converged;
        py::list summaries;
        for (const RealizationResult& r : report.results) {
          summaries.append(SummaryObject(r));
        }
        result["results"] = summaries;
        return result;
      },
      py::arg("config"), py::arg("out"), py::arg("overwrite"),
      py::arg("tasks"), py::arg("log"), py::arg("interval"));

  m.def(
      "parse_task_selection",
      [](const std::string& text, int num_tasks) {
        return ParseTaskSelection(text, num_tasks);
      },
      py::arg("text"), py::arg("num_tasks"));

  m.def(
      "compare",
      [](const ExperimentConfig& config, const std::vector<std::string>& names,
         const std::string& out, bool overwrite, py::object log) {
        std::vector<MinimizerType> minimizers;
        for (const std::string& name : names) {
          MinimizerType type;
          if (!StringToMinimizerType(name, &type)) {
            std::string allowed;
            for (const std::string& n : MinimizerTypeNames()) {
              allowed += (allowed.empty() ? "" : ", ") + n;
            }
            throw py::value_error("minimizers: unknown minimizer '" + name +
                                  "'; allowed: " + allowed);
          }
          minimizers.push_back(type);
        }
        ExperimentConfig quiet = config;
        quiet.relax.display.quiet = true;
        ConfigureProcessForRelaxation();
        PythonPoll poll(py::none(), 0.1, config.relax.force_tolerance);
        PythonLog python_log(&poll, log);
        const std::vector<ComparisonRow> rows =
            Observed(&poll, &python_log, [&] {
              return RunComparison(quiet, minimizers, out, overwrite,
                                   python_log.stream());
            });
        py::list result;
        for (const ComparisonRow& row : rows) {
          py::dict d;
          d["minimizer"] = MinimizerTypeToString(row.minimizer);
          d["vacancy_concentration"] = row.vacancy_concentration;
          d["realizations"] = row.realizations;
          d["converged"] = row.converged;
          d["iterations"] = row.iterations;
          d["evaluations"] = row.evaluations;
          d["wall_seconds"] = row.wall_seconds;
          d["ms_per_iteration"] = row.ms_per_iteration;
          d["energy_per_spring"] = row.energy_per_spring;
          d["energy_per_spring_error"] = row.energy_per_spring_error;
          d["max_force"] = row.max_force;
          d["width_saturation"] = row.width_saturation;
          d["hurst"] = row.hurst;
          result.append(d);
        }
        return py::make_tuple(
            result, ComparisonTable(rows, config.analysis.scaling.q));
      },
      py::arg("config"), py::arg("minimizers"), py::arg("out"),
      py::arg("overwrite"), py::arg("log"));

  m.def(
      "collect",
      [](const std::string& out) {
        const std::string config_path = out + "/config.yaml";
        if (!PathExists(config_path)) {
          throw AnalyzeInputError(out +
                                  ": not a gelnet run directory (no "
                                  "config.yaml)");
        }
        const ExperimentConfig config = LoadExperimentConfig(config_path, {});
        CollectReport report;
        {
          py::gil_scoped_release release;
          report = CollectExperiment(config, out, CollectScope::kEverything);
        }
        py::dict result;
        result["tasks"] = report.tasks;
        result["complete"] = report.complete;
        py::list missing, running;
        for (const ExperimentTask& task : report.missing) {
          missing.append(TaskDict(task));
        }
        for (const ExperimentTask& task : report.running) {
          running.append(TaskDict(task));
        }
        result["missing"] = missing;
        result["running"] = running;
        result["corrupt"] = report.corrupt;
        return result;
      },
      py::arg("out"));

  m.def(
      "task_states",
      [](const ExperimentConfig& config, const std::string& out) {
        py::list rows;
        const bool exists = PathExists(out);
        for (const ExperimentTask& task : ExperimentTasks(config)) {
          py::dict row = TaskDict(task);
          row["state"] = exists ? TaskStateToString(TaskStateIn(out, task))
                                : TaskStateToString(TaskState::kPending);
          rows.append(row);
        }
        return rows;
      },
      py::arg("config"), py::arg("out"));

  m.def(
      "analyze_run",
      [](const std::string& run_dir, const std::string& out,
         const std::vector<std::string>& overrides, py::object log) {
        PythonPoll poll(py::none(), 0.1, 1.0);
        PythonLog python_log(&poll, log);
        return Observed(&poll, &python_log, [&] {
          return AnalyzeRunDirectory(run_dir, out, overrides,
                                     python_log.stream());
        });
      },
      py::arg("run_dir"), py::arg("out"), py::arg("overrides"),
      py::arg("log"));

  m.def(
      "analyze_image_file",
      [](const std::string& path, const std::string& out,
         const std::vector<std::string>& overrides,
         std::optional<double> pixel_size, int channel) {
        const AnalysisOptions options = FileAnalysisOptions(overrides);
        if (pixel_size) PositiveArg(*pixel_size, "pixel_size");
        ImageFileAnalysis result;
        {
          py::gil_scoped_release release;
          result = AnalyzeImageFile(path, out, options, pixel_size, channel,
                                    overrides);
        }
        return py::make_tuple(py::cast(std::move(result.file)),
                              py::cast(std::move(result.analysis)));
      },
      py::arg("path"), py::arg("out"), py::arg("overrides"),
      py::arg("pixel_size"), py::arg("channel"));

  m.def(
      "analyze_profile_file",
      [](const std::string& path, const std::string& out,
         const std::vector<std::string>& overrides) {
        const AnalysisOptions options = FileAnalysisOptions(overrides);
        py::gil_scoped_release release;
        return AnalyzeProfileFile(path, out, options);
      },
      py::arg("path"), py::arg("out"), py::arg("overrides"));
}

}  // namespace python
}  // namespace gelnet
