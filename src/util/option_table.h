// Option descriptors: every configurable field of an Options struct declared
// once, with its key, type, bounds and meaning (header-only, no YAML).
//
// A module lists its fields in a table, e.g.
//
//   const std::vector<OptionDescriptor<FireOptions>>& FireOptionTable() {
//     static const auto* const kTable = new std::vector<...>{
//         Option<FireOptions>("dt_start", [](auto& o) -> auto& {
//           return o.dt_start; }, GreaterThan(0), "initial FIRE time step"),
//     };
//     return *kTable;
//   }
//
// and derives from it: Options::IsValid (ValidateOptions: the bounds of
// every field plus the table's OptionOrder constraints), the YAML keys of the
// config layer (which nests the module tables under "network.", "relax.",
// "analysis."), the table of docs/options.md (OptionMarkdownRows) and the
// round-trip tests. Defaults are never written in a table: they are read from
// the default-constructed struct.
#ifndef GELNET_UTIL_OPTION_TABLE_H_
#define GELNET_UTIL_OPTION_TABLE_H_

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace gelnet {

// The shortest text that reads back to the same double: fixed notation for
// magnitudes in [1e-4, 1e7) ("10", "0.0001"), scientific otherwise ("1e-06",
// "1e+09").
inline std::string FormatOptionDouble(double value) {
  char buffer[64];
  const double magnitude = std::fabs(value);
  const bool fixed = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e7);
  const std::to_chars_result result = std::to_chars(
      buffer, buffer + sizeof(buffer), value,
      fixed ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buffer, result.ptr);
}

// `text` (a number as %g or std::to_chars write it) as a YAML float that
// YAML 1.1 readers (PyYAML's safe_load) read as a float too: "1e-06" is a
// float in YAML 1.2 but a string in YAML 1.1, whose float has a '.'; so a
// mantissa without one gets ".0" ("1.0e-06"). The value is unchanged.
inline std::string YamlFloatText(std::string text) {
  const std::size_t exponent = text.find_first_of("eE");
  if (exponent != std::string::npos &&
      text.find('.') == std::string::npos) {
    text.insert(exponent, ".0");
  }
  return text;
}

// The allowed range of a numeric option (of each element of a list).
struct Bounds {
  std::optional<double> lower;
  bool lower_inclusive = true;
  std::optional<double> upper;
  bool upper_inclusive = true;
  // If > 0, integers must also be a multiple of it.
  int multiple_of = 0;
  // Lists of numbers only: whether two elements may be equal and whether
  // the list may be empty (a list of counts, not of distinct values).
  bool list_distinct = true;
  bool list_may_be_empty = false;

  bool Contains(double value) const {
    if (std::isnan(value)) return false;
    if (lower && (lower_inclusive ? value < *lower : value <= *lower)) {
      return false;
    }
    if (upper && (upper_inclusive ? value > *upper : value >= *upper)) {
      return false;
    }
    if (multiple_of > 0 &&
        std::fmod(value, static_cast<double>(multiple_of)) != 0.0) {
      return false;
    }
    return true;
  }

  bool empty() const { return !lower && !upper && multiple_of <= 0; }

  // The range alone: "> 0", ">= 1", "(0, 1]", "a multiple of 16, >= 16";
  // "" when unbounded.
  std::string Text() const {
    std::string range;
    if (lower && upper) {
      range = std::string(lower_inclusive ? "[" : "(") +
              FormatOptionDouble(*lower) + ", " + FormatOptionDouble(*upper) +
              (upper_inclusive ? "]" : ")");
    } else if (lower) {
      range = std::string(lower_inclusive ? ">= " : "> ") +
              FormatOptionDouble(*lower);
    } else if (upper) {
      range = std::string(upper_inclusive ? "<= " : "< ") +
              FormatOptionDouble(*upper);
    }
    if (multiple_of <= 0) return range;
    const std::string multiple = "a multiple of " + std::to_string(multiple_of);
    return range.empty() ? multiple : multiple + ", " + range;
  }

  // "must be >= 3", "must be in [0, 1)", "must be a multiple of 16 and
  // >= 16"; "" when unbounded.
  std::string Requirement() const {
    std::string range;
    if (lower && upper) {
      range = "in " +
              Bounds{lower, lower_inclusive, upper, upper_inclusive, 0}.Text();
    } else if (lower || upper) {
      range = Bounds{lower, lower_inclusive, upper, upper_inclusive, 0}.Text();
    }
    if (multiple_of <= 0) return range.empty() ? "" : "must be " + range;
    const std::string multiple =
        "must be a multiple of " + std::to_string(multiple_of);
    return range.empty() ? multiple : multiple + " and " + range;
  }
};

