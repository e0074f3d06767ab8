#pragma once
// A QApplication for drawing figures on a machine with no display.

#include <memory>

class QApplication;

namespace qnav::cli {

/// Creates a QApplication on the offscreen platform (unless QT_QPA_PLATFORM already names one)
/// and destroys it when it goes out of scope.
class HeadlessQt {
  public:
    HeadlessQt();
    ~HeadlessQt();
    HeadlessQt(const HeadlessQt&) = delete;
    HeadlessQt& operator=(const HeadlessQt&) = delete;

  private:
    int argc_ = 1;
    char name_[9] = "qnav-cli";
    char* argv_[2] = {name_, nullptr};
    std::unique_ptr<QApplication> app_;
};

}  // namespace qnav::cli
