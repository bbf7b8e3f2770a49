// Runs the otmsoil binary (OTMSOIL_BINARY, set by tests/CMakeLists.txt) with a command line
// and collects its exit code and its output (stdout and stderr together).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace otm::test {

struct Outcome {
  int exit_code;  // 124 when `timeout` stopped it, -1 when it died of a signal
  std::string output;
};

// Runs a shell script and collects its exit code and its standard output.
inline Outcome run_shell(const std::string& script) {
  FILE* pipe = popen(script.c_str(), "r");
  std::string output;
  char buffer[4096];
  std::size_t read = 0;
  while (pipe && (read = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
    output.append(buffer, read);
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// `arguments` are passed through the shell; the run is stopped after `timeout_seconds`.
inline Outcome run_otmsoil(const std::string& arguments, int timeout_seconds = 300) {
  return run_shell("timeout " + std::to_string(timeout_seconds) + " " +
                   std::string(OTMSOIL_BINARY) + " " + arguments + " 2>&1");
}

inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace otm::test
