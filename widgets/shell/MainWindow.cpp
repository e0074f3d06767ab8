#include "widgets/shell/MainWindow.h"

#include "core/learning/ValueRows.h"

#include "core/maze/MazeImporters.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/panels/ParametersPanel.h"
#include "widgets/panels/RewardTablesPanel.h"
#include "widgets/panels/ScenarioPanel.h"
#include "widgets/panels/TableViews.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/HistoryBudget.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ClassroomMenus.h"
#include "widgets/shell/ExperimentsMenu.h"
#include "widgets/shell/FigureExportMenu.h"
#include "widgets/shell/PresentationMode.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace qnav {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("QNav \u2014 Q-learning robot navigation"));
    setWindowIcon(QIcon(":/qnav/qnav.svg"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);
    controller_ = new SimulationController(this);
    files_ = new SessionFiles(controller_, this);
    buildCentral();
    buildDocks();

    // The status bar: the run's state, then what the last action said, then the numbers. All
    // permanent widgets, so that a message never hides the numbers, nor they the message.
    runIndicator_ = new QLabel;
    runIndicator_->setObjectName("runIndicator");
    statusBar()->addPermanentWidget(runIndicator_);
    messageLabel_ = new QLabel;
    messageLabel_->setObjectName("statusMessage");
    messageLabel_->setStyleSheet(
        "QLabel { background: #fff2c0; color: #202020; padding: 1px 6px; border-radius: 3px; }");
    statusBar()->addPermanentWidget(messageLabel_);
    statusLabel_ = new QLabel;
    statusLabel_->setObjectName("statusText");
    statusBar()->addPermanentWidget(statusLabel_, 1);
    RunTimeline::Parts timelineParts;
    timelineParts.controller = controller_;
    timelineParts.slider = timelineSlider_;
    timelineParts.liveButton = liveButton_;
    timelineParts.label = timelineLabel_;
    timeline_ = new RunTimeline(timelineParts, this);
    RunPresenter::Parts parts;
    parts.controller = controller_;
    parts.timeline = timeline_;
    parts.scene = scene_;
    parts.actionValueModel = actionValueModel_;
    parts.decisionText = decisionText_;
    parts.charts = chartsPanel_->charts();
    parts.status = statusLabel_;
    parts.runIndicator = runIndicator_;
    parts.message = messageLabel_;
    parts.visibleFigures = [this] { return chartsPanel_->visibleFigures(); };
    presenter_ = new RunPresenter(parts, this);
    connect(chartsPanel_, &QTabWidget::currentChanged, presenter_, &RunPresenter::refreshChartsNow);
    connect(presenter_, &RunPresenter::chartsRefreshed, scenarioPanel_,
            &ScenarioPanel::refreshIfShown);
    connect(chartsPanel_, &ChartsPanel::chosenStatesChanged, presenter_,
            &RunPresenter::refreshChartsNow);
    connect(chartsPanel_, &ChartsPanel::stepRangeChosen, presenter_, &RunPresenter::showStepRange);
    connect(chartsPanel_, &ChartsPanel::wholeRunRequested, presenter_, &RunPresenter::showWholeRun);
    connect(presenter_, &RunPresenter::stepWindowChanged, chartsPanel_, &ChartsPanel::showZoom);
    presentation_ = new PresentationMode(this, scene_, chartsPanel_->charts(), presenter_);

    buildActions();
    connect(files_, &SessionFiles::statusMessage, presenter_, &RunPresenter::showMessage);
    // One place for what an action says: a part that calls statusBar()->showMessage (the editor,
    // the menus) is shown in the message label too, which the numbers never squeeze out.
    connect(statusBar(), &QStatusBar::messageChanged, this, [this](const QString& text) {
        if (text.isEmpty())
            return;
        presenter_->showMessage(text);
        statusBar()->clearMessage();
    });
    connect(controller_, &SimulationController::mazeChanged, this, [this] {
        const QString name = QString::fromStdString(controller_->maze().name);
        setWindowTitle(
            tr("QNav \u2014 %1")
                .arg(name.isEmpty() ? QFileInfo(controller_->mazePath()).fileName() : name));
        view_->fitToMaze();
        scenarioPanel_->clearScenario();  // a scenario loads its maze first, then says so
    });
    restoreSettings();

    editor_ = new MazeEditor({.window = this,
                              .controller = controller_,
                              .files = files_,
                              .scene = scene_,
                              .view = view_,
                              .fileMenu = fileMenu_,
                              .simulationToolBar = simulationToolBar_,
                              .runDocks = runDocks_});
    // The Scenarios menu and File > Export figures.
    classroomMenus_ =
        new ClassroomMenus({.window = this,
                            .menuBefore = helpMenuAction_,
                            .fileMenu = fileMenu_,
                            .exportBefore = quitSeparator_,
                            .controller = controller_,
                            .files = files_,
                            .parameters = parameterEditing_,
                            .scenarioPanel = scenarioPanel_,
                            .chosenStates = chartsPanel_->charts()->chosenStatesChart()});
    // Experiments > Parameter sweep.
    experimentsMenu_ = new ExperimentsMenu({.window = this,
                                            .menuBefore = helpMenuAction_,
                                            .controller = controller_,
                                            .files = files_,
                                            .parameters = parameterEditing_});
    // In edit mode the arrow keys nudge the selection.
    connect(editor_->editAction(), &QAction::toggled, this, [this](bool editing) {
        for (QAction* a : historyKeys_)
            a->setEnabled(!editing);
        // Ctrl+S saves what is being edited: the maze in edit mode, else the experiment.
        const QKeySequence save(QKeySequence::Save), mazeOnly(tr("Ctrl+Alt+S"));
        saveExperimentAction_->setShortcut(editing ? QKeySequence() : save);
        editor_->saveMazeAction()->setShortcuts(editing ? QList<QKeySequence>{save, mazeOnly}
                                                        : QList<QKeySequence>{mazeOnly});
    });
}

