// Relaxation of a spring network to a local energy minimum (docs/model.md,
// "Relaxation").
//
// The public face of the relax layer: options, the run summary and Relax().
// Ceres is used behind it and never appears in this header.
#ifndef GELNET_RELAX_RELAXER_H_
#define GELNET_RELAX_RELAXER_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "network/network.h"
#include "util/option_table.h"

namespace gelnet {

// The minimisers. Each has a YAML spelling (relax.minimizer) given by
// MinimizerTypeToString.
enum class MinimizerType {
  // Ceres Problem with one analytic residual block per spring,
  // r = sqrt(k) (l - l0) (with gravity also one per free node,
  // r = sqrt(2 g h): relax/kernels/spring_cost.h, WeightCost), minimised by
  // Ceres' LINE_SEARCH / LBFGS: the reference implementation.
  kLbfgs,
  // Ceres GradientProblemSolver / LBFGS over one fused, threaded
  // energy-and-gradient pass over all springs (relax/fused_energy.h).
  kFusedLbfgs,
  // The same fused function with Ceres' STEEPEST_DESCENT directions.
  kSteepestDescent,
  // The same with Ceres' NONLINEAR_CONJUGATE_GRADIENT directions
  // (RelaxOptions::nonlinear_cg).
  kNonlinearCg,
  // Ceres TRUST_REGION (RelaxOptions::trust_region_strategy) on the residual
  // Problem with SPARSE_NORMAL_CHOLESKY (SuiteSparse CHOLMOD).
  kTrustRegion,
  // FIRE 2.0 (Guenole et al., Comput. Mater. Sci. 175, 109584 (2020)) on the
  // fused energy and gradient.
  kFire,
  // Ceres GradientProblemSolver / LBFGS in preconditioned coordinates
  // z = L' P (x - x_base), P_perm' L L' P_perm the clipped spring Hessian
  // (RelaxOptions::preconditioned), re-factorised by the refresh rule
  // (relax/preconditioned_relaxer.h).
  kPreconditionedLbfgs,
  // Newton steps with the full spring Hessian, shifted by a multiple of the
  // identity until CHOLMOD factorises it, and a backtracking line search.
  kNewton,
  // The paper's protocol: Liu and Nocedal's L-BFGS (memory, initial inverse
  // Hessian, first step and More-Thuente line search as in their Fortran
  // LBFGS) on the fused energy, capped at RelaxOptions::paper.max_evaluations
  // energy-and-gradient evaluations (relax/minimizers/paper_lbfgs.h).
  kPaperLbfgs,
  // Overdamped dynamics dx/dt = -grad E (one friction per coordinate)
  // integrated by backward Euler with adaptive steps, each step a proximal
  // subproblem solved by L-BFGS preconditioned by the clipped Hessian plus
  // the step's 1/h (RelaxOptions::flow, relax/minimizers/gradient_flow.h).
  kGradientFlow,
  // Trust-region Newton with the exact spring Hessian: each step
  // approximately minimises the quadratic model within a trust region in the
  // norm of the clipped-Hessian preconditioner P by Steihaug-Toint truncated
  // conjugate gradients preconditioned by P's Cholesky factor, following
  // directions of negative curvature to the boundary
  // (RelaxOptions::newton_tr, relax/minimizers/newton_trust_region.h).
  kNewtonTrustRegion,
};

// The preconditioner of preconditioned_lbfgs.
enum class PreconditionerType {
  // Sparse Cholesky factor of the spring Hessian with the negative geometric
  // stiffness clipped (relax/spring_hessian.h), by CHOLMOD.
  kCholeskyClipped,
  // The diagonal of the same matrix.
  kJacobi,
};

// Which free nodes the diagonal shift of the Cholesky preconditioner acts on
// (PreconditionerOptions::PerNetwork::shift_scope).
enum class ShiftScope {
  // Every free node.
  kAll,
  // Only the nodes of floppy parts (not rigid with the substrate by the
  // pebble game, network/rigidity.h); the rigid ones get the intact shift.
  // On a network periodic in y (no substrate) the same as kAll.
  kFloppy,
};

// Fill-reducing ordering of the sparse Cholesky factorisations.
enum class FactorOrdering { kMetis, kAmd };

// Precision of the stored factor used in the triangular solves of
// preconditioned_lbfgs (CHOLMOD factorises in double either way).
enum class FactorPrecision { kSingle, kDouble, kHalf };

// Ceres' nonlinear conjugate gradient variants.
enum class NonlinearCgType { kFletcherReeves, kPolakRibiere, kHestenesStiefel };

// Ceres' trust-region strategies.
enum class TrustRegionStrategy { kLevenbergMarquardt, kDogleg };

// Ceres' line-search types (ceres::LineSearchType).
enum class LineSearchType { kWolfe, kArmijo };

// Ceres' step-size interpolation (ceres::LineSearchInterpolationType).
enum class LineSearchInterpolation { kCubic, kQuadratic, kBisection };

// Why a relaxation ended (RelaxSummary::termination). The YAML spelling
// (summary.yaml, runs.csv) is given by TerminationToString.
enum class Termination {
  // "force_tolerance": the max free force fell below force_tolerance; the
  // only termination of a converged run.
  kForceTolerance,
  // "function_tolerance": the total energy changed by less than
  // function_tolerance |E| in one iteration (not converged).
  kFunctionTolerance,
  // "max_iterations": the iteration cap was reached.
  kMaxIterations,
  // "max_wall_seconds": the wall-clock cap was reached.
  kMaxWallSeconds,
  // "max_evaluations": paper_lbfgs used up RelaxOptions::paper.max_evaluations.
  kMaxEvaluations,
  // "stalled": the minimiser gave up before the force criterion was met (a
  // line-search failure, a preconditioner that could not be factorised,
  // Ceres' parameter tolerance, ...); termination_message says why.
  kStalled,
  // "interrupted": stopped on request before the force criterion was met
  // (Relax()'s IterationObserver returned true, e.g. on Ctrl-C in the Python
  // package), with the state of the last iteration. The CLI never asks.
  kInterrupted,
};

const char* TerminationToString(Termination termination);
bool StringToTermination(const std::string& name, Termination* termination);
std::vector<std::string> TerminationNames();

const char* MinimizerTypeToString(MinimizerType type);
bool StringToMinimizerType(const std::string& name, MinimizerType* type);
const char* LineSearchTypeToString(LineSearchType type);
bool StringToLineSearchType(const std::string& name, LineSearchType* type);
const char* LineSearchInterpolationToString(LineSearchInterpolation type);
bool StringToLineSearchInterpolation(const std::string& name,
                                     LineSearchInterpolation* type);
const char* NonlinearCgTypeToString(NonlinearCgType type);
bool StringToNonlinearCgType(const std::string& name, NonlinearCgType* type);
const char* TrustRegionStrategyToString(TrustRegionStrategy type);
bool StringToTrustRegionStrategy(const std::string& name,
                                 TrustRegionStrategy* type);
const char* PreconditionerTypeToString(PreconditionerType type);
bool StringToPreconditionerType(const std::string& name,
                                PreconditionerType* type);
const char* ShiftScopeToString(ShiftScope scope);
bool StringToShiftScope(const std::string& name, ShiftScope* scope);
std::vector<std::string> ShiftScopeNames();
const char* FactorOrderingToString(FactorOrdering type);
bool StringToFactorOrdering(const std::string& name, FactorOrdering* type);
const char* FactorPrecisionToString(FactorPrecision type);
bool StringToFactorPrecision(const std::string& name, FactorPrecision* type);
std::vector<std::string> PreconditionerTypeNames();
std::vector<std::string> FactorOrderingNames();
std::vector<std::string> FactorPrecisionNames();
std::vector<std::string> NonlinearCgTypeNames();
std::vector<std::string> TrustRegionStrategyNames();
// Every accepted spelling, for error messages and documentation.
std::vector<std::string> MinimizerTypeNames();
std::vector<std::string> LineSearchTypeNames();
std::vector<std::string> LineSearchInterpolationNames();

// The spellings above, for the option tables (util/option_table.h).
template <>
struct OptionEnum<MinimizerType> {
  static const char* ToString(MinimizerType v) {
    return MinimizerTypeToString(v);
  }
  static bool FromString(const std::string& s, MinimizerType* v) {
    return StringToMinimizerType(s, v);
  }
  static std::vector<std::string> Names() { return MinimizerTypeNames(); }
};
template <>
struct OptionEnum<LineSearchType> {
  static const char* ToString(LineSearchType v) {
    return LineSearchTypeToString(v);
  }
  static bool FromString(const std::string& s, LineSearchType* v) {
    return StringToLineSearchType(s, v);
  }
  static std::vector<std::string> Names() { return LineSearchTypeNames(); }
};
template <>
struct OptionEnum<LineSearchInterpolation> {
  static const char* ToString(LineSearchInterpolation v) {
    return LineSearchInterpolationToString(v);
  }
  static bool FromString(const std::string& s, LineSearchInterpolation* v) {
    return StringToLineSearchInterpolation(s, v);
  }
  static std::vector<std::string> Names() {
    return LineSearchInterpolationNames();
  }
};
template <>
struct OptionEnum<NonlinearCgType> {
  static const char* ToString(NonlinearCgType v) {
    return NonlinearCgTypeToString(v);
  }
  static bool FromString(const std::string& s, NonlinearCgType* v) {
    return StringToNonlinearCgType(s, v);
  }
  static std::vector<std::string> Names() { return NonlinearCgTypeNames(); }
};
template <>
struct OptionEnum<TrustRegionStrategy> {
  static const char* ToString(TrustRegionStrategy v) {
    return TrustRegionStrategyToString(v);
  }
  static bool FromString(const std::string& s, TrustRegionStrategy* v) {
    return StringToTrustRegionStrategy(s, v);
  }
  static std::vector<std::string> Names() { return TrustRegionStrategyNames(); }
};
template <>
struct OptionEnum<PreconditionerType> {
  static const char* ToString(PreconditionerType v) {
    return PreconditionerTypeToString(v);
  }
  static bool FromString(const std::string& s, PreconditionerType* v) {
    return StringToPreconditionerType(s, v);
  }
  static std::vector<std::string> Names() { return PreconditionerTypeNames(); }
};
template <>
struct OptionEnum<ShiftScope> {
  static const char* ToString(ShiftScope v) { return ShiftScopeToString(v); }
  static bool FromString(const std::string& s, ShiftScope* v) {
    return StringToShiftScope(s, v);
  }
  static std::vector<std::string> Names() { return ShiftScopeNames(); }
};
template <>
struct OptionEnum<FactorOrdering> {
  static const char* ToString(FactorOrdering v) {
    return FactorOrderingToString(v);
  }
  static bool FromString(const std::string& s, FactorOrdering* v) {
    return StringToFactorOrdering(s, v);
  }
  static std::vector<std::string> Names() { return FactorOrderingNames(); }
};
template <>
struct OptionEnum<FactorPrecision> {
  static const char* ToString(FactorPrecision v) {
    return FactorPrecisionToString(v);
  }
  static bool FromString(const std::string& s, FactorPrecision* v) {
    return StringToFactorPrecision(s, v);
  }
  static std::vector<std::string> Names() { return FactorPrecisionNames(); }
};

// Ceres' line search and L-BFGS direction settings of the line-search
// minimisers (lbfgs, fused_lbfgs, steepest_descent, nonlinear_cg, the
// warm-up and segments of preconditioned_lbfgs; newton reads
// sufficient_decrease).
struct LineSearchOptions {
  // Ceres max_lbfgs_rank: number of (step, gradient change) pairs kept by
  // L-BFGS to approximate the inverse Hessian. Requires >= 1.
  int lbfgs_rank = 20;

