#pragma once
#include <chrono>
#include <cstddef>
#include <cstdio>

namespace qnav::cli {

/// A progress line on stderr with the elapsed time and an ETA: "sweep [####....] 40/120 33%
/// 12 s, ETA 24 s". On a terminal it is one line redrawn at most ten times a second; elsewhere
/// (logs, CI) nothing unless asked for (`--progress`), and then a line at most every second and
/// the last one, so that a log stays readable. Never on stdout, whose contents stay the same.
class ProgressBar {
  public:
    enum class Show { OnTerminal, Always };
    explicit ProgressBar(const char* label, Show show = Show::OnTerminal);
    /// `done` units were finished before this job started (a resumed sweep's): the ETA counts
    /// only the rate of this job.
    void startAt(std::size_t done);
    void update(std::size_t done, std::size_t total);
    void finish();

  private:
    void draw(std::size_t done, std::size_t total, std::chrono::steady_clock::time_point now);

    const char* label_;
    bool terminal_;
    bool enabled_;
    bool drawn_ = false;
    std::size_t doneAtStart_ = 0;
    std::size_t lastDone_ = 0;
    std::size_t lastTotal_ = 0;
    std::chrono::steady_clock::time_point lastDraw_{};
    std::chrono::steady_clock::time_point start_;
};

}  // namespace qnav::cli
