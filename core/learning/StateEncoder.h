#pragma once
// Turns the three grouped distances into a discrete state.
//
// rank (the paper): s = [left right front] as ranks, 1 = smallest distance, 3 = largest. The six
// states are indexed in the canonical order 123, 132, 213, 231, 312, 321. Ties: equal distances
// are ranked in the order left, right, front (the earlier direction gets the smaller rank), so
// (500, 500, 900) is [1 2 3] and (700, 700, 700) is [1 2 3].
//
// rank_health: the rank state and whether the observation is sub-health (12 states: the six
// health states 123h..321h, then the six sub-health ones 123s..321s).
//
// binned: each distance in three absolute levels (n)ear < subhealth_mm <= (m)id < far_mm <= (f)ar,
// and the rank order where levels tie: 60 states, labelled by the levels of left, right, front
// and the rank state ("mmf213": left and right both mid, the right one the smaller). The levels
// alone (27 states) cannot say which of two mid distances is the larger, which is what the
// paper's rewards are made of (they are indexed by the rank state): in the spiral's corridors
// most places are "mmm", and a learner whose state cannot tell its rewards apart learns their
// average. The rank part makes every binned state a refinement of one rank state. States are
// ordered by their levels (left, right, front, each n < m < f), then by the rank state.

#include "core/common/GroupedDistances.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace qnav {

inline constexpr int kRankStateCount = 6;
/// Binned states: the level triples (27) with each rank order their ties allow.
inline constexpr int kBinnedStateCount = 60;
/// The canonical labels, in row order.
inline constexpr std::array<std::string_view, kRankStateCount> kRankStateLabels{
    "123", "132", "213", "231", "312", "321"};

/// The rank vector [left right front] for the distances.
std::array<int, 3> rankVector(const GroupedDistances& d);
/// Canonical index (0..5) of the rank state of the distances.
int rankStateIndex(const GroupedDistances& d);
/// Canonical index of a label such as "132", or nothing.
std::optional<int> rankStateFromLabel(std::string_view label);

enum class StateEncoding { Rank, RankHealth, Binned };
/// A state label as the paper writes the vector: "[1 3 2]" for "132", "[1 3 2] sub" for "132s",
/// "[1 3 2] health" for "132h", and for binned labels the levels spaced out before the rank
/// vector ("m m f [2 1 3]" for "mmf213").
std::string stateVectorText(std::string_view encoderLabel);

std::string_view encodingName(StateEncoding e);

class StateEncoder {
  public:
    StateEncoder(StateEncoding encoding, double subHealthMm, double farMm);
    StateEncoding encoding() const { return encoding_; }
    double subHealthMm() const { return subHealthMm_; }  ///< rank_health, binned: near below it
    double farMm() const { return farMm_; }              ///< binned: far from it
    int stateCount() const;
    int encode(const GroupedDistances& d) const;
    /// The label of state `index`: "132", "132h", "nmf123".
    std::string label(int index) const;

  private:
    int level(double distanceMm) const;
    StateEncoding encoding_;
    double subHealthMm_;
    double farMm_;
};

}  // namespace qnav
