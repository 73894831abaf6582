#include "relax/convergence.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace gelnet {

const char* StopMessage(Termination termination) {
  switch (termination) {
    case Termination::kForceTolerance:
      return "max force below force_tolerance";
    case Termination::kFunctionTolerance:
      return "function tolerance reached";
    case Termination::kMaxIterations:
      return "Maximum number of iterations reached.";
    case Termination::kMaxWallSeconds:
      return "Maximum solver time reached.";
    default:
      break;
  }
  return TerminationToString(termination);
}

std::string StopSentence(const char* minimizer, Termination termination,
                         const RelaxOptions& options, double max_force) {
  char buffer[256];
  switch (termination) {
    case Termination::kForceTolerance:
      std::snprintf(buffer, sizeof(buffer),
                    "%s met the force tolerance: max force %.3e < %.1e.",
                    minimizer, max_force, options.force_tolerance);
      break;
    case Termination::kFunctionTolerance:
      std::snprintf(buffer, sizeof(buffer),
                    "%s met the function tolerance %g with max force %.3e.",
                    minimizer, options.function_tolerance, max_force);
      break;
    case Termination::kMaxIterations:
      std::snprintf(buffer, sizeof(buffer),
                    "%s reached the iteration limit of %.0f with max force "
                    "%.3e.",
                    minimizer, static_cast<double>(options.max_iterations),
                    max_force);
      break;
    case Termination::kMaxWallSeconds:
      std::snprintf(buffer, sizeof(buffer),
                    "%s reached the wall-clock limit of %g s with max force "
                    "%.3e.",
                    minimizer, options.max_wall_seconds, max_force);
      break;
    default:
      std::snprintf(buffer, sizeof(buffer), "%s: %s with max force %.3e.",
                    minimizer, TerminationToString(termination), max_force);
      break;
  }
  return buffer;
}

ConvergenceMonitor::ConvergenceMonitor(const RelaxOptions& options,
                                       int64_t num_springs,
                                       ProgressSink progress)
    : force_tolerance_(options.force_tolerance),
      function_tolerance_(options.function_tolerance),
      progress_interval_seconds_(options.display.progress_interval_seconds),
      trace_every_iteration_(options.display.trace_every_iteration),
      quiet_(options.display.quiet || !progress),
      num_springs_(num_springs > 0 ? num_springs : 1),
      progress_(std::move(progress)),
      start_(std::chrono::steady_clock::now()) {}

double ConvergenceMonitor::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start_)
      .count();
}

void ConvergenceMonitor::Resume(const RelaxCheckpoint& checkpoint) {
  resumed_from_ = &checkpoint;
  iteration_offset_ = checkpoint.iterations;
  seconds_offset_ = checkpoint.wall_seconds;
  trace_ = checkpoint.trace;
  last_print_iteration_ = checkpoint.iterations;
}

void ConvergenceMonitor::EnableCheckpoints(double seconds, CheckpointSink sink,
                                           const RelaxCheckpoint& base) {
  checkpoint_seconds_ = seconds;
  sink_ = std::move(sink);
  base_ = base;
}

bool ConvergenceMonitor::Observe(int64_t session_iteration, double energy,
                                 double max_force, bool accepted_step) {
  const int64_t iteration = iteration_offset_ + session_iteration;
  if (function_tolerance_ > 0.0 && accepted_step && has_previous_ &&
      iteration > previous_iteration_ &&
      std::fabs(energy - previous_energy_) <=
          function_tolerance_ * std::fabs(energy)) {
    function_tolerance_met_ = true;
  }
  if (!has_previous_ || (accepted_step && iteration > previous_iteration_)) {
    has_previous_ = true;
    previous_iteration_ = iteration;
    previous_energy_ = energy;
  }
  iteration_ = iteration;
  energy_ = energy;
  max_force_ = max_force;
  const double session_seconds = ElapsedSeconds();
  const double seconds = seconds_offset_ + session_seconds;
  // Every iteration, or a point when the iteration or the time has grown by
  // 2%; never an iteration twice (a restarted segment, or the phase after a
  // warm-up, observes its first iteration again, possibly much later, after
  // a factorisation: kept once).
  const bool record =
      trace_.empty() || (iteration > trace_.back().iteration &&
                         (trace_every_iteration_ ||
                          iteration >= trace_.back().iteration * 1.02 + 1 ||
                          seconds >= trace_.back().seconds * 1.02 + 0.01));
  if (record) {
    trace_.push_back({iteration, seconds, energy, max_force});
  }
  if (!quiet_) {
    if (session_iteration == 0 ||
        session_seconds - last_print_seconds_ >= progress_interval_seconds_) {
      Print(session_iteration == 0 && iteration_offset_ > 0 ? " (resumed)"
                                                            : "");
    }
  }
  if (checkpoint_seconds_ > 0.0 && sink_ && capture_ && session_iteration > 0 &&
      session_seconds - last_checkpoint_seconds_ >= checkpoint_seconds_) {
    RelaxCheckpoint checkpoint = base_;
    capture_(&checkpoint);
    if (!outer_state_.empty()) checkpoint.state_integers = outer_state_;
    checkpoint.iterations = iteration;
    checkpoint.evaluations += base_.evaluations;
    checkpoint.restarts += base_.restarts;
    checkpoint.wall_seconds = seconds;
    checkpoint.trace = trace_;
    if (checkpoint.trace.empty() ||
        checkpoint.trace.back().iteration != iteration) {
      checkpoint.trace.push_back({iteration, seconds, energy, max_force});
    }
    sink_(checkpoint);
    ++checkpoints_written_;
    last_checkpoint_seconds_ = ElapsedSeconds();
  }
  if (observer_ && !stop_requested_ &&
      observer_(TracePoint{iteration, seconds, energy, max_force})) {
    stop_requested_ = true;
  }
  return stop_requested_ || max_force < force_tolerance_;
}

std::optional<Termination> ConvergenceMonitor::StopTest(
    bool converged, int64_t iteration, const RelaxOptions& options) const {
  return gelnet::StopTest(
      converged, function_tolerance_met_, iteration >= options.max_iterations,
      [&] { return ElapsedSeconds() >= options.max_wall_seconds; });
}

void ConvergenceMonitor::Finish() {
  if (!trace_.empty() && trace_.back().iteration != iteration_) {
    trace_.push_back(
        {iteration_, seconds_offset_ + ElapsedSeconds(), energy_, max_force_});
  }
  if (!quiet_ && last_print_iteration_ != iteration_) Print(" (final)");
}

void ConvergenceMonitor::Print(const char* tag) {
  const double elapsed = ElapsedSeconds();
  const double interval = elapsed - last_print_seconds_;
  const double rate =
      interval > 0.0 ? (iteration_ - last_print_iteration_) / interval : 0.0;
  char line[256];
  std::snprintf(line, sizeof(line),
                "  iter %8lld  E/spring %.12e  max force %.3e  elapsed %8.1f s"
                "  rate %7.1f it/s%s",
                static_cast<long long>(iteration_), energy_ / num_springs_,
                max_force_, seconds_offset_ + elapsed, rate, tag);
  progress_(line);
  last_print_seconds_ = elapsed;
  last_print_iteration_ = iteration_;
}

}  // namespace gelnet
