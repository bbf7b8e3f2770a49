// Scene reader: JSON (with comments) -> --set overrides -> validated Scene.
// Every object declares its allowed keys before it is read, so a typo is reported as an
// unknown key instead of being ignored; every message is one line naming file and key path.
#include "scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

#include "physics/mixture.hpp"
#include "scene/accelerogram.hpp"
#include "scene/input_file.hpp"

namespace otm {

std::string escape_control_characters(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xf]};
    }
  }
  return out;
}

std::string excerpt(const std::string& text) {
  if (text.size() <= kMaxExcerpt) return text;
  std::size_t cut = kMaxExcerpt - 3;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

namespace {

using json = nlohmann::json;
using Point = std::array<double, 2>;

// Numbers in messages: short, and still valid JSON.
std::string fmt(double v, int digits = 15) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// Bounds and other numbers the reader derives, in 6 digits: 1e+09, 0.138155.
std::string fmt6(double v) {
  return fmt(v, 6);
}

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

// A value as it is quoted in messages: valid JSON when short, else its beginning and "...".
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

// "; did you mean "x"?" when one allowed name is close to the given one, else "".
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

  [[noreturn]] void fail(const std::string& message) const {
    throw SceneError(*file_ + ": " + (path_.empty() ? "(top level)" : excerpt(path_)) + ": " +
                     message);
  }
  [[noreturn]] void fail(const json& value, const std::string& message) const {
    fail(show(value) + " " + message);
  }

 private:
  std::string join(const std::string& part) const {
    return path_.empty() ? part : path_ + "." + part;
  }
  const std::string* file_;
  std::string path_, name_;
};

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

[[noreturn]] void not_an_object(const json& v, const Loc& loc) {
  wrong_type(v, loc, "an object");
}

// A JSON object whose allowed keys are fixed up front. Construction rejects unknown keys;
// finish() asserts that every key present was also read, so no accepted key is ignored.
class Obj {
 public:
  // `variant` (e.g. for type "ramp") tells which form of the object set the allowed keys.
  Obj(const json& j, Loc loc, std::vector<std::string> keys, const std::string& variant = "")
      : j_(j), loc_(std::move(loc)), keys_(std::move(keys)) {
    if (!j_.is_object()) not_an_object(j_, loc_);
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (std::find(keys_.begin(), keys_.end(), it.key()) == keys_.end())
        at(it.key()).fail("unknown key; allowed keys" + (variant.empty() ? "" : " " + variant) +
                          ": " + plain_list(keys_) + suggestion(it.key(), keys_));
    }
  }

  Loc at(const std::string& key) const { return loc_ / key; }
  const Loc& loc() const { return loc_; }

  // The value, or nullptr if the key is absent or null ("not given").
  const json* find(const std::string& key) {
    if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
      throw std::logic_error("scene reader: key " + key + " read but not declared");
    read_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() || it->is_null() ? nullptr : &*it;
  }
  const json& get(const std::string& key) {
    const json* v = find(key);
    if (v == nullptr) at(key).fail("missing required key");
    return *v;
  }

  double number(const std::string& key) { return to_number(get(key), at(key)); }
  std::optional<double> optional_number(const std::string& key) {
    const json* v = find(key);
    return v ? std::optional<double>(to_number(*v, at(key))) : std::nullopt;
  }
  double number_or(const std::string& key, double fallback) {
    return optional_number(key).value_or(fallback);
  }
  double positive(const std::string& key) {
    const double v = number(key);
    check_positive(v, at(key));
    return v;
  }
  double positive_or(const std::string& key, double fallback) {
    const double v = number_or(key, fallback);
    check_positive(v, at(key));
    return v;
  }
  std::optional<long> optional_integer(const std::string& key, long at_least) {
    const json* v = find(key);
    if (v == nullptr) return std::nullopt;
    const long n = to_integer(*v, at(key));
    check_at_least(n, at(key), at_least);
    return n;
  }
  std::string str(const std::string& key) { return to_str(get(key), at(key)); }
  Point point(const std::string& key) { return to_point(get(key), at(key)); }
  template <class E>
  E enumeration(const std::string& key, const EnumTable<E>& table) {
    return to_enum(get(key), at(key), table);
  }
  template <class E>
  E enumeration_or(const std::string& key, const EnumTable<E>& table, E fallback) {
    const json* v = find(key);
    return v ? to_enum(*v, at(key), table) : fallback;
  }

  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (read_.count(it.key()) == 0)
        throw std::logic_error("scene reader: key " + at(it.key()).path() + " accepted, not read");
  }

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

// ---------------------------------------------------------------------------------------------
// JSON text and overrides

// Nested arrays and objects a scene may use (the schema needs 5): deeper text is rejected
// before it becomes JSON values, whose destruction and printing recurse once per level.
constexpr std::size_t kMaxNesting = 64;

// A text that is not JSON at all (a syntax error); the message starts with "line L, column C".
struct MalformedJson {
  std::string what;
};

