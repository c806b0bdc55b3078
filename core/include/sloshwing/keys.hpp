#pragma once
// A plugin's keys, declared once: each key is a constant that holds its name, type, default,
// bounds, unit and a one-line description, and the plugin reads the key through it, so the value
// it uses and the documentation cannot differ. `sloshwing plugins --keys NAME` prints a plugin's
// list (its static keys(), exported by SLOSHWING_PLUGIN) and the key tables of docs/case-files.md are checked
// against it; after configure the core refuses a plugin that read a key it does not declare.
//
//   const NumberKey fill_key{.name = "fill", .unit = "", .doc = "liquid depth / tank height",
//                            .bounds = Bounds{0, 1, true, false}};
//   const double fill = fill_key.read(p);           // required: p.get_number("fill", bounds)
//   const IntegerKey modes_key{.name = "modes", .doc = "slosh modes", .lo = 1, .hi = 50, .fallback = 3};
//   static KeyList keys() { return {fill_key.info(), modes_key.info()}; }
//
// A key without a fallback is required when read with read(p); read_optional(p) gives nothing
// when it is absent, and read(p, fallback) takes a default computed at run time (its default_text
// says how, for the list).
#include <sloshwing/params.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sloshwing {

// One key as `sloshwing plugins --keys NAME` prints it.
struct KeyInfo {
  std::string name;           // in the plugin's table; "tank.width" for a key of its sub-table tank
  std::string type;           // number, integer, boolean, string, choice, array, points, table
  std::string default_value;  // empty when required
  std::string range;          // "(0, 1]", "one of: a, b", empty when any value of the type goes
  std::string unit;           // "m", "kg/m^3"; empty for none
  std::string doc;            // one line
};

using KeyList = std::vector<KeyInfo>;

namespace detail {
inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
inline std::string bounds_text(const Bounds& b) {
  if (b.lo == -std::numeric_limits<double>::infinity() && b.hi == std::numeric_limits<double>::infinity()) return "";
  std::string hi = b.hi == std::numeric_limits<double>::infinity() ? "inf" : number_text(b.hi);
  std::string lo = b.lo == -std::numeric_limits<double>::infinity() ? "-inf" : number_text(b.lo);
  return std::string(b.lo_open ? "(" : "[") + lo + ", " + hi + (b.hi_open ? ")" : "]");
}
}  // namespace detail

// One list after the other: a fuel plugin's keys are the tank's and then its model's own.
inline KeyList joined(KeyList first, const KeyList& then) {
  first.insert(first.end(), then.begin(), then.end());
  return first;
}

// What every key below does with its name alike: given(p) says whether the case gives the key,
// error(p, what) is an InputError naming the file, line and key. A macro rather than a base class,
// so that the keys stay aggregates that take designated initializers (`.name = ...`), which a
// base class would forbid.
#define SLOSHWING_KEY_NAMED                                 \
  bool given(const Params& p) const { return p.has(name); } \
  InputError error(const Params& p, const std::string& what) const { return p.error(name, what); }

struct NumberKey {
  const char* name;
  const char* unit = "";
  const char* doc = "";
  Bounds bounds = Bounds::any();
  std::optional<double> fallback = std::nullopt;
  const char* default_text = nullptr;  // a default computed at run time, or a choice among keys

  double read(const Params& p) const {
    return fallback ? p.get_number(name, *fallback, bounds) : p.get_number(name, bounds);
  }
  double read(const Params& p, double computed_fallback) const { return p.get_number(name, computed_fallback, bounds); }
  std::optional<double> read_optional(const Params& p) const {
    return p.has(name) ? std::optional<double>(p.get_number(name, bounds)) : std::nullopt;
  }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const {
    return {name,
            "number",
            default_text ? default_text
            : fallback   ? detail::number_text(*fallback)
                         : "",
            detail::bounds_text(bounds),
            unit,
            doc};
  }
};

struct IntegerKey {
  const char* name;
  const char* unit = "";
  const char* doc = "";
  std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  std::int64_t hi = std::numeric_limits<std::int64_t>::max();
  std::optional<std::int64_t> fallback = std::nullopt;
  const char* default_text = nullptr;

  std::int64_t read(const Params& p) const {
    return fallback ? p.get_integer_or(name, *fallback, lo, hi) : p.get_integer(name, lo, hi);
  }
  std::int64_t read(const Params& p, std::int64_t computed_fallback) const {
    return p.get_integer_or(name, computed_fallback, lo, hi);
  }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const {
    const bool any_lo = lo == std::numeric_limits<std::int64_t>::min(),
               any_hi = hi == std::numeric_limits<std::int64_t>::max();
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
    std::string range;
    if (!(any_lo && any_hi))
      range.append("[")
          .append(any_lo ? "-inf" : std::to_string(lo))
          .append(", ")
          .append(any_hi ? "inf" : std::to_string(hi))
          .append("]");
    return {name, "integer", default_text ? default_text : fallback ? std::to_string(*fallback) : "", range, unit, doc};
  }
};

struct BoolKey {
  const char* name;
  const char* doc = "";
  std::optional<bool> fallback = std::nullopt;

  bool read(const Params& p) const { return fallback ? p.get_bool_or(name, *fallback) : p.get_bool(name); }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const { return {name, "boolean", fallback ? (*fallback ? "true" : "false") : "", "", "", doc}; }
};

