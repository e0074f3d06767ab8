#pragma once
// What every fuzz target checks beyond "no crash, no sanitizer report": the reader's contract
// (a value, or at least one located error with a message) and, for what it accepts, that writing
// it back and reading that again gives the same value (a file QNav saves, QNav can open).

#include "core/common/Issues.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace qnav::fuzz {

/// Aborts with `what` when `condition` fails, so that libFuzzer keeps the input as a crash.
inline void require(bool condition, const char* what) {
    if (!condition) {
        std::fprintf(stderr, "fuzz check failed: %s\n", what);
        std::abort();
    }
}

/// The input bytes as text, as a file's contents are read.
inline std::string_view textOf(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// A failed read says why: at least one error, each with a message.
template <typename T>
void requireReaderContract(const Result<T>& result) {
    require(result.ok() != hasErrors(result.issues), "a value exactly when there is no error");
    for (const Issue& issue : result.issues)
        require(!issue.message.empty(), "every issue has a message");
}

}  // namespace qnav::fuzz