MainWindow::~MainWindow() = default;

void MainWindow::buildCentral() {
    scene_ = new MazeScene(this);
    view_ = new MazeView(scene_);
    connect(view_, &MazeView::repainted, controller_, &SimulationController::reportRepaintMs);
    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(view_, 1);
    auto* timelineRow = new QHBoxLayout;
    timelineRow->setContentsMargins(6, 0, 6, 2);
    auto* timelineTitle = new QLabel(tr("Timeline"));
    timelineSlider_ = new QSlider(Qt::Horizontal);
    timelineSlider_->setObjectName("timeline");
    timelineSlider_->setToolTip(
        tr("Drag to replay the recorded steps: robot, cones and Q-table as they were"));
    timelineLabel_ = new QLabel;
    timelineLabel_->setObjectName("timelineLabel");
    timelineLabel_->setMinimumWidth(120);
    liveButton_ = new QPushButton(tr("Live"));
    liveButton_->setObjectName("liveButton");
    liveButton_->setToolTip(tr("Back to the running simulation"));
    liveButton_->setFocusPolicy(Qt::NoFocus);  // Space stays the run key after a click
    timelineRow->addWidget(timelineTitle);
    timelineRow->addWidget(timelineSlider_, 1);
    timelineRow->addWidget(timelineLabel_);
    timelineRow->addWidget(liveButton_);
    layout->addLayout(timelineRow);
    setCentralWidget(central);
}