  // Ceres use_approximate_eigenvalue_bfgs_scaling: scale the initial inverse
  // Hessian of each L-BFGS step by s'y / y'y (Nocedal & Wright Eq. 7.20)
  // instead of using the identity. Without it the first trial step of every
  // iteration ignores the network's stiffness scale.
  bool approximate_eigenvalue_scaling = true;

  // Ceres line_search_type. WOLFE enforces both the sufficient-decrease and
  // the curvature condition; ARMIJO only the first.
  LineSearchType type = LineSearchType::kWolfe;

  // Ceres line_search_interpolation_type.
  LineSearchInterpolation interpolation = LineSearchInterpolation::kCubic;

  // Ceres line_search_sufficient_function_decrease, the Armijo constant c1:
  // accept a step a when f(x + a p) <= f(x) + c1 a g'p. Requires 0 < c1 < c2.
  double sufficient_decrease = 1e-4;

  // Ceres line_search_sufficient_curvature_decrease, the strong-Wolfe
  // constant c2: |g(x + a p)'p| <= c2 |g'p|. Requires c1 < c2 < 1.
  double sufficient_curvature_decrease = 0.9;

  // Ceres max_line_search_step_contraction: a backtracking step shrinks by at
  // least this factor... (0 < value < min_step_contraction).
  double max_step_contraction = 1e-3;

