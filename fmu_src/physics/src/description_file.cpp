#include "lwr/physics/description_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lwr::physics {

std::optional<std::string> read_description_file(const std::string& path, const std::string& noun,
                                                  std::string& why) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    why = path + ": not a regular file";
    return std::nullopt;
  }
  if (std::filesystem::is_regular_file(status) &&
      std::filesystem::file_size(path, error) > kMaxDescriptionBytes) {
    why = path + ": larger than 64 MiB, not " + noun;
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = path + ": cannot open " + noun + " (" + std::strerror(errno) + ")";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    why = path + ": cannot read " + noun;
    return std::nullopt;
  }
  return text.str();
}

}  // namespace lwr::physics