void MainWindow::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* content,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(content);
        addDockWidget(area, d);
        runDocks_.push_back(d);
        return d;
    };
    auto* parametersPanel = new ParametersPanel;
    parametersPanel->setParams(controller_->params());
    auto* paramsDock =
        dock(tr("Parameters"), "parametersDock", parametersPanel, Qt::LeftDockWidgetArea);

    actionValueModel_ = new ActionValueTableModel(this);
    auto* qView = makeTableView(actionValueModel_);
    qView->setObjectName("qTableView");
    qView->setToolTip(
        tr("Q(s, a): heat map, \u2605 greedy action, \u25B6 current state; P(a|s) under the "
           "current tau"));
    connect(actionValueModel_, &ActionValueTableModel::currentRowChanged, qView,
            [qView](int row) { qView->scrollTo(qView->model()->index(row, 0)); });
    auto* qDock = dock(tr("Q-table"), "qTableDock", qView, Qt::RightDockWidgetArea);

    auto* rewards = new RewardTablesPanel;
    auto* rewardsDock = dock(tr("Reward tables"), "rewardsDock", rewards, Qt::RightDockWidgetArea);
    parameterEditing_ = new ParameterEditing(controller_, parametersPanel, rewards, this);

    decisionText_ = new QTextBrowser;
    decisionText_->setObjectName("decisionText");
    decisionText_->setOpenLinks(false);
    auto* decisionDock =
        dock(tr("This step"), "decisionDock", decisionText_, Qt::RightDockWidgetArea);
    splitDockWidget(qDock, rewardsDock, Qt::Vertical);
    splitDockWidget(rewardsDock, decisionDock, Qt::Vertical);

    chartsPanel_ =
        new ChartsPanel([this] { return ValueRows::of(controller_->simulation().agent()); });
    auto* chartsDock = dock(tr("Charts"), "chartsDock", chartsPanel_, Qt::BottomDockWidgetArea);
    chartsDock->setMinimumHeight(220);
    // The charts span the window's width under the view and the left dock.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    resizeDocks({chartsDock}, {300}, Qt::Vertical);
    resizeDocks({paramsDock, qDock}, {330, 470}, Qt::Horizontal);
    resizeDocks({qDock, rewardsDock, decisionDock}, {200, 190, 260}, Qt::Vertical);
    // The loaded scenario beside the run, a tab with the parameters (hidden until one loads).
    scenarioPanel_ = new ScenarioPanel(
        [this]() -> const History& { return controller_->simulation().history(); });
    // Scrolls rather than cut its text off in a short dock (a projector's tabbed right column).
    auto* scenarioScroll = new QScrollArea;
    scenarioScroll->setWidget(scenarioPanel_);
    scenarioScroll->setWidgetResizable(true);
    scenarioScroll->setFrameShape(QFrame::NoFrame);
    scenarioScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scenarioDock_ = dock(tr("Scenario"), "scenarioDock", scenarioScroll, Qt::LeftDockWidgetArea);
    tabifyDockWidget(paramsDock, scenarioDock_);
    scenarioDock_->hide();
    connect(scenarioPanel_, &ScenarioPanel::chartRequested, chartsPanel_, &ChartsPanel::showFigure);
    paramsDock_ = paramsDock;
    qDock_ = qDock;
    // Linear Q learns weights over features, not a Q-table: the dock says which it shows.
    const auto nameValuesDock = [this] {
        const LearnerKind learner = controller_->simulation().agent().learner();
        qDock_->setWindowTitle(isTabular(learner)             ? tr("Q-table")
                               : learnsLinearWeights(learner) ? tr("Weights (linear Q)")
                                                              : tr("Network Q (DQN)"));
    };
    nameValuesDock();
    for (auto signal : {&SimulationController::learningReset, &SimulationController::mazeChanged})
        connect(controller_, signal, this, nameValuesDock);
    rewardsDock_ = rewardsDock;
    decisionDock_ = decisionDock;
    chartsDock_ = chartsDock;
}

void MainWindow::arrangeDocksFor(const QSize& available) {
    // Below these sizes the docks of the full layout do not all fit whole: some share a place as
    // tabs (each one click away) rather than be cut off or squeezed until numbers wrap.
    const bool narrow = available.width() < 1300;
    const bool low = available.height() < 850;
    if (narrow) {
        addDockWidget(Qt::RightDockWidgetArea, paramsDock_);
        tabifyDockWidget(rewardsDock_, paramsDock_);
    }
    if (low || narrow) {
        tabifyDockWidget(rewardsDock_, decisionDock_);
        decisionDock_->raise();  // This step is what a class reads while the robot runs
    }
    tabifyDockWidget(paramsDock_, scenarioDock_);  // wherever the parameters went
    const int chartsHeight = low ? std::max(200, available.height() / 4) : 300;
    resizeDocks({chartsDock_}, {chartsHeight}, Qt::Vertical);
    const int rightWidth = std::max(qDock_->widget()->minimumSizeHint().width() + 12,
                                    narrow ? available.width() / 2 : 470);
    if (narrow)
        resizeDocks({qDock_}, {rightWidth}, Qt::Horizontal);
    else
        resizeDocks({paramsDock_, qDock_}, {330, rightWidth}, Qt::Horizontal);
}