  // Ceres min_line_search_step_contraction: ...and at most this factor
  // (max_step_contraction < value < 1).
  double min_step_contraction = 0.6;

  // Ceres max_line_search_step_expansion: growth factor of the Wolfe bracket
  // search. Requires > 1.
  double max_step_expansion = 10.0;

  // Ceres min_line_search_step_size: the line search fails below this step.
  // Requires > 0.
  double min_step_size = 1e-9;

  // Ceres max_num_line_search_step_size_iterations. Requires >= 1.
  int max_iterations = 20;

  // Ceres max_num_line_search_direction_restarts: how often L-BFGS may fall
  // back to steepest descent when it fails to produce a descent direction
  // before the run ends in failure. Requires >= 0.
  int max_direction_restarts = 5;
};

// FIRE 2.0 (minimizer fire; Guenole et al. 2020, Algorithm 2; Table 1's
// values except dt (scaled to the stiffest springs) and f_alpha (0.999);
// unit masses, time in units of 1/sqrt(k l^2)).
struct FireOptions {
  // Initial, largest and smallest time step. Require
  // 0 < dt_min <= dt_start <= dt_max.
  double dt_start = 0.002;
  double dt_max = 0.02;
  double dt_min = 0.00004;
  // Steps with P = F.v > 0 before dt may grow again after a P <= 0 event.
  // Requires >= 0.
  int n_delay = 20;
  // dt *= f_inc (> 1) while P > 0 after the delay; dt *= f_dec (in (0, 1)) on
  // P <= 0.
  double f_inc = 1.1;
  double f_dec = 0.5;
  // Mixing v <- (1 - alpha) v + alpha |v| F/|F|, alpha reset to alpha_start
  // (in (0, 1)) on P <= 0 and multiplied by f_alpha (in (0, 1]) while P > 0.
  double alpha_start = 0.25;
  double f_alpha = 0.999;
  // Largest displacement of any coordinate in one step (lattice units).
  // Requires > 0.
  double max_step = 0.1;
  // Stop (stalled) after this many consecutive steps with P <= 0. Requires
  // >= 1.
  int n_negative_max = 2000;
};

// Minimizer newton (max_step: newton_trust_region too).
struct NewtonOptions {
  // Largest change of any coordinate in one Newton step (the step is scaled
  // down to it). Requires > 0.
  double max_step = 0.25;
};

// Minimizer newton_trust_region (relax/minimizers/newton_trust_region.h).
// The model of a step p at x is m(p) = g'p + p'H p / 2 with the exact spring
// Hessian H; the trust region is ||p||_P = sqrt(p'P p) <= radius, P the
// preconditioner of preconditioned_lbfgs (the clipped Hessian with the
// network's floor and shift, RelaxOptions::preconditioned), which also
// preconditions the conjugate gradients.
struct NewtonTrustRegionOptions {
  // The first radius, in units of ||P^-1 g||_P = sqrt(g'P^-1 g) at the
  // start: 1 allows the full preconditioned gradient step. Requires > 0.
  double initial_radius = 1.0;
  // A step is accepted when the actual decrease of E is more than this
  // fraction of the model's, rho = (E(x) - E(x + p)) / -m(p) > accept_ratio;
  // the radius shrinks to a quarter of the step for rho < 1/4 and doubles
  // for rho > 3/4 at the boundary (Nocedal and Wright, Algorithm 4.1).
  // Requires >= 0 and < 0.25.
  double accept_ratio = 0.01;
  // The conjugate gradients stop when the model's gradient has fallen by
  // min(cg_tolerance, sqrt(max force)) in the P^-1 norm (an inexact Newton
  // step whose forcing term vanishes with the force: superlinear
  // convergence). Requires > 0 and < 1.
  double cg_tolerance = 0.5;
  // ... or after this many Hessian-vector products. Requires >= 1.
  int max_cg_iterations = 1000;
  // Re-factorise P at the current point every this many accepted steps (1:
  // at every step). Requires >= 1.
  int refactorize_every = 1;
  // Relax first by plain L-BFGS on the fused path (fused_lbfgs, rank
  // line_search.lbfgs_rank) until the max force falls below this, then by
  // trust-region Newton steps (0: no warm-up). The early path decides which
  // minimum a frustrated network ends in: from the lattice the Newton steps'
  // minima are 1-3% higher in energy than plain L-BFGS's (issue 27).
  // Requires >= 0.
  double warmup_force = 0.0;
};

// Minimizer gradient_flow: backward Euler on dx/dt = -grad E,
//   x_{n+1} = argmin_x E(x) + |x - x_n|^2 / (2 h_n),
// with h_n chosen so that the local error of each step stays near
// error_tolerance (relax/minimizers/gradient_flow.h).
struct GradientFlowOptions {
  // The first step h_0, in the time units of the dynamics (k = 1 / l0 per
  // spring, unit friction). The error control corrects a poor choice within
  // a few steps. Requires > 0.
  double initial_time_step = 0.02;
  // Local error per step, max over the free coordinates, in lattice
  // spacings: h_n^2 / (h_n + h_{n-1}) max_i |v_n,i - v_{n-1},i| with
  // v_n = (x_n - x_{n-1}) / h_n. A step more than twice over is repeated
  // with a smaller h. Requires > 0.
  double error_tolerance = 1e-2;
  // Largest growth of h from one step to the next. Requires > 1.
  double max_step_growth = 4.0;
  // Each step's subproblem is solved until max_i |dE/dx_i + (x_i - x_n,i) /
  // h_n| is below this times error_tolerance / h_n (its error in x is then
  // at most this fraction of the tolerance), or below a tenth of
  // force_tolerance. Requires > 0 and < 1.
  double subproblem_tolerance = 0.1;
  // Ceres max_num_iterations of one step's subproblem. Requires >= 1.
  int max_subproblem_iterations = 1000;
};

// Minimizer paper_lbfgs: the relaxation the paper ran (Buendia, Mitchell and
// Rikvold 2002: "the L-BFGS subroutine ... must be called about 3 x 10^4
// times"), with the settings of Liu and Nocedal's LBFGS code. The line-search
// constants are theirs and fixed (relax/minimizers/more_thuente.h).
struct PaperLbfgsOptions {
  // m, the correction pairs kept. Liu and Nocedal recommend 3 <= m <= 7 and
  // their driver uses 5; the paper does not say. Requires >= 1.
  int memory = 5;
  // The run ends (termination max_evaluations) when this many energy and
  // gradient evaluations have been made, the paper's "about 3 x 10^4
  // calls" of the subroutine; 0 = no cap. Requires >= 0.
  int max_evaluations = 30000;
};

// Minimizer preconditioned_lbfgs (ordering is read by newton too).
struct PreconditionerOptions {
  // Ceres max_lbfgs_rank in the preconditioned coordinates
  // (line_search.lbfgs_rank is that of the other L-BFGS minimisers).
  // Measured at 256 x 192: rank 3 / 5 / 8 / 20 took 551 / 402 / 496 / 630
  // iterations to 1e-6; with a good preconditioner old pairs add little and
  // cost 4 vector passes each per iteration. Requires >= 1.
  int lbfgs_rank = 5;
  // The preconditioner P (see PreconditionerType).
  PreconditionerType type = PreconditionerType::kCholeskyClipped;
  // preconditioned_lbfgs and newton: fill-reducing ordering of CHOLMOD's
  // symbolic analysis (done once per relaxation, re-used by every
  // factorisation of the same pattern).
  FactorOrdering ordering = FactorOrdering::kMetis;
  // Precision of the copy of the factor used in the two triangular solves of
  // every evaluation (float arithmetic for half and single). half (IEEE
  // binary16, F16C) moves a quarter of the bytes of double and leaves the
  // iteration counts unchanged; the function and gradient handed to Ceres
  // stay consistent (the same rounded factor maps z to x and the gradient
  // back). Measured at 1024 x 768: 205 ms per pair of solves in half, about
  // 2.5 times less than in single.
  FactorPrecision precision = FactorPrecision::kHalf;
  // Re-factorise P at the current configuration (and restart L-BFGS memory)
  // the first time the max force falls below each of these forces. Each must
  // be >= 0; 0 never triggers.
  std::vector<double> refresh_forces = {1e-2, 1e-4};
  // At every refresh (not the first factorisation) factorise the full Hessian
  // plus the shift, the model the minimum itself has, and fall back to the
  // clipped one if CHOLMOD finds it not positive definite.
  bool refresh_full_hessian = false;
  // Relax first by plain L-BFGS on the fused path (fused_lbfgs, rank
  // line_search.lbfgs_rank) until the max force falls below this force, and
  // precondition from there. 0 (or anything below force_tolerance) starts
  // preconditioned. Requires >= 0.
  double warmup_force = 0.0;

