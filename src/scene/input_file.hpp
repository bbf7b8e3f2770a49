// Reading the files a scene names (the scene itself, records): regular files only, of a
// bounded size, so that a device such as /dev/zero, a pipe or a huge file is refused instead
// of being read forever.
#pragma once

#include <cstddef>
#include <string>

namespace otm {

// Scene files are a few kilobytes; records (accelerograms) up to tens of megabytes (a record
// holds up to 8 bytes of samples per byte of file).
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxRecordBytes = std::size_t{64} << 20;

// The contents of `path`. Throws SceneError "<prefix>: cannot open: <why>" if it is missing,
// is not a regular file or cannot be read, and "<prefix>: larger than <max_bytes> bytes; ..."
// if it holds more than `max_bytes`.
std::string read_input_file(const std::string& path, std::size_t max_bytes,
                            const std::string& prefix);

}  // namespace otm
