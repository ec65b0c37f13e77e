#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hypark {

/// No hypark input comes near this; a device like /dev/zero would otherwise
/// be read until memory runs out.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// Reads a whole user-supplied file. `what` names the kind of file for the
/// message ("TPCAP file", "problem file", "log"): a missing, unreadable or
/// directory path throws InputError "cannot read WHAT PATH: <reason>", one
/// longer than kMaxInputFileBytes (256 MiB) "cannot read WHAT PATH: larger than 256 MiB".
/// POSIX calls rather than std::ifstream so the reason is the real errno
/// (an ifstream "opens" a directory and then reads nothing).
std::string readInputFile(const std::string& path, std::string_view what);

}  // namespace hypark
