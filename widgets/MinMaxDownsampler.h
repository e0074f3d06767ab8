#pragma once
// Keeps a long series (one value per step, up to millions) as at most `maxBuckets` buckets, each
// with the minimum and maximum of its samples and where they occurred. Appending is O(1)
// amortised: when the buckets are full, neighbours merge and each bucket covers twice as many
// steps. points() gives two points per bucket (min and max in step order), so a chart with
// about two points per pixel column shows every spike, and QLineSeries::replace() stays fast.

#include <QList>
#include <QPointF>

#include <cstdint>
#include <vector>

namespace qnav {

class MinMaxDownsampler {
  public:
    explicit MinMaxDownsampler(std::size_t maxBuckets = 1024);

    void append(double value);
    void clear();
    std::size_t sampleCount() const { return count_; }
    std::size_t bucketCount() const { return buckets_.size(); }
    std::size_t samplesPerBucket() const { return samplesPerBucket_; }
    double minimum() const { return minimum_; }
    double maximum() const { return maximum_; }

    /// The points to draw, x = 1-based sample index + `xOffset`, in increasing x.
    QList<QPointF> points(double xOffset = 0.0) const;

  private:
    struct Bucket {
        double min;
        double max;
        std::uint64_t minIndex;
        std::uint64_t maxIndex;
    };
    void mergePairs();
    std::size_t maxBuckets_;
    std::size_t samplesPerBucket_ = 1;
    std::size_t count_ = 0;
    std::vector<Bucket> buckets_;
    double minimum_ = 0.0;
    double maximum_ = 0.0;
};

}  // namespace qnav