  // The settings that differ between networks without vacancies (intact)
  // and networks with vacancies (with_vacancies); ForNetwork() picks one.
  struct PerNetwork {
    // Every diagonal entry of the clipped Hessian (of the nodes shift_scope
    // selects) is raised by shift times its mean diagonal entry before
    // factorising. A uniform shift must stay below the softest elastic mode
    // of the plate (about (pi / 2 ly)^2 of the mean diagonal; 4e-6 at
    // ly = 768), or it ruins P for the long wavelengths. In the floppy parts
    // of a network with vacancies it does another job: it keeps P locally
    // diagonal there, so that they move node by node as under plain L-BFGS
    // and end in its minima (the floor alone moves them as a whole and
    // ends elsewhere: docs/performance.md, "Networks with vacancies").
    // Measured at c = 0, 256 x 192, 1e-6 / 1e-4 / 1e-3 took 404 / 462 / 660
    // iterations. Requires > 0.
    double shift;
    // Also re-factorise when the max force has not halved for this many
    // iterations since the last refresh or halving. Requires >= 0; 0
    // disables the stall rule. Measured without vacancies
    // (docs/notes/2026-12-15-preconditioner-options.md, "The stall rule
    // without vacancies"): it never fired up to 512 x 384, and at 1024 x 768
    // it cost a factorisation and up to 274 iterations.
    int refresh_stall_iterations;
    // ... and run the warm-up (warmup_force) for at most this many
    // iterations (0: no limit but the force). Requires >= 0. Measured
    // (docs/minimizers.md, "Preconditioned minima and the plain warm-up"): at c
    // = 0.3 a 300-iteration warm-up removes the 1-1.4% excess of the
    // preconditioned minima's energy over plain L-BFGS's at the cost of a few
    // per cent of the iterations; without vacancies the warm-up needed grows
    // with the size (4,000 iterations at 128 x 96) and costs 2.7x the time at
    // 1024 x 768.
    int warmup_iterations;
    // Floor of the clipped geometric factor of every spring (spring_law.h):
    // every spring of P gets a transverse stiffness of at least this times
    // its k, so P >= this times the k-weighted graph Laplacian (times I),
    // which is positive definite on every network attached to the substrate
    // (detached clusters are discarded). Unlike a uniform shift it scales
    // like the elastic energy with the wavelength, so P stays a good model
    // of the long waves, and it keeps marginally rigid clusters (near
    // rigidity percolation) from near-singular steps. Alone (shift 1e-6) it
    // is the fastest setting but its minima differ from plain L-BFGS's above
    // c = 0.2. Measured at 256 x 192, c = 0.3 (one network, shift 1e-6):
    // floors 0.03 / 0.1 / 0.3 took 4,184 / 3,007 / 3,134 iterations; without
    // vacancies 0.1 changed nothing measurable on two networks (514 / 497
    // against 547 / 557). Requires >= 0 and < 1.
    double transverse_stiffness;
    // The free nodes the shift acts on: all, or only those of floppy parts
    // (ShiftScope::kFloppy; the rigid ones then get intact.shift).
    ShiftScope shift_scope;
    // The shift of the first factorisation only (until the first refresh),
    // in place of `shift`; 0 = `shift` from the start. A large first shift
    // leaves the modes softer than it (wavelengths beyond about
    // 1 / sqrt(initial_shift) spacings) to plain-gradient-like steps while
    // the short ones are preconditioned, so that the local frustration
    // relaxes first, as under plain L-BFGS (issue 27, the c = 0 question).
    // Requires >= 0.
    double initial_shift = 0.0;
  };
  PerNetwork intact{1e-6, 0, 0, 0.0, ShiftScope::kAll};
  // With vacancies: the shift on the floppy nodes only, the floor on every
  // spring. Its minima agree with plain L-BFGS's about as well as those of
  // a uniform shift of 1e-2 (the earlier default), in 1.5-10 times fewer
  // iterations (docs/performance.md, "Networks with vacancies").
  PerNetwork with_vacancies{1e-2, 300, 300, 0.1, ShiftScope::kFloppy};

