// Reader of a recorded time history (an accelerogram, or any sampled f(t)) for the time
// function type "record": a text file of two columns, time [s] and value, separated by
// whitespace and/or one comma; '#' starts a comment (whole line or trailing); blank lines are
// skipped. At least two rows, strictly increasing times.
#pragma once

#include <string>

#include "scene/time_function.hpp"

namespace otm {

// Reads `path` into a TimeFunction of type record. Throws SceneError
// "<scene_file>: <key>: <path> line <n>: <problem>" (or without the line for a missing file).
TimeFunction read_record(const std::string& path, const std::string& scene_file,
                         const std::string& key);

}  // namespace otm
