// Internal to the scene reader (src/scene/read_*.cpp, scene.cpp): where a value sits (Loc), a
// JSON object with declared keys (Obj), typed values, range checks, and values and numbers
// as messages quote them. Every failure is a SceneError naming file and key path.
#pragma once

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.hpp"

namespace otm::scene_reader {

using json = nlohmann::json;
using Point = std::array<double, 2>;

// Numbers in messages: short, and still valid JSON.
std::string fmt(double v, int digits = 15);

// Bounds and other numbers the reader derives, in 6 digits: 1e+09, 0.138155.
std::string fmt6(double v);

// A value as it is quoted in messages: valid JSON when short, else its beginning and "...".
std::string show(const json& value);

std::string quoted_list(const std::vector<std::string>& names);  // "a", "b"
std::string plain_list(const std::vector<std::string>& names);   // a, b

// "; did you mean "x"?" when one allowed name is close to the given one, else "".
std::string suggestion(const std::string& given, const std::vector<std::string>& allowed);

// Letters, digits and _, at least one.
bool is_identifier(const std::string& s);

// "an object", "an array", "a string", "a boolean", "null" or "a number".
std::string described_type(const json& v);

// Where a value sits in the scene: the file and the dotted key path (array indices as parts).
class Loc {
 public:
  Loc(const std::string& file, std::string path, std::string name)
      : file_(&file), path_(std::move(path)), name_(std::move(name)) {}

  Loc operator/(const std::string& key) const { return {*file_, join(key), key}; }
  Loc operator/(std::size_t index) const { return {*file_, join(std::to_string(index)), name_}; }

  const std::string& path() const { return path_; }
  const std::string& name() const { return name_; }  // last key, for "allowed porosity > 0"
  const std::string& file() const { return *file_; }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail(const json& value, const std::string& message) const;

 private:
  std::string join(const std::string& part) const;
  const std::string* file_;
  std::string path_, name_;
};

// "<value> is <its type>; expected <expected>".
[[noreturn]] void wrong_type(const json& v, const Loc& loc, const std::string& expected);
[[noreturn]] void not_an_object(const json& v, const Loc& loc);

// ---------------------------------------------------------------------------------------------
// Typed values

double to_number(const json& v, const Loc& loc);  // finite
long to_integer(const json& v, const Loc& loc);   // also an integral float such as 1e6
bool to_bool(const json& v, const Loc& loc);
std::string to_str(const json& v, const Loc& loc);
Point to_point(const json& v, const Loc& loc);  // [x, y]

template <class E>
using EnumTable = std::vector<std::pair<std::string, E>>;

template <class E>
E to_enum(const json& v, const Loc& loc, const EnumTable<E>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.push_back(entry.first);
  if (!v.is_string()) wrong_type(v, loc, "one of " + quoted_list(names));
  const auto& text = v.get_ref<const std::string&>();
  for (const auto& entry : table)
    if (entry.first == text) return entry.second;
  loc.fail(v, "is not a known " + loc.name() + "; allowed " + quoted_list(names) +
                  suggestion(text, names));
}

// Range checks; the message names the bound with loc.name().
void check_positive(double v, const Loc& loc);                    // v > 0
void check_open(double v, const Loc& loc, double lo, double hi);  // lo < v < hi
void check_at_least(long v, const Loc& loc, long lo);             // v >= lo

// A JSON object whose allowed keys are fixed up front. Construction rejects unknown keys;
// finish() asserts that every key present was also read, so no accepted key is ignored.
class Obj {
 public:
  // `variant` (e.g. for type "ramp") tells which form of the object set the allowed keys.
  Obj(const json& j, Loc loc, std::vector<std::string> keys, const std::string& variant = "");

  Loc at(const std::string& key) const { return loc_ / key; }
  const Loc& loc() const { return loc_; }

  // The value, or nullptr if the key is absent or null ("not given").
  const json* find(const std::string& key);
  const json& get(const std::string& key);  // fails if not given

  double number(const std::string& key);
  std::optional<double> optional_number(const std::string& key);
  double number_or(const std::string& key, double fallback);
  double positive(const std::string& key);
  double positive_or(const std::string& key, double fallback);
  std::optional<long> optional_integer(const std::string& key, long at_least);
  std::string str(const std::string& key);
  Point point(const std::string& key);
  template <class E>
  E enumeration(const std::string& key, const EnumTable<E>& table) {
    return to_enum(get(key), at(key), table);
  }
  template <class E>
  E enumeration_or(const std::string& key, const EnumTable<E>& table, E fallback) {
    const json* v = find(key);
    return v ? to_enum(*v, at(key), table) : fallback;
  }

  void finish() const;

 private:
  const json& j_;
  Loc loc_;
  std::vector<std::string> keys_;
  std::set<std::string> read_;
};

// Reads the discriminating string (e.g. "type") of an object before its keys are declared.
template <class E>
E peek_enum(const json& j, const Loc& loc, const std::string& key, const EnumTable<E>& table) {
  if (!j.is_object()) not_an_object(j, loc);
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) (loc / key).fail("missing required key");
  return to_enum(*it, loc / key, table);
}

}  // namespace otm::scene_reader