  // with_vacancies on a network with vacancies, intact otherwise.
  const PerNetwork& ForNetwork(const Network& network) const {
    return network.vacancies > 0 ? with_vacancies : intact;
  }
};

// Progress lines and the trace.
struct DisplayOptions {
  // Seconds between progress lines (iteration, energy per spring, max force,
  // elapsed, rate). 0 prints every iteration. Requires >= 0.
  double progress_interval_seconds = 10.0;
  // Record every iteration in RelaxSummary::trace (trace.csv), not the
  // sampled history (a point when the iteration or the time has grown by 2%).
  bool trace_every_iteration = false;

  // No progress lines at all.
  bool quiet = false;
};

// Every key, its bounds and meaning: RelaxOptionTable() below.
struct RelaxOptions {
  // The default is the fastest minimiser that converges at every size and
  // vacancy concentration measured (docs/performance.md).
  MinimizerType minimizer = MinimizerType::kPreconditionedLbfgs;

  // The convergence criterion shared by every minimiser: the run has converged
  // when max_i |dE/dx_i| over the free coordinates is below force_tolerance
  // (an absolute force in units of k l). Requires > 0.
  double force_tolerance = 1e-6;

  // Ceres max_num_iterations: the run stops unconverged after this many
  // iterations. Requires >= 0.
  int max_iterations = 200000;

