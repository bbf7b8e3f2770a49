// Message formatting, typed values, range checks and the key bookkeeping of Loc and Obj.
#include "scene/reader_support.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace otm::scene_reader {

namespace {

// Writes `value` as JSON into `out` until `out` holds more than kMaxExcerpt characters: a value
// may be an array of a million numbers, and only its beginning is shown.
void append_excerpt(const json& value, std::string& out) {
  const auto dump = [](const json& scalar) {
    return scalar.dump(-1, ' ', false, json::error_handler_t::replace);
  };
  if (value.is_array() || value.is_object()) {
    out += value.is_array() ? '[' : '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end() && out.size() <= kMaxExcerpt; ++it) {
      if (!first) out += ',';
      first = false;
      if (value.is_object()) out += dump(json(excerpt(it.key()))) + ':';
      append_excerpt(it.value(), out);
    }
    out += value.is_array() ? ']' : '}';
  } else if (value.is_string()) {
    out += dump(json(excerpt(value.get_ref<const std::string&>())));
  } else {
    out += dump(value);
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string fmt(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string fmt6(double v) {
  return fmt(v, 6);
}

std::string show(const json& value) {
  std::string text;
  append_excerpt(value, text);
  return excerpt(text);
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out;
}

std::string plain_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string suggestion(const std::string& given, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const auto& name : allowed) {
    const std::size_t d = edit_distance(given, name);
    if (d < best_distance) best = name, best_distance = d;
  }
  return best.empty() ? "" : "; did you mean \"" + best + "\"?";
}

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

void Loc::fail(const std::string& message) const {
  throw SceneError(*file_ + ": " + (path_.empty() ? "(top level)" : excerpt(path_)) + ": " +
                   message);
}

void Loc::fail(const json& value, const std::string& message) const {
  fail(show(value) + " " + message);
}

std::string Loc::join(const std::string& part) const {
  return path_.empty() ? part : path_ + "." + part;
}

std::string described_type(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}

[[noreturn]] void wrong_type(const json& v, const Loc& loc, const std::string& expected) {
  loc.fail(v, "is " + described_type(v) + "; expected " + expected);
}

[[noreturn]] void not_an_object(const json& v, const Loc& loc) {
  wrong_type(v, loc, "an object");
}

// ---------------------------------------------------------------------------------------------
// Typed values

double to_number(const json& v, const Loc& loc) {
  if (!v.is_number()) wrong_type(v, loc, "a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) loc.fail(v, "is not finite; expected a finite number");
  return x;
}

long to_integer(const json& v, const Loc& loc) {
  if (!v.is_number()) wrong_type(v, loc, "an integer");
  if (v.is_number_unsigned() && v.get<unsigned long>() > static_cast<unsigned long>(LONG_MAX))
    loc.fail(v, "is too large; expected an integer");
  if (v.is_number_integer()) return v.get<long>();
  // Accept integral floats such as 1e6 (handy for max_steps).
  const double x = v.get<double>();
  if (!(std::fabs(x) <= 9e15) || x != std::floor(x)) loc.fail(v, "is not an integer");
  return static_cast<long>(x);
}

bool to_bool(const json& v, const Loc& loc) {
  if (!v.is_boolean()) wrong_type(v, loc, "true or false");
  return v.get<bool>();
}

std::string to_str(const json& v, const Loc& loc) {
  if (!v.is_string()) wrong_type(v, loc, "a string");
  return v.get<std::string>();
}

Point to_point(const json& v, const Loc& loc) {
  if (!v.is_array() || v.size() != 2) {
    if (v.is_array()) loc.fail(v, "has " + std::to_string(v.size()) + " entries; expected [x, y]");
    wrong_type(v, loc, "an array [x, y]");
  }
  return {to_number(v[0], loc / 0), to_number(v[1], loc / 1)};
}

void check_positive(double v, const Loc& loc) {
  if (!(v > 0.0)) loc.fail(fmt(v) + " is out of range; allowed " + loc.name() + " > 0");
}

void check_open(double v, const Loc& loc, double lo, double hi) {
  if (!(v > lo && v < hi))
    loc.fail(fmt(v) + " is out of range; allowed " + fmt(lo) + " < " + loc.name() + " < " +
             fmt(hi));
}

void check_at_least(long v, const Loc& loc, long lo) {
  if (v < lo)
    loc.fail(std::to_string(v) + " is out of range; allowed an integer " + loc.name() +
             " >= " + std::to_string(lo));
}

Obj::Obj(const json& j, Loc loc, std::vector<std::string> keys, const std::string& variant)
    : j_(j), loc_(std::move(loc)), keys_(std::move(keys)) {
  if (!j_.is_object()) not_an_object(j_, loc_);
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (std::find(keys_.begin(), keys_.end(), it.key()) == keys_.end())
      at(it.key()).fail("unknown key; allowed keys" + (variant.empty() ? "" : " " + variant) +
                        ": " + plain_list(keys_) + suggestion(it.key(), keys_));
  }
}

const json* Obj::find(const std::string& key) {
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
    throw std::logic_error("scene reader: key " + key + " read but not declared");
  read_.insert(key);
  const auto it = j_.find(key);
  return it == j_.end() || it->is_null() ? nullptr : &*it;
}

const json& Obj::get(const std::string& key) {
  const json* v = find(key);
  if (v == nullptr) at(key).fail("missing required key");
  return *v;
}

double Obj::number(const std::string& key) {
  return to_number(get(key), at(key));
}

std::optional<double> Obj::optional_number(const std::string& key) {
  const json* v = find(key);
  return v ? std::optional<double>(to_number(*v, at(key))) : std::nullopt;
}

double Obj::number_or(const std::string& key, double fallback) {
  return optional_number(key).value_or(fallback);
}

double Obj::positive(const std::string& key) {
  const double v = number(key);
  check_positive(v, at(key));
  return v;
}

double Obj::positive_or(const std::string& key, double fallback) {
  const double v = number_or(key, fallback);
  check_positive(v, at(key));
  return v;
}

std::optional<long> Obj::optional_integer(const std::string& key, long at_least) {
  const json* v = find(key);
  if (v == nullptr) return std::nullopt;
  const long n = to_integer(*v, at(key));
  check_at_least(n, at(key), at_least);
  return n;
}

std::string Obj::str(const std::string& key) {
  return to_str(get(key), at(key));
}

Point Obj::point(const std::string& key) {
  return to_point(get(key), at(key));
}

void Obj::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (read_.count(it.key()) == 0)
      throw std::logic_error("scene reader: key " + at(it.key()).path() + " accepted, not read");
}

}  // namespace otm::scene_reader
