#pragma once
// The learning curve's points: one per finished episode (its number, its steps, escaped or not)
// while there are at most maxBuckets of them, then buckets of 2, 4, 8... neighbouring episodes,
// each drawn by its shortest and its longest episode, so that an hour-long run's hundreds of
// thousands of episodes cost a fixed memory and what a thousand cost to draw, and every spike
// (a long episode among short ones) still shows. The same min/max idea as MinMaxDownsampler;
// written apart because each kept point carries its episode's outcome.

#include <cstddef>
#include <vector>

namespace qnav {

struct EpisodePoint {
    int episode = 0;
    int steps = 0;
    bool escaped = false;
    bool operator==(const EpisodePoint&) const = default;
};

class EpisodeOutcomes {
  public:
    explicit EpisodeOutcomes(std::size_t maxBuckets = 1024);

    /// The next finished episode (in episode order).
    void append(const EpisodePoint& point);
    void clear();
    /// Episodes appended.
    std::size_t count() const { return count_; }
    std::size_t episodesPerBucket() const { return perBucket_; }
    /// The points to draw in episode order: every episode while each bucket holds one, then each
    /// bucket's shortest and longest (one point when they are the same episode).
    std::vector<EpisodePoint> points() const;
    /// The most steps of any episode appended (0 when none).
    int mostSteps() const { return mostSteps_; }

  private:
    struct Bucket {
        EpisodePoint shortest;
        EpisodePoint longest;
    };
    void mergePairs();

    std::size_t maxBuckets_;
    std::size_t perBucket_ = 1;
    std::size_t count_ = 0;
    int mostSteps_ = 0;
    std::vector<Bucket> buckets_;
};

}  // namespace qnav