void MainWindow::buildActions() {
    QMenu* file = fileMenu_ = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open maze\u2026"), QKeySequence::Open, files_,
                    &SessionFiles::chooseAndOpenMaze);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    connect(files_, &SessionFiles::recentMazesChanged, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    file->addSeparator();
    file->addAction(tr("Open e&xperiment\u2026"), QKeySequence(tr("Ctrl+Shift+O")), files_,
                    &SessionFiles::chooseAndOpenExperiment);
    saveExperimentAction_ = file->addAction(tr("&Save experiment\u2026"), QKeySequence::Save,
                                            files_, &SessionFiles::chooseAndSaveExperiment);
    file->addSeparator();
    file->addAction(tr("Export &steps.csv\u2026"), QKeySequence(tr("Ctrl+E")), files_,
                    &SessionFiles::chooseAndExportStepsCsv);
    file->addAction(tr("Export &Q-table\u2026"), files_, &SessionFiles::chooseAndExportQTable);
    file->addAction(tr("&Import Q-table\u2026"), files_, &SessionFiles::chooseAndImportQTable);
    file->addMenu(new FigureExportMenu(view_->viewport(), chartsPanel_, this, file));
    quitSeparator_ = file->addSeparator();
    // Ctrl+Q on every platform: QKeySequence::Quit has no key on some (Windows, offscreen).
    file->addAction(tr("&Quit"), QKeySequence(tr("Ctrl+Q")), this, &QWidget::close);

    QMenu* runMenu = menuBar()->addMenu(tr("&Run"));
    // Space and N go through the timeline, which knows whether a replay is shown.
    runAction_ = runMenu->addAction(tr("&Run / Pause"), QKeySequence(Qt::Key_Space), timeline_,
                                    &RunTimeline::runKey);
    runAction_->setCheckable(true);
    connect(controller_, &SimulationController::runningChanged, runAction_, &QAction::setChecked);
    // A refused run leaves the button up (the toggle checked it).
    connect(controller_, &SimulationController::runRefused, this,
            [this] { runAction_->setChecked(controller_->isRunning()); });
    QAction* step = runMenu->addAction(tr("&Step one decision"), QKeySequence(Qt::Key_N), timeline_,
                                       &RunTimeline::stepKey);
    QAction* previous =
        runMenu->addAction(tr("Replay the &previous step"), QKeySequence(Qt::Key_Left), timeline_,
                           &RunTimeline::previousStep);
    QAction* next = runMenu->addAction(tr("Replay the ne&xt step"), QKeySequence(Qt::Key_Right),
                                       timeline_, &RunTimeline::nextStep);
    historyKeys_ = {previous, next};
    QAction* resetEpisode = runMenu->addAction(tr("Reset &episode"), QKeySequence(tr("Ctrl+R")),
                                               controller_, &SimulationController::resetEpisode);
    QAction* resetLearning = runMenu->addAction(tr("Reset &learning (clear the Q-table)"),
                                                QKeySequence(tr("Ctrl+Shift+R")), controller_,
                                                &SimulationController::resetLearning);
    runMenu->addSeparator();
    runMenu->addAction(tr("&Faster"), QKeySequence(Qt::Key_Plus), this,
                       [this] { controller_->setSpeedIndex(controller_->speedIndex() + 1); });
    runMenu->addAction(tr("S&lower"), QKeySequence(Qt::Key_Minus), this,
                       [this] { controller_->setSpeedIndex(controller_->speedIndex() - 1); });
    QAction* pauseAtEnd = runMenu->addAction(tr("&Pause when the episodes are done"));
    pauseAtEnd->setCheckable(true);
    pauseAtEnd->setChecked(controller_->pauseAtEpisodeEnd());
    connect(pauseAtEnd, &QAction::toggled, controller_,
            &SimulationController::setPauseAtEpisodeEnd);

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    QAction* fit =
        viewMenu->addAction(tr("&Fit maze"), QKeySequence(tr("F")), view_, &MazeView::fitToMaze);
    viewMenu->addAction(tr("Zoom &in"), QKeySequence::ZoomIn, view_, &MazeView::zoomIn);
    viewMenu->addAction(tr("Zoom &out"), QKeySequence::ZoomOut, view_, &MazeView::zoomOut);
    viewMenu->addSeparator();
    auto toggle = [viewMenu](const QString& text, bool on, auto&& apply) {
        QAction* a = viewMenu->addAction(text);
        a->setCheckable(true);
        a->setChecked(on);
        QObject::connect(a, &QAction::toggled, apply);
        return a;
    };
    toggle(tr("&Trail (coloured by time)"), true,
           [this](bool on) { presenter_->setShowTrail(on); });
    toggle(tr("Sonar &cones"), true, [this](bool on) { scene_->robot()->setShowCones(on); });
    toggle(tr("Sonar r&ays and hits"), true, [this](bool on) { scene_->robot()->setShowRays(on); });
    toggle(tr("Sub-health and protection &rings"), true,
           [this](bool on) { scene_->robot()->setShowRings(on); });
    toggle(tr("&Grid (0.5 m)"), true, [this](bool on) { view_->setShowGrid(on); });
    QAction* policy = toggle(tr("Greedy action and Q-&values on the robot"), false,
                             [this](bool on) { scene_->setShowPolicy(on); });
    policy->setObjectName("showPolicyOnRobot");
    policy->setShortcut(QKeySequence(tr("G")));
    addPlaceMapMenu(viewMenu);
    viewMenu->addSeparator();
    QAction* presentation =
        viewMenu->addAction(tr("&Presentation mode"), QKeySequence(Qt::Key_F11));
    presentation->setCheckable(true);
    connect(presentation, &QAction::toggled, presentation_, &PresentationMode::setOn);
    viewMenu->addSeparator();
    for (QDockWidget* d : runDocks_)
        viewMenu->addAction(d->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), QKeySequence(Qt::Key_F1), this,
                    &MainWindow::showShortcuts);
    help->addAction(tr("&About QNav"), this, &MainWindow::showAbout);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    helpMenuAction_ = help->menuAction();

    QToolBar* bar = simulationToolBar_ = addToolBar(tr("Simulation"));
    bar->setObjectName("simulationToolBar");
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->addAction(runAction_);
    bar->addAction(step);
    bar->addAction(resetEpisode);
    bar->addAction(resetLearning);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Speed ")));
    speedSlider_ = new QSlider(Qt::Horizontal);
    speedSlider_->setRange(0, static_cast<int>(SimulationController::speeds().size()) - 1);
    speedSlider_->setValue(controller_->speedIndex());
    speedSlider_->setMaximumWidth(160);
    speedSlider_->setToolTip(tr("From slower than the real AmigoBot to as fast as possible"));
    speedLabel_ = new QLabel(SimulationController::speedLabel(controller_->speedIndex()));
    speedLabel_->setMinimumWidth(130);
    bar->addWidget(speedSlider_);
    bar->addWidget(speedLabel_);
    connect(speedSlider_, &QSlider::valueChanged, controller_,
            &SimulationController::setSpeedIndex);
    connect(controller_, &SimulationController::speedChanged, this, [this](int index) {
        speedSlider_->setValue(index);
        speedLabel_->setText(SimulationController::speedLabel(index));
    });
    bar->addSeparator();
    bar->addAction(fit);
    for (QAction* a : {runAction_, step, resetEpisode, resetLearning, fit})
        a->setToolTip(a->text().remove('&') + QStringLiteral(" (%1)").arg(a->shortcut().toString(
                                                  QKeySequence::NativeText)));
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& path : files_->recentMazes())
        recentMenu_
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] { files_->openMazeAfterConfirm(path); })
            ->setToolTip(path);
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::restoreSettings() {
    QSettings settings;
    resize(1500, 950);
    const QScreen* screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    const QSize available = screen ? screen->availableGeometry().size() : QSize(1500, 950);
    const bool restored = restoreGeometry(settings.value(settings_keys::kGeometry).toByteArray());
    // A layout saved on a larger screen does not fit this one: lay the docks out afresh.
    const bool fits = restored && frameGeometry().width() <= available.width() &&
                      frameGeometry().height() <= available.height();
    if (!fits || !restoreState(settings.value(settings_keys::kWindowState).toByteArray()))
        arrangeDocksFor(available);
    fitToScreen();
    placingClock_.start();
    // "As fast as possible" is a choice for one run, not a way to start the next session.
    const int fastest = static_cast<int>(SimulationController::speeds().size()) - 1;
    controller_->setSpeedIndex(std::min(
        settings.value(settings_keys::kSpeed, controller_->speedIndex()).toInt(), fastest - 1));
    applySavedHistoryBudget(*controller_);
}

