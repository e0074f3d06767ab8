#pragma once
#include <chrono>
#include <cstddef>
#include <cstdio>

namespace qnav::cli {

/// A one-line progress bar on stderr, drawn only when stderr is a terminal (so logs and CI
/// output stay clean), redrawn at most ten times a second.
class ProgressBar {
  public:
    explicit ProgressBar(const char* label);
    void update(std::size_t done, std::size_t total);
    void finish();

  private:
    const char* label_;
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point lastDraw_{};
    std::chrono::steady_clock::time_point start_;
};

}  // namespace qnav::cli