  // Ceres max_solver_time_in_seconds: wall-clock cap on one relaxation.
  // Requires > 0.
  double max_wall_seconds = 1e9;

  // The run ends (termination function_tolerance, not converged) at the
  // first iteration whose change of the TOTAL energy is at most
  // function_tolerance |E| (ConvergenceMonitor; Ceres' own test, which sees
  // a cost re-referenced at every restart, is off). 0 disables the test, so
  // only the force criterion ends a healthy run. Requires >= 0.
  double function_tolerance = 0.0;

  // Ceres parameter_tolerance: Ceres stops when the step is below
  // parameter_tolerance (|x| + parameter_tolerance). 0 disables it.
  // Requires >= 0.
  double parameter_tolerance = 0.0;

  // How often a stalled minimiser may be restarted from where it stopped, with
  // the energy re-referenced to that point (and L-BFGS memory cleared). A
  // restart is made only while each restart lowers the max force. Requires
  // >= 0; 0 reports the first stall.
  int max_restarts = 20;

  // Ceres num_threads for residual and Jacobian evaluation. Requires >= 1.
  int threads = 2;

  // A relaxation hands a RelaxCheckpoint to Relax()'s CheckpointSink every
  // checkpoint_seconds of its run (at the first iteration after), so that a
  // killed run can continue (Relax(..., resume)). 0: never. Minimisers that
  // support it: paper_lbfgs (exactly: it continues as if never stopped),
  // lbfgs, fused_lbfgs, steepest_descent, nonlinear_cg, fire and
  // preconditioned_lbfgs (from the checkpoint's displacements, with fresh
  // internal state: a new factorisation, an empty L-BFGS memory, no
  // warm-up); not trust_region and newton. Requires >= 0.
  double checkpoint_seconds = 0.0;

  // The memory (GB) the L-BFGS histories (2 x rank vectors of the
  // parameters) may take: the configuration layer refuses a rank whose
  // history would not fit, naming it, before anything runs. 0: the
  // machine's physical memory. Changes no result. Requires >= 0.
  double memory_limit_gb = 0.0;

  LineSearchOptions line_search;

