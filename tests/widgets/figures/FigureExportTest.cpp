// Figures as files: every chart of the window as PNG (at 2x, not blank) and SVG (vectors), and an
// unknown suffix refused.
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/figures/FigureExport.h"
#include "widgets/session/SimulationController.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace qnav;

class FigureExportTest : public QObject {
    Q_OBJECT
  private slots:
    void chartsExportAsPngAndSvg() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.runSteps(120);
        HistorySeries series;
        series.consume(c.simulation().history(), 6);
        HistoryCharts charts;
        charts.update(series, c.simulation().encoder());
        QTemporaryDir dir;
        for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
            const auto figure = static_cast<HistoryCharts::Figure>(f);
            QString error;
            const QString png = dir.filePath(HistoryCharts::figureFileName(figure) + ".png");
            const QString svg = dir.filePath(HistoryCharts::figureFileName(figure) + ".svg");
            QVERIFY2(saveChartFigure(charts.chart(figure), QSize(800, 500), png, &error),
                     qPrintable(error));
            QVERIFY2(saveChartFigure(charts.chart(figure), QSize(800, 500), svg, &error),
                     qPrintable(error));
            const QImage image(png);
            QVERIFY(!image.isNull());
            QCOMPARE(image.size(), QSize(1600, 1000));  // rendered at 2x
            // Not a blank page: the plot put dark pixels somewhere.
            int dark = 0;
            for (int y = 0; y < image.height(); y += 4)
                for (int x = 0; x < image.width(); x += 4)
                    dark += qGray(image.pixel(x, y)) < 128 ? 1 : 0;
            QVERIFY(dark > 50);
            const QByteArray svgText = testing::fileBytes(svg);
            QVERIFY(svgText.contains("<svg"));
            QVERIFY(svgText.contains("<path") || svgText.contains("<polyline"));
        }
        QString error;
        QVERIFY(!saveChartFigure(charts.chart(HistoryCharts::Figure::Actions), QSize(100, 100),
                                 dir.filePath("x.bmpx"), &error));
        QVERIFY(error.contains("unknown figure format"));
    }

    // A figure is saved as every other file: a replaced file keeps its mode, a read-only one is
    // refused and left as it was, a link is written through.
    void aFigureIsSavedAsEveryFileIs() {
        QWidget widget;
        widget.resize(120, 80);
        QTemporaryDir dir;
        const QString shared = dir.filePath("shared.png");
        QVERIFY(QFile(shared).open(QIODevice::WriteOnly));
        QVERIFY(::chmod(QFile::encodeName(shared).constData(), 0640) == 0);
        QString error;
        QVERIFY2(saveWidgetFigure(&widget, shared, &error), qPrintable(error));
        QVERIFY(!QImage(shared).isNull());
        struct stat info {};
        QCOMPARE(::stat(QFile::encodeName(shared).constData(), &info), 0);
        QCOMPARE(info.st_mode & 0777, 0640u);

        const QString link = dir.filePath("link.png");
        QVERIFY(QFile::link(shared, link));
        widget.resize(60, 40);
        QVERIFY2(saveWidgetFigure(&widget, link, &error), qPrintable(error));
        QVERIFY(QFileInfo(link).isSymLink());
        QCOMPARE(QImage(shared).size(), QSize(120, 80));  // 2x of 60 x 40, through the link

        const QString kept = dir.filePath("kept.png");
        {
            QFile file(kept);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("the teacher's slide");
        }
        QVERIFY(::chmod(QFile::encodeName(kept).constData(), 0444) == 0);
        QVERIFY(!saveWidgetFigure(&widget, kept, &error));
        QVERIFY2(error.contains("read-only") && error.contains("kept.png"), qPrintable(error));
        QCOMPARE(testing::fileBytes(kept), QByteArray("the teacher's slide"));
    }
};

QTEST_MAIN(FigureExportTest)
#include "FigureExportTest.moc"
