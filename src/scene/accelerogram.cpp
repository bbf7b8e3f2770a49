#include "scene/accelerogram.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "scene/input_file.hpp"
#include "scene/scene.hpp"

namespace otm {

namespace {

// Splits a data line into fields at whitespace and commas (a comma counts as one separator,
// so "0.1, 2.0" and "0.1 2.0" are the same; empty fields between two commas are an error).
bool split_fields(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string current;
  bool after_comma = false;
  auto flush = [&]() {
    if (!current.empty()) fields.push_back(current);
    current.clear();
  };
  for (const char c : line) {
    if (c == ',') {
      if (current.empty() && (after_comma || fields.empty())) return false;
      flush();
      after_comma = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      flush();
    } else {
      if (current.empty()) after_comma = false;
      current += c;
    }
  }
  if (after_comma && current.empty()) return false;  // trailing comma
  flush();
  return true;
}

bool parse_double(const std::string& text, double& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(value);
}

std::string quoted(const std::string& text) {
  return "\"" + excerpt(text) + "\"";
}

}  // namespace

TimeFunction read_record(const std::string& path, const std::string& scene_file,
                         const std::string& key) {
  const std::string where = scene_file + ": " + key + ": " + path;
  std::istringstream in(read_input_file(path, kMaxRecordBytes, where));
  TimeFunction f;
  f.type = TimeFunction::Type::record;
  std::string line;
  std::vector<std::string> fields;
  for (long number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::string at = where + " line " + std::to_string(number) + ": ";
    if (!split_fields(line, fields)) throw SceneError(at + "empty field between separators");
    if (fields.empty()) continue;
    if (fields.size() != 2)
      throw SceneError(at + std::to_string(fields.size()) +
                       " fields; expected two columns, time [s] and value");
    double t = 0.0, v = 0.0;
    if (!parse_double(fields[0], t))
      throw SceneError(at + "time " + quoted(fields[0]) + " is not a finite number");
    if (!parse_double(fields[1], v))
      throw SceneError(at + "value " + quoted(fields[1]) + " is not a finite number");
    if (!f.times.empty() && !(t > f.times.back())) {
      std::ostringstream s;
      s.precision(15);
      s << "time " << t << " does not increase (previous row " << f.times.back()
        << "); allowed strictly increasing times";
      throw SceneError(at + s.str());
    }
    f.times.push_back(t);
    f.values.push_back(v);
  }
  if (f.times.size() < 2)
    throw SceneError(where + ": " + std::to_string(f.times.size()) +
                     " data rows; a record needs at least 2");
  return f;
}

}  // namespace otm
