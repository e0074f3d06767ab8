#include "core/common/FileBytes.h"

#include <algorithm>
#include <fstream>

namespace qnav {

std::optional<std::string> readFileBytes(const std::filesystem::path& path, std::size_t maxBytes) {
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored))
        return std::nullopt;  // a directory opens as a stream that reads nothing
    std::ifstream stream(path, std::ios::binary);
    if (!stream)
        return std::nullopt;
    std::string bytes;
    // Read in pieces: the whole limit is not allocated for a small file.
    constexpr std::size_t kPieceBytes = 1 << 16;
    while (bytes.size() <= maxBytes) {
        const std::size_t old = bytes.size();
        bytes.resize(old + std::min(kPieceBytes, maxBytes + 1 - old));
        stream.read(bytes.data() + old, static_cast<std::streamsize>(bytes.size() - old));
        bytes.resize(old + static_cast<std::size_t>(stream.gcount()));
        if (!stream)
            break;
    }
    if (stream.bad())
        return std::nullopt;
    return bytes;
}

}  // namespace qnav
