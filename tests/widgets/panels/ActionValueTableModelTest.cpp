// The Q-table model: labels, heat map, greedy marks, current row, probabilities under tau.
#include "widgets/panels/ActionValueTableModel.h"

#include "widgets/panels/TableViews.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace qnav;

class ActionValueTableModelTest : public QObject {
    Q_OBJECT
  private slots:
    void snapshotShowsValuesGreedyAndProbabilities() {
        QTable q(6);
        q.setValue(1, Action::Right, 5.0);  // [1 3 2]: R best
        q.setValue(1, Action::Left, -3.0);
        q.setValue(4, Action::Left, 2.0);  // [3 1 2]: L and F tied
        q.setValue(4, Action::Forward, 2.0);
        SimulationParams params;
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        ActionValueTableModel model;
        model.setSnapshot(makeActionValueSnapshot(q, encoder, params, 0.5, 1));
        QCOMPARE(model.rowCount(), 6);
        QCOMPARE(model.columnCount(), 6);
        QCOMPARE(model.headerData(0, Qt::Vertical, Qt::DisplayRole).toString(), QString("[1 2 3]"));
        QVERIFY(model.headerData(1, Qt::Vertical, Qt::DisplayRole).toString().contains("[1 3 2]"));
        QVERIFY(model.headerData(1, Qt::Vertical, Qt::DisplayRole)
                    .toString()
                    .startsWith(QChar(0x25B6)));
        QVERIFY(model.data(model.index(1, ActionValueTableModel::QRight), Qt::DisplayRole)
                    .toString()
                    .contains(QChar(0x2605)));
        QVERIFY(!model.data(model.index(1, ActionValueTableModel::QLeft), Qt::DisplayRole)
                     .toString()
                     .contains(QChar(0x2605)));
        QVERIFY(model.isGreedy(4, ActionValueTableModel::QLeft));
        QVERIFY(model.isGreedy(4, ActionValueTableModel::QForward));
        QVERIFY(!model.isGreedy(4, ActionValueTableModel::QRight));
        // Probabilities: the Boltzmann softmax at tau 0.5, summing to one.
        double sum = 0;
        for (int c = ActionValueTableModel::PLeft; c <= ActionValueTableModel::PForward; ++c)
            sum += model.data(model.index(1, c), Qt::DisplayRole).toDouble();
        QVERIFY(std::abs(sum - 1.0) < 2e-3);
        const double pRight = model.snapshot().probabilities[1][1];
        const double expected =
            1.0 / (1.0 + std::exp((-3.0 - 5.0) / 0.5) + std::exp((0.0 - 5.0) / 0.5));
        QVERIFY(std::abs(pRight - expected) < 1e-12);
        // Heat map: punishment red-ish, reward green-ish, zero white.
        const QColor red = ActionValueTableModel::heatColor(-3, 5),
                     green = ActionValueTableModel::heatColor(5, 5),
                     white = ActionValueTableModel::heatColor(0, 5);
        QVERIFY(red.red() > red.green());
        QVERIFY(green.green() > green.red());
        QCOMPARE(white, QColor(255, 255, 255));
        // The current row's probabilities are highlighted.
        QVERIFY(
            model.data(model.index(1, ActionValueTableModel::PLeft), Qt::BackgroundRole).isValid());
        QVERIFY(!model.data(model.index(2, ActionValueTableModel::PLeft), Qt::BackgroundRole)
                     .isValid());
    }

    void theCurrentStatesHeaderIsTintedWithoutAPaletteOfItsOwn() {
        // Qt::BackgroundRole on a header gives a new cache key at every paint (see
        // kHeaderHighlightRole): the current state asks for the tint through its own role.
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        ActionValueTableModel model;
        model.setSnapshot(makeActionValueSnapshot(QTable(6), encoder, SimulationParams{}, 0.5, 2));
        QVERIFY(!model.headerData(2, Qt::Vertical, Qt::BackgroundRole).isValid());
        QVERIFY(model.headerData(2, Qt::Vertical, kHeaderHighlightRole).canConvert<QBrush>());
        QVERIFY(!model.headerData(3, Qt::Vertical, kHeaderHighlightRole).isValid());
        std::unique_ptr<QTableView> view(makeTableView(&model));
        view->resize(wholeContentsSize(*view) + QSize(20, 20));
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        const QImage shot = view->grab().toImage();
        QHeaderView* side = view->verticalHeader();
        auto colourAt = [&](int section) {
            // Right of the label, inside the section's bevel.
            const QPoint inHeader(side->x() + side->width() - 5,
                                  side->y() + side->sectionViewportPosition(section) +
                                      side->sectionSize(section) / 2);
            return shot.pixelColor(inHeader);
        };
        const QColor current = colourAt(2), other = colourAt(3);
        if (qEnvironmentVariableIsSet("QNAV_TEST_SHOT"))
            shot.save(qEnvironmentVariable("QNAV_TEST_SHOT"));
        QVERIFY2(current.blue() + 40 < current.red(),
                 qPrintable("the current state's header is tinted: " + current.name()));
        QVERIFY2(std::abs(other.blue() - other.red()) < 20, "the other headers are not");
    }

