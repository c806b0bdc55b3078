#pragma once
// Typed access to one table of a case file. A plugin reads its parameters through this class and
// every bad value is reported with the file, line and key it came from. Every key read (or asked
// for with a default) is remembered, so that after configure() the core can reject keys the plugin
// never asked for, with a suggestion for a likely typo.
#include <sloshwing/detail/suggest.hpp>
#include <sloshwing/errors.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace sloshwing {

class Params;
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                           std::vector<std::vector<double>>, std::shared_ptr<Params>>;

// Closed or open bounds on a number. Params::get_number refuses NaN and infinities always.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bounds open(double lo, double hi) { return {lo, hi, true, true}; }

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string str() const {
    std::ostringstream s;
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};

class Params {
 public:
  struct Entry {
    Value value;
    SourceLocation where;
  };

  // name: the table's dotted name as the user writes it ("structure", "fuel.tank").
  Params(std::string name = "", SourceLocation where = {}) : name_(std::move(name)), where_(std::move(where)) {}

  const std::string& name() const { return name_; }
  const SourceLocation& where() const { return where_; }
  bool has(const std::string& key) const {
    asked_.insert(key);
    return entries_.count(key) != 0;
  }
  // Where a key was set, or where the table starts if it was not.
  SourceLocation where(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? where_ : it->second.where;
  }

  // An InputError for this key, naming file, line and "[table] key".
  InputError error(const std::string& key, const std::string& what) const {
    return InputError(where(key), label(key), what);
  }

  // ---- required values; a missing key is an error -------------------------------------------
  double get_number(const std::string& key, Bounds bounds = Bounds::any()) const {
    return check_number(key, number_at(require(key), key), bounds);
  }
  std::int64_t get_integer(const std::string& key, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                           std::int64_t hi = std::numeric_limits<std::int64_t>::max()) const {
    const Entry& e = require(key);
    const auto* v = std::get_if<std::int64_t>(&e.value);
    if (!v) throw error(key, "expected an integer, got " + type_name(e.value));
    if (*v < lo || *v > hi)
      throw error(
          key, "value " + std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *v;
  }
  bool get_bool(const std::string& key) const {
    const Entry& e = require(key);
    const auto* v = std::get_if<bool>(&e.value);
    if (!v) throw error(key, "expected true or false, got " + type_name(e.value));
    return *v;
  }
  std::string get_string(const std::string& key) const {
    const Entry& e = require(key);
    const auto* v = std::get_if<std::string>(&e.value);
    if (!v) throw error(key, "expected a string, got " + type_name(e.value));
    return *v;
  }
  // A string that must be one of `choices`; otherwise the error lists the valid ones.
  std::string get_choice(const std::string& key, const std::vector<std::string>& choices) const {
    const std::string v = get_string(key);
    for (const auto& c : choices)
      if (c == v) return v;
    throw error(key, "unknown value '" + v + "'" + detail::did_you_mean(v, choices) +
                         "; valid values: " + detail::join(choices));
  }
  std::vector<double> get_vector(const std::string& key, Bounds bounds = Bounds::any()) const {
    const Entry& e = require(key);
    std::vector<double> out;
    if (const auto* v = std::get_if<std::vector<double>>(&e.value))
      out = *v;
    else
      throw error(key, "expected an array of numbers, got " + type_name(e.value));
    for (double x : out) check_number(key, x, bounds);
    return out;
  }
  // An array of points such as [[0, 0], [1, 0], [1, 1]]; each row must have `columns` numbers.
  std::vector<std::vector<double>> get_rows(const std::string& key, std::size_t columns) const {
    const Entry& e = require(key);
    const auto* v = std::get_if<std::vector<std::vector<double>>>(&e.value);
    if (!v) throw error(key, "expected an array of arrays of numbers, got " + type_name(e.value));
    for (const auto& row : *v) {
      if (row.size() != columns)
        throw error(
            key, "each row must have " + std::to_string(columns) + " numbers, one has " + std::to_string(row.size()));
      for (double x : row) check_number(key, x, Bounds::any());
    }
    return *v;
  }
  const Params& get_table(const std::string& key) const {
    const Entry& e = require(key);
    const auto* v = std::get_if<std::shared_ptr<Params>>(&e.value);
    if (!v) throw error(key, "expected a table, got " + type_name(e.value));
    return **v;
  }

  // The sub-table of settings that only the plugin `plugin` reads ("[fuel.fuel_sph]"), empty when
  // the case gives none. A role table keeps the keys every plugin of its role shares (a fuel
  // plugin's tank and fill) and one such sub-table per model; the core sets aside the sub-tables
  // named after the role's other plugins, so that a case swaps one model for another by its
  // `plugin` line alone.
  // The core adds an empty one before configure when the case has none (a table made here, in the
  // plugin's code, could not outlive the plugin's library); tables that no core made answer with
  // one of no keys.
  const Params& model_table(const std::string& plugin) const {
    static const Params none;
    return has(plugin) ? get_table(plugin) : none;
  }
  // A sub-table the reader neither reads nor rejects: another model's settings (see model_table).
  void set_aside(const std::string& key) const {
    asked_.insert(key);
    set_aside_.insert(key);
  }

  // ---- optional values: the fallback when the key is absent, checked like a given value ------
  double get_number(const std::string& key, double fallback, Bounds bounds) const {
    return has(key) ? get_number(key, bounds) : fallback;
  }
  std::int64_t get_integer_or(const std::string& key, std::int64_t fallback,
                              std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                              std::int64_t hi = std::numeric_limits<std::int64_t>::max()) const {
    return has(key) ? get_integer(key, lo, hi) : fallback;
  }
  bool get_bool_or(const std::string& key, bool fallback) const { return has(key) ? get_bool(key) : fallback; }
  std::string get_string_or(const std::string& key, const std::string& fallback) const {
    return has(key) ? get_string(key) : fallback;
  }
  std::string get_choice_or(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) const {
    return has(key) ? get_choice(key, choices) : fallback;
  }

  // ---- building (the core's case-file reader uses these) -------------------------------------
  void set(const std::string& key, Value value, SourceLocation where) {
    entries_[key] = Entry{std::move(value), std::move(where)};
  }
  // The sub-table `key`, created if absent (for dotted --set overrides).
  Params& table_for_update(const std::string& key, const SourceLocation& where) {
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      auto sub = std::make_shared<Params>(name_.empty() ? key : name_ + "." + key, where);
      set(key, sub, where);
      return *sub;
    }
    auto* sub = std::get_if<std::shared_ptr<Params>>(&it->second.value);
    if (!sub) throw InputError(where, label(key), "is a value, not a table");
    return **sub;
  }
  const std::map<std::string, Entry>& entries() const { return entries_; }

