// The configuration from Python (gelnet/_options.py): the key table, the
// parser of the config layer (the same names, defaults, bounds and messages
// as the YAML files and --set), and the resolved configuration as a dict.
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/tasks.h"
#include "python/common.h"

namespace gelnet {
namespace python {
namespace {

// "bool", "int", "uint64", "double", "list", "string", "path" or "enum".
std::string KindOf(const OptionDescriptor<ExperimentConfig>& descriptor) {
  using C = ExperimentConfig;
  struct Visitor {
    bool is_path;
    std::string operator()(const OptionRef<C, bool>&) const { return "bool"; }
    std::string operator()(const OptionRef<C, int>&) const { return "int"; }
    std::string operator()(const OptionRef<C, uint64_t>&) const {
      return "uint64";
    }
    std::string operator()(const OptionRef<C, double>&) const {
      return "double";
    }
    std::string operator()(const OptionRef<C, std::vector<double>>&) const {
      return "list";
    }
    std::string operator()(const OptionRef<C, std::string>&) const {
      return is_path ? "path" : "string";
    }
    std::string operator()(const OptionEnumRef<C>&) const { return "enum"; }
  };
  return std::visit(Visitor{descriptor.is_path}, descriptor.ref);
}

// The value of a key as a Python object of its type.
py::object ValueOf(const OptionDescriptor<ExperimentConfig>& descriptor,
                   const ExperimentConfig& config) {
  using C = ExperimentConfig;
  C& c = const_cast<C&>(config);  // Only read.
  struct Visitor {
    C& c;
    py::object operator()(const OptionRef<C, bool>& r) const {
      return py::bool_(r(c));
    }
    py::object operator()(const OptionRef<C, int>& r) const {
      return py::int_(r(c));
    }
    py::object operator()(const OptionRef<C, uint64_t>& r) const {
      return py::int_(r(c));
    }
    py::object operator()(const OptionRef<C, double>& r) const {
      return py::float_(r(c));
    }
    py::object operator()(const OptionRef<C, std::vector<double>>& r) const {
      return py::cast(r(c));
    }
    py::object operator()(const OptionRef<C, std::string>& r) const {
      return py::str(r(c));
    }
    py::object operator()(const OptionEnumRef<C>& r) const {
      return py::str(r.get(c));
    }
  };
  return std::visit(Visitor{c}, descriptor.ref);
}

// Sets dict[a][b]... = value for the dotted key "a.b.c".
void SetNested(py::dict root, const std::string& key, py::object value) {
  py::dict node = root;
  size_t begin = 0;
  for (;;) {
    const size_t dot = key.find('.', begin);
    const std::string name = key.substr(begin, dot - begin);
    if (dot == std::string::npos) {
      node[py::str(name)] = value;
      return;
    }
    if (!node.contains(name)) node[py::str(name)] = py::dict();
    node = node[py::str(name)].cast<py::dict>();
    begin = dot + 1;
  }
}

py::dict TipDict(const TipOptions& tip) {
  py::dict d;
  d["shape"] = TipShapeToString(tip.shape);
  d["radius"] = tip.radius;
  d["half_angle"] = tip.half_angle;
  d["width"] = tip.width;
  d["file"] = tip.file;
  return d;
}

}  // namespace

void RegisterOptions(py::module_& m) {
  m.def(
      "option_table",
      [] {
        py::list rows;
        for (const auto& descriptor : ExperimentOptionTable()) {
          std::string kind = KindOf(descriptor);
          py::list names;
          if (const auto* e = std::get_if<OptionEnumRef<ExperimentConfig>>(
                  &descriptor.ref)) {
            for (const std::string& name : e->names()) names.append(name);
          }
          if (descriptor.key == "relax.minimizer") {
            kind = "minimizer";
            for (const std::string& name : MinimizerTypeNames()) {
              names.append(name);
            }
          }
          rows.append(py::make_tuple(descriptor.key, kind,
                                     OptionDefaultText(descriptor),
                                     OptionAllowedText(descriptor),
                                     descriptor.meaning, names));
        }
        rows.append(py::make_tuple(
            "analysis.tips", "tips", "[]",
            "list of maps with the keys of analysis.tip",
            "tips applied in turn to the same surfaces (a tip sweep)",
            py::list()));
        return rows;
      },
      "Every configuration key: (key, kind, default, allowed, meaning, "
      "spellings), the table of docs/options.md.");

  m.def("options_markdown", &OptionsMarkdownTable,
        "The key table of docs/options.md (gelnet options --markdown).");
  m.def("options_text", &OptionsText,
        "Every key, its default and meaning (gelnet options).");

  py::class_<ExperimentConfig>(m, "Config", R"doc(
A resolved, validated configuration (what config.yaml of a run holds).

Made by gelnet.config() from a YAML file, YAML text or a dict, and by every
function that takes keyword options; as_dict() gives every key's value.
)doc")
      .def_property_readonly("name",
                             [](const ExperimentConfig& c) { return c.name; })
      .def_property_readonly("seed",
                             [](const ExperimentConfig& c) { return c.seed; })
      .def_property_readonly(
          "vacancy_concentrations",
          [](const ExperimentConfig& c) { return c.vacancy_concentrations; })
      .def_property_readonly(
          "minimizers",
          [](const ExperimentConfig& c) {
            std::vector<std::string> names;
            for (const MinimizerType type : c.minimizers) {
              names.emplace_back(MinimizerTypeToString(type));
            }
            if (names.empty()) {
              names.emplace_back(MinimizerTypeToString(c.relax.minimizer));
            }
            return names;
          })
      .def_property_readonly("num_tasks", &ExperimentConfig::NumTasks)
      .def(
          "as_dict",
          [](const ExperimentConfig& c) {
            py::dict root;
            for (const auto& descriptor : ExperimentOptionTable()) {
              SetNested(root, descriptor.key, ValueOf(descriptor, c));
            }
            if (c.minimizers.size() > 1) {
              py::list names;
              for (const MinimizerType type : c.minimizers) {
                names.append(MinimizerTypeToString(type));
              }
              SetNested(root, "relax.minimizer", names);
            }
            py::list tips;
            for (const TipOptions& tip : c.tips) tips.append(TipDict(tip));
            SetNested(root, "analysis.tips", tips);
            return root;
          },
          "Every key's value, nested by section as in config.yaml.")
      .def("yaml", &ResolvedConfigYaml,
           "The resolved configuration as YAML (config.yaml of a run).")
      .def(
          "tasks",
          [](const ExperimentConfig& c) {
            py::list rows;
            for (const ExperimentTask& task : ExperimentTasks(c)) {
              py::dict row;
              row["index"] = task.index;
              row["vacancy_concentration"] = task.vacancy_concentration;
              row["realization"] = task.realization;
              row["seed"] = task.seed;
              row["directory"] = task.directory;
              rows.append(row);
            }
            return rows;
          },
          "The tasks (gelnet tasks): index, vacancy_concentration, "
          "realization, seed and directory of each.")
      .def(
          "realization_seed",
          [](const ExperimentConfig& c, double concentration, int realization) {
            return RealizationSeed(c, concentration, realization);
          },
          py::arg("vacancy_concentration"), py::arg("realization"),
          "The seed of a realisation (RealizationSeed), as gelnet run uses.")
      .def("__repr__", [](const ExperimentConfig& c) {
        return "<gelnet.Config '" + c.name + "': " +
               std::to_string(c.network.lx) + " x " +
               std::to_string(c.network.ly) + ", " +
               std::to_string(c.vacancy_concentrations.size()) +
               " concentration(s), " + std::to_string(c.NumTasks()) +
               " task(s)>";
      });

  m.def(
      "parse_config",
      [](const std::string& text, const std::string& source,
         const std::vector<std::string>& overrides) {
        return ParseExperimentConfig(text, source, overrides);
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"),
      "ParseExperimentConfig: YAML text and --set overrides; raises "
      "OptionError.");
  m.def(
      "load_config",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return LoadExperimentConfig(path, overrides);
      },
      py::arg("path"), py::arg("overrides"),
      "LoadExperimentConfig: a YAML file and --set overrides; raises "
      "OptionError.");
}

}  // namespace python
}  // namespace gelnet