    void aLongTableScrollsInsteadOfGrowingPastTheScreen() {
        ActionValueTableModel model;
        const StateEncoder rank(StateEncoding::Rank, 300, 1000);
        model.setSnapshot(makeActionValueSnapshot(QTable(6), rank, SimulationParams{}, 0.5, 0));
        std::unique_ptr<QTableView> view(makeTableView(&model));
        QCOMPARE(view->minimumSize(), wholeContentsSize(*view));  // six rows: all of them whole
        const int sixRows = view->minimumHeight();

        const StateEncoder binned(StateEncoding::Binned, 300, 1000);
        model.setSnapshot(
            makeActionValueSnapshot(QTable(kBinnedStateCount), binned, SimulationParams{}, 0.5, 0));
        const QSize whole = wholeContentsSize(*view);
        QVERIFY2(view->minimumHeight() < whole.height() / 3,
                 qPrintable(QString("60 rows: minimum %1 px of %2")
                                .arg(view->minimumHeight())
                                .arg(whole.height())));
        // Twelve rows whole: twice the six rows' part, and room for the scroll bar beside them.
        const int header = view->horizontalHeader()->sizeHint().height();
        QVERIFY(std::abs((view->minimumHeight() - header) - 2 * (sixRows - header)) <= 4);
        // Its minimum width holds the three Q columns whole; at that width the P(a|s) columns
        // scroll into view, none narrower than its numbers.
        QVERIFY(view->minimumWidth() < whole.width());
        view->resize(view->minimumSize());
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        QVERIFY(view->verticalScrollBar()->isVisible());
        QVERIFY(view->verticalScrollBar()->maximum() > 0);
        QVERIFY(view->horizontalScrollBar()->maximum() > 0);
        for (int column = 0; column < model.columnCount(); ++column)
            QVERIFY2(
                view->columnWidth(column) >=
                    static_cast<QAbstractItemView*>(view.get())->sizeHintForColumn(column),
                qPrintable(QString("column %1: %2 px").arg(column).arg(view->columnWidth(column))));
        const int firstP = view->columnViewportPosition(ActionValueTableModel::PLeft);
        QVERIFY(firstP + view->columnWidth(ActionValueTableModel::PLeft) >
                view->viewport()->width());  // scrolled to, not squeezed in

        // The current state's row is told when it moves, and only then.
        QSignalSpy moved(&model, &ActionValueTableModel::currentRowChanged);
        model.setSnapshot(makeActionValueSnapshot(QTable(kBinnedStateCount), binned,
                                                  SimulationParams{}, 0.5, 45));
        model.setSnapshot(makeActionValueSnapshot(QTable(kBinnedStateCount), binned,
                                                  SimulationParams{}, 0.5, 45));
        QCOMPARE(moved.count(), 1);
        QCOMPARE(moved.at(0).at(0).toInt(), 45);
    }

    void probabilitiesFollowEveryPolicy() {
        QTable q(6);
        q.setValue(2, Action::Forward, 4.0);  // [2 1 3]: F greedy
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        SimulationParams params;
        params.exploration = ExplorationKind::EpsilonGreedy;
        params.epsilon = 0.3;
        auto probabilities = [&](int state) {
            return makeActionValueSnapshot(q, encoder, params, 0.5, -1)
                .probabilities[static_cast<std::size_t>(state)];
        };
        auto near = [](const ActionProbabilities& a, const ActionProbabilities& b) {
            for (std::size_t k = 0; k < a.size(); ++k)
                if (std::abs(a[k] - b[k]) > 1e-12)
                    return false;
            return true;
        };
        // Greedy with 1 - epsilon, uniform otherwise; a tie of three shares it all.
        QVERIFY(near(probabilities(2), {0.1, 0.1, 0.8}));
        QVERIFY(near(probabilities(0), kUniformProbabilities));
        params.policy = PolicyKind::Random;
        QCOMPARE(probabilities(2), kUniformProbabilities);
        // largest_distance looks at distances, not states: no probabilities per state.
        params.policy = PolicyKind::LargestDistance;
        QCOMPARE(probabilities(2), (ActionProbabilities{0.0, 0.0, 0.0}));
    }

    void encodingChangeReshapesTheModel() {
        ActionValueTableModel model;
        SimulationParams params;
        const StateEncoder binned(StateEncoding::Binned, 300, 1000);
        model.setSnapshot(
            makeActionValueSnapshot(QTable(kBinnedStateCount), binned, params, 0.9, 0));
        QCOMPARE(model.rowCount(), kBinnedStateCount);
    }
};

QTEST_MAIN(ActionValueTableModelTest)
#include "ActionValueTableModelTest.moc"
