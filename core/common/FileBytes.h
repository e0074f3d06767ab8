#pragma once
// Reading an input file without trusting it: only a regular file is read (a device such as
// /dev/zero, a pipe that would wait for a writer, a socket or a folder is refused before a byte is
// read), and at most one byte more than its reader accepts, so that a huge file named as a
// config, an experiment or a maze is refused as too large instead of filling the memory.

#include "core/common/Issues.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace qnav {

/// The first `maxBytes` + 1 bytes of `path` (all of a file that is not larger): a result longer
/// than `maxBytes` means too large, for the reader to say so. An error (no place) saying why
/// when it is not a regular file or cannot be opened or read ("no such file", "permission
/// denied: ...", "is a device or a pipe, not a file").
Result<std::string> readFileBytes(const std::filesystem::path& path, std::size_t maxBytes);

}  // namespace qnav
