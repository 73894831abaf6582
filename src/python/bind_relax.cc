// gelnet.relax: Relax() with the GIL released, progress reported to a Python
// callback, Ctrl-C as a cooperative stop (Termination::kInterrupted), and
// the summary with the fields of summary.yaml.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "io/summary_file.h"
#include "python/common.h"
#include "relax/relaxer.h"
#include "util/version.h"

namespace gelnet {
namespace python {

// ---------------------------------------------------------------------------
// PythonPoll

PythonPoll::PythonPoll(py::object progress, double interval,
                       double force_tolerance)
    : progress_(std::move(progress)),
      interval_(interval),
      force_tolerance_(force_tolerance) {}

PythonPoll::~PythonPoll() { Clear(); }

void PythonPoll::Keep() {
  PyErr_Fetch(&error_, &error_value_, &error_traceback_);
  interrupted_ = error_ != nullptr &&
                 PyErr_GivenExceptionMatches(error_, PyExc_KeyboardInterrupt);
}

void PythonPoll::Clear() {
  Py_XDECREF(error_);
  Py_XDECREF(error_value_);
  Py_XDECREF(error_traceback_);
  error_ = error_value_ = error_traceback_ = nullptr;
}

void PythonPoll::Rethrow() {
  PyErr_Restore(error_, error_value_, error_traceback_);
  error_ = error_value_ = error_traceback_ = nullptr;
  throw py::error_already_set();
}

// What a progress callback receives.
struct RelaxProgress {
  int64_t iteration = 0;
  double seconds = 0.0;
  double energy = 0.0;
  double max_force = 0.0;
  double force_tolerance = 0.0;
  // log(F_0 / F_low) / log(F_0 / tolerance), clipped to [0, 1], F_0 the
  // first iteration's max force and F_low the lowest so far: how far the
  // max force has come on a log scale towards the tolerance, never going
  // back (a progress bar's position).
  double fraction = 0.0;
  bool final = false;
};

bool PythonPoll::Observe(int64_t iteration, double seconds, double energy,
                         double max_force) {
  if (failed()) return true;
  if (first_force_ < 0.0 || iteration == 0) {
    first_force_ = lowest_force_ = max_force;
  }
  lowest_force_ = std::min(lowest_force_, max_force);
  const double now = std::chrono::duration<double>(
                         std::chrono::steady_clock::now().time_since_epoch())
                         .count();
  if (last_poll_ >= 0.0 && now - last_poll_ < interval_) return false;
  last_poll_ = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    Keep();
    return true;
  }
  if (progress_.is_none()) return false;
  RelaxProgress report;
  report.iteration = iteration;
  report.seconds = seconds;
  report.energy = energy;
  report.max_force = max_force;
  report.force_tolerance = force_tolerance_;
  const double span = std::log(first_force_ / force_tolerance_);
  report.fraction =
      lowest_force_ < force_tolerance_
          ? 1.0
          : (span > 0.0 && std::isfinite(span)
                 ? std::clamp(std::log(first_force_ / lowest_force_) / span,
                              0.0, 1.0)
                 : 0.0);
  try {
    const py::object answer = progress_(report);
    // A callback that returns True asks to stop (not an error).
    if (py::isinstance<py::bool_>(answer) && answer.cast<bool>()) return true;
  } catch (py::error_already_set& e) {
    e.restore();
    Keep();
    return true;
  }
  return false;
}

void PythonPoll::Line(py::handle log, const std::string& line) {
  if (log.is_none()) return;
  py::gil_scoped_acquire gil;
  if (failed()) return;
  try {
    log(line);
  } catch (py::error_already_set& e) {
    e.restore();
    Keep();
  }
}

// ---------------------------------------------------------------------------
// The summary: summary.yaml's fields, in its order (io/summary_file.cc,
// SummaryYaml), typed. tests/python/test_relax.py checks that the keys are
// those of a summary.yaml the CLI writes.

namespace {

py::dict SummaryDict(const RealizationResult& result) {
  const RelaxSummary& relax = result.relax;
  py::dict d;
  d["seed"] = result.seed;
  d["experiment_seed"] = result.experiment_seed;
  d["gelnet_commit"] = GelnetCommit();
  d["vacancy_concentration"] = result.vacancy_concentration;
  d["realization"] = result.realization;
  d["lx"] = result.lx;
  d["ly"] = result.ly;
  d["vacancies"] = result.vacancies;
  d["discarded_nodes"] = result.discarded_nodes;
  d["nodes"] = result.nodes;
  d["free_nodes"] = result.free_nodes;
  d["springs"] = result.springs;
  d["minimizer"] = MinimizerTypeToString(relax.minimizer);
  d["threads"] = result.threads;
  d["lbfgs_rank"] = result.lbfgs_rank;
  d["iterations"] = relax.iterations;
  d["restarts"] = relax.restarts;
  d["evaluations"] = relax.evaluations;
  d["gradient_evaluations"] = relax.gradient_evaluations;
  d["initial_energy"] = relax.initial_energy;
  d["energy"] = relax.energy;
  d["energy_per_spring"] =
      result.springs > 0 ? relax.energy / result.springs : 0.0;
  if (result.gravity != 0.0) {
    d["gravity"] = result.gravity;
    d["gravity_energy"] = relax.gravity_energy;
  }
  d["max_force"] = relax.max_force;
  d["force_tolerance"] = relax.force_tolerance;
  d["converged"] = relax.converged;
  d["termination"] = TerminationToString(relax.termination);
  d["termination_message"] = relax.termination_message;
  d["wall_seconds"] = relax.wall_seconds;
  py::dict timing;
  timing["network_build_seconds"] = result.network_build_seconds;
  timing["preprocessor_seconds"] = relax.preprocessor_seconds;
  timing["evaluation_seconds"] = relax.evaluation_seconds;
  timing["line_search_seconds"] = relax.line_search_seconds;
  timing["minimizer_other_seconds"] = relax.minimizer_other_seconds;
  timing["postprocessor_seconds"] = relax.postprocessor_seconds;
  d["timing"] = timing;
  py::dict preconditioner;
  preconditioner["warmup_iterations"] = relax.warmup_iterations;
  preconditioner["factorizations"] = relax.factorizations;
  preconditioner["full_factorizations"] = relax.full_factorizations;
  preconditioner["factor_nonzeros"] = relax.factor_nonzeros;
  preconditioner["factorization_seconds"] = relax.linear_solver_seconds;
  preconditioner["solve_seconds"] = relax.solve_seconds;
  preconditioner["floppy_nodes"] = relax.floppy_nodes;
  preconditioner["rigidity_seconds"] = relax.rigidity_seconds;
  preconditioner["flow_steps"] = relax.flow_steps;
  preconditioner["flow_rejected_steps"] = relax.flow_rejected_steps;
  preconditioner["flow_time"] = relax.flow_time;
  preconditioner["hessian_vector_products"] = relax.hessian_vector_products;
  preconditioner["rejected_steps"] = relax.rejected_steps;
  py::list refreshes;
  for (const RelaxSummary::Refresh& refresh : relax.refreshes) {
    py::dict r;
    r["iteration"] = refresh.iteration;
    r["energy_before"] = refresh.energy_before;
    r["energy_after"] = refresh.energy_after;
    r["max_force"] = refresh.max_force;
    refreshes.append(r);
  }
  preconditioner["refreshes"] = refreshes;
  d["preconditioner"] = preconditioner;
  py::dict checkpoints;
  checkpoints["resumed"] = relax.resumed;
  checkpoints["resumed_at_iteration"] = relax.resumed_at_iteration;
  checkpoints["written"] = relax.checkpoints;
  d["checkpoints"] = checkpoints;
  return d;
}

}  // namespace

py::object SummaryObject(const RealizationResult& result) {
  std::vector<TracePoint> trace = result.relax.trace;
  return py::module_::import("gelnet._results")
      .attr("Summary")(SummaryDict(result), SummaryYaml(result),
                       Owned(std::move(trace)));
}

namespace {

// The result of one relaxation of `holder`'s network with the options of
// `config` (its relax: section): (displacement (N, 2), summary).
py::tuple RelaxNetwork(std::shared_ptr<PyNetwork> holder, py::handle config,
                       py::handle displacement, py::object progress,
                       py::object log, double interval) {
  const Network& network = holder->network;
  if (network.num_free_nodes() == 0) {
    throw py::value_error(
        "the network has no free nodes (" + std::to_string(network.num_nodes()) +
        " nodes, all fixed; vacancy_concentration " +
        std::string(py::str(py::float_(network.vacancy_concentration))) +
        " left none above the substrate): nothing to relax");
  }
  const ExperimentConfig& experiment = ConfigArg(config);
  const RelaxOptions options = experiment.relax;
  std::vector<double> u;
  if (!displacement.is_none()) {
    u = DisplacementArg(network, displacement);
  }
  if (!(interval >= 0.0)) {
    throw py::value_error("progress_interval must be >= 0, got " +
                          std::string(py::str(py::float_(interval))));
  }
  ConfigureProcessForRelaxation();
  PythonPoll poll(progress, interval, options.force_tolerance);
  ProgressSink sink;
  if (!log.is_none()) {
    sink = [&poll, &log](const std::string& line) { poll.Line(log, line); };
  }
  const IterationObserver observer = [&poll](const TracePoint& point) {
    return poll.Observe(point.iteration, point.seconds, point.energy,
                        point.max_force);
  };
  RealizationResult result;
  result.experiment_seed = holder->experiment_seed;
  result.seed = network.seed;
  result.vacancy_concentration = network.vacancy_concentration;
  result.realization = holder->realization;
  result.lx = network.lx;
  result.ly = network.ly;
  result.vacancies = network.vacancies;
  result.discarded_nodes = network.discarded_nodes;
  result.nodes = network.num_nodes();
  result.free_nodes = network.num_free_nodes();
  result.springs = network.num_springs();
  result.gravity = network.gravity;
  result.threads = options.threads;
  result.lbfgs_rank = options.line_search.lbfgs_rank;
  result.network_build_seconds = holder->build_seconds;
  {
    py::gil_scoped_release release;
    result.relax =
        Relax(network, options, &u, sink, nullptr, nullptr, observer);
  }
  const bool callback_failed = poll.failed();
  if (poll.failed()) {
    // Ctrl-C (or a KeyboardInterrupt from the callback) is the stop the
    // summary reports; any other exception of the callback is raised.
    if (!poll.interrupted()) poll.Rethrow();
    poll.Clear();
  }
  // The final report, unless the callback itself raised (then it has seen
  // enough); a KeyboardInterrupt there does not lose the result either.
  if (!progress.is_none() && !callback_failed) {
    RelaxProgress report;
    report.iteration = result.relax.iterations;
    report.seconds = result.relax.wall_seconds;
    report.energy = result.relax.energy;
    report.max_force = result.relax.max_force;
    report.force_tolerance = options.force_tolerance;
    report.fraction = result.relax.converged ? 1.0 : 0.0;
    if (!result.relax.converged && !result.relax.trace.empty()) {
      double first = result.relax.trace.front().max_force;
      double lowest = result.relax.max_force;
      for (const TracePoint& point : result.relax.trace) {
        lowest = std::min(lowest, point.max_force);
      }
      const double span = std::log(first / options.force_tolerance);
      if (span > 0.0 && std::isfinite(span)) {
        report.fraction =
            std::clamp(std::log(first / lowest) / span, 0.0, 1.0);
      }
    }
    report.final = true;
    try {
      progress(report);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_KeyboardInterrupt)) throw;
    }
  }
  return py::make_tuple(
      Owned(std::move(u), {static_cast<py::ssize_t>(network.num_nodes()), 2}),
      SummaryObject(result));
}

}  // namespace

