#include "relax/relaxer.h"

#include <malloc.h>
#include <cmath>
#include <cstdio>

#include <limits>
#include <mutex>
#include <stdexcept>

#include "glog/logging.h"

#include "relax/convergence.h"
#include "relax/kernels/energy.h"
#include "relax/minimizers/registry.h"

namespace gelnet {
namespace {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

constexpr EnumName<Termination> kTerminationNames[] = {
    {Termination::kForceTolerance, "force_tolerance"},
    {Termination::kFunctionTolerance, "function_tolerance"},
    {Termination::kMaxIterations, "max_iterations"},
    {Termination::kMaxWallSeconds, "max_wall_seconds"},
    {Termination::kMaxEvaluations, "max_evaluations"},
    {Termination::kStalled, "stalled"},
    {Termination::kInterrupted, "interrupted"},
};
constexpr EnumName<PreconditionerType> kPreconditionerNames[] = {
    {PreconditionerType::kCholeskyClipped, "cholesky_clipped"},
    {PreconditionerType::kJacobi, "jacobi"},
};
constexpr EnumName<ShiftScope> kShiftScopeNames[] = {
    {ShiftScope::kAll, "all"},
    {ShiftScope::kFloppy, "floppy"},
};
constexpr EnumName<FactorOrdering> kOrderingNames[] = {
    {FactorOrdering::kMetis, "metis"},
    {FactorOrdering::kAmd, "amd"},
};
constexpr EnumName<FactorPrecision> kPrecisionNames[] = {
    {FactorPrecision::kSingle, "single"},
    {FactorPrecision::kDouble, "double"},
    {FactorPrecision::kHalf, "half"},
};
constexpr EnumName<NonlinearCgType> kNonlinearCgNames[] = {
    {NonlinearCgType::kFletcherReeves, "fletcher_reeves"},
    {NonlinearCgType::kPolakRibiere, "polak_ribiere"},
    {NonlinearCgType::kHestenesStiefel, "hestenes_stiefel"},
};
constexpr EnumName<TrustRegionStrategy> kTrustRegionNames[] = {
    {TrustRegionStrategy::kLevenbergMarquardt, "levenberg_marquardt"},
    {TrustRegionStrategy::kDogleg, "dogleg"},
};
constexpr EnumName<LineSearchType> kLineSearchNames[] = {
    {LineSearchType::kWolfe, "wolfe"},
    {LineSearchType::kArmijo, "armijo"},
};
constexpr EnumName<LineSearchInterpolation> kInterpolationNames[] = {
    {LineSearchInterpolation::kCubic, "cubic"},
    {LineSearchInterpolation::kQuadratic, "quadratic"},
    {LineSearchInterpolation::kBisection, "bisection"},
};

template <typename Enum, size_t M>
const char* ToName(const EnumName<Enum> (&table)[M], Enum value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

template <typename Enum, size_t M>
bool FromName(const EnumName<Enum> (&table)[M], const std::string& name,
              Enum* value) {
  for (const auto& entry : table) {
    if (name == entry.name) {
      *value = entry.value;
      return true;
    }
  }
  return false;
}

template <typename Enum, size_t M>
std::vector<std::string> Names(const EnumName<Enum> (&table)[M]) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace

const char* TerminationToString(Termination termination) {
  return ToName(kTerminationNames, termination);
}
bool StringToTermination(const std::string& name, Termination* termination) {
  return FromName(kTerminationNames, name, termination);
}
std::vector<std::string> TerminationNames() { return Names(kTerminationNames); }

const char* MinimizerTypeToString(MinimizerType type) {
  const MinimizerEntry* entry = FindMinimizer(type);
  return entry != nullptr ? entry->name : "unknown";
}
bool StringToMinimizerType(const std::string& name, MinimizerType* type) {
  for (const MinimizerEntry& entry : MinimizerTable()) {
    if (name == entry.name) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}
std::vector<std::string> MinimizerTypeNames() {
  std::vector<std::string> names;
  for (const MinimizerEntry& entry : MinimizerTable()) {
    names.emplace_back(entry.name);
  }
  return names;
}

const char* PreconditionerTypeToString(PreconditionerType type) {
  return ToName(kPreconditionerNames, type);
}
bool StringToPreconditionerType(const std::string& name,
                                PreconditionerType* type) {
  return FromName(kPreconditionerNames, name, type);
}
std::vector<std::string> PreconditionerTypeNames() {
  return Names(kPreconditionerNames);
}
const char* ShiftScopeToString(ShiftScope scope) {
  return ToName(kShiftScopeNames, scope);
}
bool StringToShiftScope(const std::string& name, ShiftScope* scope) {
  return FromName(kShiftScopeNames, name, scope);
}
std::vector<std::string> ShiftScopeNames() { return Names(kShiftScopeNames); }
const char* FactorOrderingToString(FactorOrdering type) {
  return ToName(kOrderingNames, type);
}
bool StringToFactorOrdering(const std::string& name, FactorOrdering* type) {
  return FromName(kOrderingNames, name, type);
}
std::vector<std::string> FactorOrderingNames() { return Names(kOrderingNames); }
const char* FactorPrecisionToString(FactorPrecision type) {
  return ToName(kPrecisionNames, type);
}
bool StringToFactorPrecision(const std::string& name, FactorPrecision* type) {
  return FromName(kPrecisionNames, name, type);
}
std::vector<std::string> FactorPrecisionNames() {
  return Names(kPrecisionNames);
}

const char* NonlinearCgTypeToString(NonlinearCgType type) {
  return ToName(kNonlinearCgNames, type);
}
bool StringToNonlinearCgType(const std::string& name, NonlinearCgType* type) {
  return FromName(kNonlinearCgNames, name, type);
}
std::vector<std::string> NonlinearCgTypeNames() {
  return Names(kNonlinearCgNames);
}
const char* TrustRegionStrategyToString(TrustRegionStrategy type) {
  return ToName(kTrustRegionNames, type);
}
bool StringToTrustRegionStrategy(const std::string& name,
                                 TrustRegionStrategy* type) {
  return FromName(kTrustRegionNames, name, type);
}
std::vector<std::string> TrustRegionStrategyNames() {
  return Names(kTrustRegionNames);
}

const char* LineSearchTypeToString(LineSearchType type) {
  return ToName(kLineSearchNames, type);
}
bool StringToLineSearchType(const std::string& name, LineSearchType* type) {
  return FromName(kLineSearchNames, name, type);
}
std::vector<std::string> LineSearchTypeNames() {
  return Names(kLineSearchNames);
}

const char* LineSearchInterpolationToString(LineSearchInterpolation type) {
  return ToName(kInterpolationNames, type);
}
bool StringToLineSearchInterpolation(const std::string& name,
                                     LineSearchInterpolation* type) {
  return FromName(kInterpolationNames, name, type);
}
std::vector<std::string> LineSearchInterpolationNames() {
  return Names(kInterpolationNames);
}

std::string RelaxSummary::BriefReport() const {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "%s: %s after %lld iterations (%lld evaluations), E %.12e -> "
                "%.12e, max force %.3e (tolerance %.1e), %.2f s",
                MinimizerTypeToString(minimizer),
                converged ? "converged" : TerminationToString(termination),
                static_cast<long long>(iterations),
                static_cast<long long>(evaluations), initial_energy, energy,
                max_force, force_tolerance, wall_seconds);
  return buffer;
}

// See relaxer.h for what these settings are for.
void ConfigureProcessForRelaxation() {
  static std::once_flag once;
  std::call_once(once, [] {
    FLAGS_minloglevel = google::GLOG_ERROR;
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  });
}

bool MinimizerSupportsCheckpoints(MinimizerType minimizer) {
  switch (minimizer) {
    case MinimizerType::kPaperLbfgs:
    case MinimizerType::kLbfgs:
    case MinimizerType::kFusedLbfgs:
    case MinimizerType::kSteepestDescent:
    case MinimizerType::kNonlinearCg:
    case MinimizerType::kFire:
    case MinimizerType::kPreconditionedLbfgs:
    case MinimizerType::kGradientFlow:
      return true;
    default:
      return false;
  }
}

RelaxSummary Relax(const Network& network, const RelaxOptions& requested,
                   std::vector<double>* displacement,
                   const ProgressSink& progress, const RelaxCheckpoint* resume,
                   const CheckpointSink& checkpoint,
                   const IterationObserver& observer) {
  std::string error;
  if (!requested.IsValid(&error)) throw std::invalid_argument(error);
  // 3D (network.dimension 3): lbfgs (Ceres' line search over the spring
  // residuals, costs written for both dimensions) and preconditioned_lbfgs
  // (the fused energy and the spring Hessian, generic in the dimension; the
  // 2D pebble game of the floppy shift scope is replaced by the uniform
  // shift). The other minimisers run 2D-only code (paper_lbfgs' passes,
  // FIRE's and Newton's kernels, Ceres' trust region over 2D costs).
  if (network.dimension == 3 && requested.minimizer != MinimizerType::kLbfgs &&
      requested.minimizer != MinimizerType::kPreconditionedLbfgs) {
    throw std::invalid_argument(
        std::string("relax.minimizer ") +
        MinimizerTypeToString(requested.minimizer) +
        " relaxes 2D networks only; a 3D network (network.dimension 3) is "
        "relaxed by lbfgs or preconditioned_lbfgs");
  }
  const int64_t dimension = network.dimension == 3 ? 3 : 2;
  const size_t size =
      static_cast<size_t>(dimension) * static_cast<size_t>(network.num_nodes());
  RelaxOptions options = requested;
  if (resume != nullptr) {
    if (resume->minimizer != requested.minimizer) {
      throw std::invalid_argument(
          std::string("the checkpoint is of minimizer ") +
          MinimizerTypeToString(resume->minimizer) + ", the run uses " +
          MinimizerTypeToString(requested.minimizer));
    }
    if (resume->displacement.size() != size) {
      throw std::invalid_argument(
          "the checkpoint has " + std::to_string(resume->displacement.size()) +
          " displacements, the network needs " + std::to_string(size));
    }
    *displacement = resume->displacement;
    // The caps count what the earlier sessions did.
    options.max_iterations = static_cast<int>(
        std::max<int64_t>(0, requested.max_iterations - resume->iterations));
    options.max_restarts =
        std::max(0, requested.max_restarts - resume->restarts);
  }
  if (displacement->empty()) displacement->assign(size, 0.0);
  if (displacement->size() != size) {
    throw std::invalid_argument(
        "displacement has " + std::to_string(displacement->size()) +
        " entries, the network needs " + std::to_string(dimension) +
        " per node = " + std::to_string(size));
  }
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (!network.node_fixed[n]) continue;
    for (int64_t c = 0; c < dimension; ++c) {
      (*displacement)[dimension * n + c] = 0.0;
    }
  }

  RelaxSummary summary;
  summary.minimizer = options.minimizer;
  summary.force_tolerance = options.force_tolerance;
  std::vector<double> gradient;
  summary.initial_energy = NetworkEnergy(network, *displacement, &gradient);

  ConvergenceMonitor monitor(options, network.num_springs(), progress);
  RelaxCheckpoint base;
  base.minimizer = options.minimizer;
  base.initial_energy = summary.initial_energy;
  if (resume != nullptr) {
    base = *resume;
    base.state.clear();
    base.state_integers.clear();
    base.trace.clear();
    base.displacement.clear();
    summary.initial_energy = resume->initial_energy;
    summary.resumed = true;
    summary.resumed_at_iteration = resume->iterations;
    monitor.Resume(*resume);
  }
  if (options.checkpoint_seconds > 0.0 && checkpoint) {
    monitor.EnableCheckpoints(options.checkpoint_seconds, checkpoint, base);
  }
  if (observer) monitor.set_observer(observer);
  if (network.num_free_nodes() == 0) {
    summary.termination = Termination::kForceTolerance;
    summary.termination_message = "no free nodes";
  } else {
    const MinimizerEntry* entry = FindMinimizer(options.minimizer);
    if (entry == nullptr) {
      throw std::invalid_argument(
          "unknown minimizer type " +
          std::to_string(static_cast<int>(options.minimizer)));
    }
    entry->relax(network, options, &monitor, displacement, &summary);
    monitor.set_checkpoint_capture(nullptr);  // it refers to the minimiser's
  }
  monitor.Finish();
  if (resume != nullptr) {
    summary.iterations += resume->iterations;
    summary.evaluations += resume->evaluations;
    summary.gradient_evaluations += resume->evaluations;
    summary.restarts += resume->restarts;
  }
  summary.checkpoints = monitor.checkpoints_written();

  summary.energy = NetworkEnergy(network, *displacement, &gradient);
  summary.gravity_energy = GravityEnergy(network, *displacement);
  summary.max_force = MaxFreeForce(network, gradient);
  summary.converged = summary.max_force < options.force_tolerance;
  if (monitor.stop_requested() && !summary.converged) {
    // The minimiser ended as on convergence because the observer asked.
    char message[160];
    std::snprintf(message, sizeof(message),
                  "stopped on request at iteration %lld with max force %.3e",
                  static_cast<long long>(summary.iterations),
                  summary.max_force);
    summary.termination = Termination::kInterrupted;
    summary.termination_message = message;
  }
  if (summary.termination == Termination::kForceTolerance &&
      !summary.converged) {
    // The minimiser's own gradient said converged, gelnet's evaluation does
    // not: report the disagreement rather than a false convergence.
    summary.termination = Termination::kStalled;
    summary.termination_message +=
        " (minimiser's gradient met the tolerance, the recomputed force did "
        "not)";
  }
  summary.wall_seconds = monitor.ElapsedSeconds() +
                         (resume != nullptr ? resume->wall_seconds : 0.0);
  summary.trace = monitor.trace();
  return summary;
}

}  // namespace gelnet