// The checks nlohmann::json leaves to its user, run over the text before it is parsed into
// values: nesting depth, duplicate keys (merged silently by the parser) and numbers beyond
// the double range (reported without their place). Each is a SceneError "<where><key path>:
// ..."; a syntax error is a MalformedJson.
class StructureCheck : public nlohmann::json_sax<json> {
 public:
  StructureCheck(const std::string& text, std::string where, std::string root)
      : text_(text), where_(std::move(where)), root_(std::move(root)) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& name) override {
    Frame& top = stack_.back();
    top.key = name;
    if (!top.keys.insert(name).second) fail("duplicate key; a key may appear once per object");
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) override {
    if (e.id == 406)  // out_of_range.406: number overflow
      fail(excerpt(token) + " (" + place(position, token) +
           ") is out of range; allowed numbers of magnitude below 1.8e308");
    // e.what(): "[json.exception.parse_error.101] parse error at line 3, column 6: <why>",
    // <why> holding "; last read: '<token>'" (then perhaps "; expected <token kind>"), the
    // text since the token began (a whole comment block, say): that part is cut to an excerpt.
    std::string what = e.what();
    const auto at = what.find("line ");
    if (at != std::string::npos) what = what.substr(at);
    const std::string last_read = "; last read: '";
    const auto cut = what.find(last_read);
    if (cut != std::string::npos) {
      // The token ends at the quote before "; expected <token kind>", if any, else at the end.
      const std::size_t begin = cut + last_read.size();
      const std::size_t expected = what.rfind("'; expected ");
      const std::size_t end = expected != std::string::npos && expected >= begin ? expected
                              : what.back() == '\''                              ? what.size() - 1
                                                                                 : what.size();
      what = what.substr(0, begin) + excerpt(what.substr(begin, end - begin)) + what.substr(end);
    }
    throw MalformedJson{what};
  }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;  // array: element being read
    std::string key;        // object: key being read
    std::set<std::string> keys;
  };

  bool value() {
    if (!stack_.empty() && stack_.back().is_array) ++stack_.back().index;
    return true;
  }
  bool open(bool is_array) {
    if (stack_.size() >= kMaxNesting)
      fail("nests arrays and objects deeper than " + std::to_string(kMaxNesting) +
           " levels; allowed at most " + std::to_string(kMaxNesting));
    stack_.push_back(Frame{is_array, 0, {}, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  // "line L, column C" of the token that ends at byte `end` (both counted from 1).
  std::string place(std::size_t end, const std::string& token) const {
    const std::size_t start = std::min(end, text_.size()) - std::min(end, token.size());
    const std::size_t newline = start == 0 ? std::string::npos : text_.rfind('\n', start - 1);
    const std::size_t line_begin = newline == std::string::npos ? 0 : newline + 1;
    const auto line = 1 + std::count(text_.begin(), text_.begin() + start, '\n');
    return "line " + std::to_string(line) + ", column " + std::to_string(start - line_begin + 1);
  }
  [[noreturn]] void fail(const std::string& message) const {
    std::string path = root_;
    for (const Frame& f : stack_)
      path += (path.empty() ? "" : ".") + (f.is_array ? std::to_string(f.index) : f.key);
    throw SceneError(where_ + (path.empty() ? "(top level)" : excerpt(path)) + ": " + message);
  }

  const std::string& text_;
  std::string where_, root_;
  std::vector<Frame> stack_;
};

// Parses `text` (comments allowed) after the structure check; `root` is the key path of the
// text's value (empty for a scene, the overridden key for a --set value).
json parse_checked(const std::string& text, const std::string& where, const std::string& root) {
  StructureCheck check(text, where, root);
  json::sax_parse(text, &check, json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/true);
  return json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
}

json parse_json(const std::string& text, const std::string& file) {
  try {
    return parse_checked(text, file + ": ", "");
  } catch (const MalformedJson& e) {
    std::string what = e.what;
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw SceneError(file + ": malformed JSON at " + what);
  }
}

void apply_override(json& root, const std::string& text, const std::string& file) {
  const std::string where = file + ": --set \"" + excerpt(text) + "\": ";
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw SceneError(where + "malformed override; expected key.path=value");
  const std::string key = text.substr(0, eq), value_text = text.substr(eq + 1);

  std::vector<std::string> parts;
  std::stringstream split(key);
  for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
  if (key.empty() || key.back() == '.' ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw SceneError(where + "malformed key path \"" + excerpt(key) +
                     "\"; expected key.path=value");
  if (parts.size() > kMaxNesting)
    throw SceneError(where + "key path of " + std::to_string(parts.size()) +
                     " parts; allowed at most " + std::to_string(kMaxNesting));

  json value;
  try {
    value = parse_checked(value_text, where, key);
  } catch (const MalformedJson&) {
    value = value_text;  // a plain string: --set soil.model=hencky
  }

  json* node = &root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (node->is_null()) *node = json::object();
    if (node->is_array()) {
      const bool numeric = std::all_of(part.begin(), part.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      });
      const std::size_t index = numeric && part.size() < 10 ? std::stoul(part) : SIZE_MAX;
      if (index > node->size())
        throw SceneError(where + excerpt(walked) + " is an array of " +
                         std::to_string(node->size()) + " entries; \"" + excerpt(part) +
                         "\" is not an index in 0.." + std::to_string(node->size()));
      if (index == node->size()) node->push_back(nullptr);  // index == size appends
      node = &(*node)[index];
    } else if (node->is_object()) {
      node = &(*node)[part];
    } else {
      throw SceneError(where + excerpt(walked) + " is " + described_type(*node) +
                       "; cannot set key \"" + excerpt(part) + "\" inside it");
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
  *node = std::move(value);
}

// ---------------------------------------------------------------------------------------------
// Geometry

// The body outline (counter-clockwise) and its boundary names, for the checks on boundary
// names and probe points. A mesh file is only read by the mesher, so both stay unknown.
struct Body {
  bool known = false;
  std::vector<Point> outline;
  std::vector<std::string> boundary_names;
  std::string description;
};

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool on_segment(const Point& a, const Point& b, const Point& p, double tol) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
  return ex * ex + ey * ey <= tol * tol;
}

bool segments_touch(const Point& a, const Point& b, const Point& c, const Point& d, double tol) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return on_segment(c, d, a, tol) || on_segment(c, d, b, tol) || on_segment(a, b, c, tol) ||
         on_segment(a, b, d, tol);
}

double extent(const std::vector<Point>& outline) {
  double xmin = outline[0][0], xmax = xmin, ymin = outline[0][1], ymax = ymin;
  for (const Point& p : outline) {
    xmin = std::min(xmin, p[0]), xmax = std::max(xmax, p[0]);
    ymin = std::min(ymin, p[1]), ymax = std::max(ymax, p[1]);
  }
  return std::max(xmax - xmin, ymax - ymin);
}

// Inside or on the boundary (within a tolerance relative to the body size).
bool contains(const std::vector<Point>& outline, const Point& p) {
  const double tol = 1e-9 * extent(outline);
  const std::size_t n = outline.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point &a = outline[i], &b = outline[j];
    if (on_segment(a, b, p, tol)) return true;
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

// Node spacings a scene may use [m]: far beyond, the point volumes h^2 and the LME locality
// gamma / h^2 leave the range of normal doubles.
constexpr double kMinSpacing = 1e-6, kMaxSpacing = 1e6;

double read_spacing(Obj& o) {
  const double h = o.positive("spacing");
  if (!(h >= kMinSpacing && h <= kMaxSpacing))
    o.at("spacing").fail(fmt(h) + " is out of range; allowed " + fmt6(kMinSpacing) +
                         " <= spacing <= " + fmt6(kMaxSpacing) + " (m)");
  return h;
}

// A coordinate or a size of the body, `value`, shown as `shown`.
void check_within_precision(double value, const std::string& shown, const Loc& loc,
                            double spacing) {
  if (!(std::fabs(value) <= kMaxSpacingsFromOrigin * spacing))
    loc.fail(shown + " is " + fmt6(std::fabs(value) / spacing) +
             " spacings from 0 (geometry.spacing = " + fmt(spacing) +
             "); allowed coordinates and sizes within " + fmt6(kMaxSpacingsFromOrigin) +
             " spacings (double precision)");
}

// A body spans at least one spacing across (a column one cell wide, its sides tied, is the 1D
// oedometer) and two along its longer side: a larger spacing meshes it as a single cell.
void check_spans_a_spacing(double size, const std::string& shown, const Loc& loc, double spacing,
                           const std::string& what) {
  if (!(size >= spacing))
    loc.fail(shown + " is less than one spacing (geometry.spacing = " + fmt(spacing) +
             "); allowed " + what + " >= spacing");
}

void check_longer_side(double x_extent, double y_extent, const Loc& spacing_loc, double spacing) {
  const double longer = std::max(x_extent, y_extent);
  if (!(longer >= 2.0 * spacing))
    spacing_loc.fail(fmt(spacing) + " is more than half the body's longer side, " + fmt(longer) +
                     " m; allowed spacing <= " + fmt(0.5 * longer) +
                     " (the body spans at least 2 spacings one way)");
}

std::vector<Point> parse_polygon_vertices(const json& j, const Loc& loc, double spacing,
                                          const Loc& spacing_loc) {
  if (!j.is_array()) wrong_type(j, loc, "an array of [x, y] vertices");
  std::vector<Point> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(to_point(j[i], loc / i));
  const std::size_t n = v.size();
  if (n < 3) loc.fail(j, "has " + std::to_string(n) + " vertices; allowed a polygon of at least 3");
  Point low = v[0], high = low;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 2; ++k) {
      check_within_precision(v[i][k], show(j[i]), loc / i, spacing);
      low[k] = std::min(low[k], v[i][k]);
      high[k] = std::max(high[k], v[i][k]);
    }
  }
  const double size = extent(v), tol = 1e-9 * size;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if (std::hypot(v[next][0] - v[i][0], v[next][1] - v[i][1]) <= tol)
      (loc / next)
          .fail(show(json(v[next])) + " repeats vertex " + std::to_string(i) +
                "; allowed distinct consecutive vertices");
  }
  // Simple polygon: adjacent edges do not fold back, other edges do not touch.
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    const double ab = std::hypot(b[0] - a[0], b[1] - a[1]),
                 bc = std::hypot(c[0] - b[0], c[1] - b[1]);
    const bool folds = std::fabs(cross(a, b, c)) <= 1e-12 * ab * bc &&
                       (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0.0;
    if (folds)
      loc.fail(
          j, "folds back at vertex " + std::to_string((i + 1) % n) + "; allowed a simple polygon");
    for (std::size_t k = i + 2; k < n; ++k) {
      if (i == 0 && k == n - 1) continue;  // adjacent through vertex 0
      if (segments_touch(a, b, v[k], v[(k + 1) % n], tol))
        loc.fail(j, "edges " + std::to_string(i) + " and " + std::to_string(k) +
                        " cross or touch; allowed a simple polygon");
    }
  }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    twice_area += v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1];
  if (std::fabs(twice_area) <= 1e-12 * size * size)
    loc.fail(j, "has zero area; allowed a polygon with positive area");
  for (std::size_t k = 0; k < 2; ++k)
    check_spans_a_spacing(
        high[k] - low[k],
        show(j) + " spanning " + fmt(high[k] - low[k]) + " m in " + (k == 0 ? "x" : "y"), loc,
        spacing, k == 0 ? "the polygon's width" : "the polygon's height");
  check_longer_side(high[0] - low[0], high[1] - low[1], spacing_loc, spacing);
  return v;
}

