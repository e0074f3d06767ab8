// File > Save view as image as the user reaches it: the menu's own actions, the save dialog
// answered with a file of the test's. The maze view and a chart come out as a PNG at twice the
// widget's size with something drawn on it and as an SVG of vectors; a read-only file chosen in the
// dialog gives the failure dialog and is left as it was.
#include "tests/widgets/support/DialogAnswers.h"
#include "tests/widgets/support/ShownWindow.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QChartView>
#include <QImage>
#include <QMenu>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace qnav;
using testing::DialogAnswers;

namespace {

/// The action `text` of the File > Save view as image menu of `window`; null if there is none.
QAction* exportFigureAction(MainWindow& window, const QString& text) {
    for (QMenu* menu : window.findChildren<QMenu*>())
        if (menu->title().remove('&') == "Save view as image")
            for (QAction* action : menu->actions())
                if (action->text() == text)
                    return action;
    return nullptr;
}

/// Pixels darker than mid-grey, every 4th pixel of every 4th row.
int darkPixels(const QImage& image) {
    int dark = 0;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            dark += qGray(image.pixel(x, y)) < 128 ? 1 : 0;
    return dark;
}

/// Exports with `action`, the save dialog answered with `path`; fails the test unless every
/// dialog came and was answered.
void exportTo(QAction* action, const QString& path) {
    DialogAnswers answers{path};
    action->trigger();
    QVERIFY(answers.allAnswered());
    QCOMPARE(answers.titles, QStringList{"Save view as image"});
}

/// The PNG is `source` at 2x with dark pixels on it, the SVG its size in vectors.
void expectFigureOf(const QWidget* source, const QString& png, const QString& svg) {
    const QImage image(png);
    QVERIFY2(!image.isNull(), qPrintable(png + " is not an image"));
    QCOMPARE(image.size(), source->size() * 2);
    QVERIFY2(darkPixels(image) > 50,
             qPrintable(QString("%1: %2 dark pixels").arg(png).arg(darkPixels(image))));
    const QByteArray text = testing::fileBytes(svg);
    QVERIFY2(text.contains("<svg"), qPrintable(svg + " is not an SVG"));
    QVERIFY2(text.contains("<path") || text.contains("<polyline"),
             qPrintable(svg + " has no vector shapes"));
    const QString viewBox =
        QString("viewBox=\"0 0 %1 %2\"").arg(source->width()).arg(source->height());
    QVERIFY2(text.contains(viewBox.toUtf8()), qPrintable(svg + " lacks " + viewBox));
}

}  // namespace

class FigureExportMenuTest : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        testing::showWindow(window_, "spiral.json");
        window_->controller()->runSteps(120);
        window_->prepareForScreenshot();  // every chart brought up to the run
        QCoreApplication::processEvents();
    }

    void cleanup() { testing::letGo(window_); }

    void theMazeViewExportsAsPngAndSvg() {
        QAction* action = exportFigureAction(*window_, "Maze view\u2026");
        QVERIFY(action);
        QTemporaryDir dir;
        const QString png = dir.filePath("maze.png"), svg = dir.filePath("maze.svg");
        exportTo(action, png);
        exportTo(action, svg);
        expectFigureOf(window_->mazeView()->viewport(), png, svg);
    }

    void aChartExportsAsPngAndSvg() {
        const auto figure = HistoryCharts::Figure::Actions;
        window_->chartsPanel()->showFigure(figure);  // its tab in front, laid out and drawn
        QCoreApplication::processEvents();
        QAction* action =
            exportFigureAction(*window_, HistoryCharts::figureTitle(figure) + "\u2026");
        QVERIFY(action);
        QTemporaryDir dir;
        const QString png = dir.filePath("actions.png"), svg = dir.filePath("actions.svg");
        exportTo(action, png);
        exportTo(action, svg);
        expectFigureOf(window_->chartsPanel()->view(figure), png, svg);
    }

    void aReadOnlyFileGivesTheFailureDialogAndIsKept() {
        QAction* action = exportFigureAction(*window_, "Maze view\u2026");
        QVERIFY(action);
        QTemporaryDir dir;
        const QString kept = dir.filePath("slide.png");
        {
            QFile file(kept);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("the teacher's slide");
        }
        QVERIFY(::chmod(QFile::encodeName(kept).constData(), 0444) == 0);
        // The dialog asks before replacing a file; Yes, and the export then fails.
        DialogAnswers answers{kept, QMessageBox::Yes, QMessageBox::Ok};
        action->trigger();
        QVERIFY(answers.allAnswered());
        QCOMPARE(answers.titles,
                 (QStringList{"Save view as image", "Save view as image", "Cannot export"}));
        const QString failure = answers.questions.value(1);
        QVERIFY2(failure.contains("read-only") && failure.contains("slide.png"),
                 qPrintable(failure));
        QCOMPARE(testing::fileBytes(kept), QByteArray("the teacher's slide"));
    }

  private:
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(FigureExportMenuTest)
#include "FigureExportMenuTest.moc"
