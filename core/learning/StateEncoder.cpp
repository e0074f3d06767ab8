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

std::string stateVectorText(std::string_view label) {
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
            return 27;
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
            return 9 * level(d.leftMm) + 3 * level(d.rightMm) + level(d.frontMm);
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
            constexpr char levels[3] = {'n', 'm', 'f'};
            return {levels[index / 9], levels[(index / 3) % 3], levels[index % 3]};
        }
    }
    return {};
}

}  // namespace qnav
