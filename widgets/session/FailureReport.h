#pragma once
// The one way a GUI operation says it failed: a warning dialog titled with what could not be
// done ("Cannot save the maze") whose text is the located message the core wrote (FILE: PLACE:
// what, one issue a line), the state before the operation left as it was. Operations that a
// program or a test drives (the start-up maze, a scenario, an autosave) take OnFailure::Quiet
// and read the message from their `error` argument instead; passing `error` alone never
// silences the dialog.

#include <QString>

class QWidget;

namespace qnav {

/// Whether a failing operation shows the dialog.
enum class OnFailure { ShowDialog, Quiet };

/// Shows the failure dialog (modal to `parent`).
void showFailure(QWidget* parent, const QString& title, const QString& locatedMessage);

/// For `return reportFailure(...)`: the message into `*error` when given, the dialog unless
/// `onFailure` is Quiet; returns false.
bool reportFailure(QWidget* parent, const QString& title, const QString& locatedMessage,
                   QString* error, OnFailure onFailure);

}  // namespace qnav