void RegisterRelax(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(TracePoint, iteration, seconds, energy, max_force);
  py::class_<RelaxProgress>(m, "RelaxProgress", R"doc(
What a progress callback of gelnet.relax receives, at most every
progress_interval seconds and once at the end (final True).

iteration, seconds, energy (total), max_force (over the free coordinates),
force_tolerance, and fraction: log(F0/Flow) / log(F0/tolerance) in [0, 1], how
far the lowest max force so far has come on a log scale towards the
tolerance (it never goes back: a progress bar's position).
)doc")
      .def_readonly("iteration", &RelaxProgress::iteration)
      .def_readonly("seconds", &RelaxProgress::seconds)
      .def_readonly("energy", &RelaxProgress::energy)
      .def_readonly("max_force", &RelaxProgress::max_force)
      .def_readonly("force_tolerance", &RelaxProgress::force_tolerance)
      .def_readonly("fraction", &RelaxProgress::fraction)
      .def_readonly("final", &RelaxProgress::final)
      .def("__repr__", [](const RelaxProgress& p) {
        char text[200];
        std::snprintf(text, sizeof(text),
                      "<gelnet.RelaxProgress iteration %lld, %.3f s, E "
                      "%.12g, max force %.3e (%.0f%%)%s>",
                      static_cast<long long>(p.iteration), p.seconds, p.energy,
                      p.max_force, 100.0 * p.fraction,
                      p.final ? ", final" : "");
        return std::string(text);
      });

  m.def("relax", &RelaxNetwork, py::arg("network"), py::arg("config"),
        py::arg("displacement"), py::arg("progress"), py::arg("log"),
        py::arg("progress_interval"),
        "Relax(): (displacement (N, 2), summary); gelnet.relax wraps it.");
  m.def("minimizers", &MinimizerTypeNames,
        "The minimisers' names (relax.minimizer).");
  m.def("terminations", &TerminationNames,
        "Every termination a summary may report.");
  m.def("trace_dtype", [] { return py::dtype::of<TracePoint>(); });
}

}  // namespace python
}  // namespace gelnet
