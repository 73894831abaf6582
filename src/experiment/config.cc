// Experiment configuration: YAML -> validated ExperimentConfig.
//
// Every configurable key is one descriptor (util/option_table.h): the module
// tables (NetworkOptionTable, RelaxOptionTable, AnalysisOptionTable) nested
// under their sections plus the experiment's own keys declared here, in
// ExperimentOptionTable(). Parsing, validation, the "did you mean"
// suggestions, ResolvedConfigYaml and the table of docs/options.md are all
// driven by it, so adding a key is one line in its module's table. Defaults are
// never written here: they are the in-class initialisers of the option structs.
#include "experiment/config.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/analysis_files.h"
#include "network/random.h"

namespace gelnet {

namespace {

// This machine's physical memory in GB (sysconf), 0 if unknown.
double PhysicalMemoryGb() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0.0;
  return static_cast<double>(pages) * static_cast<double>(page_size) / 1e9;
}

constexpr char kOverrideSource[] = "--set";

std::string FormatConfigError(const std::string& source, int line,
                              const std::string& key,
                              const std::string& problem) {
  std::string message = source;
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  if (!key.empty()) message += "key '" + key + "': ";
  message += problem;
  return message;
}

// Where a value is being read from: the source, the 1-based line (0 for
// none) and the dotted key. Fail() throws the ConfigError for it.
struct Site {
  std::string source;
  int line = 0;
  std::string key;

  [[noreturn]] void Fail(const std::string& problem) const {
    throw ConfigError(source, line, key, problem);
  }
};

// 1-based line of a node, 0 when it has no position.
int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? 0 : mark.line + 1;
}

std::string FormatDouble(double value) { return FormatOptionDouble(value); }

// What a node is, for "expected X, got Y" messages.
std::string DescribeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "null (no value)";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") return "the quoted string '" + node.Scalar() + "'";
      return "'" + node.Scalar() + "'";
  }
  return "an unknown node";
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined;
}

// ---------------------------------------------------------------------------
// Ranges of numeric keys: Bounds (util/option_table.h).

void CheckBounds(const Site& site, const Bounds& bounds, double value,
                 const std::string& value_text,
                 const std::string& prefix = "") {
  if (!bounds.Contains(value)) {
    site.Fail(prefix + bounds.Requirement() + ", got " + value_text);
  }
}

// ---------------------------------------------------------------------------
// Strict scalar parsing.

// The text of a plain (unquoted) scalar; anything else is a type error
// naming `expected`.
const std::string& PlainScalar(const YAML::Node& node, const Site& site,
                               const std::string& expected) {
  if (!node.IsScalar() || node.Tag() == "!") {
    site.Fail("expected " + expected + ", got " + DescribeNode(node));
  }
  return node.Scalar();
}

// Strips one leading '+' (YAML allows it, from_chars does not); returns
// false if what remains does not start with a digit or (if allowed) '-'.
bool StripPlus(std::string* text, bool allow_minus) {
  if (!text->empty() && (*text)[0] == '+') text->erase(0, 1);
  if (text->empty()) return false;
  const char first = (*text)[0];
  return (first >= '0' && first <= '9') || first == '.' ||
         (allow_minus && first == '-');
}

int64_t ParseInt64(const YAML::Node& node, const Site& site,
                   const std::string& expected) {
  const std::string& raw = PlainScalar(node, site, expected);
  std::string text = raw;
  int64_t value = 0;
  if (StripPlus(&text, /*allow_minus=*/true) && text[0] != '.') {
    const char* end = text.data() + text.size();
    const std::from_chars_result result =
        std::from_chars(text.data(), end, value);
    if (result.ec == std::errc::result_out_of_range) {
      site.Fail("integer out of range, got " + raw);
    }
    if (result.ec == std::errc() && result.ptr == end) return value;
  }
  site.Fail("expected " + expected + ", got " + DescribeNode(node));
}

uint64_t ParseUint64(const YAML::Node& node, const Site& site,
                     const std::string& expected) {
  const std::string& raw = PlainScalar(node, site, expected);
  std::string text = raw;
  uint64_t value = 0;
  if (StripPlus(&text, /*allow_minus=*/false) && text[0] != '.') {
    const char* end = text.data() + text.size();
    const std::from_chars_result result =
        std::from_chars(text.data(), end, value);
    if (result.ec == std::errc::result_out_of_range) {
      site.Fail(
          "must be <= " + std::to_string(std::numeric_limits<uint64_t>::max()) +
          ", got " + raw);
    }
    if (result.ec == std::errc() && result.ptr == end) return value;
  }
  site.Fail("expected " + expected + ", got " + DescribeNode(node));
}