inline Bounds Unbounded() { return Bounds{}; }
inline Bounds AtLeast(double lower) {
  return Bounds{lower, true, std::nullopt, true, 0};
}
inline Bounds GreaterThan(double lower) {
  return Bounds{lower, false, std::nullopt, true, 0};
}
// [lower, upper)
inline Bounds ClosedOpen(double lower, double upper) {
  return Bounds{lower, true, upper, false, 0};
}
// (lower, upper)
inline Bounds Open(double lower, double upper) {
  return Bounds{lower, false, upper, false, 0};
}
// (lower, upper]
inline Bounds LeftOpenClosed(double lower, double upper) {
  return Bounds{lower, false, upper, true, 0};
}
// Multiples of `multiple` that are >= lower.
inline Bounds MultipleOf(int multiple, double lower) {
  return Bounds{lower, true, std::nullopt, true, multiple};
}

// The spellings of an enum option: specialised beside the enum, e.g.
//   template <> struct OptionEnum<LineSearchType> {
//     static const char* ToString(LineSearchType);
//     static bool FromString(const std::string&, LineSearchType*);
//     static std::vector<std::string> Names();
//   };
template <typename E>
struct OptionEnum;

// A field of type T of the options O, reached through O&.
template <typename O, typename T>
using OptionRef = std::function<T&(O&)>;

// An enum field, seen through its spellings.
template <typename O>
struct OptionEnumRef {
  std::function<std::string(const O&)> get;
  // False (and *options unchanged) for an unknown spelling.
  std::function<bool(const std::string&, O*)> set;
  std::function<std::vector<std::string>()> names;
};

template <typename O>
struct OptionDescriptor {
  using Ref = std::variant<OptionRef<O, bool>, OptionRef<O, int>,
                           OptionRef<O, uint64_t>, OptionRef<O, double>,
                           OptionRef<O, std::vector<double>>,
                           OptionRef<O, std::string>, OptionEnumRef<O>>;

  // The key relative to its table ("fire_dt_start"); nested tables prefix
  // it ("relax.fire_dt_start").
  std::string key;
  Ref ref;
  // For numbers and each element of a list of numbers.
  Bounds bounds;
  // One line.
  std::string meaning;
  // Replaces the allowed values derived from the type and bounds in the
  // documentation when they do not say everything (e.g. "ascending").
  std::string allowed;
  // Strings only: a file path (any text, empty for none), not a label.
  bool is_path = false;
};

// The value of a field as text: numbers as FormatOptionDouble (integers in
// decimal), lists as "[a, b]", bools as true / false, enums by spelling.
template <typename O>
std::string OptionValueText(const OptionDescriptor<O>& descriptor,
                            const O& options) {
  O& o = const_cast<O&>(options);  // Only read.
  struct Visitor {
    O& o;
    std::string operator()(const OptionRef<O, bool>& r) const {
      return r(o) ? "true" : "false";
    }
    std::string operator()(const OptionRef<O, int>& r) const {
      return std::to_string(r(o));
    }
    std::string operator()(const OptionRef<O, uint64_t>& r) const {
      return std::to_string(r(o));
    }
    std::string operator()(const OptionRef<O, double>& r) const {
      return FormatOptionDouble(r(o));
    }
    std::string operator()(const OptionRef<O, std::vector<double>>& r) const {
      std::string text = "[";
      for (const double value : r(o)) {
        if (text.size() > 1) text += ", ";
        text += FormatOptionDouble(value);
      }
      return text + "]";
    }
    std::string operator()(const OptionRef<O, std::string>& r) const {
      return r(o);
    }
    std::string operator()(const OptionEnumRef<O>& r) const { return r.get(o); }
  };
  return std::visit(Visitor{o}, descriptor.ref);
}

// The default: the field's value in a default-constructed O.
template <typename O>
std::string OptionDefaultText(const OptionDescriptor<O>& descriptor) {
  static const O* const kDefaults = new O();
  return OptionValueText(descriptor, *kDefaults);
}

// What may be given: descriptor.allowed, else the enum spellings, "true or
// false", the bounds, "any" for unbounded numbers.
template <typename O>
std::string OptionAllowedText(const OptionDescriptor<O>& descriptor) {
  if (!descriptor.allowed.empty()) return descriptor.allowed;
  if (const auto* e = std::get_if<OptionEnumRef<O>>(&descriptor.ref)) {
    std::string text;
    for (const std::string& name : e->names()) {
      if (!text.empty()) text += ", ";
      text += name;
    }
    return text;
  }
  if (std::holds_alternative<OptionRef<O, bool>>(descriptor.ref)) {
    return "true, false";
  }
  std::string range = descriptor.bounds.Text();
  if (range.empty()) range = "any";
  if (std::holds_alternative<OptionRef<O, std::vector<double>>>(
          descriptor.ref)) {
    return "list, each " + range;
  }
  return range;
}