  // Keys present but never asked for, recursively ("tank.fill"), each with a did-you-mean.
  // Throws the first as an InputError; `who` names the reader ("plugin 'pitch_plunge'").
  void reject_unused(const std::string& who) const {
    for (const auto& [key, entry] : entries_) {
      if (!asked_.count(key)) {
        std::vector<std::string> known(asked_.begin(), asked_.end());
        throw InputError(
            entry.where, label(key),
            "unknown key for " + who + detail::did_you_mean(key, known) +
                (known.empty() ? std::string("; it takes no keys here") : "; known keys: " + detail::join(known)));
      }
      if (set_aside_.count(key)) continue;
      if (const auto* sub = std::get_if<std::shared_ptr<Params>>(&entry.value)) (*sub)->reject_unused(who);
    }
  }

  // Every key asked for, sub-tables' keys dotted ("tank.width"), except in set-aside sub-tables:
  // what the core compares with the keys a plugin declares (keys.hpp).
  std::vector<std::string> asked_keys() const {
    std::vector<std::string> out;
    for (const auto& key : asked_) {
      if (set_aside_.count(key)) continue;
      out.push_back(key);
      const auto it = entries_.find(key);
      if (it == entries_.end()) continue;
      if (const auto* sub = std::get_if<std::shared_ptr<Params>>(&it->second.value))
        for (const auto& k : (*sub)->asked_keys()) out.push_back(key + "." + k);
    }
    return out;
  }

  static std::string type_name(const Value& v) {
    switch (v.index()) {
      case 0: return "a boolean";
      case 1: return "an integer";
      case 2: return "a number";
      case 3: return "a string";
      case 4: return "an array of numbers";
      case 5: return "an array of arrays";
      default: return "a table";
    }
  }

 private:
  std::string label(const std::string& key) const { return name_.empty() ? key : "[" + name_ + "] " + key; }

  const Entry& require(const std::string& key) const {
    asked_.insert(key);
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      // A key of the table that nobody asks for and that is spelt like this one is most likely it,
      // misspelt: say so, at its line.
      for (const auto& [other, entry] : entries_) {
        if (asked_.count(other) || detail::did_you_mean(other, {key}).empty()) continue;
        throw InputError(entry.where, label(key),
                         "required key is missing; this table has '" + other +
                             "', which is not a key here: did you mean '" + key + "'?");
      }
      throw InputError(where_, label(key), "required key is missing");
    }
    return it->second;
  }
  double number_at(const Entry& e, const std::string& key) const {
    if (const auto* d = std::get_if<double>(&e.value)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&e.value)) return static_cast<double>(*i);
    throw error(key, "expected a number, got " + type_name(e.value));
  }
  double check_number(const std::string& key, double v, const Bounds& bounds) const {
    if (!std::isfinite(v)) throw error(key, "must be a finite number, got " + std::to_string(v));
    if (!bounds.contains(v)) {
      std::ostringstream s;
      s << "value " << v << " is outside " << bounds.str();
      throw error(key, s.str());
    }
    return v;
  }

  std::string name_;
  SourceLocation where_;
  std::map<std::string, Entry> entries_;
  mutable std::set<std::string> asked_;
  mutable std::set<std::string> set_aside_;
};

}  // namespace sloshwing
