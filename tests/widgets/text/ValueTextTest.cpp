// Values in the window: fixed decimals in the user's format within the normal range, at most
// nine characters beyond it, whatever finite value a table holds.
#include "widgets/text/ValueText.h"

#include <QtTest>

#include <limits>

using namespace qnav;

class ValueTextTest : public QObject {
    Q_OBJECT
  private slots:
    void init() { QLocale::setDefault(QLocale::c()); }
    void cleanup() { QLocale::setDefault(QLocale::system()); }

    void normalValuesKeepTheirDecimals() {
        QCOMPARE(valueText(6.084), QString("6.08"));
        QCOMPARE(valueText(-0.5, 3), QString("-0.500"));
        QCOMPARE(valueText(99999.994), QString("99999.99"));
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QCOMPARE(valueText(6.084), QString("6,08"));
    }

    void hugeAndTinyEndsStayShort() {
        const double largest = std::numeric_limits<double>::max();
        QCOMPARE(valueText(1e308), QString("1e+308"));
        QCOMPARE(valueText(1.23e308), QString("1.2e+308"));
        for (double v : {largest, -largest, 1e5, -3.3e17, 1e300, -1e-300,
                         std::numeric_limits<double>::infinity()})
            QVERIFY2(valueText(v).size() <= 9, qPrintable(valueText(v)));
        QCOMPARE(valueText(1e-300), QString("0.00"));  // a tiny value is near zero, as shown
    }
};

QTEST_MAIN(ValueTextTest)
#include "ValueTextTest.moc"