// A descriptor for the field `access` returns: `access` is a generic lambda
// [](auto& o) -> auto& { return o.field; }.
template <typename O, typename Access>
OptionDescriptor<O> Option(std::string key, Access access, Bounds bounds,
                           std::string meaning, std::string allowed = "") {
  using T = std::decay_t<decltype(access(std::declval<O&>()))>;
  OptionDescriptor<O> descriptor;
  descriptor.key = std::move(key);
  descriptor.bounds = bounds;
  descriptor.meaning = std::move(meaning);
  descriptor.allowed = std::move(allowed);
  if constexpr (std::is_enum_v<T>) {
    OptionEnumRef<O> ref;
    ref.get = [access](const O& o) {
      return std::string(OptionEnum<T>::ToString(access(const_cast<O&>(o))));
    };
    ref.set = [access](const std::string& name, O* o) {
      T value{};
      if (!OptionEnum<T>::FromString(name, &value)) return false;
      access(*o) = value;
      return true;
    };
    ref.names = [] { return OptionEnum<T>::Names(); };
    descriptor.ref = std::move(ref);
  } else {
    descriptor.ref =
        OptionRef<O, T>([access](O& o) -> T& { return access(o); });
  }
  return descriptor;
}

// The same without bounds (bools, enums, strings, unbounded numbers).
template <typename O, typename Access>
OptionDescriptor<O> Option(std::string key, Access access,
                           std::string meaning) {
  return Option<O>(std::move(key), access, Unbounded(), std::move(meaning));
}

// A cross-field constraint: the value at key `smaller` must be < (strict) or
// <= the value at key `larger`.
template <typename O>
struct OptionOrder {
  std::string smaller;
  std::string larger;
  bool strict = true;
  std::function<double(const O&)> get_smaller;
  std::function<double(const O&)> get_larger;

  bool Holds(const O& o) const {
    return strict ? get_smaller(o) < get_larger(o)
                  : get_smaller(o) <= get_larger(o);
  }
};

// Finds the descriptor with `key`, nullptr if none.
template <typename O>
const OptionDescriptor<O>* FindOption(
    const std::vector<OptionDescriptor<O>>& table, const std::string& key) {
  for (const OptionDescriptor<O>& descriptor : table) {
    if (descriptor.key == key) return &descriptor;
  }
  return nullptr;
}

// An order constraint between two numeric keys of `table`.
template <typename O>
OptionOrder<O> Order(const std::vector<OptionDescriptor<O>>& table,
                     const std::string& smaller, const std::string& larger,
                     bool strict) {
  auto getter = [&table](const std::string& key) {
    const OptionDescriptor<O>* descriptor = FindOption(table, key);
    // An internal invariant of the table files: a constraint names keys of
    // its own table. Returns NaN (never satisfied) otherwise, so the
    // constraint test catches the typo.
    if (descriptor == nullptr) {
      return std::function<double(const O&)>(
          [](const O&) { return std::nan(""); });
    }
    return std::function<double(const O&)>([ref = descriptor->ref](const O& o) {
      O& m = const_cast<O&>(o);
      if (const auto* d = std::get_if<OptionRef<O, double>>(&ref)) {
        return (*d)(m);
      }
      if (const auto* i = std::get_if<OptionRef<O, int>>(&ref)) {
        return static_cast<double>((*i)(m));
      }
      return std::nan("");
    });
  };
  return OptionOrder<O>{smaller, larger, strict, getter(smaller),
                        getter(larger)};
}

// `table` of the sub-options Inner, seen from Outer through `access`
// ([](Outer& o) -> Inner& { return o.inner; }), keys prefixed by `prefix`.
template <typename Outer, typename Inner, typename Access>
std::vector<OptionDescriptor<Outer>> NestOptions(
    const std::string& prefix,
    const std::vector<OptionDescriptor<Inner>>& table, Access access) {
  std::vector<OptionDescriptor<Outer>> nested;
  for (const OptionDescriptor<Inner>& inner : table) {
    OptionDescriptor<Outer> outer;
    outer.key = prefix + inner.key;
    outer.bounds = inner.bounds;
    outer.meaning = inner.meaning;
    outer.allowed = inner.allowed;
    outer.is_path = inner.is_path;
    std::visit(
        [&](const auto& ref) {
          using Ref = std::decay_t<decltype(ref)>;
          if constexpr (std::is_same_v<Ref, OptionEnumRef<Inner>>) {
            OptionEnumRef<Outer> wrapped;
            wrapped.get = [ref, access](const Outer& o) {
              return ref.get(access(const_cast<Outer&>(o)));
            };
            wrapped.set = [ref, access](const std::string& name, Outer* o) {
              return ref.set(name, &access(*o));
            };
            wrapped.names = ref.names;
            outer.ref = std::move(wrapped);
          } else {
            using T = std::decay_t<decltype(ref(std::declval<Inner&>()))>;
            outer.ref = OptionRef<Outer, T>(
                [ref, access](Outer& o) -> T& { return ref(access(o)); });
          }
        },
        inner.ref);
    nested.push_back(std::move(outer));
  }
  return nested;
}