Body parse_geometry(const json& j, const Loc& loc, const std::string& scene_file, GeometrySpec& g) {
  static const EnumTable<GeometrySpec::Type> kTypes = {
      {"rectangle", GeometrySpec::Type::rectangle},
      {"polygon", GeometrySpec::Type::polygon},
      {"mesh_file", GeometrySpec::Type::mesh_file},
      {"embankment", GeometrySpec::Type::embankment}};
  g.type = peek_enum(j, loc, "type", kTypes);
  Body body;
  switch (g.type) {
    case GeometrySpec::Type::rectangle: {
      Obj o(j, loc, {"type", "width", "height", "origin", "spacing"}, "for type \"rectangle\"");
      o.get("type");
      g.width = o.positive("width");
      g.height = o.positive("height");
      if (o.find("origin")) g.origin = o.point("origin");
      g.spacing = read_spacing(o);
      o.finish();
      for (std::size_t k = 0; k < 2; ++k)
        check_within_precision(g.origin[k], show(json(g.origin)), o.at("origin"), g.spacing);
      check_within_precision(g.width, fmt(g.width), o.at("width"), g.spacing);
      check_within_precision(g.height, fmt(g.height), o.at("height"), g.spacing);
      check_spans_a_spacing(g.width, fmt(g.width), o.at("width"), g.spacing, "width");
      check_spans_a_spacing(g.height, fmt(g.height), o.at("height"), g.spacing, "height");
      check_longer_side(g.width, g.height, o.at("spacing"), g.spacing);
      const double x0 = g.origin[0], y0 = g.origin[1], x1 = x0 + g.width, y1 = y0 + g.height;
      body.known = true;
      body.outline = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      body.boundary_names = {"left", "right", "bottom", "top"};
      body.description =
          "the rectangle [" + fmt(x0) + ", " + fmt(x1) + "] x [" + fmt(y0) + ", " + fmt(y1) + "]";
      break;
    }
    case GeometrySpec::Type::polygon: {
      Obj o(j, loc, {"type", "vertices", "edge_names", "spacing"}, "for type \"polygon\"");
      o.get("type");
      g.spacing = read_spacing(o);
      g.vertices =
          parse_polygon_vertices(o.get("vertices"), o.at("vertices"), g.spacing, o.at("spacing"));
      const std::size_t n = g.vertices.size();
      if (const json* names = o.find("edge_names")) {
        const Loc names_loc = o.at("edge_names");
        if (!names->is_array()) wrong_type(*names, names_loc, "an array of edge names");
        if (names->size() != n)
          names_loc.fail(*names, "has " + std::to_string(names->size()) + " names; allowed " +
                                     std::to_string(n) + ", one per edge");
        for (std::size_t i = 0; i < n; ++i) {
          std::string name = to_str((*names)[i], names_loc / i);
          if (!is_identifier(name))
            (names_loc / i).fail(json(name), "is not a valid name; allowed letters, digits, _");
          for (std::size_t k = 0; k < i; ++k)
            if (g.edge_names[k] == name)
              (names_loc / i)
                  .fail(json(name),
                        "repeats edge_names." + std::to_string(k) + "; allowed unique edge names");
          g.edge_names.push_back(std::move(name));
        }
      } else {
        for (std::size_t i = 0; i < n; ++i) g.edge_names.push_back("edge_" + std::to_string(i));
      }
      o.finish();
      double twice_area = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        twice_area += g.vertices[i][0] * g.vertices[(i + 1) % n][1] -
                      g.vertices[(i + 1) % n][0] * g.vertices[i][1];
      if (twice_area < 0.0) {
        // Clockwise: keep vertex 0 and reverse the rest; edge i then runs along the old edge
        // n-1-i (reversed), so the edge names are reversed too and keep naming the same segment.
        std::reverse(g.vertices.begin() + 1, g.vertices.end());
        std::reverse(g.edge_names.begin(), g.edge_names.end());
      }
      body.known = true;
      body.outline = g.vertices;
      body.boundary_names = g.edge_names;
      body.description = "the polygon";
      break;
    }
    case GeometrySpec::Type::embankment: {
      Obj o(j, loc,
            {"type", "height", "crest_width", "slope", "foundation_thickness", "foundation_margin",
             "spacing"},
            "for type \"embankment\"");
      o.get("type");
      g.embankment_height = o.positive("height");
      g.crest_width = o.positive("crest_width");
      g.slope = o.positive("slope");
      g.foundation_thickness = o.positive("foundation_thickness");
      g.foundation_margin = o.positive("foundation_margin");
      g.spacing = read_spacing(o);
      o.finish();
      for (const auto& [key, size] : {std::pair<const char*, double>{"height", g.embankment_height},
                                      {"crest_width", g.crest_width},
                                      {"foundation_thickness", g.foundation_thickness},
                                      {"foundation_margin", g.foundation_margin}}) {
        check_within_precision(size, fmt(size), o.at(key), g.spacing);
        check_spans_a_spacing(size, fmt(size), o.at(key), g.spacing, key);
      }
      check_within_precision(g.slope * g.embankment_height, fmt(g.slope), o.at("slope"), g.spacing);
      // Counter-clockwise from the left end of the base; x = 0 on the axis.
      const double H = g.embankment_height, Hf = g.foundation_thickness;
      const double half_crest = 0.5 * g.crest_width, toe = half_crest + g.slope * H;
      const double half_width = toe + g.foundation_margin;
      g.vertices = {{-half_width, 0.0}, {half_width, 0.0},    {half_width, Hf},
                    {toe, Hf},          {half_crest, Hf + H}, {-half_crest, Hf + H},
                    {-toe, Hf},         {-half_width, Hf}};
      g.edge_names = {"base",  "right",      "foundation_top_right", "slope_right",
                      "crest", "slope_left", "foundation_top_left",  "left"};
      g.periodic_edges = {{"left", "right"}};
      body.known = true;
      body.outline = g.vertices;
      body.boundary_names = g.edge_names;
      body.description = "the embankment";
      break;
    }
    case GeometrySpec::Type::mesh_file: {
      Obj o(j, loc, {"type", "file", "spacing"}, "for type \"mesh_file\"");
      o.get("type");
      const std::string file = o.str("file");
      if (file.empty()) o.at("file").fail("\"\" is empty; allowed a path to a Gmsh .msh file");
      namespace fs = std::filesystem;
      fs::path resolved(file);
      if (resolved.is_relative()) resolved = fs::path(scene_file).parent_path() / resolved;
      resolved = resolved.lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(resolved, ec))
        o.at("file").fail(json(file), "not found (looked for " + resolved.string() +
                                          "); allowed a path relative to the scene file");
      g.mesh_file = resolved.string();
      g.spacing = read_spacing(o);
      o.finish();
      break;
    }
  }
  return body;
}

