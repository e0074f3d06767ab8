#include "widgets/editor/MazeEditor.h"

#include "core/common/Issues.h"
#include "core/config/BundledMazes.h"
#include "widgets/editor/EditorTools.h"
#include "widgets/editor/ImportDialog.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeItemRef.h"
#include "widgets/editor/PropertyPanel.h"
#include "widgets/editor/TemplateDialog.h"
#include "widgets/editor/ValidationPanel.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"

#include <algorithm>

#include <QActionGroup>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QRegularExpression>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoView>

namespace qnav {

MazeEditor::MazeEditor(const Hooks& hooks)
    : QObject(hooks.window),
      hooks_(hooks),
      document_(new MazeDocument(this)),
      tools_(new EditorTools(hooks.view, document_, this)) {
    setObjectName("mazeEditor");
    SimulationController* controller = hooks_.controller;
    document_->resetTo(controller->maze(), controller->mazePath());
    buildDocks();
    buildActions();
    connect(document_, &MazeDocument::changed, this, [this] {
        if (editing_)
            hooks_.scene->setMaze(document_->maze());
        updateTitle();  // the name follows an import, a template, a rename, an undo
    });
    connect(document_, &MazeDocument::dirtyChanged, this, &MazeEditor::updateTitle);
    connect(document_, &MazeDocument::pathChanged, this, &MazeEditor::updateTitle);
    connect(validation_, &ValidationPanel::issuesChanged, this, &MazeEditor::updateRunBlocker);
    // The narrow-passage warning depends on the protection distance the run will use.
    auto followProtection = [this, controller] {
        const SimulationParams& params = controller->params();
        validation_->setProtectMm(params.protection ? params.protectMm : 0.0);
    };
    connect(controller, &SimulationController::paramsChanged, this, followProtection);
    followProtection();
    // A maze opened elsewhere (File > Open, recent files, drops) becomes the document.
    connect(controller, &SimulationController::mazeChanged, this, [this, controller] {
        if (!(document_->maze() == controller->maze()))
            document_->resetTo(controller->maze(), controller->mazePath());
        updateTitle();
    });
    // Run while editing: apply the edited maze and run on it.
    connect(controller, &SimulationController::runningChanged, this, [this](bool running) {
        if (running && editing_)
            editAction_->setChecked(false);
    });
    hooks_.window->installEventFilter(this);  // to ask before closing over unsaved changes
    // Opening a maze (any way the user can) over unsaved edits asks first.
    hooks_.files->setReplaceMazeGuard([this] { return confirmDiscardOrSave(); });
    updateRunBlocker();
}

void MazeEditor::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* content,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, hooks_.window);
        d->setObjectName(name);
        d->setWidget(content);
        hooks_.window->addDockWidget(area, d);
        d->hide();
        docks_.push_back(d);
        return d;
    };
    auto* properties = new PropertyPanel(document_);
    validation_ = new ValidationPanel(document_);
    auto* undoView = new QUndoView(document_->undoStack());
    undoView->setObjectName("undoHistoryView");
    undoView->setEmptyLabel(tr("<opened maze>"));
    QDockWidget* propertiesDock =
        dock(tr("Maze item"), "mazeItemDock", properties, Qt::LeftDockWidgetArea);
    QDockWidget* validationDock =
        dock(tr("Maze problems"), "mazeProblemsDock", validation_, Qt::LeftDockWidgetArea);
    QDockWidget* historyDock =
        dock(tr("Undo history"), "undoHistoryDock", undoView, Qt::LeftDockWidgetArea);
    hooks_.window->splitDockWidget(propertiesDock, validationDock, Qt::Vertical);
    hooks_.window->splitDockWidget(validationDock, historyDock, Qt::Vertical);
}

