#pragma once
// Lists validateMaze's errors and warnings for the document, live; clicking one selects the items
// it names ("/walls/3" selects wall 3; a narrow passage selects both of its obstacles).

#include "core/common/Issues.h"
#include "core/maze/MazeValidator.h"

#include <QWidget>

class QListWidget;

namespace qnav {

class MazeDocument;

/// A problem in the user's language, its items named as the editor names them ("wall 3", not
/// "/walls/2") and its numbers in the user's format.
QString problemText(const Issue& issue);

class ValidationPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ValidationPanel(MazeDocument* document, QWidget* parent = nullptr);
    const Issues& issues() const { return issues_; }
    QListWidget* list() const { return list_; }
    /// The protection distance the maze will run with (0: protection off), for the
    /// narrow-passage warning.
    void setProtectMm(double protectMm);

  signals:
    /// The issues were recomputed.
    void issuesChanged(const Issues& issues);

  private:
    void revalidate();
    MazeDocument* document_;
    QListWidget* list_;
    Issues issues_;
    double protectMm_ = kPaperProtectMm;
};

}  // namespace qnav