// ---------------------------------------------------------------------------------------------
// Blocks

TimeFunction parse_time_function(const json& j, const Loc& loc) {
  using T = TimeFunction::Type;
  static const EnumTable<T> kTypes = {{"constant", T::constant},
                                      {"ramp", T::ramp},
                                      {"half_cosine", T::half_cosine},
                                      {"harmonic", T::harmonic},
                                      {"record", T::record}};
  TimeFunction f;
  f.type = peek_enum(j, loc, "type", kTypes);
  const std::string variant = "for type " + j.at("type").dump();
  switch (f.type) {
    case T::constant: {
      Obj o(j, loc, {"type"}, variant);
      o.get("type");
      o.finish();
      break;
    }
    case T::ramp:
    case T::half_cosine: {
      Obj o(j, loc, {"type", "duration"}, variant);
      o.get("type");
      f.duration = o.positive("duration");
      o.finish();
      break;
    }
    case T::harmonic: {
      Obj o(j, loc, {"type", "frequency", "phase", "ramp_periods"}, variant);
      o.get("type");
      f.frequency = o.positive("frequency");
      f.phase = o.number_or("phase", 0.0);
      f.ramp_periods = o.number_or("ramp_periods", 0.0);
      if (f.ramp_periods < 0.0)
        o.at("ramp_periods")
            .fail(fmt(f.ramp_periods) + " is out of range; allowed ramp_periods >= 0");
      o.finish();
      break;
    }
    case T::record: {
      // A recorded history (accelerogram), read now; path relative to the scene file.
      static const EnumTable<RecordFormat> kFormats = {{"two_column", RecordFormat::two_column},
                                                       {"peer_at2", RecordFormat::peer_at2}};
      Obj o(j, loc, {"type", "file", "format"}, variant);
      o.get("type");
      const std::string file = o.str("file");
      if (file.empty()) o.at("file").fail("\"\" is empty; allowed a path to a record file");
      const RecordFormat format = o.enumeration_or("format", kFormats, record_format_of(file));
      std::filesystem::path resolved(file);
      if (resolved.is_relative())
        resolved = std::filesystem::path(loc.file()).parent_path() / resolved;
      o.finish();
      f = read_record(resolved.lexically_normal().string(), loc.file(), o.at("file").path(),
                      format);
      break;
    }
  }
  return f;
}

TimeFunction optional_time_function(Obj& o) {
  const json* v = o.find("time_function");
  return v ? parse_time_function(*v, o.at("time_function")) : TimeFunction{};
}

