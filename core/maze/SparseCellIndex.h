#pragma once
// Items (obstacles, by their index) filed under the square cells of an unbounded uniform grid that
// they come near, for the neighbour queries of the narrow-passage search: which obstacles may be
// close to each other, and which lie near a point or a short segment. The filing is one sorted
// array of (cell, item), so empty space costs nothing and a maze of any extent is indexed in
// O(n log n) of its obstacles' lengths over the cell size. (The physics' StaticShapeIndex is a
// dense grid of Box2D shapes over the maze's bounds; this one must also take a kilometre-long
// diagonal wall without filing the cells of its bounding box.)

#include "core/common/Geometry.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace qnav {

class SparseCellIndex {
  public:
    /// Cells of side `cellM` (metres), cell (0, 0) with its lower corner at the origin.
    explicit SparseCellIndex(double cellM);

    /// Files `item` under every cell that holds a point within `reachM` of the segment [a, b]
    /// (a point: a == b), and maybe a few more.
    void addSegment(std::int32_t item, const Vec2& a, const Vec2& b, double reachM);
    /// Files `item` under every cell that the rectangle [lowM, highM] overlaps; a rectangle of
    /// more than kMaxAreaCells cells is instead visited by every query.
    void addArea(std::int32_t item, const Vec2& lowM, const Vec2& highM);
    /// Sorts the filing: call it once, after the last add and before the first query.
    void finish();

    /// Calls `visit(item)` once for every item filed under a cell that the rectangle [lowM, highM]
    /// overlaps (and every item of a huge area).
    template <typename Visit>
    void forEachItemNear(const Vec2& lowM, const Vec2& highM, Visit&& visit) const {
        ++query_;
        auto once = [&](std::int32_t item) {
            auto& seen = seenInQuery_[static_cast<std::size_t>(item)];
            if (seen != query_) {
                seen = query_;
                visit(item);
            }
        };
        for (const std::int32_t item : everywhere_)
            once(item);
        const auto [x0, y0] = cellOf(lowM);
        const auto [x1, y1] = cellOf(highM);
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x)
                for (auto [it, end] = cellEntries(x, y); it != end; ++it)
                    once(it->second);
    }

    /// Every pair of distinct items filed under a common cell, each pair once, smaller item
    /// first, in increasing order.
    std::vector<std::pair<std::int32_t, std::int32_t>> pairsSharingACell() const;

    /// Largest area filed cell by cell.
    static constexpr std::int64_t kMaxAreaCells = 4096;

  private:
    using Entry = std::pair<std::uint64_t, std::int32_t>;  ///< (cell key, item)
    std::pair<std::int64_t, std::int64_t> cellOf(const Vec2& pointM) const;
    static std::uint64_t keyOf(std::int64_t x, std::int64_t y);
    void addCells(std::int32_t item, std::int64_t x0, std::int64_t y0, std::int64_t x1,
                  std::int64_t y1);
    std::pair<std::vector<Entry>::const_iterator, std::vector<Entry>::const_iterator> cellEntries(
        std::int64_t x, std::int64_t y) const;

    double cellM_;
    std::vector<Entry> entries_;
    std::vector<std::int32_t> everywhere_;
    /// Per item, the query that last visited it (so that a query visits each item once).
    mutable std::vector<std::uint32_t> seenInQuery_;
    mutable std::uint32_t query_ = 0;
};

}  // namespace qnav
