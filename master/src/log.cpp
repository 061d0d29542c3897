#include "master/log.hpp"

#include <cstdio>

namespace lwr::master {

bool parse_log_level(const std::string& text, LogLevel& level) {
  if (text == "error") level = LogLevel::error;
  else if (text == "warning") level = LogLevel::warning;
  else if (text == "info") level = LogLevel::info;
  else if (text == "debug") level = LogLevel::debug;
  else return false;
  return true;
}

void log_line(const std::string& line) {
  const std::string text = line + "\n";
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

}  // namespace lwr::master
