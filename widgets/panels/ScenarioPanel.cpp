#include "widgets/panels/ScenarioPanel.h"

#include "core/runner/History.h"
#include "widgets/panels/CoreText.h"

#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace qnav {

ScenarioPanel::ScenarioPanel(HistorySource history, QWidget* parent)
    : QWidget(parent), history_(std::move(history)) {
    setObjectName("scenarioPanel");
    auto* layout = new QVBoxLayout(this);
    title_ = new QLabel;
    title_->setObjectName("scenarioTitle");
    title_->setWordWrap(true);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    description_ = new QLabel;
    description_->setObjectName("scenarioDescription");
    description_->setWordWrap(true);
    description_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    commandLine_ = new QLabel;
    commandLine_->setObjectName("scenarioCommandLine");
    commandLine_->setWordWrap(true);
    commandLine_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    chartButton_ = new QPushButton;
    chartButton_->setObjectName("scenarioChartButton");
    chartButton_->setFocusPolicy(Qt::NoFocus);  // Space stays the run key after a click
    connect(chartButton_, &QPushButton::clicked, this, [this] { emit chartRequested(figure_); });
    figures_ = new QLabel;
    figures_->setObjectName("scenarioFigures");
    figures_->setWordWrap(true);
    layout->addWidget(title_);
    layout->addWidget(description_);
    layout->addWidget(chartButton_);
    layout->addWidget(figures_);
    layout->addWidget(commandLine_);
    layout->addStretch(1);
    clearScenario();
}

HistoryCharts::Figure ScenarioPanel::figureOf(WatchedChart chart) {
    switch (chart) {
        case WatchedChart::Actions:
            return HistoryCharts::Figure::Actions;
        case WatchedChart::TauReward:
            return HistoryCharts::Figure::TauReward;
        case WatchedChart::AllQValues:
            return HistoryCharts::Figure::AllQValues;
        case WatchedChart::StateQValues:
            return HistoryCharts::Figure::StateQValues;
        case WatchedChart::LearningCurve:
            return HistoryCharts::Figure::LearningCurve;
    }
    return HistoryCharts::Figure::Actions;
}

void ScenarioPanel::setScenario(const Scenario& scenario) {
    name_ = scenario.name;
    figure_ = figureOf(scenario.watchedChart);
    title_->setText(coreText("Scenarios", scenario.title));
    description_->setText(coreText("Scenarios", scenario.description));
    chartButton_->setText(tr("Show %1").arg(HistoryCharts::figureTitle(figure_)));
    chartButton_->show();
    commandLine_->setText(
        tr("Press Run (Space) to start. The same from the command line: "
           "<tt>qnav-cli run --maze mazes/%1 --preset %2</tt>")
            .arg(QString::fromStdString(scenario.mazeFile), QString::fromStdString(scenario.name)));
    commandLine_->show();
    refresh();
    emit chartRequested(figure_);
}

void ScenarioPanel::clearScenario() {
    name_.reset();
    title_->setText(tr("No scenario loaded"));
    description_->setText(
        tr("Choose one from the Scenarios menu: it loads a maze and parameters, and this panel "
           "keeps what to watch for beside the run."));
    chartButton_->hide();
    commandLine_->hide();
    refresh();
}

void ScenarioPanel::countNewSteps() const {
    const History& history = history_();
    if (counts_.generation != history.generation() || counts_.steps > history.size())
        counts_ = Counts{history.generation()};  // a new run
    constexpr std::size_t kSplitStep = 150;      // the paper's "after 150 steps"
    for (std::size_t i = counts_.steps; i < history.size(); ++i) {
        const StepRecord& step = history.steps()[i];
        const std::size_t episode = history.episodeOfStep(i);
        if (step.action == Action::Backward)
            ++(i < kSplitStep ? counts_.backwardBefore : counts_.backwardAfter);
        if (step.action == Action::Left || step.action == Action::Right)
            ++counts_.turns;
        if (i > 0 && episode == counts_.lastEpisode) {
            ++counts_.pairs;
            if ((counts_.lastAction == Action::Left && step.action == Action::Right) ||
                (counts_.lastAction == Action::Right && step.action == Action::Left))
                ++counts_.alternations;
        }
        counts_.lastAction = step.action;
        counts_.lastEpisode = episode;
    }
    counts_.steps = history.size();
    const auto& episodes = history.episodes();
    for (;
         counts_.finishedEpisodes < episodes.size() && episodes[counts_.finishedEpisodes].finished;
         ++counts_.finishedEpisodes) {
        counts_.escaped += episodes[counts_.finishedEpisodes].escaped ? 1 : 0;
        counts_.finishedCollisions += episodes[counts_.finishedEpisodes].collisions;
    }
}

QStringList ScenarioPanel::runFigures() const {
    countNewSteps();
    const History& history = history_();
    const int escaped = counts_.escaped;
    // The running episode's collisions so far, with the finished ones'.
    const bool running = counts_.finishedEpisodes < history.episodes().size();
    const int collisions =
        counts_.finishedCollisions + (running ? history.episodes().back().collisions : 0);
    const QLocale locale;
    auto percent = [&](double part, double whole) {
        return locale.toString(whole > 0 ? 100.0 * part / whole : 0.0, 'f', 0);
    };
    return {tr("Steps: %1").arg(locale.toString(static_cast<qulonglong>(history.size()))),
            tr("Episodes escaped: %1 of %2").arg(escaped).arg(history.episodes().size()),
            tr("Collisions: %1").arg(collisions),
            tr("Backward moves: %1 up to step 150, %2 after")
                .arg(counts_.backwardBefore)
                .arg(counts_.backwardAfter),
            tr("L-R alternations: %1 % of consecutive steps")
                .arg(percent(static_cast<double>(counts_.alternations),
                             static_cast<double>(counts_.pairs))),
            tr("Turns (L or R): %1 % of steps")
                .arg(percent(counts_.turns, static_cast<double>(history.size())))};
}

void ScenarioPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();  // its tab was chosen: the run as it is now
}

void ScenarioPanel::refreshIfShown() {
    // Whole-run passes over the history: only while someone can read them.
    if (isVisible() && !visibleRegion().isEmpty())
        refresh();
}

void ScenarioPanel::refresh() {
    QString html = tr("<b>This run so far</b>");
    for (const QString& line : runFigures())
        html += "<br>" + line.toHtmlEscaped();
    if (figures_->text() != html)
        figures_->setText(html);
}

}  // namespace qnav
