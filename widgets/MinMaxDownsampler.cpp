#include "widgets/MinMaxDownsampler.h"

#include <algorithm>

namespace qnav {

MinMaxDownsampler::MinMaxDownsampler(std::size_t maxBuckets)
    : maxBuckets_(std::max<std::size_t>(2, maxBuckets)) {
    buckets_.reserve(maxBuckets_ + 1);
}

void MinMaxDownsampler::clear() {
    buckets_.clear();
    samplesPerBucket_ = 1;
    count_ = 0;
    minimum_ = maximum_ = 0.0;
}

void MinMaxDownsampler::append(double value) {
    const std::uint64_t index = count_;
    if (count_ == 0)
        minimum_ = maximum_ = value;
    minimum_ = std::min(minimum_, value);
    maximum_ = std::max(maximum_, value);
    if (count_ % samplesPerBucket_ == 0) {
        if (buckets_.size() == maxBuckets_)
            mergePairs();
    }
    // After a merge the last bucket may have room again; start a new one only on a boundary.
    if (buckets_.empty() || index / samplesPerBucket_ >= buckets_.size()) {
        buckets_.push_back({value, value, index, index});
    } else {
        Bucket& b = buckets_.back();
        if (value < b.min) {
            b.min = value;
            b.minIndex = index;
        }
        if (value > b.max) {
            b.max = value;
            b.maxIndex = index;
        }
    }
    ++count_;
}

void MinMaxDownsampler::mergePairs() {
    std::vector<Bucket> merged;
    merged.reserve(maxBuckets_ + 1);
    for (std::size_t i = 0; i < buckets_.size(); i += 2) {
        Bucket b = buckets_[i];
        if (i + 1 < buckets_.size()) {
            const Bucket& c = buckets_[i + 1];
            if (c.min < b.min) {
                b.min = c.min;
                b.minIndex = c.minIndex;
            }
            if (c.max > b.max) {
                b.max = c.max;
                b.maxIndex = c.maxIndex;
            }
        }
        merged.push_back(b);
    }
    buckets_ = std::move(merged);
    samplesPerBucket_ *= 2;
}

QList<QPointF> MinMaxDownsampler::points(double xOffset) const {
    QList<QPointF> out;
    out.reserve(static_cast<qsizetype>(buckets_.size() * 2));
    for (const Bucket& b : buckets_) {
        const double xMin = static_cast<double>(b.minIndex) + 1.0 + xOffset;
        const double xMax = static_cast<double>(b.maxIndex) + 1.0 + xOffset;
        if (b.minIndex == b.maxIndex) {
            out.append({xMin, b.min});
        } else if (b.minIndex < b.maxIndex) {
            out.append({xMin, b.min});
            out.append({xMax, b.max});
        } else {
            out.append({xMax, b.max});
            out.append({xMin, b.min});
        }
    }
    return out;
}

}  // namespace qnav
