#pragma once
// Reading a description file (a URDF, a contact scene) that a parameter names. Anyone can set
// that parameter: a device or a FIFO there (/dev/zero, a pipe) would be read forever, so only a
// regular file of at most kMaxDescriptionBytes is read.
#include <cstdint>
#include <optional>
#include <string>

namespace lwr::physics {

inline constexpr std::uintmax_t kMaxDescriptionBytes = std::uintmax_t{64} << 20;

/// The text of the file at `path`, or nothing with `why` set ("PATH: not a regular file",
/// "PATH: cannot open NOUN (reason)", ...). `noun` names the file in the messages, e.g.
/// "the scene file".
std::optional<std::string> read_description_file(const std::string& path, const std::string& noun,
                                                  std::string& why);

}  // namespace lwr::physics
