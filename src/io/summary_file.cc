#include "io/summary_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "io/files.h"
#include "util/option_table.h"
#include "util/version.h"

namespace gelnet {
namespace {

constexpr char kChecksumKey[] = "checksum: ";

std::string Exact(double value) {
  return YamlFloatText(ShortestRoundTrip(value));
}

template <typename T>
T Field(const YAML::Node& node, const char* key, const std::string& source) {
  const YAML::Node value = node[key];
  if (!value) {
    throw std::runtime_error(source + ": summary has no field '" + key + "'");
  }
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(source + ": summary field '" + key +
                             "' is malformed");
  }
}

}  // namespace

std::string SummaryYaml(const RealizationResult& result) {
  const RelaxSummary& relax = result.relax;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << result.seed;
  out << YAML::Key << "experiment_seed" << YAML::Value
      << result.experiment_seed;
  out << YAML::Key << "gelnet_commit" << YAML::Value << GelnetCommit();
  out << YAML::Key << "vacancy_concentration" << YAML::Value << YAML::Auto
      << Exact(result.vacancy_concentration);
  out << YAML::Key << "realization" << YAML::Value << result.realization;
  out << YAML::Key << "lx" << YAML::Value << result.lx;
  out << YAML::Key << "ly" << YAML::Value << result.ly;
  // Only in 3D: a 2D summary is exactly what it was before the 3D model.
  if (result.dimension == 3) {
    out << YAML::Key << "dimension" << YAML::Value << result.dimension;
    out << YAML::Key << "lz" << YAML::Value << result.lz;
  }
  out << YAML::Key << "vacancies" << YAML::Value << result.vacancies;
  out << YAML::Key << "discarded_nodes" << YAML::Value
      << result.discarded_nodes;
  out << YAML::Key << "nodes" << YAML::Value << result.nodes;
  out << YAML::Key << "free_nodes" << YAML::Value << result.free_nodes;
  out << YAML::Key << "springs" << YAML::Value << result.springs;
  out << YAML::Key << "minimizer" << YAML::Value
      << MinimizerTypeToString(relax.minimizer);
  out << YAML::Key << "threads" << YAML::Value << result.threads;
  out << YAML::Key << "lbfgs_rank" << YAML::Value << result.lbfgs_rank;
  out << YAML::Key << "iterations" << YAML::Value << relax.iterations;
  out << YAML::Key << "restarts" << YAML::Value << relax.restarts;
  out << YAML::Key << "evaluations" << YAML::Value << relax.evaluations;
  out << YAML::Key << "gradient_evaluations" << YAML::Value
      << relax.gradient_evaluations;
  out << YAML::Key << "initial_energy" << YAML::Value
      << Exact(relax.initial_energy);
  out << YAML::Key << "energy" << YAML::Value << Exact(relax.energy);
  out << YAML::Key << "energy_per_spring" << YAML::Value
      << Exact(result.springs > 0 ? relax.energy / result.springs : 0.0);
  // Only with gravity: without, the summary is exactly what it was before
  // gravity existed.
  if (result.gravity != 0.0) {
    out << YAML::Key << "gravity" << YAML::Value << Exact(result.gravity);
    out << YAML::Key << "gravity_energy" << YAML::Value
        << Exact(relax.gravity_energy);
  }
  out << YAML::Key << "max_force" << YAML::Value << Exact(relax.max_force);
  out << YAML::Key << "force_tolerance" << YAML::Value
      << Exact(relax.force_tolerance);
  out << YAML::Key << "converged" << YAML::Value << relax.converged;
  out << YAML::Key << "termination" << YAML::Value
      << TerminationToString(relax.termination);
  out << YAML::Key << "termination_message" << YAML::Value << YAML::DoubleQuoted
      << relax.termination_message;
  out << YAML::Key << "wall_seconds" << YAML::Value
      << Exact(relax.wall_seconds);
  out << YAML::Key << "timing" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "network_build_seconds" << YAML::Value
      << Exact(result.network_build_seconds);
  out << YAML::Key << "preprocessor_seconds" << YAML::Value
      << Exact(relax.preprocessor_seconds);
  out << YAML::Key << "evaluation_seconds" << YAML::Value
      << Exact(relax.evaluation_seconds);
  out << YAML::Key << "line_search_seconds" << YAML::Value
      << Exact(relax.line_search_seconds);
  out << YAML::Key << "minimizer_other_seconds" << YAML::Value
      << Exact(relax.minimizer_other_seconds);
  out << YAML::Key << "postprocessor_seconds" << YAML::Value
      << Exact(relax.postprocessor_seconds);
  out << YAML::EndMap;
  // The work of the sparse factorisations (preconditioned_lbfgs, newton;
  // zeros for the other minimisers), so that no script parses
  // termination_message.
  out << YAML::Key << "preconditioner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "warmup_iterations" << YAML::Value
      << relax.warmup_iterations;
  out << YAML::Key << "factorizations" << YAML::Value << relax.factorizations;
  out << YAML::Key << "full_factorizations" << YAML::Value
      << relax.full_factorizations;
  out << YAML::Key << "factor_nonzeros" << YAML::Value << relax.factor_nonzeros;
  out << YAML::Key << "factorization_seconds" << YAML::Value
      << Exact(relax.linear_solver_seconds);
  out << YAML::Key << "solve_seconds" << YAML::Value
      << Exact(relax.solve_seconds);
  out << YAML::Key << "floppy_nodes" << YAML::Value << relax.floppy_nodes;
  out << YAML::Key << "rigidity_seconds" << YAML::Value
      << Exact(relax.rigidity_seconds);
  // gradient_flow's steps (zeros for the other minimisers).
  out << YAML::Key << "flow_steps" << YAML::Value << relax.flow_steps;
  out << YAML::Key << "flow_rejected_steps" << YAML::Value
      << relax.flow_rejected_steps;
  out << YAML::Key << "flow_time" << YAML::Value << Exact(relax.flow_time);
  // newton_trust_region's work (zeros for the other minimisers).
  out << YAML::Key << "hessian_vector_products" << YAML::Value
      << relax.hessian_vector_products;
  out << YAML::Key << "rejected_steps" << YAML::Value << relax.rejected_steps;
  out << YAML::Key << "refreshes" << YAML::Value << YAML::BeginSeq;
  for (const RelaxSummary::Refresh& refresh : relax.refreshes) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "iteration" << YAML::Value << refresh.iteration;
    out << YAML::Key << "energy_before" << YAML::Value
        << Exact(refresh.energy_before);
    out << YAML::Key << "energy_after" << YAML::Value
        << Exact(refresh.energy_after);
    out << YAML::Key << "max_force" << YAML::Value << Exact(refresh.max_force);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  // Checkpoints (RelaxOptions::checkpoint_seconds): whether this result
  // continued one, from which iteration, and how many this session wrote.
  out << YAML::Key << "checkpoints" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "resumed" << YAML::Value << relax.resumed;
  out << YAML::Key << "resumed_at_iteration" << YAML::Value
      << relax.resumed_at_iteration;
  out << YAML::Key << "written" << YAML::Value << relax.checkpoints;
  out << YAML::EndMap;
  out << YAML::EndMap;
  const std::string body = std::string(out.c_str()) + "\n";
  // Last: the checksum of everything above it (ParseSummaryYaml checks it).
  return body + kChecksumKey + TextChecksum(body) + "\n";
}