double ParseDouble(const YAML::Node& node, const Site& site,
                   const std::string& expected,
                   const std::string& prefix = "") {
  const std::string& raw = PlainScalar(node, site, expected);
  std::string text = raw;
  // YAML's .inf / .nan and their relatives.
  std::string word;
  for (const char ch : raw) {
    if (ch != '+' && ch != '-' && ch != '.') {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  if (word == "inf" || word == "infinity" || word == "nan") {
    site.Fail(prefix + "must be a finite number, got " + raw);
  }
  double value = 0.0;
  if (StripPlus(&text, /*allow_minus=*/true)) {
    const char* end = text.data() + text.size();
    const std::from_chars_result result =
        std::from_chars(text.data(), end, value, std::chars_format::general);
    if (result.ptr == end && result.ec == std::errc::result_out_of_range) {
      site.Fail(prefix + "number out of the range of a double, got " + raw);
    }
    if (result.ec == std::errc() && result.ptr == end) {
      if (!std::isfinite(value)) {
        site.Fail(prefix + "must be a finite number, got " + raw);
      }
      return value;
    }
  }
  site.Fail(prefix + "expected " + expected + ", got " + DescribeNode(node));
}

// ---------------------------------------------------------------------------
// Codecs: how a value of each C++ type is read from and written to YAML.

template <typename T, typename Enable = void>
struct Codec;

template <>
struct Codec<int> {
  static int Parse(const YAML::Node& node, const Site& site,
                   const Bounds& bounds) {
    const int64_t value = ParseInt64(node, site, "an integer");
    CheckBounds(site, bounds, static_cast<double>(value),
                std::to_string(value));
    if (value > std::numeric_limits<int>::max()) {
      site.Fail(
          "must be <= " + std::to_string(std::numeric_limits<int>::max()) +
          ", got " + std::to_string(value));
    }
    if (value < std::numeric_limits<int>::min()) {
      site.Fail(
          "must be >= " + std::to_string(std::numeric_limits<int>::min()) +
          ", got " + std::to_string(value));
    }
    return static_cast<int>(value);
  }
  static void Emit(int value, YAML::Emitter* out) { *out << value; }
};

template <>
struct Codec<uint64_t> {
  static uint64_t Parse(const YAML::Node& node, const Site& site,
                        const Bounds& /*bounds*/) {
    return ParseUint64(
        node, site,
        "a non-negative integer (at most " +
            std::to_string(std::numeric_limits<uint64_t>::max()) + ")");
  }
  static void Emit(uint64_t value, YAML::Emitter* out) {
    *out << std::to_string(value);
  }
};

template <>
struct Codec<double> {
  static double Parse(const YAML::Node& node, const Site& site,
                      const Bounds& bounds) {
    const double value = ParseDouble(node, site, "a number");
    CheckBounds(site, bounds, value, FormatDouble(value));
    return value;
  }
  static void Emit(double value, YAML::Emitter* out) {
    *out << YamlFloatText(FormatDouble(value));
  }
};

template <>
struct Codec<bool> {
  static bool Parse(const YAML::Node& node, const Site& site,
                    const Bounds& /*bounds*/) {
    static constexpr char kExpected[] = "a boolean (true or false)";
    const std::string& text = PlainScalar(node, site, kExpected);
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
    site.Fail(std::string("expected ") + kExpected + ", got " +
              DescribeNode(node));
  }
  static void Emit(bool value, YAML::Emitter* out) { *out << value; }
};

// A label: a non-empty string of [A-Za-z0-9_.-].
template <>
struct Codec<std::string> {
  static std::string Parse(const YAML::Node& node, const Site& site,
                           const Bounds& /*bounds*/) {
    if (!node.IsScalar()) {
      site.Fail("expected a string, got " + DescribeNode(node));
    }
    const std::string& text = node.Scalar();
    if (text.empty()) site.Fail("must not be empty");
    for (const char ch : text) {
      const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                      (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' ||
                      ch == '-';
      if (!ok) {
        site.Fail("must consist of the characters [A-Za-z0-9_.-], got '" +
                  text + "'");
      }
    }
    return text;
  }
  static void Emit(const std::string& value, YAML::Emitter* out) {
    *out << value;
  }
};

// A file path: any string, empty for none.
struct PathCodec {
  static std::string Parse(const YAML::Node& node, const Site& site) {
    if (node.IsNull()) return "";
    if (!node.IsScalar()) {
      site.Fail("expected a file path, got " + DescribeNode(node));
    }
    return node.Scalar();
  }
  static void Emit(const std::string& value, YAML::Emitter* out) {
    *out << YAML::DoubleQuoted << value;
  }
};

// A list of numbers (concentrations, orders q, refresh forces): a sequence
// of numbers (or one number) within the bounds, no two within 1e-6 of each
// other relative to the larger magnitude (so that no two q print to the same
// column name). Concentrations are further distinct by ConcentrationKey
// (ConfigBuilder::Validate), which names their directories.
template <>
struct Codec<std::vector<double>> {
  static std::vector<double> Parse(const YAML::Node& node, const Site& site,
                                   const Bounds& bounds) {
    static constexpr char kExpected[] = "a number or a list of numbers";
    if (node.IsScalar()) {
      const double value = ParseDouble(node, site, kExpected);
      CheckBounds(site, bounds, value, FormatDouble(value));
      return {value};
    }
    if (!node.IsSequence()) {
      site.Fail(std::string("expected ") + kExpected + ", got " +
                DescribeNode(node));
    }
    if (node.size() == 0 && !bounds.list_may_be_empty) {
      site.Fail("must not be empty");
    }
    std::vector<double> values;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node element = node[i];
      Site element_site = site;
      if (site.line > 0 && LineOf(element) > 0) {
        element_site.line = LineOf(element);
      }
      const std::string prefix = "element " + std::to_string(i) + ": ";
      const double value =
          ParseDouble(element, element_site, "a number", prefix);
      CheckBounds(element_site, bounds, value, FormatDouble(value), prefix);
      for (size_t j = 0; bounds.list_distinct && j < values.size(); ++j) {
        if (std::fabs(value - values[j]) <=
            1e-6 * std::max(std::fabs(value), std::fabs(values[j]))) {
          element_site.Fail(prefix + "duplicate value " + FormatDouble(value) +
                            " (same as element " + std::to_string(j) + ", " +
                            FormatDouble(values[j]) + ", to 1e-6 relative)");
        }
      }
      values.push_back(value);
    }
    return values;
  }
  static void Emit(const std::vector<double>& values, YAML::Emitter* out) {
    *out << YAML::Flow << YAML::BeginSeq;
    for (const double value : values) *out << YamlFloatText(FormatDouble(value));
    *out << YAML::EndSeq;
  }
};

// ---------------------------------------------------------------------------
// The key table: the module tables nested under their sections, and the
// experiment's own keys, each declared once (ExperimentOptionTable()).

// relax.minimizer given as a list (ExperimentConfig::minimizers).
constexpr char kMinimizerKey[] = "relax.minimizer";
// The tip sweep (ExperimentConfig::tips): a key of the key tree without a
// descriptor (its value is a list of maps); OptionsMarkdownTable adds its row.
constexpr char kTipsKey[] = "analysis.tips";

// The keys only one dimension knows (network.dimension): refused, where they
// were set, with the other dimension. The 2D ones: the periodic bulk, the
// weight in -y, the sampling of the 2D surface h(x) and the splicing of its
// jumps, and the bulk band and boxes of R(L) (no 3D bulk analysis yet); the
// 3D ones: the layers and the sampling of h(x, y).
const std::vector<std::string>& TwoDimensionalKeys() {
  static const auto* const kKeys = new std::vector<std::string>{
      "network.periodic_y",          "network.gravity",
      "analysis.samples_per_unit",   "analysis.remove_jumps_threshold",
      "analysis.bulk_band_bottom",   "analysis.bulk_band_top",
      "analysis.bulk_min_box",       "analysis.bulk_max_box",
      "analysis.bulk_boxes_per_octave"};
  return *kKeys;
}
const std::vector<std::string>& ThreeDimensionalKeys() {
  static const auto* const kKeys = new std::vector<std::string>{
      "network.lz", "analysis.samples_per_unit_3d"};
  return *kKeys;
}

// clang-format off
// The keys of ExperimentConfig itself, in the order they are emitted around
// the module tables.
std::vector<OptionDescriptor<ExperimentConfig>> TopKeys() {
  using C = ExperimentConfig;
  return {
    Option<C>("name", [](auto& c) -> auto& { return c.name; }, Unbounded(), "label; default output directory `results/<name>`", "`[A-Za-z0-9_.-]+`"),
    Option<C>("seed", [](auto& c) -> auto& { return c.seed; }, Unbounded(), "experiment seed; realisation r at concentration c uses `DeriveSeed(seed, round(1e6 c), r)`", "0 .. 2^64-1"),
  };
}
// Integers >= 1, repeats allowed, possibly none.
Bounds CountList() {
  Bounds bounds = AtLeast(1);
  bounds.multiple_of = 1;
  bounds.list_distinct = false;
  bounds.list_may_be_empty = true;
  return bounds;
}

std::vector<OptionDescriptor<ExperimentConfig>> NetworkKeys() {
  using C = ExperimentConfig;
  return {
    Option<C>("network.vacancy_concentrations", [](auto& c) -> auto& { return c.vacancy_concentrations; }, ClosedOpen(0, 1), "fraction c of sites removed, exactly round(c lx ly) (3D: round(c lx ly lz)); one task per c", "number or list, each in [0, 1), distinct"),
    Option<C>("network.realizations", [](auto& c) -> auto& { return c.realizations; }, AtLeast(1), "realisations per concentration (at most 100000 networks over all concentrations: a larger ensemble is several experiments with different `seed`s)", ">= 1, networks in all <= 100000"),
    Option<C>("network.realizations_by_concentration", [](auto& c) -> auto& { return c.realizations_by_concentration; }, CountList(), "realisations of each concentration in turn, replacing `network.realizations` (the paper: 10, and 13 at c = 0.495); empty: `network.realizations` everywhere", "empty, or one integer >= 1 per concentration"),
  };
}
std::vector<OptionDescriptor<ExperimentConfig>> OutputKeys() {
  using C = ExperimentConfig;
  return {
    Option<C>("output.network", [](auto& c) -> auto& { return c.output.network; }, "write `network.h5` per realisation"),
  };
}
// clang-format on

}  // namespace

const std::vector<OptionDescriptor<ExperimentConfig>>& ExperimentOptionTable() {
  using C = ExperimentConfig;
  static const auto* const kTable = [] {
    auto* table = new std::vector<OptionDescriptor<C>>;
    auto append = [table](std::vector<OptionDescriptor<C>> rows) {
      table->insert(table->end(), rows.begin(), rows.end());
    };
    append(TopKeys());
    append(NestOptions<C>("network.", NetworkOptionTable(),
                          [](C& c) -> NetworkOptions& { return c.network; }));
    append(NetworkKeys());
    append(NestOptions<C>("relax.", RelaxOptionTable(),
                          [](C& c) -> RelaxOptions& { return c.relax; }));
    append(NestOptions<C>("analysis.", AnalysisOptionTable(),
                          [](C& c) -> AnalysisOptions& { return c.analysis; }));
    append(OutputKeys());
    for (OptionDescriptor<C>& descriptor : *table) {
      if (descriptor.key == kMinimizerKey) {
        descriptor.meaning +=
            "; a list of distinct ones runs a comparison on the same networks";
        descriptor.allowed = "one or a list of: " + [] {
          std::string names;
          for (const std::string& name : MinimizerTypeNames()) {
            names += (names.empty() ? "" : ", ") + name;
          }
          return names;
        }();
      }
    }
    return table;
  }();
  return *kTable;
}

const std::vector<OptionOrder<ExperimentConfig>>& ExperimentOptionOrders() {
  using C = ExperimentConfig;
  static const auto* const kOrders = [] {
    auto* orders = new std::vector<OptionOrder<C>>(
        NestOrders<C>("relax.", RelaxOptionOrders(),
                      [](C& c) -> RelaxOptions& { return c.relax; }));
    const std::vector<OptionOrder<C>> analysis =
        NestOrders<C>("analysis.", AnalysisOptionOrders(),
                      [](C& c) -> AnalysisOptions& { return c.analysis; });
    orders->insert(orders->end(), analysis.begin(), analysis.end());
    return orders;
  }();
  return *kOrders;
}

std::string OptionsText() {
  std::string text;
  bool tips_written = false;
  const auto& table = ExperimentOptionTable();
  for (size_t i = 0; i < table.size(); ++i) {
    const auto& descriptor = table[i];
    text += descriptor.key + ": " + OptionDefaultText(descriptor) + "  # " +
            OptionAllowedText(descriptor) + "; " + descriptor.meaning + "\n";
    const bool last_analysis =
        descriptor.key.rfind("analysis.", 0) == 0 &&
        (i + 1 == table.size() || table[i + 1].key.rfind("analysis.", 0) != 0);
    if (last_analysis && !tips_written) {
      text += std::string(kTipsKey) +
              ": []  # list of maps with the keys of analysis.tip; tips "
              "applied in turn to the same surfaces (a tip sweep)\n";
      tips_written = true;
    }
  }
  return text;
}

std::string OptionsMarkdownTable() {
  std::string rows = OptionMarkdownRows(ExperimentOptionTable());
  // analysis.tips after the last analysis key.
  const std::string tips_row =
      "| `analysis.tips` | `[]` | list of maps with the keys of "
      "`analysis.tip` | tips applied in turn to the same surfaces (a tip "
      "sweep): per tip `OUT/tips/NN_LABEL/` and `OUT/tip_sweep.csv` |\n";
  size_t insert_at = std::string::npos;
  for (size_t at = rows.find("| `analysis."); at != std::string::npos;
       at = rows.find("| `analysis.", at + 1)) {
    insert_at = rows.find('\n', at) + 1;
  }
  if (insert_at == std::string::npos) insert_at = rows.size();
  rows.insert(insert_at, tips_row);
  return "| key | default | allowed | meaning |\n"
         "| --- | --- | --- | --- |\n" +
         rows;
}

namespace {

struct KeySpec {
  // Dotted path, e.g. "relax.lbfgs_rank".
  std::string path;
  // Reads `node` into the field; throws ConfigError through `site`.
  std::function<void(const YAML::Node& node, const Site& site,
                     ExperimentConfig* config)>
      parse;
  // Writes the field's value.
  std::function<void(const ExperimentConfig& config, YAML::Emitter* out)> emit;
};

// The parser and emitter of one descriptor, by its type.
KeySpec KeyOf(const OptionDescriptor<ExperimentConfig>& descriptor) {
  using C = ExperimentConfig;
  KeySpec spec;
  spec.path = descriptor.key;
  const Bounds bounds = descriptor.bounds;
  const bool is_path = descriptor.is_path;
  std::visit(
      [&spec, bounds, is_path](const auto& ref) {
        using Ref = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<Ref, OptionEnumRef<C>>) {
          spec.parse = [ref](const YAML::Node& node, const Site& site,
                             C* config) {
            const std::string allowed = JoinNames(ref.names());
            if (!node.IsScalar()) {
              site.Fail("expected one of " + allowed + ", got " +
                        DescribeNode(node));
            }
            if (!ref.set(node.Scalar(), config)) {
              site.Fail("unknown value '" + node.Scalar() +
                        "'; allowed values: " + allowed);
            }
          };
          spec.emit = [ref](const C& config, YAML::Emitter* out) {
            *out << ref.get(config);
          };
        } else if constexpr (std::is_same_v<Ref, OptionRef<C, std::string>>) {
          if (is_path) {
            spec.parse = [ref](const YAML::Node& node, const Site& site,
                               C* config) {
              ref(*config) = PathCodec::Parse(node, site);
            };
            spec.emit = [ref](const C& config, YAML::Emitter* out) {
              PathCodec::Emit(ref(const_cast<C&>(config)), out);
            };
          } else {
            spec.parse = [ref, bounds](const YAML::Node& node, const Site& site,
                                       C* config) {
              ref(*config) = Codec<std::string>::Parse(node, site, bounds);
            };
            spec.emit = [ref](const C& config, YAML::Emitter* out) {
              Codec<std::string>::Emit(ref(const_cast<C&>(config)), out);
            };
          }
        } else {
          using T = std::decay_t<decltype(ref(std::declval<C&>()))>;
          spec.parse = [ref, bounds](const YAML::Node& node, const Site& site,
                                     C* config) {
            ref(*config) = Codec<T>::Parse(node, site, bounds);
          };
          spec.emit = [ref](const C& config, YAML::Emitter* out) {
            Codec<T>::Emit(ref(const_cast<C&>(config)), out);
          };
        }
      },
      descriptor.ref);
  return spec;
}

// relax.minimizer: one minimiser, or a list of distinct ones to compare on
// the same networks (ExperimentConfig::minimizers; relax.minimizer is then
// the first).
KeySpec MinimizerKey() {
  KeySpec spec;
  spec.path = kMinimizerKey;
  auto parse_one = [](const YAML::Node& node, const Site& site,
                      const std::string& prefix) {
    const std::string allowed = JoinNames(MinimizerTypeNames());
    if (!node.IsScalar()) {
      site.Fail(prefix + "expected one of " + allowed + ", got " +
                DescribeNode(node));
    }
    MinimizerType type{};
    if (!StringToMinimizerType(node.Scalar(), &type)) {
      site.Fail(prefix + "unknown value '" + node.Scalar() +
                "'; allowed values: " + allowed);
    }
    return type;
  };
  spec.parse = [parse_one](const YAML::Node& node, const Site& site,
                           ExperimentConfig* config) {
    if (!node.IsSequence()) {
      config->relax.minimizer = parse_one(node, site, "");
      config->minimizers = {config->relax.minimizer};
      return;
    }
    if (node.size() == 0) site.Fail("must not be an empty list");
    std::vector<MinimizerType> minimizers;
    for (size_t i = 0; i < node.size(); ++i) {
      Site element_site = site;
      if (site.line > 0 && LineOf(node[i]) > 0) {
        element_site.line = LineOf(node[i]);
      }
      const std::string prefix = "element " + std::to_string(i) + ": ";
      const MinimizerType type = parse_one(node[i], element_site, prefix);
      for (size_t j = 0; j < minimizers.size(); ++j) {
        if (minimizers[j] == type) {
          element_site.Fail(prefix + "duplicate value '" + node[i].Scalar() +
                            "' (same as element " + std::to_string(j) + ")");
        }
      }
      minimizers.push_back(type);
    }
    config->minimizers = minimizers;
    config->relax.minimizer = minimizers.front();
  };
  spec.emit = [](const ExperimentConfig& config, YAML::Emitter* out) {
    if (config.minimizers.size() <= 1) {
      *out << std::string(MinimizerTypeToString(config.relax.minimizer));
      return;
    }
    *out << YAML::Flow << YAML::BeginSeq;
    for (const MinimizerType type : config.minimizers) {
      *out << std::string(MinimizerTypeToString(type));
    }
    *out << YAML::EndSeq;
  };
  return spec;
}

const std::vector<KeySpec>& KeyTable();

// The directory relative paths in `source` are taken from: the config file's
// own directory, or the working directory for --set and text.
std::filesystem::path SourceDirectory(const std::string& source) {
  std::error_code error;
  if (source != kOverrideSource &&
      std::filesystem::is_regular_file(source, error)) {
    return std::filesystem::absolute(source, error).parent_path();
  }
  return std::filesystem::current_path(error);
}

// Reads the table of a file tip (analysis.tip.file, or a file in
// analysis.tips) into tip->profile_radius / profile_height, and replaces
// tip->file by its absolute path, so that the config.yaml of a run still
// finds it. Errors name `site` (the key that gave the file) and the file.
void LoadTipTable(const Site& site, TipOptions* tip) {
  if (tip->shape != TipShape::kFile) return;
  if (tip->file.empty()) site.Fail("shape file needs a tip file (key 'file')");
  std::error_code error;
  std::filesystem::path path(tip->file);
  if (path.is_relative()) path = SourceDirectory(site.source) / path;
  path = std::filesystem::absolute(path, error).lexically_normal();
  CsvTable table;
  try {
    table = ReadCsv(path.string());
  } catch (const std::runtime_error& e) {
    site.Fail(std::string("tip file: ") + e.what());
  }
  const int r = table.Column("r");
  const int p = table.Column("p");
  if (r < 0 || p < 0) {
    site.Fail("tip file " + path.string() +
              ":1: the header must name columns 'r' and 'p'");
  }
  tip->file = path.string();
  tip->profile_radius.clear();
  tip->profile_height.clear();
  for (const std::vector<double>& row : table.rows) {
    tip->profile_radius.push_back(row[r]);
    tip->profile_height.push_back(row[p]);
  }
  std::string problem;
  if (!tip->IsValid(&problem)) {
    site.Fail("tip file " + path.string() + ": " + problem);
  }
}

// analysis.tips: a list of tips (maps with the keys of analysis.tip), each
// applied in turn to the same relaxed surfaces (ExperimentConfig::tips).
KeySpec TipsKey() {
  KeySpec spec;
  spec.path = kTipsKey;
  spec.parse = [](const YAML::Node& node, const Site& site,
                  ExperimentConfig* config) {
    if (node.IsNull()) {
      config->tips.clear();
      return;
    }
    if (!node.IsSequence()) {
      site.Fail(
          "expected a list of tips (maps such as {shape: paraboloid, "
          "radius: 2}), got " +
          DescribeNode(node));
    }
    std::vector<TipOptions> tips;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node& element = node[i];
      Site element_site{
          site.source,
          site.line > 0 && LineOf(element) > 0 ? LineOf(element) : site.line,
          site.key + "[" + std::to_string(i) + "]"};
      if (!element.IsMap()) {
        element_site.Fail("expected a map of tip keys, got " +
                          DescribeNode(element));
      }
      ExperimentConfig scratch;
      std::vector<std::string> names;
      for (const auto& descriptor : TipOptionTable()) {
        names.push_back(descriptor.key);
      }
      for (const auto& entry : element) {
        const std::string name =
            entry.first.IsScalar() ? entry.first.Scalar() : std::string();
        Site key_site{element_site.source,
                      site.line > 0 && LineOf(entry.first) > 0
                          ? LineOf(entry.first)
                          : element_site.line,
                      element_site.key + "." + name};
        if (std::find(names.begin(), names.end(), name) == names.end()) {
          key_site.Fail("unknown tip key; allowed: " + JoinNames(names));
        }
        const KeySpec* key = nullptr;
        for (const KeySpec& candidate : KeyTable()) {
          if (candidate.path == "analysis.tip." + name) key = &candidate;
        }
        key->parse(entry.second, key_site, &scratch);
      }
      TipOptions& tip = scratch.analysis.tip;
      std::string problem;
      if (tip.shape != TipShape::kFile && !tip.IsValid(&problem)) {
        element_site.Fail(problem);
      }
      LoadTipTable(element_site, &tip);
      tips.push_back(tip);
    }
    config->tips = tips;
  };
  spec.emit = [](const ExperimentConfig& config, YAML::Emitter* out) {
    *out << YAML::BeginSeq;
    for (const TipOptions& tip : config.tips) {
      *out << YAML::Flow << YAML::BeginMap;
      for (const auto& descriptor : TipOptionTable()) {
        *out << YAML::Key << descriptor.key << YAML::Value;
        const std::string text = OptionValueText(descriptor, tip);
        if (std::holds_alternative<OptionRef<TipOptions, std::string>>(
                descriptor.ref)) {
          *out << YAML::DoubleQuoted << text;
        } else {
          *out << text;
        }
      }
      *out << YAML::EndMap;
    }
    *out << YAML::EndSeq;
  };
  return spec;
}

