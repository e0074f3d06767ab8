// The chart downsampler keeps every column's minimum and maximum, whatever the length.
#include "widgets/MinMaxDownsampler.h"

#include <QtTest>

#include <cmath>

using namespace qnav;

class MinMaxDownsamplerTest : public QObject {
    Q_OBJECT
  private slots:
    void shortSeriesAreKeptWhole() {
        MinMaxDownsampler d(64);
        for (int i = 0; i < 10; ++i)
            d.append(i * 0.5);
        const auto points = d.points();
        QCOMPARE(points.size(), 10);
        QCOMPARE(points.front(), QPointF(1, 0.0));
        QCOMPARE(points.back(), QPointF(10, 4.5));
    }

    void aMillionSamplesKeepTheirExtremesAndSpikes() {
        MinMaxDownsampler d(1024);
        constexpr int n = 1'000'000;
        for (int i = 0; i < n; ++i) {
            double v = std::sin(i * 1e-4);
            if (i == 123'457)
                v = 50.0;  // one spike up
            if (i == 876'543)
                v = -40.0;  // one spike down
            d.append(v);
        }
        QCOMPARE(d.sampleCount(), std::size_t(n));
        QVERIFY(d.bucketCount() <= 1024);
        const auto points = d.points();
        QVERIFY(points.size() <= 2048);
        double lo = 1e9, hi = -1e9;
        for (qsizetype i = 0; i < points.size(); ++i) {
            lo = std::min(lo, points[i].y());
            hi = std::max(hi, points[i].y());
            if (i > 0)
                QVERIFY(points[i].x() >= points[i - 1].x());  // in step order
        }
        QCOMPARE(hi, 50.0);
        QCOMPARE(lo, -40.0);
        QCOMPARE(d.maximum(), 50.0);
        QCOMPARE(d.minimum(), -40.0);
        // The spikes sit at their own steps (1-based x).
        bool spikeAtItsStep = false;
        for (const auto& p : points)
            spikeAtItsStep = spikeAtItsStep || (p.y() == 50.0 && p.x() == 123'458.0);
        QVERIFY(spikeAtItsStep);
    }

    void everyBucketHoldsItsOwnExtremes() {
        // Compare with a brute-force min/max over the same bucket boundaries.
        MinMaxDownsampler d(16);
        std::vector<double> values;
        for (int i = 0; i < 1000; ++i)
            values.push_back(std::fmod(i * 7.31, 13.0) - (i % 97 == 0 ? 20 : 0));
        for (double v : values)
            d.append(v);
        const std::size_t per = d.samplesPerBucket();
        const auto points = d.points();
        for (std::size_t b = 0; b * per < values.size(); ++b) {
            double lo = 1e9, hi = -1e9;
            for (std::size_t i = b * per; i < std::min(values.size(), (b + 1) * per); ++i) {
                lo = std::min(lo, values[i]);
                hi = std::max(hi, values[i]);
            }
            bool foundLo = false, foundHi = false;
            for (const auto& p : points) {
                const auto index = static_cast<std::size_t>(p.x()) - 1;
                if (index / per != b)
                    continue;
                foundLo = foundLo || p.y() == lo;
                foundHi = foundHi || p.y() == hi;
            }
            QVERIFY2(foundLo && foundHi, qPrintable(QString("bucket %1").arg(b)));
        }
    }

    void clearStartsOver() {
        MinMaxDownsampler d(8);
        for (int i = 0; i < 100; ++i)
            d.append(i);
        d.clear();
        QCOMPARE(d.sampleCount(), std::size_t(0));
        QVERIFY(d.points().isEmpty());
        d.append(3);
        QCOMPARE(d.points().size(), 1);
    }
};

QTEST_MAIN(MinMaxDownsamplerTest)
#include "MinMaxDownsamplerTest.moc"
