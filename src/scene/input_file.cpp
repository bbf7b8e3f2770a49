#include "scene/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "scene/scene.hpp"

namespace otm {

std::string read_input_file(const std::string& path, std::size_t max_bytes,
                            const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (ec || !fs::exists(status))
    throw SceneError(prefix +
                     ": cannot open: " + (ec ? ec.message() : std::string(std::strerror(ENOENT))));
  if (fs::is_directory(status)) throw SceneError(prefix + ": cannot open: is a directory");
  if (!fs::is_regular_file(status))
    throw SceneError(prefix +
                     ": cannot open: not a regular file (a device, a pipe or a socket); allowed "
                     "a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(prefix + ": cannot open: " + std::strerror(errno));
  // In chunks, stopping past max_bytes: a file that grows while it is read is still bounded.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= max_bytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw SceneError(prefix + ": cannot read: " + std::strerror(errno));
  if (text.size() > max_bytes)
    throw SceneError(prefix + ": larger than " + std::to_string(max_bytes) +
                     " bytes; allowed a file of at most " + std::to_string(max_bytes) + " bytes");
  return text;
}

}  // namespace otm
