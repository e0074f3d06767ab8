#include "widgets/charts/EpisodeOutcomes.h"

#include <algorithm>

namespace qnav {

EpisodeOutcomes::EpisodeOutcomes(std::size_t maxBuckets)
    : maxBuckets_(std::max<std::size_t>(maxBuckets, 2)) {}

void EpisodeOutcomes::clear() {
    perBucket_ = 1;
    count_ = 0;
    mostSteps_ = 0;
    buckets_.clear();
}

void EpisodeOutcomes::append(const EpisodePoint& point) {
    if (count_ == buckets_.size() * perBucket_) {  // the last bucket is full
        if (buckets_.size() == maxBuckets_)
            mergePairs();
    }
    if (count_ == buckets_.size() * perBucket_) {
        buckets_.push_back({point, point});
    } else {
        Bucket& last = buckets_.back();
        // Ties keep the earlier episode: the picture does not change as equal ones come.
        if (point.steps < last.shortest.steps)
            last.shortest = point;
        if (point.steps > last.longest.steps)
            last.longest = point;
    }
    ++count_;
    mostSteps_ = std::max(mostSteps_, point.steps);
}

void EpisodeOutcomes::mergePairs() {
    std::vector<Bucket> merged;
    merged.reserve(maxBuckets_ / 2 + 1);
    for (std::size_t i = 0; i < buckets_.size(); i += 2) {
        Bucket b = buckets_[i];
        if (i + 1 < buckets_.size()) {
            const Bucket& next = buckets_[i + 1];
            if (next.shortest.steps < b.shortest.steps)
                b.shortest = next.shortest;
            if (next.longest.steps > b.longest.steps)
                b.longest = next.longest;
        }
        merged.push_back(b);
    }
    buckets_ = std::move(merged);
    perBucket_ *= 2;
}

std::vector<EpisodePoint> EpisodeOutcomes::points() const {
    std::vector<EpisodePoint> out;
    out.reserve(buckets_.size() * 2);
    for (const Bucket& b : buckets_) {
        if (b.shortest.episode == b.longest.episode) {
            out.push_back(b.shortest);
        } else if (b.shortest.episode < b.longest.episode) {
            out.push_back(b.shortest);
            out.push_back(b.longest);
        } else {
            out.push_back(b.longest);
            out.push_back(b.shortest);
        }
    }
    return out;
}

}  // namespace qnav