// Exactly two elastic constants -> (lame_lambda, shear_modulus); the implied Poisson ratio must
// lie in (-1, 0.5). Plane strain uses the 3D constants unchanged.
void parse_elastic_constants(Obj& o, SoilSpec& s) {
  static const std::vector<std::string> kKeys = {"young_modulus", "poisson_ratio", "bulk_modulus",
                                                 "shear_modulus", "lame_lambda"};
  json given = json::object();
  std::optional<double> E, nu, K, G, lambda;
  std::optional<double>* const slots[] = {&E, &nu, &K, &G, &lambda};
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    const std::string& key = kKeys[i];
    const auto v = o.optional_number(key);
    if (!v) continue;
    given[key] = *v;
    if (key == "poisson_ratio")
      check_open(*v, o.at(key), -1.0, 0.5);
    else if (key != "lame_lambda")
      check_positive(*v, o.at(key));
    *slots[i] = *v;
  }
  const Loc& loc = o.loc();
  if (given.size() != 2)
    loc.fail(given, "gives " + std::to_string(given.size()) +
                        (given.size() == 1 ? " elastic constant" : " elastic constants") +
                        "; allowed exactly two of " + plain_list(kKeys));

  double lam = 0.0, mu = 0.0;
  if (E && nu) {
    mu = *E / (2.0 * (1.0 + *nu));
    lam = *E * *nu / ((1.0 + *nu) * (1.0 - 2.0 * *nu));
  } else if (E && K) {
    mu = 3.0 * *K * *E / (9.0 * *K - *E);
    lam = 3.0 * *K * (3.0 * *K - *E) / (9.0 * *K - *E);
  } else if (E && G) {
    mu = *G;
    lam = *G * (*E - 2.0 * *G) / (3.0 * *G - *E);
  } else if (E && lambda) {
    const double r = std::sqrt(*E * *E + 9.0 * *lambda * *lambda + 2.0 * *E * *lambda);
    mu = (*E - 3.0 * *lambda + r) / 4.0;
    lam = *lambda;
  } else if (nu && K) {
    mu = 3.0 * *K * (1.0 - 2.0 * *nu) / (2.0 * (1.0 + *nu));
    lam = 3.0 * *K * *nu / (1.0 + *nu);
  } else if (nu && G) {
    mu = *G;
    lam = 2.0 * *G * *nu / (1.0 - 2.0 * *nu);
  } else if (nu && lambda) {
    if (*nu == 0.0)
      loc.fail(given, *lambda == 0.0
                          ? "do not determine shear_modulus; allowed another pair"
                          : "are inconsistent (poisson_ratio 0 needs lame_lambda 0); allowed "
                            "another pair");
    mu = *lambda * (1.0 - 2.0 * *nu) / (2.0 * *nu);
    lam = *lambda;
  } else if (K && G) {
    mu = *G;
    lam = *K - 2.0 * *G / 3.0;
  } else if (K && lambda) {
    mu = 1.5 * (*K - *lambda);
    lam = *lambda;
  } else {  // G && lambda
    mu = *G;
    lam = *lambda;
  }
  // Constants so small that lambda and G both underflow to 0 (5e-324) determine no material.
  if (lam == 0.0 && mu == 0.0) {
    std::size_t smallest = kKeys.size();
    for (std::size_t i = 0; i < kKeys.size(); ++i)
      if (kKeys[i] != "poisson_ratio" && *slots[i] &&
          (smallest == kKeys.size() || std::fabs(**slots[i]) < std::fabs(**slots[smallest])))
        smallest = i;
    o.at(kKeys[smallest])
        .fail(fmt(**slots[smallest]) +
              " is too small: lame_lambda and shear_modulus both come out as 0 (below the "
              "smallest double); allowed a " +
              kKeys[smallest] + " for which shear_modulus > 0");
  }
  // E, nu, K and G are checked where given; for the derived constants check the implied ones.
  const double implied_nu = lam / (2.0 * (lam + mu));
  if (!(implied_nu > -1.0 && implied_nu < 0.5))
    loc.fail(given,
             "imply poisson_ratio = " + fmt(implied_nu) + "; allowed -1 < poisson_ratio < 0.5");
  if (!(mu > 0.0) || !std::isfinite(mu) || !std::isfinite(lam))
    loc.fail(given, "imply shear_modulus = " + fmt(mu) + "; allowed shear_modulus > 0");
  s.lame_lambda = lam;
  s.shear_modulus = mu;
}

// An angle given in degrees, returned in radians.
double degrees(double value) {
  return value * std::acos(-1.0) / 180.0;
}

SoilSpec parse_soil(const json& j, const Loc& loc) {
  using M = SoilSpec::Model;
  static const EnumTable<M> kModels = {{"hencky", M::hencky},
                                       {"neo_hookean_compaction", M::neo_hookean_compaction},
                                       {"hencky_cauchy", M::hencky_cauchy},
                                       {"drucker_prager", M::drucker_prager}};
  const M model = peek_enum(j, loc, "model", kModels);
  std::vector<std::string> keys = {"model",         "young_modulus", "poisson_ratio",
                                   "bulk_modulus",  "shear_modulus", "lame_lambda",
                                   "solid_density", "porosity",      "grain_bulk_modulus"};
  if (model == M::drucker_prager) {
    for (const char* key : {"friction_angle", "dilatancy_angle", "cohesion", "hardening",
                            "residual_cohesion", "cone"})
      keys.emplace_back(key);
  }
  Obj o(j, loc, keys, model == M::drucker_prager ? "for model \"drucker_prager\"" : "");
  SoilSpec s;
  s.model = o.enumeration("model", kModels);
  parse_elastic_constants(o, s);
  s.solid_density = o.positive("solid_density");
  s.porosity = o.number("porosity");
  check_open(s.porosity, o.at("porosity"), 0.0, 1.0);
  s.grain_bulk_modulus = o.positive_or("grain_bulk_modulus", s.grain_bulk_modulus);
  if (model == M::drucker_prager) {
    // Reference §4.1; angles in degrees in the scene.
    const double phi = o.number("friction_angle");
    if (!(phi >= 0.0 && phi < 90.0))
      o.at("friction_angle")
          .fail(fmt(phi) + " is out of range; allowed 0 <= friction_angle < 90 (degrees)");
    const double psi = o.number("dilatancy_angle");
    if (!(psi > -90.0 && psi <= phi))
      o.at("dilatancy_angle")
          .fail(fmt(psi) + " is out of range; allowed -90 < dilatancy_angle <= friction_angle = " +
                fmt(phi) + " (degrees)");
    s.friction_angle = degrees(phi);
    s.dilatancy_angle = degrees(psi);
    s.cohesion = o.number("cohesion");
    if (!(s.cohesion >= 0.0))
      o.at("cohesion").fail(fmt(s.cohesion) + " is out of range; allowed cohesion >= 0 (Pa)");
    s.hardening = o.number_or("hardening", 0.0);
    s.residual_cohesion = o.number_or("residual_cohesion", 0.0);
    if (!(s.residual_cohesion >= 0.0 && s.residual_cohesion <= s.cohesion))
      o.at("residual_cohesion")
          .fail(fmt(s.residual_cohesion) +
                " is out of range; allowed 0 <= residual_cohesion <= cohesion = " +
                fmt(s.cohesion) + " (Pa)");
    static const EnumTable<ConeMatching> kCones = {{"outer", ConeMatching::outer},
                                                   {"inner", ConeMatching::inner},
                                                   {"plane_strain", ConeMatching::plane_strain}};
    s.cone = o.enumeration_or("cone", kCones, ConeMatching::plane_strain);
  }
  o.finish();
  return s;
}

PermeabilityLaw parse_permeability_law(const json& j, const Loc& loc) {
  using T = PermeabilityLaw::Type;
  static const EnumTable<T> kTypes = {{"constant", T::constant},
                                      {"power_of_J", T::power_of_J},
                                      {"kozeny_carman", T::kozeny_carman}};
  PermeabilityLaw law;
  law.type = peek_enum(j, loc, "type", kTypes);
  const std::string variant = "for type " + j.at("type").dump();
  if (law.type == T::power_of_J) {
    Obj o(j, loc, {"type", "exponent"}, variant);
    o.get("type");
    law.exponent = o.number("exponent");
    if (!(law.exponent >= 0.0 && law.exponent <= 10.0))
      o.at("exponent").fail(fmt(law.exponent) + " is out of range; allowed 0 <= exponent <= 10");
    o.finish();
  } else {
    Obj o(j, loc, {"type"}, variant);
    o.get("type");
    o.finish();
  }
  return law;
}