const std::vector<KeySpec>& KeyTable() {
  static const auto* const kTable = [] {
    auto* table = new std::vector<KeySpec>;
    for (const auto& descriptor : ExperimentOptionTable()) {
      table->push_back(descriptor.key == kMinimizerKey ? MinimizerKey()
                                                       : KeyOf(descriptor));
    }
    // After the analysis keys: the section stays contiguous.
    auto last_analysis = table->begin();
    for (auto it = table->begin(); it != table->end(); ++it) {
      if (it->path.rfind("analysis.", 0) == 0) last_analysis = it + 1;
    }
    table->insert(last_analysis, TipsKey());
    return table;
  }();
  return *kTable;
}

// ---------------------------------------------------------------------------
// The key tree implied by the table.

std::string JoinPath(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

std::string LastComponent(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

const KeySpec* FindKey(const std::string& path) {
  for (const KeySpec& spec : KeyTable()) {
    if (spec.path == path) return &spec;
  }
  return nullptr;
}

// True for "" (the top level) and every proper prefix of a table path.
bool IsSection(const std::string& path) {
  if (path.empty()) return true;
  const std::string prefix = path + ".";
  for (const KeySpec& spec : KeyTable()) {
    if (spec.path.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

bool IsKnown(const std::string& path) {
  return FindKey(path) != nullptr || IsSection(path);
}

// The names allowed directly under `section`, in table order.
std::vector<std::string> ChildNames(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> names;
  for (const KeySpec& spec : KeyTable()) {
    if (spec.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = spec.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      names.push_back(name);
    }
  }
  return names;
}

size_t Levenshtein(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The best suggestion for the unknown `name` under `section`, or "".
std::string Suggestion(const std::string& section, const std::string& name) {
  constexpr size_t kMaxDistance = 3;
  std::string best;
  size_t best_distance = kMaxDistance + 1;
  std::string prefix_match;
  for (const std::string& candidate : ChildNames(section)) {
    const size_t distance = Levenshtein(name, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
    if (prefix_match.empty() && !name.empty() &&
        candidate.compare(0, name.size(), name) == 0) {
      prefix_match = candidate;
    }
  }
  // A key of another section with exactly this name ("lx" at the top level
  // means "network.lx") beats a distant local match.
  if (best_distance > 1) {
    for (const KeySpec& spec : KeyTable()) {
      if (LastComponent(spec.path) == name && spec.path != name) {
        return spec.path;
      }
    }
  }
  if (!best.empty()) return best;
  return prefix_match;
}

[[noreturn]] void FailUnknownKey(const std::string& section,
                                 const std::string& name, const Site& site) {
  const std::string suggestion = Suggestion(section, name);
  if (!suggestion.empty()) {
    site.Fail("unknown key; did you mean '" + suggestion + "'?");
  }
  site.Fail("unknown key; allowed " +
            (section.empty() ? std::string("top-level keys")
                             : "keys in '" + section + "'") +
            ": " + JoinNames(ChildNames(section)));
}

std::string Trim(const std::string& text) {
  const char* kSpace = " \t\r\n";
  const size_t begin = text.find_first_not_of(kSpace);
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(kSpace);
  return text.substr(begin, end - begin + 1);
}

// ---------------------------------------------------------------------------
// Applying YAML to a configuration.

class ConfigBuilder {
 public:
  ConfigBuilder(std::string source, ExperimentConfig* config)
      : source_(std::move(source)), config_(config) {}

  void ApplyDocument(const YAML::Node& root) {
    if (root.IsNull()) return;  // An empty file: all defaults.
    if (!root.IsMap()) {
      throw ConfigError(
          source_, LineOf(root), "",
          "the top level must be a map of keys, got " + DescribeNode(root));
    }
    ApplyValue("", root, Site{source_, LineOf(root), ""},
               /*use_lines=*/true);
  }

  void ApplyOverride(const std::string& assignment) {
    const size_t equals = assignment.find('=');
    if (equals == std::string::npos) {
      throw ConfigError(kOverrideSource, 0, "",
                        "expected KEY=VALUE, got '" + assignment + "'");
    }
    const std::string key = Trim(assignment.substr(0, equals));
    const Site site{kOverrideSource, 0, key};
    if (key.empty()) site.Fail("empty key in '" + assignment + "'");

    std::string path;
    size_t begin = 0;
    while (true) {
      const size_t dot = key.find('.', begin);
      const std::string name = key.substr(
          begin, dot == std::string::npos ? std::string::npos : dot - begin);
      if (name.empty()) site.Fail("empty component in the dotted key");
      if (FindKey(path) != nullptr) {
        site.Fail("'" + path + "' is a value, not a map of keys");
      }
      const std::string child = JoinPath(path, name);
      if (!IsKnown(child)) FailUnknownKey(path, name, site);
      path = child;
      if (dot == std::string::npos) break;
      begin = dot + 1;
    }

    YAML::Node value;
    try {
      value = YAML::Load(assignment.substr(equals + 1));
    } catch (const YAML::ParserException& e) {
      site.Fail("malformed YAML value '" + assignment.substr(equals + 1) +
                "': " + e.msg);
    }
    ApplyValue(path, value, site, /*use_lines=*/false);
  }

  // analysis.tip with shape file: reads its table (LoadTipTable), the file
  // relative to the config file that named it.
  void LoadTipFiles() {
    if (config_->analysis.tip.shape != TipShape::kFile) return;
    const Assignment* set = FindAssignment("analysis.tip.file");
    if (set == nullptr) set = FindAssignment("analysis.tip.shape");
    const Site site{set ? set->source : source_, set ? set->line : 0,
                    "analysis.tip.file"};
    LoadTipTable(site, &config_->analysis.tip);
  }

  void Validate() const {
    // Concentrations name their directories by ConcentrationKey (c to 1e-6).
    const std::vector<double>& concentrations = config_->vacancy_concentrations;
    for (size_t i = 0; i < concentrations.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (ConcentrationKey(concentrations[i]) !=
            ConcentrationKey(concentrations[j])) {
          continue;
        }
        const Assignment* set =
            FindAssignment("network.vacancy_concentrations");
        throw ConfigError(
            set ? set->source : source_, set ? set->line : 0,
            "network.vacancy_concentrations",
            "element " + std::to_string(i) + ": duplicate value " +
                FormatDouble(concentrations[i]) + " (same as element " +
                std::to_string(j) + ", " + FormatDouble(concentrations[j]) +
                ", to 1e-6 absolute: directory names and seeds use "
                "round(1e6 c))");
      }
    }
    const std::vector<double>& counts = config_->realizations_by_concentration;
    if (!counts.empty()) {
      const Assignment* set =
          FindAssignment("network.realizations_by_concentration");
      const std::string source = set ? set->source : source_;
      const int line = set ? set->line : 0;
      if (counts.size() != concentrations.size()) {
        throw ConfigError(source, line, "network.realizations_by_concentration",
                          "has " + std::to_string(counts.size()) +
                              " elements, but "
                              "network.vacancy_concentrations has " +
                              std::to_string(concentrations.size()) +
                              " (one count per concentration, or none)");
      }
    }
    ValidateNetworkCount();
    ValidateHistoryMemory();
    for (const OptionOrder<ExperimentConfig>& order :
         ExperimentOptionOrders()) {
      if (order.Holds(*config_)) continue;
      const double smaller = order.get_smaller(*config_);
      const double larger = order.get_larger(*config_);
      const std::string relation = order.strict ? "<" : "<=";
      const std::string inverse = order.strict ? ">" : ">=";
      const Assignment* smaller_set = FindAssignment(order.smaller);
      const Assignment* larger_set = FindAssignment(order.larger);
      const bool blame_smaller =
          smaller_set != nullptr &&
          (larger_set == nullptr || smaller_set->order > larger_set->order);
      if (blame_smaller) {
        throw ConfigError(smaller_set->source, smaller_set->line, order.smaller,
                          "must be " + relation + " " + order.larger + " (" +
                              FormatDouble(larger) + "), got " +
                              FormatDouble(smaller));
      }
      throw ConfigError(larger_set ? larger_set->source : source_,
                        larger_set ? larger_set->line : 0, order.larger,
                        "must be " + inverse + " " + order.smaller + " (" +
                            FormatDouble(smaller) + "), got " +
                            FormatDouble(larger));
    }

    // 3D relaxes with lbfgs unless relax.minimizer names another (checked
    // by ValidateDimension: preconditioned_lbfgs allowed, the rest refused).
    if (config_->network.dimension == 3 &&
        FindAssignment(kMinimizerKey) == nullptr) {
      config_->relax.minimizer = MinimizerType::kLbfgs;
      config_->minimizers.clear();
    }
    ValidateDimension();
    if (config_->network.periodic_y) ValidatePeriodicBulk();

    // Backstops: the lower layers' own validation (e.g. the network's size
    // limit, which no single key's range expresses).
    std::string error;
    for (const double c : config_->vacancy_concentrations) {
      NetworkOptions network = config_->network;
      network.vacancy_concentration = c;
      if (!network.IsValid(&error)) FailSection("network", error);
    }
    if (!config_->relax.IsValid(&error)) FailSection("relax", error);
    if (!config_->analysis.IsValid(&error)) FailSection("analysis", error);
  }

 private:
  // At most kMaxExperimentNetworks networks in all: the count would
  // otherwise overflow the task numbering long before it finished.
  void ValidateNetworkCount() const {
    int64_t networks = 0;
    const size_t concentrations = config_->vacancy_concentrations.size();
    const bool by_concentration =
        !config_->realizations_by_concentration.empty();
    for (size_t i = 0; i < concentrations; ++i) {
      networks +=
          by_concentration
              ? static_cast<int64_t>(config_->realizations_by_concentration[i])
              : config_->realizations;
      if (networks > kMaxExperimentNetworks) break;
    }
    if (networks <= kMaxExperimentNetworks) return;
    const std::string key = by_concentration
                                ? "network.realizations_by_concentration"
                                : "network.realizations";
    const Assignment* set = FindAssignment(key);
    char problem[512];
    if (by_concentration) {
      std::snprintf(problem, sizeof(problem),
                    "asks for more than %lld networks over its %zu "
                    "concentrations; one experiment runs at most %lld (a "
                    "larger ensemble is several experiments with different "
                    "`seed`s, each its own gelnet run)",
                    static_cast<long long>(kMaxExperimentNetworks),
                    concentrations,
                    static_cast<long long>(kMaxExperimentNetworks));
    } else {
      std::snprintf(
          problem, sizeof(problem),
          "%d realisations at each of %zu concentration(s) would start %.3g "
          "networks of %d x %d; one experiment runs at most %lld (at most "
          "%lld realisations here; a larger ensemble is several experiments "
          "with different `seed`s, each its own gelnet run)",
          config_->realizations, concentrations,
          static_cast<double>(config_->realizations) *
              static_cast<double>(concentrations),
          config_->network.lx, config_->network.ly,
          static_cast<long long>(kMaxExperimentNetworks),
          static_cast<long long>(kMaxExperimentNetworks /
                                 static_cast<int64_t>(concentrations)));
    }
    throw ConfigError(set ? set->source : source_, set ? set->line : 0, key,
                      problem);
  }

  // The L-BFGS histories are the largest arrays a relaxation allocates:
  // 2 rank vectors of 2 doubles per node (s and y). A rank whose history
  // cannot fit is refused here, naming the memory, instead of ending in
  // std::bad_alloc once the run has started.
  void ValidateHistoryMemory() const {
    const double limit_gb = config_->relax.memory_limit_gb > 0.0
                                ? config_->relax.memory_limit_gb
                                : PhysicalMemoryGb();
    if (!(limit_gb > 0.0)) return;  // unknown: nothing to check against
    const NetworkOptions& network = config_->network;
    const double doubles_per_vector =
        network.dimension == 3 ? 3.0 * network.lx * network.ly * network.lz
                               : 2.0 * network.lx * network.ly;
    const struct {
      const char* key;
      int rank;
    } histories[] = {
        {"relax.lbfgs_rank", config_->relax.line_search.lbfgs_rank},
        {"relax.preconditioned_lbfgs_rank",
         config_->relax.preconditioned.lbfgs_rank},
        {"relax.paper_lbfgs_memory", config_->relax.paper.memory},
    };
    for (const auto& history : histories) {
      const double gb = 2.0 * history.rank * doubles_per_vector * 8.0 / 1e9;
      if (gb <= limit_gb) continue;
      const int fits = static_cast<int>(
          std::floor(limit_gb * 1e9 / (2.0 * doubles_per_vector * 8.0)));
      char problem[640];
      std::snprintf(
          problem, sizeof(problem),
          "%d keeps 2 x %d history vectors of %.0f doubles for a %d x %d "
          "network: %.3g GB, more than the %.3g GB allowed (%s); at most %d "
          "fits (Ceres' default rank is 20, the paper's m 5); on a larger "
          "node set relax.memory_limit_gb to its memory in GB",
          history.rank, history.rank, doubles_per_vector, config_->network.lx,
          config_->network.ly, gb, limit_gb,
          config_->relax.memory_limit_gb > 0.0
              ? "relax.memory_limit_gb"
              : "this machine's physical memory; relax.memory_limit_gb 0",
          std::max(fits, 0));
      const Assignment* set = FindAssignment(history.key);
      throw ConfigError(set ? set->source : source_, set ? set->line : 0,
                        history.key, problem);
    }
  }

  struct Assignment {
    std::string source;
    int line = 0;
    int order = 0;
  };

  // network.dimension: the keys only the other dimension knows are refused
  // where they were set, as are a rest-length law the dimension does not
  // allow and a 3D layer that is not periodic in y (an odd or too small ly).
  void ValidateDimension() const {
    const int dimension = config_->network.dimension;
    const Assignment* dimension_set = FindAssignment("network.dimension");
    const std::string dimension_text =
        "network.dimension " + std::to_string(dimension) +
        (dimension_set != nullptr && dimension_set->line > 0
             ? " (" + dimension_set->source + ":" +
                   std::to_string(dimension_set->line) + ")"
             : std::string(dimension == 2 ? " (the default)" : ""));
    const std::vector<std::string>& refused =
        dimension == 3 ? TwoDimensionalKeys() : ThreeDimensionalKeys();
    for (const std::string& key : refused) {
      const Assignment* set = FindAssignment(key);
      if (set == nullptr) continue;
      throw ConfigError(
          set->source, set->line, key,
          std::string("is a key of the ") + (dimension == 3 ? "2D" : "3D") +
              " model only, not allowed with " + dimension_text +
              "; the keys of the other dimension are " +
              JoinNames(dimension == 3 ? ThreeDimensionalKeys()
                                       : TwoDimensionalKeys()) +
              " (docs/model.md, \"The three-dimensional model\")");
    }
    if (dimension == 3) {
      // Two minimisers relax a 3D network: lbfgs (Ceres' 3D spring costs;
      // the default in 3D) and preconditioned_lbfgs (gelnet's fused energy
      // and Hessian, generic in the dimension); every other one runs 2D-only
      // code. Refused here, before a run writes anything, rather than by
      // the relaxation.
      std::vector<MinimizerType> minimizers = config_->minimizers;
      if (minimizers.empty()) minimizers = {config_->relax.minimizer};
      for (const MinimizerType type : minimizers) {
        if (type == MinimizerType::kLbfgs ||
            type == MinimizerType::kPreconditionedLbfgs) {
          continue;
        }
        const Assignment* set = FindAssignment(kMinimizerKey);
        throw ConfigError(
            set ? set->source : source_, set ? set->line : 0, kMinimizerKey,
            std::string(MinimizerTypeToString(type)) +
                " relaxes 2D networks only, not allowed with " +
                dimension_text + "; allowed: lbfgs, preconditioned_lbfgs");
      }
    }
    const RestLengthDistribution law =
        config_->network.rest_length_distribution;
    if (dimension == 2 && law == RestLengthDistribution::kMaxwell) {
      const Assignment* set =
          FindAssignment("network.rest_length_distribution");
      throw ConfigError(
          set ? set->source : source_, set ? set->line : 0,
          "network.rest_length_distribution",
          "maxwell (the length of a 3D Gaussian vector) is not allowed with " +
              dimension_text +
              "; allowed: by_dimension, rayleigh (with "
              "network.dimension 3 also maxwell)");
    }
    const int ly = config_->network.ly;
    if (dimension == 3 && (ly % 2 != 0 || ly < 4)) {
      const Assignment* ly_set = FindAssignment("network.ly");
      const bool blame_ly =
          ly_set != nullptr &&
          (dimension_set == nullptr || ly_set->order > dimension_set->order);
      const Assignment* set = blame_ly ? ly_set : dimension_set;
      throw ConfigError(
          set ? set->source : source_, set ? set->line : 0,
          blame_ly ? "network.ly" : "network.dimension",
          std::string(blame_ly ? "with network.dimension 3 " : "") +
              "needs an even network.ly >= 4 (every layer is periodic in y: "
              "the row offsets (j mod 2)/2 must repeat across the seam), "
              "got " +
              std::to_string(ly));
    }
  }

  // network.periodic_y: the rows must pair across the seam. (The keys of the
  // surface analysis and the bulk band are accepted and do not apply.)
  void ValidatePeriodicBulk() const {
    const int ly = config_->network.ly;
    if (ly % 2 == 0 && ly >= 4) return;
    const Assignment* ly_set = FindAssignment("network.ly");
    const Assignment* periodic_set = FindAssignment("network.periodic_y");
    const bool blame_ly =
        ly_set != nullptr &&
        (periodic_set == nullptr || ly_set->order > periodic_set->order);
    const Assignment* set = blame_ly ? ly_set : periodic_set;
    throw ConfigError(
        set ? set->source : source_, set ? set->line : 0,
        blame_ly ? "network.ly" : "network.periodic_y",
        std::string(blame_ly ? "with network.periodic_y " : "") +
            "needs an even network.ly >= 4 (the row offsets (j mod 2)/2 "
            "must repeat across the seam), got " +
            std::to_string(ly));
  }

  // Reports `problem` about a whole section at the key of it set last.
  [[noreturn]] void FailSection(const std::string& section,
                                const std::string& problem) const {
    const Assignment* latest = nullptr;
    const std::string prefix = section + ".";
    for (const auto& [path, assignment] : assigned_) {
      if (path.compare(0, prefix.size(), prefix) == 0 &&
          (latest == nullptr || assignment.order > latest->order)) {
        latest = &assignment;
      }
    }
    if (latest == nullptr) throw ConfigError(source_, 0, section, problem);
    throw ConfigError(latest->source, latest->line, section, problem);
  }

  const Assignment* FindAssignment(const std::string& path) const {
    const auto it = assigned_.find(path);
    return it == assigned_.end() ? nullptr : &it->second;
  }

  // Applies `value` at `path` (a key of the table or a section); `site` names
  // the source and the line of the key that introduced it.
  void ApplyValue(const std::string& path, const YAML::Node& value,
                  const Site& site, bool use_lines) {
    if (const KeySpec* spec = FindKey(path)) {
      spec->parse(value, site, config_);
      assigned_[path] = Assignment{site.source, site.line, ++order_};
      return;
    }
    if (!value.IsMap()) {
      site.Fail("expected a map of keys, got " + DescribeNode(value));
    }
    std::map<std::string, int> seen;
    for (const auto& entry : value) {
      const YAML::Node& key_node = entry.first;
      const int line = use_lines ? LineOf(key_node) : 0;
      if (!key_node.IsScalar()) {
        Site{site.source, line, path}.Fail("keys must be strings, got " +
                                           DescribeNode(key_node));
      }
      const std::string& name = key_node.Scalar();
      const std::string child = JoinPath(path, name);
      const Site child_site{site.source, line, child};
      const auto [it, inserted] = seen.emplace(name, line);
      if (!inserted) {
        child_site.Fail(it->second > 0 ? "duplicate key (first given at line " +
                                             std::to_string(it->second) + ")"
                                       : "duplicate key");
      }
      if (name.empty() || name.find('.') != std::string::npos ||
          !IsKnown(child)) {
        FailUnknownKey(path, name, child_site);
      }
      ApplyValue(child, entry.second, child_site, use_lines);
    }
  }

  std::string source_;
  ExperimentConfig* config_;
  std::map<std::string, Assignment> assigned_;
  int order_ = 0;
};

// Whether the resolved YAML of a configuration of `dimension` writes the key
// `path`. A 2D configuration leaves out network.dimension, lz and
// rest_length_distribution (2, unused and Rayleigh: their values cannot
// matter), so that it resolves exactly as before the 3D model existed (its
// config.yaml and checkpoint identity unchanged); a 3D one leaves out the 2D
// keys, which would be refused when the YAML is read back.
bool IsWrittenInDimension(const std::string& path, int dimension) {
  if (dimension == 3) {
    const std::vector<std::string>& refused = TwoDimensionalKeys();
    return std::find(refused.begin(), refused.end(), path) == refused.end();
  }
  const std::vector<std::string>& three_d = ThreeDimensionalKeys();
  return path != "network.dimension" &&
         path != "network.rest_length_distribution" &&
         std::find(three_d.begin(), three_d.end(), path) == three_d.end();
}

void EmitSection(const std::string& section, const ExperimentConfig& config,
                 YAML::Emitter* out) {
  *out << YAML::BeginMap;
  for (const std::string& name : ChildNames(section)) {
    const std::string path = JoinPath(section, name);
    if (!IsWrittenInDimension(path, config.network.dimension)) continue;
    *out << YAML::Key << name << YAML::Value;
    if (const KeySpec* spec = FindKey(path)) {
      spec->emit(config, out);
    } else {
      EmitSection(path, config, out);
    }
  }
  *out << YAML::EndMap;
}

}  // namespace

ConfigError::ConfigError(std::string source, int line, std::string key,
                         std::string problem)
    : std::runtime_error(FormatConfigError(source, line, key, problem)),
      source_(std::move(source)),
      line_(line),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

ExperimentConfig LoadExperimentConfig(
    const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path, 0, "", "cannot read file: it is a directory");
  }
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ConfigError(path, 0, "",
                      std::string("cannot read file") +
                          (error != 0 ? std::string(": ") + std::strerror(error)
                                      : std::string()));
  }
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  if (in.bad()) throw ConfigError(path, 0, "", "cannot read file");
  return ParseExperimentConfig(text, path, overrides);
}

ExperimentConfig ParseExperimentConfig(
    const std::string& yaml_text, const std::string& source,
    const std::vector<std::string>& overrides) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      "malformed YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    throw ConfigError(source, LineOf(documents[1]), "",
                      "expected a single YAML document, got " +
                          std::to_string(documents.size()));
  }

  ExperimentConfig config;
  ConfigBuilder builder(source, &config);
  try {
    if (!documents.empty()) builder.ApplyDocument(documents[0]);
    for (const std::string& assignment : overrides) {
      builder.ApplyOverride(assignment);
    }
  } catch (const YAML::Exception& e) {
    // Not expected: every node access above is type-checked first.
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      std::string("YAML error: ") + e.msg);
  }
  builder.LoadTipFiles();
  builder.Validate();
  return config;
}

std::string ResolvedConfigYaml(const ExperimentConfig& config) {
  YAML::Emitter out;
  EmitSection("", config, &out);
  return std::string(out.c_str()) + "\n";
}

ExperimentConfig ResultDefiningConfig(const ExperimentConfig& config) {
  ExperimentConfig result = config;
  result.relax.display = DisplayOptions();
  result.relax.checkpoint_seconds = RelaxOptions().checkpoint_seconds;
  result.relax.memory_limit_gb = RelaxOptions().memory_limit_gb;
  return result;
}

int64_t ConcentrationKey(double vacancy_concentration) {
  return std::llround(vacancy_concentration * 1e6);
}

uint64_t RealizationSeed(const ExperimentConfig& config, double c,
                         int realization) {
  return DeriveSeed(config.seed, static_cast<uint64_t>(ConcentrationKey(c)),
                    static_cast<uint64_t>(realization), 0);
}

}  // namespace gelnet