void MazeEditor::buildActions() {
    editAction_ = new QAction(tr("Edit maze"), this);
    editAction_->setObjectName("editMazeAction");
    editAction_->setCheckable(true);
    editAction_->setShortcut(QKeySequence(tr("Ctrl+Shift+E")));
    editAction_->setToolTip(
        tr("Edit the maze: draw walls, boxes, cones, the start and the exit "
           "(Ctrl+Shift+E)"));
    connect(editAction_, &QAction::toggled, this, &MazeEditor::setEditMode);
    if (hooks_.simulationToolBar) {
        hooks_.simulationToolBar->addSeparator();
        hooks_.simulationToolBar->addAction(editAction_);
    }
    hooks_.window->addAction(editAction_);

    // The maze file actions go at the top of the File menu.
    QMenu* fileMenu = hooks_.fileMenu;
    QAction* first = fileMenu->actions().isEmpty() ? nullptr : fileMenu->actions().front();
    auto add = [this, fileMenu, first](const QString& text, const QKeySequence& keys, auto slot) {
        auto* action = new QAction(text, this);
        action->setShortcut(keys);
        connect(action, &QAction::triggered, this, slot);
        fileMenu->insertAction(first, action);
        return action;
    };
    add(tr("&New maze"), QKeySequence::New, &MazeEditor::newMaze);
    add(tr("New from &template\u2026"), QKeySequence(), &MazeEditor::newFromTemplate);
    add(tr("&Import maze\u2026"), QKeySequence(tr("Ctrl+I")), &MazeEditor::chooseAndImportMaze);
    if (first)
        fileMenu->insertSeparator(first);
    // Ctrl+S too while editing (the window gives it to the maze then; see MainWindow).
    saveMazeAction_ = add(tr("Save &maze"), QKeySequence(tr("Ctrl+Alt+S")), &MazeEditor::saveMaze);
    add(tr("Save maze &as\u2026"), QKeySequence(), &MazeEditor::chooseAndSaveMazeAs);
    if (first)
        fileMenu->insertSeparator(first);

    toolBar_ = new QToolBar(tr("Maze editor"), hooks_.window);
    toolBar_->setObjectName("mazeEditorToolBar");
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    hooks_.window->addToolBarBreak();
    hooks_.window->addToolBar(toolBar_);
    auto* group = new QActionGroup(this);
    const std::pair<QString, EditorTools::Tool> toolList[] = {
        {tr("Select"), EditorTools::Tool::Select}, {tr("Wall"), EditorTools::Tool::Wall},
        {tr("Box"), EditorTools::Tool::Box},       {tr("Cone"), EditorTools::Tool::Cone},
        {tr("Start"), EditorTools::Tool::Start},   {tr("Exit"), EditorTools::Tool::Exit}};
    for (const auto& [name, tool] : toolList) {
        QAction* action = toolBar_->addAction(name);
        action->setCheckable(true);
        action->setChecked(tool == tools_->tool());
        action->setObjectName("tool" + name);
        group->addAction(action);
        connect(action, &QAction::triggered, this, [this, t = tool] { tools_->setTool(t); });
        // The buttons follow the tool however it was chosen (a shortcut, a test, a template).
        connect(tools_, &EditorTools::toolChanged, action,
                [action, t = tool](EditorTools::Tool now) { action->setChecked(now == t); });
    }
    toolBar_->addSeparator();
    QUndoStack* stack = document_->undoStack();
    QAction* undo = stack->createUndoAction(this, tr("Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = stack->createRedoAction(this, tr("Redo"));
    // Ctrl+Y as well as the platform's redo key (Ctrl+Shift+Z here): both are what people try.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(tr("Ctrl+Y"))))
        redoKeys.append(QKeySequence(tr("Ctrl+Y")));
    redo->setShortcuts(redoKeys);
    toolBar_->addAction(undo);
    toolBar_->addAction(redo);
    toolBar_->addSeparator();
    QAction* snap = toolBar_->addAction(tr("Snap to grid"));
    snap->setCheckable(true);
    snap->setChecked(tools_->snapToGrid());
    connect(snap, &QAction::toggled, this, [this](bool on) { tools_->setSnapToGrid(on); });
    auto* grid = new QDoubleSpinBox;
    grid->setObjectName("gridStepMm");
    grid->setRange(1, 1000);
    grid->setDecimals(0);
    grid->setSuffix(tr(" mm grid"));
    grid->setValue(tools_->gridStepM() * 1000);
    connect(grid, &QDoubleSpinBox::valueChanged, this,
            [this](double mm) { tools_->setGridStepM(mm / 1000); });
    toolBar_->addWidget(grid);
    auto* cone = new QDoubleSpinBox;
    cone->setObjectName("coneRadiusMm");
    cone->setRange(10, 1000);
    cone->setDecimals(0);
    cone->setPrefix(tr("cone r "));
    cone->setSuffix(tr(" mm"));
    cone->setValue(tools_->coneRadiusM() * 1000);
    connect(cone, &QDoubleSpinBox::valueChanged, this,
            [this](double mm) { tools_->setConeRadiusM(mm / 1000); });
    toolBar_->addWidget(cone);
    toolBar_->addSeparator();
    // The maze's name: the window's title, the figures' subtitles, the file's "name". A rename is
    // an edit like any other (undoable); an import names the maze after its file.
    nameEdit_ = new QLineEdit;
    nameEdit_->setObjectName("mazeName");
    nameEdit_->setPlaceholderText(tr("maze name"));
    nameEdit_->setToolTip(tr("The maze's name, shown in the title and on exported figures"));
    nameEdit_->setMaximumWidth(220);
    connect(nameEdit_, &QLineEdit::editingFinished, this, [this] {
        const std::string name = nameEdit_->text().trimmed().toStdString();
        if (name == document_->maze().name)
            return;
        Maze renamed = document_->maze();
        renamed.name = name;
        document_->undoStack()->push(
            new ReplaceMazeCommand(document_, renamed, tr("rename the maze")));
    });
    toolBar_->addWidget(nameEdit_);
    toolBar_->hide();

    cursorLabel_ = new QLabel;
    cursorLabel_->setMinimumWidth(170);
    cursorLabel_->hide();
    hooks_.window->statusBar()->addPermanentWidget(cursorLabel_);
    connect(tools_, &EditorTools::cursorTextChanged, cursorLabel_, &QLabel::setText);
}

void MazeEditor::setEditMode(bool on) {
    if (on == editing_)
        return;
    editing_ = on;
    if (editAction_->isChecked() != on)
        editAction_->setChecked(on);
    SimulationController* controller = hooks_.controller;
    MazeScene* scene = hooks_.scene;
    if (on) {
        controller->pause();
        trailWasVisible_ = scene->trail()->isVisible();
        scene->robot()->hide();
        scene->trail()->hide();
        scene->setMaze(document_->maze());
        hooks_.window->statusBar()->showMessage(
            tr("Edit mode: draw with the tools; Run or Edit maze again applies the maze"), 5000);
    } else {
        scene->robot()->show();
        scene->trail()->setVisible(trailWasVisible_);
        applyToSimulation();
        scene->setMaze(controller->maze());
    }
    tools_->setActive(on);
    toolBar_->setVisible(on);
    cursorLabel_->setVisible(on);
    hideRunDocks(on);
    for (QDockWidget* d : docks_)
        d->setVisible(on);
    if (on && !docksSized_) {
        // The first time: room for the problem messages, which are the longest text.
        docksSized_ = true;
        hooks_.window->resizeDocks({docks_.front()}, {400}, Qt::Horizontal);
        hooks_.window->resizeDocks(QList<QDockWidget*>(docks_.begin(), docks_.end()),
                                   {190, 380, 260}, Qt::Vertical);
    }
    updateTitle();
}

void MazeEditor::hideRunDocks(bool hide) {
    if (!hide) {
        for (const QPointer<QDockWidget>& d : hiddenRunDocks_)
            if (d)
                d->show();
        hiddenRunDocks_.clear();
        return;
    }
    for (QDockWidget* d : hooks_.runDocks)
        if (d->isVisible()) {
            hiddenRunDocks_.emplace_back(d);
            d->hide();
        }
}

void MazeEditor::applyToSimulation() {
    SimulationController* controller = hooks_.controller;
    if (document_->maze() == controller->maze())
        return;
    const auto errors =
        std::count_if(validation_->issues().begin(), validation_->issues().end(),
                      [](const Issue& i) { return i.severity == Issue::Severity::Error; });
    if (errors > 0) {
        hooks_.window->statusBar()->showMessage(
            tr("The edited maze has errors; the simulation keeps the previous maze"), 8000);
        return;
    }
    try {
        controller->replaceMazeKeepingLearning(document_->maze(), document_->path());
    } catch (const std::exception&) {
        // E.g. a pending change of the state encoding: the old Q-table no longer fits.
        try {
            controller->setMaze(document_->maze(), document_->path());
            hooks_.window->statusBar()->showMessage(
                tr("Episode restarts on the edited maze; the Q-table was cleared (its encoding "
                   "changed)"),
                8000);
        } catch (const std::exception& e) {
            showFailure(hooks_.window, tr("Cannot use the maze"), QString::fromUtf8(e.what()));
        }
    }
}

void MazeEditor::updateRunBlocker() {
    std::vector<const Issue*> errors;
    for (const auto& issue : validation_->issues())
        if (issue.severity == Issue::Severity::Error)
            errors.push_back(&issue);
    if (errors.empty()) {
        hooks_.controller->setRunBlocker(QString());
        return;
    }
    const Issue& first = *errors.front();
    hooks_.controller->setRunBlocker(
        tr("the maze has %n error(s): %1", nullptr, static_cast<int>(errors.size()))
            .arg((first.place.empty() ? QString()
                                      : describePlace(first.place) + QStringLiteral(": ")) +
                 problemText(first)));
}

void MazeEditor::updateTitle() {
    const QString name = QString::fromStdString(document_->maze().name);
    if (nameEdit_ && !nameEdit_->hasFocus())
        nameEdit_->setText(name);
    const QString shown = !name.isEmpty()                ? name
                          : !document_->path().isEmpty() ? QFileInfo(document_->path()).fileName()
                                                         : tr("untitled maze");
    hooks_.window->setWindowTitle(
        tr("QNav \u2014 %1%2[*]").arg(shown, editing_ ? tr(" (editing)") : QString()));
    hooks_.window->setWindowModified(document_->isDirty());
}

bool MazeEditor::confirmDiscardOrSave() {
    if (!document_->isDirty())
        return true;
    const QMessageBox::StandardButton answer =
        unsavedChangesPrompt_
            ? unsavedChangesPrompt_()
            : QMessageBox::question(hooks_.window, tr("Unsaved maze"),
                                    tr("The maze has unsaved changes. Save them first?"),
                                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                    QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        saveMaze();
        return !document_->isDirty();  // a failed or cancelled save keeps the edits
    }
    return answer == QMessageBox::Discard;  // Cancel, or the box closed: keep everything
}

void MazeEditor::setUnsavedChangesPrompt(UnsavedChangesPrompt prompt) {
    unsavedChangesPrompt_ = std::move(prompt);
}

void MazeEditor::newMaze() {
    if (!confirmDiscardOrSave())
        return;
    Maze blank;
    blank.name = tr("New maze").toStdString();
    blank.exit = {{1.0, -0.5}, {1.5, 0.5}};
    document_->resetTo(blank, QString());
    setEditMode(true);
}

void MazeEditor::newFromTemplate() {
    TemplateDialog dialog(hooks_.window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    try {
        const Maze maze = dialog.maze();
        document_->undoStack()->push(new ReplaceMazeCommand(
            document_, maze, tr("new from template: %1").arg(dialog.templateName())));
        document_->setPath(QString());  // so that Save asks for a new file
        setEditMode(true);
        hooks_.view->fitToMaze();
    } catch (const std::exception& e) {
        showFailure(hooks_.window, tr("Cannot make the maze"), QString::fromUtf8(e.what()));
    }
}

bool MazeEditor::importMaze(const QString& path, const MazeImportOptions& options, QString* error) {
    const Result<Maze> result = importMazeFile(path.toStdString(), options);
    if (!result.ok()) {
        if (error)
            *error =
                QString::fromStdString(formatIssues(path.toStdString(), result.issues)).trimmed();
        return false;
    }
    document_->undoStack()->push(new ReplaceMazeCommand(
        document_, *result.value, tr("import %1").arg(QFileInfo(path).fileName())));
    document_->setPath(QString());  // not the source file: Save asks for a QNav maze file
    setEditMode(true);
    hooks_.view->fitToMaze();
    const auto warnings =
        std::count_if(result.issues.begin(), result.issues.end(),
                      [](const auto& i) { return i.severity == Issue::Severity::Warning; });
    hooks_.window->statusBar()->showMessage(
        tr("Imported %1 (%n warning(s); Save maze as\u2026 writes it as a QNav maze)", nullptr,
           static_cast<int>(warnings))
            .arg(QFileInfo(path).fileName()),
        10000);
    return true;
}

void MazeEditor::chooseAndImportMaze() {
    const QString path = QFileDialog::getOpenFileName(
        hooks_.window, tr("Import maze"), QString(),
        tr("Mazes of other formats (*.txt *.maz *.map *.json);;Micromouse text mazes (*.txt);;"
           "Binary micromouse mazes (*.maz);;ARIA maps (*.map);;QNav mazes (*.json);;"
           "All files (*)"));
    if (!path.isEmpty())
        askAndImportMaze(path);
}

void MazeEditor::askAndImportMaze(const QString& path) {
    std::optional<MazeImportOptions> options;
    if (importOptionsPrompt_) {
        options = importOptionsPrompt_(path);
    } else {
        ImportDialog dialog(path, hooks_.window);
        if (dialog.exec() == QDialog::Accepted)
            options = dialog.options();
    }
    if (!options)
        return;
    QString error;
    if (!importMaze(path, *options, &error))
        showFailure(hooks_.window, tr("Cannot import the maze"), error);
}

void MazeEditor::setImportOptionsPrompt(ImportOptionsPrompt prompt) {
    importOptionsPrompt_ = std::move(prompt);
}

bool MazeEditor::saveMazeAs(const QString& path, QString* error) {
    if (isBundledMazeFile(path.toStdString())) {
        if (error)
            *error = tr("%1 is one of the mazes that come with QNav, a template: save your maze "
                        "under another name or folder.")
                         .arg(path);
        return false;
    }
    QString message;
    if (!document_->save(path, &message)) {
        if (error)
            *error = message;
        return false;
    }
    hooks_.window->statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    updateTitle();
    return true;
}

void MazeEditor::saveMaze() {
    if (document_->path().isEmpty() || isBundledMazeFile(document_->path().toStdString())) {
        chooseAndSaveMazeAs();
        return;
    }
    QString error;
    if (!saveMazeAs(document_->path(), &error))
        showFailure(hooks_.window, tr("Cannot save the maze"), error);
}

QString MazeEditor::proposedSavePath() const {
    const QString current = document_->path();
    if (!current.isEmpty() && !isBundledMazeFile(current.toStdString()))
        return current;
    // A new maze, or a bundled template: a file of the maze's name in the user's documents.
    QString name = QString::fromStdString(document_->maze().name).trimmed();
    name.replace(QRegularExpression(QStringLiteral("[^\\w\\- ]+")), QStringLiteral(" "));
    name = name.simplified();
    if (name.isEmpty())
        name = current.isEmpty() ? tr("maze") : QFileInfo(current).completeBaseName();
    return QDir(SessionFiles::saveFolder()).filePath(name + ".json");
}

void MazeEditor::chooseAndSaveMazeAs() {
    const QString path = QFileDialog::getSaveFileName(hooks_.window, tr("Save maze"),
                                                      proposedSavePath(), tr("QNav maze (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveMazeAs(path, &error))
        showFailure(hooks_.window, tr("Cannot save the maze"), error);
}

bool MazeEditor::eventFilter(QObject* watched, QEvent* event) {
    if (watched != hooks_.window || event->type() != QEvent::Close)
        return false;
    if (!confirmDiscardOrSave()) {
        event->ignore();
        return true;
    }
    // The window saves its dock layout next: the run-mode docks as the user left them.
    hideRunDocks(false);
    return false;
}

}  // namespace qnav