WaterSpec parse_water(const json& j, const Loc& loc) {
  Obj o(j, loc, {"bulk_modulus", "density", "permeability", "permeability_law"});
  WaterSpec w;
  w.bulk_modulus = o.positive("bulk_modulus");
  w.density = o.positive_or("density", w.density);
  w.permeability = o.positive("permeability");
  if (const json* v = o.find("permeability_law"))
    w.permeability_law = parse_permeability_law(*v, o.at("permeability_law"));
  o.finish();
  return w;
}

void check_boundary(const std::string& name, const Loc& loc, const Body& body) {
  if (!body.known) return;  // mesh file: names are checked after meshing
  const auto& names = body.boundary_names;
  if (std::find(names.begin(), names.end(), name) == names.end())
    loc.fail(json(name), "is not a boundary of " + body.description + "; allowed " +
                             quoted_list(names) + suggestion(name, names));
}

ComponentBC parse_component(const json& j, const Loc& loc) {
  ComponentBC c;
  const std::string allowed = "\"free\", \"fixed\" or {\"velocity\": v, \"time_function\": ...}";
  if (j.is_string()) {
    const auto& kind = j.get_ref<const std::string&>();
    if (kind == "free") return c;
    c.kind = ComponentBC::Kind::fixed;
    if (kind == "fixed") return c;
    loc.fail(
        j, "is not a boundary condition; allowed " + allowed + suggestion(kind, {"free", "fixed"}));
  }
  if (!j.is_object()) wrong_type(j, loc, allowed);
  Obj o(j, loc, {"velocity", "time_function"});
  c.kind = ComponentBC::Kind::velocity;
  c.velocity = o.number("velocity");
  c.time_function = optional_time_function(o);
  o.finish();
  return c;
}

std::map<std::string, BoundarySpec> parse_boundaries(const json& j, const Loc& loc,
                                                     const Body& body, bool has_water) {
  if (!j.is_object()) not_an_object(j, loc);
  static const std::vector<std::string> kDofs = {"u_x", "u_y", "w_x", "w_y"};
  std::map<std::string, BoundarySpec> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const Loc bloc = loc / it.key();
    if (body.known && std::find(body.boundary_names.begin(), body.boundary_names.end(), it.key()) ==
                          body.boundary_names.end())
      bloc.fail("unknown boundary; allowed boundaries of " + body.description + ": " +
                plain_list(body.boundary_names) + suggestion(it.key(), body.boundary_names));
    Obj o(it.value(), bloc, {"u_x", "u_y", "w_x", "w_y", "pore_pressure", "absorbing"});
    if (!has_water) {  // a dry scene has no w unknowns and no pore pressure
      for (const char* key : {"w_x", "w_y", "pore_pressure"})
        if (const json* v = o.find(key))
          o.at(key).fail(*v,
                         "is not allowed in a dry scene (no \"water\" block); allowed keys: u_x, "
                         "u_y");
    }
    BoundarySpec spec;
    for (std::size_t d = 0; d < kDofs.size(); ++d)
      if (const json* v = o.find(kDofs[d])) spec.dof[d] = parse_component(*v, o.at(kDofs[d]));
    spec.pore_pressure = o.optional_number("pore_pressure");
    if (const json* v = o.find("absorbing")) spec.absorbing = to_bool(*v, o.at("absorbing"));
    o.finish();
    out[it.key()] = spec;
  }
  return out;
}

// "tied": [["left", "right"], ...]: pairs of two different boundaries, each boundary in one
// pair at most (the node-by-node matching is checked after meshing, in build_model).
std::vector<std::array<std::string, 2>> parse_tied(const json& j, const Loc& loc,
                                                   const Body& body) {
  if (!j.is_array()) wrong_type(j, loc, "an array of boundary pairs [[\"left\", \"right\"]]");
  std::vector<std::array<std::string, 2>> pairs;
  std::set<std::string> used;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Loc ploc = loc / i;
    if (!j[i].is_array() || j[i].size() != 2)
      ploc.fail(j[i], "is not a pair; allowed [\"first_boundary\", \"second_boundary\"]");
    std::array<std::string, 2> pair;
    for (std::size_t k = 0; k < 2; ++k) {
      pair[k] = to_str(j[i][k], ploc / k);
      check_boundary(pair[k], ploc / k, body);
      if (!used.insert(pair[k]).second)
        (ploc / k).fail(json(pair[k]), "is tied twice; allowed each boundary in one pair");
    }
    pairs.push_back(pair);
  }
  return pairs;
}

std::vector<LoadSpec> parse_loads(const json& j, const Loc& loc, const Body& body) {
  if (!j.is_array()) wrong_type(j, loc, "an array of loads");
  std::vector<LoadSpec> loads;
  for (std::size_t i = 0; i < j.size(); ++i) {
    Obj o(j[i], loc / i, {"boundary", "traction", "time_function"});
    LoadSpec load;
    load.boundary = o.str("boundary");
    check_boundary(load.boundary, o.at("boundary"), body);
    load.traction = o.point("traction");
    load.time_function = optional_time_function(o);
    o.finish();
    loads.push_back(load);
  }
  return loads;
}

TimeSpec parse_time(const json& j, const Loc& loc) {
  Obj o(j, loc, {"end", "cfl", "dt", "max_steps", "critical_dt_every"});
  TimeSpec t;
  t.end = o.positive("end");
  t.cfl = o.number_or("cfl", t.cfl);
  if (!(t.cfl > 0.0 && t.cfl <= 2.0))
    o.at("cfl").fail(fmt(t.cfl) + " is out of range; allowed 0 < cfl <= 2");
  t.dt = o.optional_number("dt");
  if (t.dt) check_positive(*t.dt, o.at("dt"));
  if (t.dt && !(t.end / *t.dt <= kMaxSteps))
    o.at("dt").fail(fmt(*t.dt) + " gives " + fmt6(t.end / *t.dt) +
                    " steps to time.end = " + fmt(t.end) + " s; allowed dt >= time.end / " +
                    fmt6(kMaxSteps) + " (at most " + fmt6(kMaxSteps) + " steps)");
  if (t.dt && !(*t.dt <= t.end))
    o.at("dt").fail(fmt(*t.dt) + " is longer than time.end = " + fmt(t.end) +
                    " s; allowed dt <= time.end");
  t.max_steps = o.optional_integer("max_steps", 1);
  if (const auto every = o.optional_integer("critical_dt_every", 1)) {
    if (*every > INT_MAX) o.at("critical_dt_every").fail(std::to_string(*every) + " is too large");
    t.critical_dt_every = static_cast<int>(*every);
  }
  o.finish();
  return t;
}