  // Ceres nonlinear_conjugate_gradient_type, for minimizer nonlinear_cg.
  NonlinearCgType nonlinear_cg = NonlinearCgType::kPolakRibiere;

  // Ceres trust_region_strategy_type, for minimizer trust_region.
  TrustRegionStrategy trust_region_strategy =
      TrustRegionStrategy::kLevenbergMarquardt;

  FireOptions fire;
  PaperLbfgsOptions paper;
  PreconditionerOptions preconditioned;
  NewtonOptions newton;
  NewtonTrustRegionOptions newton_tr;
  GradientFlowOptions flow;
  DisplayOptions display;

  // Every key within its bounds (RelaxOptionTable()) and the cross-key
  // constraints (RelaxOptionConstraints()); otherwise false with a message
  // naming the key in *error.
  bool IsValid(std::string* error) const;
};

// Every key of RelaxOptions (the YAML keys under relax:, flat: e.g.
// "fire_dt_start" is fire.dt_start), with bounds and meaning
// (relax/option_table.cc).
const std::vector<OptionDescriptor<RelaxOptions>>& RelaxOptionTable();
// The constraints between keys of RelaxOptionTable().
const std::vector<OptionOrder<RelaxOptions>>& RelaxOptionOrders();

// One sample of a relaxation's history.
struct TracePoint {
  int64_t iteration = 0;
  double seconds = 0.0;  // since the start of Relax()
  double energy = 0.0;
  double max_force = 0.0;
};

// What one relaxation did. Energies are totals over all springs, including
// springs whose both ends are fixed, plus with gravity the weight energy
// g sum_free y of the free nodes (docs/model.md, "Weak gravity").
struct RelaxSummary {
  MinimizerType minimizer = MinimizerType::kPreconditionedLbfgs;
  int64_t iterations = 0;
  // Restarts after stalls (see RelaxOptions::max_restarts).
  int restarts = 0;
  // Energy evaluations and gradient evaluations, as counted by the minimiser.
  int64_t evaluations = 0;
  int64_t gradient_evaluations = 0;
  double initial_energy = 0.0;
  double energy = 0.0;
  // The weight part of `energy`, g sum_free y at the final configuration
  // (recomputed like max_force); 0 without gravity.
  double gravity_energy = 0.0;
  // max_i |dE/dx_i| over the free coordinates at the final configuration,
  // recomputed by gelnet's own compensated evaluation.
  double max_force = 0.0;
  double force_tolerance = 0.0;
  // True only if max_force < force_tolerance.
  bool converged = false;
  // Why the run ended. kForceTolerance if and only if converged: a stall is
  // never reported as convergence.
  Termination termination = Termination::kStalled;
  // The minimiser's own words, e.g. Ceres' Solver::Summary::message.
  std::string termination_message;
  double wall_seconds = 0.0;
  // Ceres' split of the time: preprocessing (building the program),
  // energy and gradient evaluation, line-search polynomial work, the rest of
  // the minimiser (L-BFGS vector algebra), postprocessing.
  double preprocessor_seconds = 0.0;
  double evaluation_seconds = 0.0;
  double line_search_seconds = 0.0;
  double minimizer_other_seconds = 0.0;
  double postprocessor_seconds = 0.0;
  // trust_region: time in the sparse linear solver (CHOLMOD);
  // preconditioned_lbfgs and newton: time in CHOLMOD's analysis and
  // factorisations (the triangular solves are part of evaluation_seconds for
  // preconditioned_lbfgs).
  double linear_solver_seconds = 0.0;
  // preconditioned_lbfgs and newton: numeric factorisations (including
  // failed attempts of newton's shift search), non-zeros of the factor L.
  int factorizations = 0;
  // preconditioned_lbfgs with refresh_full_hessian: factorisations of the
  // full Hessian that succeeded (included in factorizations).
  int full_factorizations = 0;
  int64_t factor_nonzeros = 0;
  // preconditioned_lbfgs and newton_trust_region: iterations of the plain
  // L-BFGS warm-up (PreconditionerOptions::warmup_force,
  // NewtonTrustRegionOptions::warmup_force), included in iterations.
  int64_t warmup_iterations = 0;
  // preconditioned_lbfgs: time in the triangular solves.
  double solve_seconds = 0.0;
  // preconditioned_lbfgs with shift_scope floppy: free nodes the pebble game
  // found in floppy parts (-1: not analysed), and the time it took.
  int64_t floppy_nodes = -1;
  double rigidity_seconds = 0.0;
  // newton_trust_region: products of the exact Hessian with a vector (the
  // conjugate-gradient iterations), and trust-region steps rejected (not
  // counted in iterations, which are the accepted steps).
  int64_t hessian_vector_products = 0;
  int64_t rejected_steps = 0;
  // gradient_flow: accepted and repeated steps, and the time of the
  // dynamics reached (the sum of the accepted h_n).
  int64_t flow_steps = 0;
  int64_t flow_rejected_steps = 0;
  double flow_time = 0.0;
  // preconditioned_lbfgs: one entry per refresh of the preconditioner
  // after the first factorisation: iteration, total energy at the end of
  // the segment before it and at the start of the segment after it, and
  // the max force there.
  struct Refresh {
    int64_t iteration = 0;
    double energy_before = 0.0;
    double energy_after = 0.0;
    double max_force = 0.0;
  };
  std::vector<Refresh> refreshes;
  // Continued from a checkpoint (Relax(..., resume)): the iterations,
  // evaluations and seconds above are totals over every session, and
  // resumed_at_iteration is where the last session started.
  bool resumed = false;
  int64_t resumed_at_iteration = 0;
  // Checkpoints handed to the sink in this session.
  int checkpoints = 0;
  // Energy and max force against iteration and time, sampled about
  // logarithmically (iteration 0, then whenever the iteration count or the
  // elapsed time has grown by 2%), and the final state.
  std::vector<TracePoint> trace;