struct StringKey {
  const char* name;
  const char* doc = "";
  std::optional<std::string> fallback = std::nullopt;

  std::string read(const Params& p) const { return fallback ? p.get_string_or(name, *fallback) : p.get_string(name); }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const { return {name, "string", fallback ? "\"" + *fallback + "\"" : "", "", "", doc}; }
};

// A string that must be one of `choices`; the error for another lists them.
struct ChoiceKey {
  const char* name;
  const char* doc = "";
  std::vector<std::string> choices = {};
  std::optional<std::string> fallback = std::nullopt;

  std::string read(const Params& p) const {
    return fallback ? p.get_choice_or(name, choices, *fallback) : p.get_choice(name, choices);
  }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const {
    std::string range = "one of:";
    for (std::size_t i = 0; i < choices.size(); ++i) range += (i ? ", \"" : " \"") + choices[i] + "\"";
    return {name, "choice", fallback ? "\"" + *fallback + "\"" : "", range, "", doc};
  }
};

// A choice read as the value it names, so that no code compares the text:
//   const EnumKey<Walls> walls{.name = "walls", .choices = {{"dynamic", Walls::dynamic}, ...}};
//   const Walls w = walls.read(p);
// The error for another text lists the names, as ChoiceKey's does.
template <class Value>
struct EnumKey {
  const char* name;
  const char* doc = "";
  std::vector<std::pair<const char*, Value>> choices = {};
  std::optional<Value> fallback = std::nullopt;

  Value read(const Params& p) const {
    const std::string text =
        fallback ? p.get_choice_or(name, names(), name_of(*fallback)) : p.get_choice(name, names());
    for (const auto& [choice, value] : choices)
      if (text == choice) return value;
    throw p.error(name, "'" + text + "' names no value");  // get_choice has refused any other text
  }
  SLOSHWING_KEY_NAMED
  // The case-file text of a value ("dynamic"), for messages and the default's column.
  std::string name_of(Value v) const {
    for (const auto& [choice, value] : choices)
      if (value == v) return choice;
    return "?";
  }
  KeyInfo info() const {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
    std::string range = "one of:";
    for (std::size_t c = 0; c < choices.size(); ++c)
      range.append(c ? ", \"" : " \"").append(choices[c].first).append("\"");
    std::string fallback_text;
    if (fallback) fallback_text.append("\"").append(name_of(*fallback)).append("\"");
    return {name, "choice", fallback_text, range, "", doc};
  }

 private:
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& c : choices) n.emplace_back(c.first);
    return n;
  }
};

// An array of numbers, each within bounds; `size` > 0 fixes its length.
struct VectorKey {
  const char* name;
  const char* unit = "";
  const char* doc = "";
  Bounds bounds = Bounds::any();
  std::size_t size = 0;
  const char* default_text = nullptr;  // absent: required when read, or nothing with read_optional

  std::vector<double> read(const Params& p) const {
    std::vector<double> v = p.get_vector(name, bounds);
    if (size > 0 && v.size() != size)
      throw p.error(name, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    return v;
  }
  std::optional<std::vector<double>> read_optional(const Params& p) const {
    return p.has(name) ? std::optional<std::vector<double>>(read(p)) : std::nullopt;
  }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const {
    const std::string type = size > 0 ? "array of " + std::to_string(size) : "array";
    return {name, type, default_text ? default_text : "", detail::bounds_text(bounds), unit, doc};
  }
};

// An array of rows of `columns` numbers ([[x, y], ...]).
struct RowsKey {
  const char* name;
  const char* unit = "";
  const char* doc = "";
  std::size_t columns = 2;
  const char* default_text = nullptr;

  std::vector<std::vector<double>> read(const Params& p) const { return p.get_rows(name, columns); }
  std::vector<std::vector<double>> read_or_none(const Params& p) const {
    return p.has(name) ? read(p) : std::vector<std::vector<double>>{};
  }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const {
    return {name, "rows of " + std::to_string(columns), default_text ? default_text : "", "", unit, doc};
  }
};

struct TableKey {
  const char* name;
  const char* doc = "";

  const Params& read(const Params& p) const { return p.get_table(name); }
  SLOSHWING_KEY_NAMED
  KeyInfo info() const { return {name, "table", "", "", "", doc}; }
};

// The list a plugin's keys join as they are declared, so that declaring a key is what lists it:
//
//   inline KeyDeclarations declared{"fuel_sph"};    // its keys' sub-table, or none
//   inline const NumberKey dx = declared.add(NumberKey{.name = "dx", ...});
//   static KeyList keys() { return declared.list(); }
//
// Keys declared one after another in one header are initialised, and so listed, in that order
// (inline variables defined in the same order in every translation unit are initialised in it).
class KeyDeclarations {
 public:
  explicit KeyDeclarations(const char* table = nullptr) : table_(table ? table : "") {}
  // The key itself, listed; `table` names a sub-table of this list's own ("tank": "tank.width").
  template <class Key>
  Key add(Key key, const char* table = nullptr) {
    KeyInfo info = key.info();
    if (table) info.name = std::string(table) + "." + info.name;
    if (!table_.empty()) info.name = table_ + "." + info.name;
    list_.push_back(std::move(info));
    return key;
  }
  const KeyList& list() const { return list_; }

 private:
  std::string table_;
  KeyList list_;
};

}  // namespace sloshwing
