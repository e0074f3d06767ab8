#include "app/cli/ProgressBar.h"

#include <string>

#include <unistd.h>

namespace qnav::cli {

ProgressBar::ProgressBar(const char* label)
    : label_(label),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0)
        return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && drawn_ && now - lastDraw_ < std::chrono::milliseconds(100))
        return;
    lastDraw_ = now;
    drawn_ = true;
    constexpr int width = 30;
    const int filled = static_cast<int>(width * done / total);
    const double seconds = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu  %.1f s", label_,
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total,
                 seconds);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (enabled_ && drawn_)
        std::fputs("\n", stderr);
    drawn_ = false;
}

}  // namespace qnav::cli