void MainWindow::fitToScreen() {
    const QScreen* screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    if (!screen)
        return;
    const QRect available = screen->availableGeometry();
    // The frame (title bar, borders) comes on top of the client size, so leave room for it.
    const QSize frame = frameGeometry().size() - geometry().size();
    const QSize room =
        available.size() - QSize(std::max(frame.width(), 0), std::max(frame.height(), 32));
    if (width() > room.width() || height() > room.height())
        resize(std::min(width(), room.width()), std::min(height(), room.height()));
    QRect placed = frameGeometry();
    if (!available.contains(placed)) {
        placed.moveTopLeft(
            {std::clamp(placed.left(), available.left(),
                        std::max(available.left(), available.right() - placed.width())),
             std::clamp(placed.top(), available.top(),
                        std::max(available.top(), available.bottom() - placed.height()))});
        move(placed.topLeft());
    }
}

void MainWindow::moveEvent(QMoveEvent* event) {
    QMainWindow::moveEvent(event);
    // Only a window manager's placing: it frames the window (no frame, no window manager: the
    // position is the program's own). A user's later move is theirs to make, off the screen or not.
    const bool framed = frameGeometry() != geometry();
    if (framed && placingClock_.isValid() && placingClock_.elapsed() < kPlacingMs && isVisible() &&
        !isFullScreen() && !isMaximized())
        fitToScreen();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    // The maze editor has asked about unsaved edits (its event filter); now the run.
    if (!files_->confirmDiscardRun()) {
        event->ignore();
        return;
    }
    closedWithNothingUnsaved_ = true;
    QSettings settings;
    settings.setValue(settings_keys::kGeometry, saveGeometry());
    settings.setValue(settings_keys::kWindowState, saveState());
    settings.setValue(settings_keys::kSpeed, controller_->speedIndex());
    controller_->pause();
    event->accept();
}

