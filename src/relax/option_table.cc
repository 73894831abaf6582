// The keys of RelaxOptions, each declared once: YAML name (flat under
// relax:), field, bounds and meaning. RelaxOptions::IsValid, the config
// layer's parser and resolved config.yaml, and the table of docs/options.md
// (gelnet options --markdown) all read this table. Defaults are the
// in-class initialisers of relax/relaxer.h.
#include <string>
#include <vector>

#include "relax/relaxer.h"

namespace gelnet {

// clang-format off
const std::vector<OptionDescriptor<RelaxOptions>>& RelaxOptionTable() {
  using O = RelaxOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
    Option<O>("minimizer", [](auto& o) -> auto& { return o.minimizer; }, "see docs/minimizers.md and docs/performance.md; 3D (network.dimension 3): lbfgs (its default there) or preconditioned_lbfgs"),
    Option<O>("force_tolerance", [](auto& o) -> auto& { return o.force_tolerance; }, GreaterThan(0), "converged when max over free coordinates of abs(dE/dx) is below this"),
    Option<O>("max_iterations", [](auto& o) -> auto& { return o.max_iterations; }, AtLeast(0), "Ceres `max_num_iterations` (total over restarts)"),
    Option<O>("max_wall_seconds", [](auto& o) -> auto& { return o.max_wall_seconds; }, GreaterThan(0), "Ceres `max_solver_time_in_seconds` (per session of a resumed run)"),
    Option<O>("checkpoint_seconds", [](auto& o) -> auto& { return o.checkpoint_seconds; }, AtLeast(0), "write the relaxation's state to checkpoint.bin this often (seconds; 0 never) so that a killed run continues from it; paper_lbfgs continues exactly, lbfgs, fused_lbfgs, steepest_descent, nonlinear_cg, fire, preconditioned_lbfgs and gradient_flow (from its first step h again) from the displacements; trust_region and newton write none"),
    Option<O>("memory_limit_gb", [](auto& o) -> auto& { return o.memory_limit_gb; }, AtLeast(0), "memory (GB) the L-BFGS histories (`lbfgs_rank`, `preconditioned_lbfgs_rank`, `paper_lbfgs_memory`: 2 x rank vectors of 2 doubles per node) may take; a configuration needing more is refused before it runs, naming the largest rank that fits; 0: this machine's physical memory (raise it to prepare a run for a larger node); changes no result"),
    Option<O>("lbfgs_rank", [](auto& o) -> auto& { return o.line_search.lbfgs_rank; }, AtLeast(1), "Ceres `max_lbfgs_rank`"),
    Option<O>("approximate_eigenvalue_scaling", [](auto& o) -> auto& { return o.line_search.approximate_eigenvalue_scaling; }, "Ceres `use_approximate_eigenvalue_bfgs_scaling` (initial inverse Hessian s'y/y'y)"),
    Option<O>("line_search", [](auto& o) -> auto& { return o.line_search.type; }, "Ceres `line_search_type`"),
    Option<O>("line_search_interpolation", [](auto& o) -> auto& { return o.line_search.interpolation; }, "Ceres `line_search_interpolation_type`"),
    Option<O>("sufficient_decrease", [](auto& o) -> auto& { return o.line_search.sufficient_decrease; }, Open(0, 1), "Armijo constant c1 < `sufficient_curvature_decrease` (Ceres `line_search_sufficient_function_decrease`)"),
    Option<O>("sufficient_curvature_decrease", [](auto& o) -> auto& { return o.line_search.sufficient_curvature_decrease; }, Open(0, 1), "strong-Wolfe constant c2 (Ceres `line_search_sufficient_curvature_decrease`)"),
    Option<O>("max_step_contraction", [](auto& o) -> auto& { return o.line_search.max_step_contraction; }, Open(0, 1), "Ceres `max_line_search_step_contraction`; < `min_step_contraction`"),
    Option<O>("min_step_contraction", [](auto& o) -> auto& { return o.line_search.min_step_contraction; }, Open(0, 1), "Ceres `min_line_search_step_contraction`"),
    Option<O>("max_step_expansion", [](auto& o) -> auto& { return o.line_search.max_step_expansion; }, GreaterThan(1), "Ceres `max_line_search_step_expansion`"),
    Option<O>("min_step_size", [](auto& o) -> auto& { return o.line_search.min_step_size; }, GreaterThan(0), "Ceres `min_line_search_step_size`"),
    Option<O>("max_line_search_iterations", [](auto& o) -> auto& { return o.line_search.max_iterations; }, AtLeast(1), "Ceres `max_num_line_search_step_size_iterations`"),
    Option<O>("max_direction_restarts", [](auto& o) -> auto& { return o.line_search.max_direction_restarts; }, AtLeast(0), "Ceres `max_num_line_search_direction_restarts`"),
    Option<O>("nonlinear_cg", [](auto& o) -> auto& { return o.nonlinear_cg; }, "Ceres `nonlinear_conjugate_gradient_type` (minimizer `nonlinear_cg`)"),
    Option<O>("trust_region_strategy", [](auto& o) -> auto& { return o.trust_region_strategy; }, "Ceres `trust_region_strategy_type` (minimizer `trust_region`)"),
    Option<O>("fire_dt_start", [](auto& o) -> auto& { return o.fire.dt_start; }, GreaterThan(0), "FIRE 2.0 initial time step; `fire_dt_min` <= it <= `fire_dt_max`"),
    Option<O>("fire_dt_max", [](auto& o) -> auto& { return o.fire.dt_max; }, GreaterThan(0), "FIRE largest time step; FIRE fails when it exceeds about 0.85/sqrt(k_max) (k = 1/l0 reaches 1e3 and more), 0.02 is safe to k_max = 1800"),
    Option<O>("fire_dt_min", [](auto& o) -> auto& { return o.fire.dt_min; }, GreaterThan(0), "FIRE smallest time step"),
    Option<O>("fire_n_delay", [](auto& o) -> auto& { return o.fire.n_delay; }, AtLeast(0), "FIRE steps with P > 0 before dt may grow again (Guenole et al. 2020, Table 1)"),
    Option<O>("fire_f_inc", [](auto& o) -> auto& { return o.fire.f_inc; }, GreaterThan(1), "FIRE dt growth factor while P > 0"),
    Option<O>("fire_f_dec", [](auto& o) -> auto& { return o.fire.f_dec; }, Open(0, 1), "FIRE dt factor on P <= 0"),
    Option<O>("fire_alpha_start", [](auto& o) -> auto& { return o.fire.alpha_start; }, Open(0, 1), "FIRE mixing alpha, reset on P <= 0"),
    Option<O>("fire_f_alpha", [](auto& o) -> auto& { return o.fire.f_alpha; }, LeftOpenClosed(0, 1), "FIRE alpha factor while P > 0 (0.999, not Table 1's 0.99: cut iterations by 40% over 8 test networks)"),
    Option<O>("fire_max_step", [](auto& o) -> auto& { return o.fire.max_step; }, GreaterThan(0), "largest displacement of a coordinate in one FIRE step"),
    Option<O>("fire_n_negative_max", [](auto& o) -> auto& { return o.fire.n_negative_max; }, AtLeast(1), "FIRE stops (stalled) after this many consecutive uphill steps"),
    Option<O>("paper_lbfgs_memory", [](auto& o) -> auto& { return o.paper.memory; }, AtLeast(1), "correction pairs m of `paper_lbfgs` (Liu and Nocedal: 3 to 7, their driver 5)"),
    Option<O>("paper_max_evaluations", [](auto& o) -> auto& { return o.paper.max_evaluations; }, AtLeast(0), "`paper_lbfgs` ends after this many energy-and-gradient evaluations (the paper's about 3e4 calls); 0 = no cap"),
    Option<O>("preconditioned_lbfgs_rank", [](auto& o) -> auto& { return o.preconditioned.lbfgs_rank; }, AtLeast(1), "Ceres `max_lbfgs_rank` of `preconditioned_lbfgs` (in preconditioned coordinates)"),
    Option<O>("preconditioner", [](auto& o) -> auto& { return o.preconditioned.type; }, "P of `preconditioned_lbfgs`: CHOLMOD Cholesky factor of the spring Hessian with negative geometric stiffness clipped, or its diagonal"),
    Option<O>("factor_ordering", [](auto& o) -> auto& { return o.preconditioned.ordering; }, "CHOLMOD's fill-reducing ordering (`preconditioned_lbfgs`, `newton`)"),
    Option<O>("factor_precision", [](auto& o) -> auto& { return o.preconditioned.precision; }, "precision of the factor copy used in the triangular solves of `preconditioned_lbfgs`"),
    Option<O>("preconditioner_shift", [](auto& o) -> auto& { return o.preconditioned.intact.shift; }, GreaterThan(0), "diagonal shift of P relative to its mean diagonal, networks without vacancies"),
    Option<O>("preconditioner_vacancy_shift", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.shift; }, GreaterThan(0), "the same for networks with vacancies"),
    Option<O>("preconditioner_initial_shift", [](auto& o) -> auto& { return o.preconditioned.intact.initial_shift; }, AtLeast(0), "networks without vacancies: the shift of P's first factorisation only (until the first refresh), relative to its mean diagonal; 0: `preconditioner_shift` from the start"),
    Option<O>("preconditioner_vacancy_initial_shift", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.initial_shift; }, AtLeast(0), "the same for networks with vacancies (on the nodes `preconditioner_vacancy_shift_scope` selects)"),
    Option<O>("refresh_forces", [](auto& o) -> auto& { return o.preconditioned.refresh_forces; }, AtLeast(0), "re-factorise P (new segment, L-BFGS memory cleared) when the max force first falls below each"),
    Option<O>("preconditioner_transverse_stiffness", [](auto& o) -> auto& { return o.preconditioned.intact.transverse_stiffness; }, ClosedOpen(0, 1), "floor of every spring's clipped geometric factor in P (a transverse stiffness of at least this times k), networks without vacancies"),
    Option<O>("preconditioner_vacancy_transverse_stiffness", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.transverse_stiffness; }, ClosedOpen(0, 1), "the same for networks with vacancies"),
    Option<O>("preconditioner_shift_scope", [](auto& o) -> auto& { return o.preconditioned.intact.shift_scope; }, "networks without vacancies: the same as `preconditioner_vacancy_shift_scope` (an intact network has no floppy part, so floppy leaves only `preconditioner_shift`)"),
    Option<O>("preconditioner_vacancy_shift_scope", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.shift_scope; }, "networks with vacancies: the free nodes `preconditioner_vacancy_shift` acts on: all, or floppy (those the pebble game finds not rigid with the substrate; the rigid ones get `preconditioner_shift`); with `network.periodic_y` (no substrate) and in 3D (network.dimension 3: the pebble game is 2D) floppy acts as all"),
    Option<O>("refresh_stall_iterations", [](auto& o) -> auto& { return o.preconditioned.intact.refresh_stall_iterations; }, AtLeast(0), "networks without vacancies: also re-factorise when a segment's lowest max force has not halved for this many iterations; 0 disables"),
    Option<O>("refresh_vacancy_stall_iterations", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.refresh_stall_iterations; }, AtLeast(0), "the same for networks with vacancies (docs/performance.md, \"Preconditioned L-BFGS\")"),
    Option<O>("refresh_full_hessian", [](auto& o) -> auto& { return o.preconditioned.refresh_full_hessian; }, "at each refresh after the first factorisation, factorise the full Hessian (+ shift) and fall back to the clipped one if it is not positive definite (docs/performance.md, \"Preconditioned L-BFGS\")"),
    Option<O>("preconditioned_warmup_force", [](auto& o) -> auto& { return o.preconditioned.warmup_force; }, AtLeast(0), "...or end the warm-up when the max force falls below this (with the warm-up iterations 0: no iteration limit)"),
    Option<O>("preconditioned_warmup_iterations", [](auto& o) -> auto& { return o.preconditioned.intact.warmup_iterations; }, AtLeast(0), "`preconditioned_lbfgs` on networks without vacancies: first run this many plain L-BFGS iterations (`fused_lbfgs`, rank `lbfgs_rank`), then precondition; 0 = no warm-up (docs/minimizers.md, \"Preconditioned minima and the plain warm-up\")"),
    Option<O>("preconditioned_vacancy_warmup_iterations", [](auto& o) -> auto& { return o.preconditioned.with_vacancies.warmup_iterations; }, AtLeast(0), "the same for networks with vacancies"),
    Option<O>("newton_max_step", [](auto& o) -> auto& { return o.newton.max_step; }, GreaterThan(0), "largest change of a coordinate in one `newton` or `newton_trust_region` step"),
    Option<O>("newton_tr_initial_radius", [](auto& o) -> auto& { return o.newton_tr.initial_radius; }, GreaterThan(0), "`newton_trust_region`: the first trust radius, in units of the P-norm of the preconditioned gradient step P^-1 g at the start"),
    Option<O>("newton_tr_accept_ratio", [](auto& o) -> auto& { return o.newton_tr.accept_ratio; }, ClosedOpen(0, 0.25), "`newton_trust_region`: accept a step when the energy falls by more than this fraction of the model's decrease"),
    Option<O>("newton_tr_cg_tolerance", [](auto& o) -> auto& { return o.newton_tr.cg_tolerance; }, Open(0, 1), "`newton_trust_region`: the conjugate gradients stop when the model's gradient has fallen by min(this, sqrt(max force)) in the P^-1 norm"),
    Option<O>("newton_tr_max_cg_iterations", [](auto& o) -> auto& { return o.newton_tr.max_cg_iterations; }, AtLeast(1), "`newton_trust_region`: Hessian-vector products allowed for one step"),
    Option<O>("newton_tr_warmup_force", [](auto& o) -> auto& { return o.newton_tr.warmup_force; }, AtLeast(0), "`newton_trust_region`: plain L-BFGS (`fused_lbfgs`) until the max force falls below this, then trust-region Newton; 0: none"),
    Option<O>("newton_tr_refactorize_every", [](auto& o) -> auto& { return o.newton_tr.refactorize_every; }, AtLeast(1), "`newton_trust_region`: re-factorise the preconditioner at the current point every this many accepted steps"),
    Option<O>("flow_initial_time_step", [](auto& o) -> auto& { return o.flow.initial_time_step; }, GreaterThan(0), "`gradient_flow`: the first time step h of backward Euler on dx/dt = -dE/dx"),
    Option<O>("flow_error_tolerance", [](auto& o) -> auto& { return o.flow.error_tolerance; }, GreaterThan(0), "`gradient_flow`: local error of one step (lattice spacings, max over coordinates) that sets h; a step twice over is repeated"),
    Option<O>("flow_max_step_growth", [](auto& o) -> auto& { return o.flow.max_step_growth; }, GreaterThan(1), "`gradient_flow`: largest factor by which h grows from one step to the next"),
    Option<O>("flow_subproblem_tolerance", [](auto& o) -> auto& { return o.flow.subproblem_tolerance; }, Open(0, 1), "`gradient_flow`: each step's subproblem is solved until its force is below this times `flow_error_tolerance` / h (or a tenth of `force_tolerance`)"),
    Option<O>("flow_max_subproblem_iterations", [](auto& o) -> auto& { return o.flow.max_subproblem_iterations; }, AtLeast(1), "`gradient_flow`: L-BFGS iterations allowed for one step's subproblem"),
    Option<O>("function_tolerance", [](auto& o) -> auto& { return o.function_tolerance; }, AtLeast(0), "end the run (not converged) at the first iteration that changes the total energy by at most this fraction of it; 0 disables it, so that only the force criterion ends a healthy run"),
    Option<O>("parameter_tolerance", [](auto& o) -> auto& { return o.parameter_tolerance; }, AtLeast(0), "Ceres `parameter_tolerance`; 0 disables it"),
    Option<O>("max_restarts", [](auto& o) -> auto& { return o.max_restarts; }, AtLeast(0), "restarts after a stall, each from where the last stopped with the energy re-referenced, while each lowers the max force (docs/minimizers.md, \"Precision and stalls\")"),
    Option<O>("threads", [](auto& o) -> auto& { return o.threads; }, AtLeast(1), "Ceres `num_threads`"),
    Option<O>("progress_interval_seconds", [](auto& o) -> auto& { return o.display.progress_interval_seconds; }, AtLeast(0), "seconds between progress lines"),
    Option<O>("trace_every_iteration", [](auto& o) -> auto& { return o.display.trace_every_iteration; }, "write every iteration to `trace.csv` (default: a point whenever the iteration or the time has grown by 2%)"),
    Option<O>("quiet", [](auto& o) -> auto& { return o.display.quiet; }, "no progress lines (also `--quiet`)"),
  };
  return *kTable;
}
// clang-format on

const std::vector<OptionOrder<RelaxOptions>>& RelaxOptionOrders() {
  const auto& table = RelaxOptionTable();
  static const auto* const kOrders = new std::vector<OptionOrder<RelaxOptions>>{
      Order(table, "sufficient_decrease", "sufficient_curvature_decrease",
            /*strict=*/true),
      Order(table, "max_step_contraction", "min_step_contraction",
            /*strict=*/true),
      Order(table, "fire_dt_min", "fire_dt_start", /*strict=*/false),
      Order(table, "fire_dt_start", "fire_dt_max", /*strict=*/false),
  };
  return *kOrders;
}

bool RelaxOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, RelaxOptionTable(), RelaxOptionOrders(), error);
}

}  // namespace gelnet
