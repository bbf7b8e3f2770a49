// Files that readers never see half-written: written beside their place, then renamed over it.
#pragma once

#include <string>

namespace otm {

// Writes `bytes` to path + ".tmp" and renames it to `path`. Throws std::runtime_error naming
// the file on failure.
void write_atomically(const std::string& path, const std::string& bytes);

// Renames `temporary` over `path` (the last step of an atomic write). Throws as above.
void replace_with(const std::string& temporary, const std::string& path);

}  // namespace otm