// Largest LME support radius [spacings] and neighbour-bin skin [support radii].
constexpr double kMaxSupportRadius = 10.0;
constexpr double kMaxSkin = 10.0;

LmeSpec parse_lme(const json& j, const Loc& loc) {
  using S = LmeSpec::Search;
  static const EnumTable<S> kSearch = {{"cell_list", S::cell_list}, {"kd_tree", S::kd_tree}};
  static const EnumTable<LmeMetric> kMetric = {{"isotropic", LmeMetric::isotropic},
                                               {"deformation", LmeMetric::deformation},
                                               {"elastic", LmeMetric::elastic}};
  Obj o(j, loc, {"gamma", "tolerance", "search", "skin", "metric"});
  LmeSpec l;
  l.metric = o.enumeration_or("metric", kMetric, l.metric);
  l.gamma = o.positive_or("gamma", l.gamma);
  l.tolerance = o.number_or("tolerance", l.tolerance);
  check_open(l.tolerance, o.at("tolerance"), 0.0, 1.0);
  // The support radius h sqrt(-ln(tolerance) / gamma) must reach the corners of a point's own
  // triangle (at least one spacing; beyond gamma = -ln(tolerance) points are left with fewer
  // than three neighbours and their shape functions fail) and stays within kMaxSupportRadius
  // spacings (100 times the neighbours of a radius of one spacing).
  const double log_tolerance = -std::log(l.tolerance);
  const double radius = std::sqrt(log_tolerance / l.gamma);  // in spacings
  if (!(radius >= 1.0 && radius <= kMaxSupportRadius))
    o.at("gamma").fail(fmt(l.gamma) + " gives a support radius of " + fmt6(radius) +
                       " spacings (with tolerance " + fmt(l.tolerance) + "); allowed " +
                       fmt6(log_tolerance / (kMaxSupportRadius * kMaxSupportRadius)) +
                       " <= gamma <= " + fmt6(log_tolerance) +
                       " = -ln(tolerance), a support radius of 1 to " + fmt6(kMaxSupportRadius) +
                       " spacings");
  l.search = o.enumeration_or("search", kSearch, l.search);
  l.skin = o.positive_or("skin", l.skin);
  if (!(l.skin <= kMaxSkin))
    o.at("skin").fail(fmt(l.skin) + " is out of range; allowed 0 < skin <= " + fmt6(kMaxSkin) +
                      " (a fraction of the support radius)");
  o.finish();
  return l;
}

SolverSpec parse_solver(const json& j, const Loc& loc) {
  using D = SolverSpec::Drag;
  static const EnumTable<D> kDrag = {{"explicit", D::explicit_},
                                     {"trapezoidal", D::trapezoidal},
                                     {"backward_euler", D::backward_euler}};
  using P = SolverSpec::PressureSmoothing;
  static const EnumTable<P> kSmoothing = {{"none", P::none}, {"nodal", P::nodal}};
  using I = SolverSpec::Integration;
  static const EnumTable<I> kIntegration = {{"point", I::point}, {"consistent", I::consistent}};
  Obj o(j, loc,
        {"drag", "pressure_smoothing", "integration", "energy_growth_limit", "mass_damping"});
  SolverSpec s;
  s.integration = o.enumeration_or("integration", kIntegration, s.integration);
  s.drag = o.enumeration_or("drag", kDrag, s.drag);
  s.pressure_smoothing = o.enumeration_or("pressure_smoothing", kSmoothing, s.pressure_smoothing);
  s.energy_growth_limit = o.number_or("energy_growth_limit", s.energy_growth_limit);
  if (!(s.energy_growth_limit > 1.0))
    o.at("energy_growth_limit")
        .fail(fmt(s.energy_growth_limit) + " is out of range; allowed energy_growth_limit > 1");
  s.mass_damping = o.number_or("mass_damping", s.mass_damping);
  if (!(s.mass_damping >= 0.0))
    o.at("mass_damping")
        .fail(fmt(s.mass_damping) + " is out of range; allowed mass_damping >= 0 (1/s)");
  o.finish();
  return s;
}

ProbeSpec parse_probe(const json& j, const Loc& loc, const Body& body) {
  static const std::vector<std::string> kFields = {"pore_pressure",
                                                   "excess_pore_pressure",
                                                   "displacement",
                                                   "velocity",
                                                   "effective_stress",
                                                   "J",
                                                   "porosity",
                                                   "plastic_strain",
                                                   "u",
                                                   "w",
                                                   "reaction",
                                                   "base_acceleration"};
  EnumTable<std::string> table;
  for (const auto& f : kFields) table.emplace_back(f, f);
  ProbeSpec p;
  p.field = peek_enum(j, loc, "field", table);
  const bool reaction = p.field == "reaction";
  const bool global = p.field == "base_acceleration";  // a(t) itself: no point, no boundary
  std::vector<std::string> keys = {"name", "field"};
  if (!global) keys.push_back(reaction ? "boundary" : "point");
  if (!global && !reaction) keys.push_back("sample");
  Obj o(j, loc, keys,
        global     ? "for field \"base_acceleration\""
        : reaction ? "for field \"reaction\""
                   : "for a point field");
  o.get("field");
  p.name = o.str("name");
  if (!is_identifier(p.name))
    o.at("name").fail(json(p.name),
                      "is not a valid probe name; allowed a non-empty name of "
                      "letters, digits and _");
  if (reaction) {
    p.boundary = o.str("boundary");
    check_boundary(p.boundary, o.at("boundary"), body);
  } else if (!global) {
    p.point = o.point("point");
    if (body.known && !contains(body.outline, p.point))
      o.at("point").fail(json(p.point),
                         "is outside the body; allowed a point inside or on the "
                         "boundary of " +
                             body.description);
    using S = ProbeSpec::Sample;
    static const EnumTable<S> kSample = {{"nearest", S::nearest}, {"interpolate", S::interpolate}};
    p.sample = o.enumeration_or("sample", kSample, p.sample);
  }
  o.finish();
  return p;
}

// Frames a run may write with output.interval: each costs a VTU file pair, and an interval
// below the precision of the time would stall the frame clock.
constexpr double kMaxFrames = 1e5;

void check_frame_count(double interval, const Loc& loc, double end_time) {
  if (!(end_time / interval <= kMaxFrames))
    loc.fail(fmt(interval) + " gives " + fmt6(end_time / interval) + " frames over time.end = " +
             fmt(end_time) + " s; allowed interval >= time.end / " + fmt6(kMaxFrames) + " = " +
             fmt6(end_time / kMaxFrames) + " (at most " + fmt6(kMaxFrames) + " frames)");
}

