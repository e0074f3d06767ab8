#include "core/maze/SparseCellIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qnav {

namespace {
/// Cell coordinates are kept within this, so that a point far outside any maze (the editor
/// allows it) cannot overflow the key.
constexpr double kMaxCellCoordinate = 1 << 30;
}  // namespace

SparseCellIndex::SparseCellIndex(double cellM) : cellM_(cellM) {}

std::pair<std::int64_t, std::int64_t> SparseCellIndex::cellOf(const Vec2& pointM) const {
    auto cell = [this](double v) {
        return static_cast<std::int64_t>(
            std::clamp(std::floor(v / cellM_), -kMaxCellCoordinate, kMaxCellCoordinate));
    };
    return {cell(pointM.x()), cell(pointM.y())};
}

std::uint64_t SparseCellIndex::keyOf(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
           static_cast<std::uint32_t>(y);
}

void SparseCellIndex::addCells(std::int32_t item, std::int64_t x0, std::int64_t y0, std::int64_t x1,
                               std::int64_t y1) {
    for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x)
            entries_.emplace_back(keyOf(x, y), item);
    if (static_cast<std::size_t>(item) >= seenInQuery_.size())
        seenInQuery_.resize(static_cast<std::size_t>(item) + 1, 0);
}

void SparseCellIndex::addSegment(std::int32_t item, const Vec2& a, const Vec2& b, double reachM) {
    // Samples every half cell along the segment; a point within reachM of the segment is within
    // reachM + a quarter cell of a sample, so the square of that half side around each sample
    // holds it. Duplicates go in finish().
    const double stepM = cellM_ / 2.0;
    const double length = (b - a).norm();
    const auto samples = static_cast<std::int64_t>(std::ceil(length / stepM));
    const double halfSide = reachM + stepM / 2.0;
    for (std::int64_t k = 0; k <= samples; ++k) {
        const Vec2 p = samples == 0
                           ? a
                           : a + (b - a) * (static_cast<double>(k) / static_cast<double>(samples));
        const auto [x0, y0] = cellOf(p - Vec2::Constant(halfSide));
        const auto [x1, y1] = cellOf(p + Vec2::Constant(halfSide));
        addCells(item, x0, y0, x1, y1);
    }
}

void SparseCellIndex::addArea(std::int32_t item, const Vec2& lowM, const Vec2& highM) {
    const auto [x0, y0] = cellOf(lowM);
    const auto [x1, y1] = cellOf(highM);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > kMaxAreaCells) {
        everywhere_.push_back(item);
        if (static_cast<std::size_t>(item) >= seenInQuery_.size())
            seenInQuery_.resize(static_cast<std::size_t>(item) + 1, 0);
        return;
    }
    addCells(item, x0, y0, x1, y1);
}

void SparseCellIndex::finish() {
    std::sort(entries_.begin(), entries_.end());
    entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
}

std::pair<std::vector<SparseCellIndex::Entry>::const_iterator,
          std::vector<SparseCellIndex::Entry>::const_iterator>
SparseCellIndex::cellEntries(std::int64_t x, std::int64_t y) const {
    const std::uint64_t key = keyOf(x, y);
    const auto begin = std::lower_bound(entries_.begin(), entries_.end(),
                                        Entry{key, std::numeric_limits<std::int32_t>::min()});
    auto end = begin;
    while (end != entries_.end() && end->first == key)
        ++end;
    return {begin, end};
}

std::vector<std::pair<std::int32_t, std::int32_t>> SparseCellIndex::pairsSharingACell() const {
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (auto first = entries_.begin(); first != entries_.end();) {
        auto last = first;
        while (last != entries_.end() && last->first == first->first)
            ++last;
        // One cell's items, in increasing order.
        for (auto i = first; i != last; ++i)
            for (auto j = i + 1; j != last; ++j)
                pairs.emplace_back(i->second, j->second);
        first = last;
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
}

}  // namespace qnav