void MainWindow::runLiveFor(double seconds) {
    controller_->run();
    // A timer, not a loop of its own: closing the window meanwhile ends the program as usual.
    QTimer::singleShot(static_cast<int>(seconds * 1000.0), this, [this, seconds] {
        controller_->pause();
        presenter_->showMessage(
            tr("Ran %L1 s live (--run-seconds); paused. Space runs on.").arg(seconds));
        emit liveRunEnded();
    });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile())
        return;
    event->acceptProposedAction();
    // Opened once the drop is over: the unsaved-changes question (or the import's size choice)
    // must not hold the file manager's drag while it waits for an answer.
    const QString path = urls.front().toLocalFile();
    const auto format = mazeFileFormatFromExtension(path.toStdString());
    const bool foreign = format && *format != MazeFileFormat::QnavJson;
    QMetaObject::invokeMethod(
        this,
        [this, path, foreign] {
            if (foreign)
                editor_->askAndImportMaze(path);
            else
                files_->openMazeAfterConfirm(path);
        },
        Qt::QueuedConnection);
}

void MainWindow::addPlaceMapMenu(QMenu* viewMenu) {
    // Every place of the maze coloured by what the learner makes of it: the states the encoding
    // tells apart (perceptual aliasing made visible), or the greedy action and its value.
    QMenu* mapMenu = viewMenu->addMenu(tr("&Map of places"));
    mapMenu->setObjectName("placeMapMenu");
    auto* kinds = new QActionGroup(mapMenu);
    auto* headings = new QActionGroup(mapMenu);
    const auto apply = [this, kinds, headings] {
        RunPresenter::PlaceMapSettings settings;
        const QString kind = kinds->checkedAction()->objectName();
        settings.on = kind != "placeMapOff";
        settings.colouring = kind == "placeMapValues" ? PlaceMapItem::Colouring::Values
                                                      : PlaceMapItem::Colouring::States;
        const QVariant heading = headings->checkedAction()->data();
        settings.robotHeading = !heading.isValid();
        settings.headingDeg = heading.isValid() ? heading.toDouble() : 90.0;
        presenter_->setPlaceMap(settings);
    };
    const auto add = [&](QActionGroup* group, const QString& text, const QString& name,
                         const QVariant& heading, bool checked) {
        QAction* a = mapMenu->addAction(text);
        a->setObjectName(name);
        a->setData(heading);
        a->setCheckable(true);
        a->setChecked(checked);
        group->addAction(a);
        connect(a, &QAction::triggered, this, apply);
    };
    add(kinds, tr("&Off"), "placeMapOff", {}, true);
    add(kinds, tr("What the robot can &tell apart (its state at each place)"), "placeMapStates", {},
        false);
    add(kinds, tr("&Greedy action and its value at each place"), "placeMapValues", {}, false);
    mapMenu->addSeparator();
    add(headings, tr("At the robot's &heading"), "placeMapRobotHeading", {}, true);
    add(headings, tr("Facing &east (0\u00B0)"), "placeMapEast", 0.0, false);
    add(headings, tr("Facing &north (90\u00B0)"), "placeMapNorth", 90.0, false);
    add(headings, tr("Facing &west (180\u00B0)"), "placeMapWest", 180.0, false);
    add(headings, tr("Facing &south (270\u00B0)"), "placeMapSouth", 270.0, false);
}