OutputSpec parse_output(const json* j, const Loc& loc, const Body& body, double end_time) {
  OutputSpec out;
  if (j == nullptr) {
    out.interval = end_time / 50.0;
    check_frame_count(out.interval, loc / "interval", end_time);
    return out;
  }
  Obj o(*j, loc, {"every", "interval", "vtu", "probe_every", "probes"});
  const auto every = o.optional_integer("every", 1);
  const auto interval = o.optional_number("interval");
  if (every && interval)
    o.at("interval")
        .fail(fmt(*interval) +
              " conflicts with output.every; allowed only one of "
              "every, interval");
  if (interval) check_positive(*interval, o.at("interval"));
  out.every = every.value_or(0);
  out.interval = every ? 0.0 : interval.value_or(end_time / 50.0);
  if (!every) check_frame_count(out.interval, o.at("interval"), end_time);
  if (const json* v = o.find("vtu")) out.vtu = to_bool(*v, o.at("vtu"));
  out.probe_every = o.optional_integer("probe_every", 1).value_or(out.probe_every);
  if (const json* probes = o.find("probes")) {
    const Loc ploc = o.at("probes");
    if (!probes->is_array()) wrong_type(*probes, ploc, "an array of probes");
    for (std::size_t i = 0; i < probes->size(); ++i) {
      ProbeSpec p = parse_probe((*probes)[i], ploc / i, body);
      for (std::size_t k = 0; k < out.probes.size(); ++k)
        if (out.probes[k].name == p.name)
          (ploc / i / "name")
              .fail(json(p.name), "repeats output.probes." + std::to_string(k) +
                                      ".name; allowed unique probe names");
      out.probes.push_back(std::move(p));
    }
  }
  o.finish();
  return out;
}

// "initial_state": {"type": "geostatic", ...} (reference §5). Needs a state-based soil model
// and vertical gravity, and excludes "initial".
GeostaticSpec parse_initial_state(const json& j, const Loc& loc, const Scene& s, bool has_initial) {
  enum class Type { geostatic };
  static const EnumTable<Type> kTypes = {{"geostatic", Type::geostatic}};
  peek_enum(j, loc, "type", kTypes);
  Obj o(j, loc, {"type", "water_table", "K0", "settling"}, "for type \"geostatic\"");
  const json& type = o.get("type");
  if (s.soil.model == SoilSpec::Model::neo_hookean_compaction ||
      s.soil.model == SoilSpec::Model::hencky_cauchy)
    o.at("type").fail(type,
                      "needs a state-based soil model (the stress is kept when the displacements "
                      "are reset); soil.model \"neo_hookean_compaction\" and \"hencky_cauchy\" "
                      "are total models; allowed soil.model \"hencky\" or \"drucker_prager\"");
  if (!s.has_water)
    o.at("type").fail(type,
                      "needs a \"water\" block (the stage sets hydrostatic pore pressures); "
                      "allowed in saturated scenes only");
  if (!(s.gravity[0] == 0.0 && s.gravity[1] < 0.0))
    o.at("type").fail(type, "needs vertical gravity; gravity is [" + fmt(s.gravity[0]) + ", " +
                                fmt(s.gravity[1]) + "]; allowed gravity [0, gy] with gy < 0");
  if (has_initial)
    o.at("type").fail(type,
                      "conflicts with the key \"initial\" (the geostatic stage sets the pore "
                      "pressure); allowed only one of initial, initial_state");
  GeostaticSpec g;
  g.water_table = o.number("water_table");
  g.K0 = o.optional_number("K0");
  if (g.K0) check_positive(*g.K0, o.at("K0"));
  const Loc sloc = o.at("settling");
  Obj settling(o.get("settling"), sloc,
               {"mass_damping", "velocity_tolerance", "min_time", "max_time"});
  g.settling_damping = settling.positive("mass_damping");
  g.velocity_tolerance = settling.positive_or("velocity_tolerance", g.velocity_tolerance);
  g.min_time = settling.optional_number("min_time");
  if (g.min_time) check_positive(*g.min_time, settling.at("min_time"));
  g.max_time = settling.positive("max_time");
  if (g.min_time && *g.min_time > g.max_time)
    settling.at("min_time")
        .fail(fmt(*g.min_time) +
              " is out of range; allowed min_time <= max_time = " + fmt(g.max_time));
  settling.finish();
  o.finish();
  return g;
}

Scene build_scene(const json& root, const std::string& file) {
  Obj o(root, Loc(file, "", ""),
        {"geometry", "soil", "water", "gravity", "base_acceleration", "initial", "initial_state",
         "boundaries", "tied", "loads", "time", "lme", "solver", "output"});
  Scene s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  const Body body = parse_geometry(o.get("geometry"), o.at("geometry"), file, s.geometry);
  s.soil = parse_soil(o.get("soil"), o.at("soil"));
  if (const json* v = o.find("water"))
    s.water = parse_water(*v, o.at("water"));
  else
    s.has_water = false;
  if (o.find("gravity")) s.gravity = o.point("gravity");
  if (const json* v = o.find("base_acceleration")) {
    Obj b(*v, o.at("base_acceleration"), {"amplitude", "time_function"});
    BaseAccelerationSpec base;
    base.amplitude = b.number("amplitude");
    base.time_function = parse_time_function(b.get("time_function"), b.at("time_function"));
    b.finish();
    s.base_acceleration = base;
  }
  if (const json* v = o.find("initial")) {
    Obj i(*v, o.at("initial"), {"pore_pressure"});
    s.initial_pore_pressure = i.number_or("pore_pressure", 0.0);
    if (!s.has_water && s.initial_pore_pressure != 0.0)
      i.at("pore_pressure")
          .fail(fmt(s.initial_pore_pressure) +
                " is not allowed in a dry scene (no \"water\" block); allowed 0");
    i.finish();
  }
  if (const json* v = o.find("initial_state"))
    s.geostatic = parse_initial_state(*v, o.at("initial_state"), s, o.find("initial") != nullptr);
  if (const json* v = o.find("boundaries"))
    s.boundaries = parse_boundaries(*v, o.at("boundaries"), body, s.has_water);
  if (const json* v = o.find("tied")) s.tied = parse_tied(*v, o.at("tied"), body);
  if (const json* v = o.find("loads")) s.loads = parse_loads(*v, o.at("loads"), body);
  s.time = parse_time(o.get("time"), o.at("time"));
  if (const json* v = o.find("lme")) s.lme = parse_lme(*v, o.at("lme"));
  if (const json* v = o.find("solver")) s.solver = parse_solver(*v, o.at("solver"));
  s.output = parse_output(o.find("output"), o.at("output"), body, s.time.end);
  o.finish();
  check_derived(s);
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides) {
  json root = parse_json(text, path);
  for (const auto& o : overrides) apply_override(root, o, path);
  return build_scene(root, path);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_input_file(path, kMaxSceneBytes, path), path, overrides);
}

}  // namespace otm
