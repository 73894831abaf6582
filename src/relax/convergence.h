// The convergence criterion and progress reporting shared by every minimiser
// (docs/model.md, "Relaxation"): converged when max |dE/dx| over free
// coordinates is below RelaxOptions::force_tolerance.
#ifndef GELNET_RELAX_CONVERGENCE_H_
#define GELNET_RELAX_CONVERGENCE_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "relax/relaxer.h"

namespace gelnet {

// The stop test every minimiser makes at an iterate, in this order:
// `converged` (the force criterion, or an observer's stop request:
// Observe() returned true) gives kForceTolerance, then
// `function_tolerance_met` kFunctionTolerance, `iterations_used_up`
// kMaxIterations and `time_used_up()` kMaxWallSeconds; std::nullopt when
// none holds and the minimiser goes on. `time_used_up` is called only when
// the tests before it fail (it reads the clock).
template <typename TimeUsedUp>
std::optional<Termination> StopTest(bool converged, bool function_tolerance_met,
                                    bool iterations_used_up,
                                    TimeUsedUp&& time_used_up) {
  if (converged) return Termination::kForceTolerance;
  if (function_tolerance_met) return Termination::kFunctionTolerance;
  if (iterations_used_up) return Termination::kMaxIterations;
  if (time_used_up()) return Termination::kMaxWallSeconds;
  return std::nullopt;
}

// The termination messages of newton and newton_trust_region (Ceres'
// wording for the limits) for the terminations StopTest() returns.
const char* StopMessage(Termination termination);

// FIRE's and paper_lbfgs' sentence for a termination StopTest() returns,
// naming `minimizer` and the max force, e.g. "FIRE met the force tolerance:
// max force 9.876e-11 < 1.0e-10."
std::string StopSentence(const char* minimizer, Termination termination,
                         const RelaxOptions& options, double max_force);

class ConvergenceMonitor {
 public:
  // num_springs normalises the printed energy.
  ConvergenceMonitor(const RelaxOptions& options, int64_t num_springs,
                     ProgressSink progress);

  // Records the state after `iteration` (the total energy, every spring
  // included, and the max free force); prints a progress line when the
  // progress interval has passed. Returns true once the force criterion holds,
  // or once the observer (set_observer) has asked to stop: the minimiser then
  // ends as on convergence and Relax() reports Termination::kInterrupted.
  // `accepted_step` is false for an iteration that left the point
  // unchanged (a rejected trust-region step): it takes no part in the
  // function-tolerance test.
  bool Observe(int64_t iteration, double energy, double max_force,
               bool accepted_step = true);

  // True once one iteration changed the total energy by at most
  // RelaxOptions::function_tolerance |E| (never with function_tolerance 0).
  // The test is on the total energy, not on a minimiser's re-referenced
  // cost, whose magnitude is only the decrease since the last restart.
  bool function_tolerance_met() const { return function_tolerance_met_; }

  // StopTest() at `iteration` (this session's count, as given to Observe())
  // with this monitor's function tolerance and clock and the limits
  // RelaxOptions::max_iterations and max_wall_seconds; `converged` is what
  // Observe() returned for the iterate (false where it was not observed).
  std::optional<Termination> StopTest(bool converged, int64_t iteration,
                                      const RelaxOptions& options) const;

  // Prints a last progress line for the final state (unless quiet).
  void Finish();

  double ElapsedSeconds() const;

  // The force below which Observe() returns true (a warm-up phase may use a
  // looser one than RelaxOptions::force_tolerance).
  void set_force_tolerance(double force) { force_tolerance_ = force; }

  // The sampled history (see RelaxSummary::trace); Finish() adds the last
  // state.
  const std::vector<TracePoint>& trace() const { return trace_; }

  // Continuing a checkpoint: the minimiser counts its iterations from 0
  // again, and the monitor reports, traces and checkpoints totals (its
  // iteration plus `checkpoint.iterations`, its time plus
  // `checkpoint.wall_seconds`), starting from the checkpoint's trace.
  void Resume(const RelaxCheckpoint& checkpoint);
  // The checkpoint given to Resume(), or nullptr: a minimiser that continues
  // exactly reads its state there.
  const RelaxCheckpoint* resumed_from() const { return resumed_from_; }

  // Checkpoints: every `seconds` of this session, at the first Observe()
  // after, if a minimiser has set a capture, `sink` gets a checkpoint. The
  // capture fills the displacement, the session's evaluations and restarts
  // and the minimiser's state; the monitor adds the totals, the trace and
  // `base` (minimiser, initial energy, earlier sessions' counts).
  using CheckpointCapture = std::function<void(RelaxCheckpoint* checkpoint)>;
  void EnableCheckpoints(double seconds, CheckpointSink sink,
                         const RelaxCheckpoint& base);
  void set_checkpoint_capture(CheckpointCapture capture) {
    capture_ = std::move(capture);
  }
  // Integers that a minimiser running another one inside it
  // (preconditioned_lbfgs's plain warm-up) puts into every checkpoint's
  // state_integers, after the inner minimiser's capture: which phase the
  // run is in, and what the resumed run needs of the phases before.
  void set_checkpoint_outer_state(std::vector<int64_t> state_integers) {
    outer_state_ = std::move(state_integers);
  }
  int checkpoints_written() const { return checkpoints_written_; }

  // Relax()'s IterationObserver: called at every Observe() until it returns
  // true; from then on stop_requested() and every Observe() return true.
  void set_observer(IterationObserver observer) {
    observer_ = std::move(observer);
  }
  bool stop_requested() const { return stop_requested_; }

 private:
  void Print(const char* tag);

  double force_tolerance_;
  double function_tolerance_;
  bool function_tolerance_met_ = false;
  bool has_previous_ = false;
  int64_t previous_iteration_ = 0;
  double previous_energy_ = 0.0;
  double progress_interval_seconds_;
  bool trace_every_iteration_;
  bool quiet_;
  int64_t num_springs_;
  ProgressSink progress_;
  std::chrono::steady_clock::time_point start_;
  double last_print_seconds_ = 0.0;
  int64_t last_print_iteration_ = 0;
  int64_t iteration_ = 0;
  double energy_ = 0.0;
  double max_force_ = 0.0;
  std::vector<TracePoint> trace_;
  // Resume() offsets.
  int64_t iteration_offset_ = 0;
  double seconds_offset_ = 0.0;
  // Checkpoints.
  double checkpoint_seconds_ = 0.0;
  double last_checkpoint_seconds_ = 0.0;
  CheckpointSink sink_;
  CheckpointCapture capture_;
  std::vector<int64_t> outer_state_;
  RelaxCheckpoint base_;
  int checkpoints_written_ = 0;
  const RelaxCheckpoint* resumed_from_ = nullptr;
  IterationObserver observer_;
  bool stop_requested_ = false;
};

}  // namespace gelnet

#endif  // GELNET_RELAX_CONVERGENCE_H_
