#pragma once
// Lists validateMaze's errors and warnings for the document, live; clicking one selects the item
// its place names ("/walls/3" selects wall 3).

#include "core/maze/MazeIssue.h"

#include <QWidget>

class QListWidget;

namespace qnav {

class MazeDocument;

class ValidationPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ValidationPanel(MazeDocument* document, QWidget* parent = nullptr);
    const std::vector<MazeIssue>& issues() const { return issues_; }
    QListWidget* list() const { return list_; }

  signals:
    /// The issues were recomputed.
    void issuesChanged(const std::vector<MazeIssue>& issues);

  private:
    void revalidate();
    MazeDocument* document_;
    QListWidget* list_;
    std::vector<MazeIssue> issues_;
};

}  // namespace qnav