template <typename Outer, typename Inner, typename Access>
std::vector<OptionOrder<Outer>> NestOrders(
    const std::string& prefix, const std::vector<OptionOrder<Inner>>& orders,
    Access access) {
  std::vector<OptionOrder<Outer>> nested;
  for (const OptionOrder<Inner>& inner : orders) {
    nested.push_back(OptionOrder<Outer>{
        prefix + inner.smaller, prefix + inner.larger, inner.strict,
        [get = inner.get_smaller, access](const Outer& o) {
          return get(access(const_cast<Outer&>(o)));
        },
        [get = inner.get_larger, access](const Outer& o) {
          return get(access(const_cast<Outer&>(o)));
        }});
  }
  return nested;
}

// The first violated bound (each element of a list; numbers must be finite)
// of `descriptor` in `options` as "KEY must be ..., got V"; "" if none.
template <typename O>
std::string OptionBoundsError(const OptionDescriptor<O>& descriptor,
                              const O& options) {
  O& o = const_cast<O&>(options);
  const Bounds& bounds = descriptor.bounds;
  auto check = [&](double value, const std::string& text,
                   const std::string& element) -> std::string {
    if (!std::isfinite(value)) {
      return descriptor.key + element + " must be a finite number, got " + text;
    }
    if (bounds.empty() || bounds.Contains(value)) return "";
    return descriptor.key + element + " " + bounds.Requirement() + ", got " +
           text;
  };
  if (const auto* r = std::get_if<OptionRef<O, int>>(&descriptor.ref)) {
    return check((*r)(o), std::to_string((*r)(o)), "");
  }
  if (const auto* r = std::get_if<OptionRef<O, uint64_t>>(&descriptor.ref)) {
    return check(static_cast<double>((*r)(o)), std::to_string((*r)(o)), "");
  }
  if (const auto* r = std::get_if<OptionRef<O, double>>(&descriptor.ref)) {
    return check((*r)(o), FormatOptionDouble((*r)(o)), "");
  }
  if (const auto* r =
          std::get_if<OptionRef<O, std::vector<double>>>(&descriptor.ref)) {
    const std::vector<double>& values = (*r)(o);
    for (size_t i = 0; i < values.size(); ++i) {
      const std::string error = check(values[i], FormatOptionDouble(values[i]),
                                      "[" + std::to_string(i) + "]");
      if (!error.empty()) return error;
    }
  }
  return "";
}

// "need SMALLER < LARGER, got A and B"; "" if the constraint holds.
template <typename O>
std::string OptionOrderError(const OptionOrder<O>& order, const O& options) {
  if (order.Holds(options)) return "";
  return "need " + order.smaller + (order.strict ? " < " : " <= ") +
         order.larger + ", got " +
         FormatOptionDouble(order.get_smaller(options)) + " and " +
         FormatOptionDouble(order.get_larger(options));
}

// Options::IsValid from a table: every bound, then every order constraint.
template <typename O>
bool ValidateOptions(const O& options,
                     const std::vector<OptionDescriptor<O>>& table,
                     const std::vector<OptionOrder<O>>& orders,
                     std::string* error) {
  for (const OptionDescriptor<O>& descriptor : table) {
    std::string message = OptionBoundsError(descriptor, options);
    if (!message.empty()) {
      *error = std::move(message);
      return false;
    }
  }
  for (const OptionOrder<O>& order : orders) {
    std::string message = OptionOrderError(order, options);
    if (!message.empty()) {
      *error = std::move(message);
      return false;
    }
  }
  return true;
}

// One Markdown row per descriptor: | `key` | `default` | allowed | meaning |.
template <typename O>
std::string OptionMarkdownRows(const std::vector<OptionDescriptor<O>>& table) {
  auto escape = [](const std::string& text) {
    std::string escaped;
    for (const char ch : text) {
      if (ch == '|') escaped += '\\';
      escaped += ch;
    }
    return escaped;
  };
  std::string rows;
  for (const OptionDescriptor<O>& descriptor : table) {
    rows += "| `" + descriptor.key + "` | `" +
            escape(OptionDefaultText(descriptor)) + "` | " +
            escape(OptionAllowedText(descriptor)) + " | " +
            escape(descriptor.meaning) + " |\n";
  }
  return rows;
}

}  // namespace gelnet

#endif  // GELNET_UTIL_OPTION_TABLE_H_
