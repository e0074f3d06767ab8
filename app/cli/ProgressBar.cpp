#include "app/cli/ProgressBar.h"

#include "core/common/ProgressEstimate.h"

#include <string>

#include <unistd.h>

namespace qnav::cli {

ProgressBar::ProgressBar(const char* label, Show show)
    : label_(label),
      terminal_(::isatty(STDERR_FILENO) == 1),
      enabled_(terminal_ || show == Show::Always),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::startAt(std::size_t done) {
    doneAtStart_ = done;
    start_ = std::chrono::steady_clock::now();
}

void ProgressBar::update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0)
        return;
    lastDone_ = done;
    lastTotal_ = total;
    const auto now = std::chrono::steady_clock::now();
    const auto interval = terminal_ ? std::chrono::milliseconds(100) : std::chrono::seconds(1);
    if (done < total && drawn_ && now - lastDraw_ < interval)
        return;
    if (done < total || terminal_)  // a log gets the last line from finish(), once
        draw(done, total, now);
}

void ProgressBar::draw(std::size_t done, std::size_t total,
                       std::chrono::steady_clock::time_point now) {
    lastDraw_ = now;
    drawn_ = true;
    constexpr std::size_t width = 30;
    const std::size_t filled = width * done / total;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const auto remaining = remainingSeconds(doneAtStart_, done, total, seconds);
    const std::string eta =
        done >= total ? "done" : "ETA " + (remaining ? durationText(*remaining) : "...");
    // Spaces at the end wipe a longer line drawn before on a terminal.
    std::fprintf(stderr, "%s%s [%s%s] %zu/%zu %3zu%%  %s, %s%s", terminal_ ? "\r" : "", label_,
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                 total, 100 * done / total, durationText(seconds).c_str(), eta.c_str(),
                 terminal_ ? "    " : "\n");
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (!enabled_)
        return;
    if (!terminal_ && lastTotal_ > 0)
        draw(lastDone_, lastTotal_, std::chrono::steady_clock::now());
    if (terminal_ && drawn_)
        std::fputs("\n", stderr);
    drawn_ = false;
}

}  // namespace qnav::cli