RealizationResult ParseSummaryYaml(const std::string& text,
                                   const std::string& source) {
  // The checksum line, where there is one (summaries written before it
  // existed have none), must match the text above it.
  const size_t checksum_at = text.rfind(std::string("\n") + kChecksumKey);
  if (checksum_at != std::string::npos) {
    const std::string body = text.substr(0, checksum_at + 1);
    std::string recorded = text.substr(checksum_at + 1 + strlen(kChecksumKey));
    while (!recorded.empty() &&
           (recorded.back() == '\n' || recorded.back() == '\r')) {
      recorded.pop_back();
    }
    if (recorded != TextChecksum(body)) {
      throw CorruptFileError(source +
                             ": checksum mismatch (the file is damaged, "
                             "truncated or was edited)");
    }
  } else if (text.find("\ncheckpoints:") != std::string::npos) {
    // Written with a checksum (the checkpoints map came with it): the last
    // line is gone, so the file was cut short.
    throw CorruptFileError(source +
                           ": no checksum line (the file is truncated)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
  RealizationResult result;
  result.seed = Field<uint64_t>(root, "seed", source);
  result.experiment_seed = Field<uint64_t>(root, "experiment_seed", source);
  result.vacancy_concentration =
      Field<double>(root, "vacancy_concentration", source);
  result.realization = Field<int>(root, "realization", source);
  result.lx = Field<int>(root, "lx", source);
  result.ly = Field<int>(root, "ly", source);
  if (root["dimension"]) {
    result.dimension = Field<int>(root, "dimension", source);
    result.lz = Field<int>(root, "lz", source);
  }
  result.vacancies = Field<int64_t>(root, "vacancies", source);
  result.discarded_nodes = Field<int64_t>(root, "discarded_nodes", source);
  result.nodes = Field<int64_t>(root, "nodes", source);
  result.free_nodes = Field<int64_t>(root, "free_nodes", source);
  result.springs = Field<int64_t>(root, "springs", source);
  result.threads = Field<int>(root, "threads", source);
  result.lbfgs_rank = Field<int>(root, "lbfgs_rank", source);
  RelaxSummary& relax = result.relax;
  const std::string minimizer = Field<std::string>(root, "minimizer", source);
  if (!StringToMinimizerType(minimizer, &relax.minimizer)) {
    throw std::runtime_error(source + ": unknown minimizer '" + minimizer +
                             "'");
  }
  relax.iterations = Field<int64_t>(root, "iterations", source);
  relax.restarts = Field<int>(root, "restarts", source);
  relax.evaluations = Field<int64_t>(root, "evaluations", source);
  relax.gradient_evaluations =
      Field<int64_t>(root, "gradient_evaluations", source);
  relax.initial_energy = Field<double>(root, "initial_energy", source);
  relax.energy = Field<double>(root, "energy", source);
  if (root["gravity"]) {
    result.gravity = Field<double>(root, "gravity", source);
    relax.gravity_energy = Field<double>(root, "gravity_energy", source);
  }
  relax.max_force = Field<double>(root, "max_force", source);
  relax.force_tolerance = Field<double>(root, "force_tolerance", source);
  relax.converged = Field<bool>(root, "converged", source);
  const std::string termination =
      Field<std::string>(root, "termination", source);
  if (!StringToTermination(termination, &relax.termination)) {
    throw std::runtime_error(source + ": unknown termination '" + termination +
                             "'");
  }
  relax.termination_message =
      Field<std::string>(root, "termination_message", source);
  relax.wall_seconds = Field<double>(root, "wall_seconds", source);
  const YAML::Node timing = root["timing"];
  if (!timing || !timing.IsMap()) {
    throw std::runtime_error(source + ": summary has no map 'timing'");
  }
  result.network_build_seconds =
      Field<double>(timing, "network_build_seconds", source);
  relax.preprocessor_seconds =
      Field<double>(timing, "preprocessor_seconds", source);
  relax.evaluation_seconds =
      Field<double>(timing, "evaluation_seconds", source);
  relax.line_search_seconds =
      Field<double>(timing, "line_search_seconds", source);
  relax.minimizer_other_seconds =
      Field<double>(timing, "minimizer_other_seconds", source);
  relax.postprocessor_seconds =
      Field<double>(timing, "postprocessor_seconds", source);
  const YAML::Node checkpoints = root["checkpoints"];
  if (checkpoints) {
    if (!checkpoints.IsMap()) {
      throw std::runtime_error(source + ": 'checkpoints' is not a map");
    }
    relax.resumed = Field<bool>(checkpoints, "resumed", source);
    relax.resumed_at_iteration =
        Field<int64_t>(checkpoints, "resumed_at_iteration", source);
    relax.checkpoints = Field<int>(checkpoints, "written", source);
  }
  // Summaries written before the map existed have none: zeros.
  const YAML::Node work = root["preconditioner"];
  if (work) {
    if (!work.IsMap()) {
      throw std::runtime_error(source + ": 'preconditioner' is not a map");
    }
    relax.warmup_iterations = Field<int64_t>(work, "warmup_iterations", source);
    relax.factorizations = Field<int>(work, "factorizations", source);
    relax.full_factorizations = Field<int>(work, "full_factorizations", source);
    relax.factor_nonzeros = Field<int64_t>(work, "factor_nonzeros", source);
    relax.linear_solver_seconds =
        Field<double>(work, "factorization_seconds", source);
    relax.solve_seconds = Field<double>(work, "solve_seconds", source);
    // Written since the pebble game (shift_scope); older summaries: -1, 0.
    if (work["floppy_nodes"]) {
      relax.floppy_nodes = Field<int64_t>(work, "floppy_nodes", source);
      relax.rigidity_seconds = Field<double>(work, "rigidity_seconds", source);
    }
    // Written since gradient_flow; older summaries: zeros.
    if (work["flow_steps"]) {
      relax.flow_steps = Field<int64_t>(work, "flow_steps", source);
      relax.flow_rejected_steps =
          Field<int64_t>(work, "flow_rejected_steps", source);
      relax.flow_time = Field<double>(work, "flow_time", source);
    }
    // Written since newton_trust_region; older summaries: zeros.
    if (work["hessian_vector_products"]) {
      relax.hessian_vector_products =
          Field<int64_t>(work, "hessian_vector_products", source);
      relax.rejected_steps = Field<int64_t>(work, "rejected_steps", source);
    }
    const YAML::Node refreshes = work["refreshes"];
    if (!refreshes || !refreshes.IsSequence()) {
      throw std::runtime_error(source +
                               ": 'preconditioner' has no list 'refreshes'");
    }
    for (const YAML::Node& node : refreshes) {
      RelaxSummary::Refresh refresh;
      refresh.iteration = Field<int64_t>(node, "iteration", source);
      refresh.energy_before = Field<double>(node, "energy_before", source);
      refresh.energy_after = Field<double>(node, "energy_after", source);
      refresh.max_force = Field<double>(node, "max_force", source);
      relax.refreshes.push_back(refresh);
    }
  }
  return result;
}

std::string TraceCsv(const std::vector<TracePoint>& trace) {
  std::ostringstream csv;
  csv << "iteration,seconds,energy,max_force\n";
  for (const TracePoint& point : trace) {
    csv << point.iteration << ',' << Exact(point.seconds) << ','
        << Exact(point.energy) << ',' << Exact(point.max_force) << '\n';
  }
  return csv.str();
}

std::string RunsCsv(const std::vector<RealizationResult>& results) {
  std::ostringstream csv;
  csv << "vacancy_concentration,realization,seed,lx,ly,vacancies,"
         "discarded_nodes,nodes,springs,minimizer,iterations,evaluations,"
         "initial_energy,energy,energy_per_spring,max_force,converged,"
         "termination,wall_seconds\n";
  for (const RealizationResult& r : results) {
    csv << Exact(r.vacancy_concentration) << ',' << r.realization << ','
        << r.seed << ',' << r.lx << ',' << r.ly << ',' << r.vacancies << ','
        << r.discarded_nodes << ',' << r.nodes << ',' << r.springs << ','
        << MinimizerTypeToString(r.relax.minimizer) << ',' << r.relax.iterations
        << ',' << r.relax.evaluations << ',' << Exact(r.relax.initial_energy)
        << ',' << Exact(r.relax.energy) << ','
        << Exact(r.springs > 0 ? r.relax.energy / r.springs : 0.0) << ','
        << Exact(r.relax.max_force) << ',' << (r.relax.converged ? 1 : 0) << ','
        << TerminationToString(r.relax.termination) << ','
        << Exact(r.relax.wall_seconds) << '\n';
  }
  return csv.str();
}

}  // namespace gelnet
