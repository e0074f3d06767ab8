#include "widgets/shell/ExperimentsMenu.h"

#include "core/config/ParamRegistry.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ParameterSweepDialog.h"

#include <QAction>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

namespace qnav {

ExperimentsMenu::ExperimentsMenu(const Hooks& hooks) : QObject(hooks.window), hooks_(hooks) {
    auto* menu = new QMenu(tr("E&xperiments"), hooks_.window);
    menu->setObjectName("experimentsMenu");
    QAction* sweep = menu->addAction(tr("&Parameter sweep\u2026"));
    sweep->setObjectName("parameterSweep");
    sweep->setStatusTip(tr("A grid of parameter values times seeds, as qnav-cli sweep"));
    connect(sweep, &QAction::triggered, this, [this] { openSweepDialog(); });
    hooks_.window->menuBar()->insertMenu(hooks_.menuBefore, menu);
}

ParameterSweepDialog* ExperimentsMenu::openSweepDialog() {
    if (!dialog_) {
        const QString mazeFile = QFileInfo(hooks_.controller->mazePath()).fileName();
        dialog_ = new ParameterSweepDialog(hooks_.controller->maze(), mazeFile,
                                           hooks_.controller->params(), hooks_.window);
        dialog_->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog_, &ParameterSweepDialog::cellChosen, this,
                [this](const SimulationParams& params) {
                    if (hooks_.files->confirmDiscardRun())
                        watch(params);
                });
    }
    dialog_->show();
    dialog_->raise();
    return dialog_;
}

void ExperimentsMenu::watch(const SimulationParams& params) {
    hooks_.controller->setParams(params);
    hooks_.controller->resetLearning();  // the cell's run from its first step, as in the sweep
    hooks_.parameters->showParams(params);
    QString values;
    if (dialog_)
        for (const auto& axis : dialog_->spec().grid.axes())
            values +=
                QString::fromStdString(axis.key + "=" + findParameter(axis.key)->get(params)) + " ";
    hooks_.window->statusBar()->showMessage(
        tr("Sweep cell loaded: %1seed %2. Press Run (Space) to watch it.")
            .arg(values)
            .arg(params.seed),
        10000);
}

}  // namespace qnav
