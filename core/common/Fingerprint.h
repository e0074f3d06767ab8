#pragma once
// A stable 64-bit fingerprint of bytes (FNV-1a), written as 16 hex digits: the same on every
// machine and library (std::hash is not), so it can name a sweep's inputs and check a journal
// line. Not a cryptographic hash: it finds damage, not tampering.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace qnav {

/// 16 lowercase hex digits of the 64-bit FNV-1a hash of `bytes`.
inline std::string fingerprintHex(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 0x100000001b3ULL;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

}  // namespace qnav