void MainWindow::prepareForScreenshot() {
    // The run-mode docks; the editor's own docks appear in edit mode only.
    for (QDockWidget* d : runDocks_)
        if (d != scenarioDock_ || scenarioPanel_->hasScenario())
            d->show();
    presenter_->refreshAll();
    chartsPanel_->charts()->update(presenter_->series(),
                                   ValueRows::of(controller_->simulation().agent()));  // every tab
    view_->fitToMaze();
}

QString MainWindow::shortcutsHtml() const {
    // Read from the actions themselves, so the list is the keys that work.
    QString rows;
    QStringList seen;
    for (const QAction* action : findChildren<QAction*>()) {
        if (action->shortcuts().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence& k : action->shortcuts())
            keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
        const QString what = action->text().remove('&').remove(QChar(0x2026));
        const QString row = QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                                .arg(keys.join(", "), what.toHtmlEscaped());
        if (!seen.contains(row)) {
            seen << row;
            rows += row;
        }
    }
    return tr("<table cellspacing=6>%1</table><p>Space, N and the arrow keys work whenever no "
              "text is being typed; Enter or Esc in a field gives them back.</p>")
        .arg(rows);
}

void MainWindow::showShortcuts() {
    QMessageBox box(this);
    box.setWindowTitle(tr("Keyboard shortcuts"));
    box.setTextFormat(Qt::RichText);
    box.setText(shortcutsHtml());
    box.exec();
}

QString MainWindow::aboutHtml() const {
    return tr("<h3>QNav %1</h3><p>A teaching lab for reinforcement learning in robot "
              "navigation. It reimplements "
              "<i>A Reinforcement Learning Based Robotic Navigation System</i>: an "
              "AmigoBot with sonar learns by "
              "Q-learning, with no map, to drive out of a spiral maze.</p>"
              "<p>Reimplemented paper: <i>A Reinforcement Learning Based Robotic "
              "Navigation System</i> (cite it, not QNav, for the method).</p>"
              "<p>States are the ranks of the left, right and front sonar distances; "
              "rewards come from the "
              "paper's health and sub-health tables (Figs. 5 and 6); actions are L, R "
              "(15\u00B0) and F (100 mm), "
              "with a protective backward move below 170 mm.</p><p>Physics: Box2D. "
              "Charts: Qt Charts.</p>")
        .arg(QApplication::applicationVersion());
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About QNav"), aboutHtml());
}

}  // namespace qnav