  std::string BriefReport() const;
};

// Process-wide settings that make relaxations quiet and fast, for a
// program's main() to call once before any Relax() (Relax() itself changes
// no process-wide state):
//  - glog (which Ceres logs through) prints errors only: Ceres reports some
//    events, e.g. nonlinear CG restarts, as warnings that ignore its SILENT
//    logging, while gelnet reports through its summary and progress lines;
//  - glibc's mmap threshold is raised to 1 GiB and its trim threshold to
//    2 GiB, so that the full-length vectors Ceres' line-search minimiser
//    allocates every iteration are re-used heap memory instead of fresh
//    mmaps whose pages fault in on first touch (measured on fused_lbfgs at
//    128 x 96, rank 10, 2000 iterations: 2.42 s -> 1.84 s).
// Calling it more than once does nothing more.
void ConfigureProcessForRelaxation();

// Called with each progress line, already formatted.
using ProgressSink = std::function<void(const std::string& line)>;

// What a relaxation needs to continue where it stopped
// (RelaxOptions::checkpoint_seconds): the displacements, the counts and
// time so far, and for a minimiser that continues exactly (paper_lbfgs) its
// own state.
struct RelaxCheckpoint {
  MinimizerType minimizer = MinimizerType::kPreconditionedLbfgs;
  // Every node's displacement (2 per node) at the checkpoint.
  std::vector<double> displacement;
  // Totals over every session so far.
  int64_t iterations = 0;
  int64_t evaluations = 0;
  int restarts = 0;
  double wall_seconds = 0.0;
  // The energy the first session started from (RelaxSummary::initial_energy).
  double initial_energy = 0.0;
  // The trace so far (RelaxSummary::trace), seconds counted from the start
  // of the first session.
  std::vector<TracePoint> trace;
  // The minimiser's own state, in the minimiser's layout; empty when it
  // restarts from `displacement` with fresh internal state.
  std::vector<double> state;
  std::vector<int64_t> state_integers;
};

// Receives each checkpoint; it should store it before returning.
using CheckpointSink = std::function<void(const RelaxCheckpoint& checkpoint)>;

// Sees every iteration a minimiser reports (ConvergenceMonitor::Observe), on
// the thread that called Relax(), with the totals the trace records
// (iteration, seconds, total energy, max free force). Returning true asks the
// relaxation to stop: the minimiser ends at that iteration as it ends on
// convergence (a Ceres-based one from its iteration callback), and Relax()
// reports Termination::kInterrupted unless the force criterion holds there.
// A cooperative stop: it takes effect at the next reported iteration, never
// inside an energy evaluation or a factorisation.
using IterationObserver = std::function<bool(const TracePoint& point)>;

// Relaxes `network` from the displacements in *displacement (2 per node, x
// then y, zero for the reference configuration; resized and zeroed if empty)
// and leaves the final displacements there. Fixed nodes keep zero
// displacement. Throws std::invalid_argument if the options are invalid.
//
// With `resume` (a checkpoint of the same network and minimiser), the run
// continues from it: *displacement is replaced by its displacements, the
// iteration and evaluation caps count the iterations and evaluations done
// before, and the summary's counts, times and trace are totals. With
// options.checkpoint_seconds > 0 and a minimiser that supports it,
// `checkpoint` receives a RelaxCheckpoint that often. Throws
// std::invalid_argument if a resume checkpoint is of another minimiser or
// network size. `observer`, if set, sees every iteration and may stop the
// run (IterationObserver); it changes nothing else.
RelaxSummary Relax(const Network& network, const RelaxOptions& options,
                   std::vector<double>* displacement,
                   const ProgressSink& progress = nullptr,
                   const RelaxCheckpoint* resume = nullptr,
                   const CheckpointSink& checkpoint = nullptr,
                   const IterationObserver& observer = nullptr);

// True if `minimizer` writes checkpoints (RelaxOptions::checkpoint_seconds).
bool MinimizerSupportsCheckpoints(MinimizerType minimizer);

}  // namespace gelnet

#endif  // GELNET_RELAX_RELAXER_H_
