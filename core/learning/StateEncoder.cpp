#include "core/learning/StateEncoder.h"

#include "core/common/NameTable.h"

#include <algorithm>

namespace qnav {

std::array<int, 3> rankVector(const GroupedDistances& d) {
    const std::array<double, 3> values{d.leftMm, d.rightMm, d.frontMm};
    std::array<int, 3> ranks{};
    for (int i = 0; i < 3; ++i) {
        int rank = 1;
        for (int j = 0; j < 3; ++j) {
            // j ranks below i when it is smaller, or equal and earlier in left, right, front.
            if (values[j] < values[i] || (values[j] == values[i] && j < i))
                ++rank;
        }
        ranks[i] = rank;
    }
    return ranks;
}

int rankStateIndex(const GroupedDistances& d) {
    const auto r = rankVector(d);
    // Canonical order is lexicographic in the vector, so the index follows from two digits.
    const int first = r[0] - 1;              // 0, 1, 2
    const int second = r[1] > r[2] ? 1 : 0;  // the smaller remaining digit first
    return first * 2 + second;
}

namespace {

constexpr std::array<char, 3> kLevelLetters{'n', 'm', 'f'};

/// The binned states in order: each (levels, rank state) pair whose ranks keep the levels' order
/// (a direction on a lower level is nearer, so it has the smaller rank). A level triple is
/// 9 * left + 3 * right + front.
struct BinnedStates {
    std::array<std::array<int, kRankStateCount>, 27> index{};  ///< -1 where none
    std::array<int, kBinnedStateCount> levels{};
    std::array<int, kBinnedStateCount> rank{};
    constexpr BinnedStates() {
        int count = 0;
        for (int triple = 0; triple < 27; ++triple) {
            const std::array<int, 3> level{triple / 9, (triple / 3) % 3, triple % 3};
            for (int r = 0; r < kRankStateCount; ++r) {
                const std::string_view digits = kRankStateLabels[static_cast<std::size_t>(r)];
                bool keepsOrder = true;
                for (std::size_t i = 0; i < 3; ++i)
                    for (std::size_t j = 0; j < 3; ++j)
                        if (level[i] < level[j] && digits[i] > digits[j])
                            keepsOrder = false;
                index[static_cast<std::size_t>(triple)][static_cast<std::size_t>(r)] =
                    keepsOrder ? count : -1;
                if (keepsOrder) {
                    levels[static_cast<std::size_t>(count)] = triple;
                    rank[static_cast<std::size_t>(count)] = r;
                    ++count;
                }
            }
        }
    }
};
constexpr BinnedStates kBinnedStates{};
static_assert(kBinnedStates.levels[kBinnedStateCount - 1] == 26 &&
                  kBinnedStates.rank[kBinnedStateCount - 1] == kRankStateCount - 1,
              "6 triples of distinct levels, 18 with one tie (2 orders each), 3 all tied (6 each)");

}  // namespace

std::string stateVectorText(std::string_view label) {
    const bool binned =
        label.size() == 6 && std::string_view("nmf").find(label[0]) != std::string_view::npos;
    if (binned)
        return std::string{label[0], ' ', label[1], ' ', label[2], ' '} +
               stateVectorText(label.substr(3));
    const bool rankDigits =
        label.size() >= 3 &&
        std::all_of(label.begin(), label.begin() + 3, [](char c) { return c >= '1' && c <= '3'; });
    if (rankDigits) {
        std::string out{'[', label[0], ' ', label[1], ' ', label[2], ']'};
        if (label.size() == 4)
            out += label[3] == 's' ? " sub" : " health";
        return out;
    }
    std::string out;
    for (char c : label) {
        if (!out.empty())
            out += ' ';
        out += c;
    }
    return out;
}

std::optional<int> rankStateFromLabel(std::string_view label) {
    for (int i = 0; i < kRankStateCount; ++i)
        if (kRankStateLabels[static_cast<std::size_t>(i)] == label)
            return i;
    return std::nullopt;
}

namespace {
constexpr auto kEncodingNames = makeNameTable<StateEncoding>(
    std::pair{StateEncoding::Rank, "rank"}, std::pair{StateEncoding::RankHealth, "rank_health"},
    std::pair{StateEncoding::Binned, "binned"});
}  // namespace

std::string_view encodingName(StateEncoding e) {
    return kEncodingNames.name(e);
}

StateEncoder::StateEncoder(StateEncoding encoding, double subHealthMm, double farMm)
    : encoding_(encoding), subHealthMm_(subHealthMm), farMm_(farMm) {}

int StateEncoder::stateCount() const {
    switch (encoding_) {
        case StateEncoding::Rank:
            return kRankStateCount;
        case StateEncoding::RankHealth:
            return 2 * kRankStateCount;
        case StateEncoding::Binned:
            return kBinnedStateCount;
    }
    return kRankStateCount;
}

int StateEncoder::level(double distanceMm) const {
    return distanceMm < subHealthMm_ ? 0 : (distanceMm < farMm_ ? 1 : 2);
}

int StateEncoder::encode(const GroupedDistances& d) const {
    switch (encoding_) {
        case StateEncoding::Rank:
            return rankStateIndex(d);
        case StateEncoding::RankHealth:
            return rankStateIndex(d) + (d.minimumMm() < subHealthMm_ ? kRankStateCount : 0);
        case StateEncoding::Binned:
            return kBinnedStates.index[static_cast<std::size_t>(
                9 * level(d.leftMm) + 3 * level(d.rightMm) + level(d.frontMm))]
                                      [static_cast<std::size_t>(rankStateIndex(d))];
    }
    return 0;
}

std::string StateEncoder::label(int index) const {
    switch (encoding_) {
        case StateEncoding::Rank:
            return std::string(kRankStateLabels[static_cast<std::size_t>(index)]);
        case StateEncoding::RankHealth:
            return std::string(
                       kRankStateLabels[static_cast<std::size_t>(index % kRankStateCount)]) +
                   (index >= kRankStateCount ? "s" : "h");
        case StateEncoding::Binned: {
            const int triple = kBinnedStates.levels[static_cast<std::size_t>(index)];
            const auto letter = [](int level) {
                return kLevelLetters[static_cast<std::size_t>(level)];
            };
            return std::string{letter(triple / 9), letter((triple / 3) % 3), letter(triple % 3)} +
                   std::string(kRankStateLabels[static_cast<std::size_t>(
                       kBinnedStates.rank[static_cast<std::size_t>(index)])]);
        }
    }
    return {};
}

}  // namespace qnav
