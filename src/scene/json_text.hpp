// Internal to the scene reader: the scene's JSON text (comments allowed) and the --set
// overrides, with the checks nlohmann::json leaves to its user (nesting depth, duplicate keys,
// numbers beyond the double range) run before the text becomes values.
#pragma once

#include <string>

#include "scene/reader_support.hpp"

namespace otm::scene_reader {

// The scene's value; throws SceneError "<file>: malformed JSON at line L, column C: ..." or
// "<file>: <key path>: ..." for a failed check.
json parse_json(const std::string& text, const std::string& file);

// Applies one --set "a.b.c=value" to `root`: `value` is parsed as JSON, else taken as a string;
// missing objects on the path are created, and an array index may append one entry.
void apply_override(json& root, const std::string& text, const std::string& file);

}  // namespace otm::scene_reader
