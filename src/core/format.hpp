// printf-style formatting into a std::string, for messages (at most 511 characters).
#pragma once

#include <cstdio>
#include <string>

namespace otm {

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace otm
