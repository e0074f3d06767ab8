#pragma once
// The state encoders a Q-table file may be read for: one of each encoding, at the defaults.

#include "core/learning/StateEncoder.h"
#include "core/params/SimulationParams.h"

#include <array>

namespace qnav::fuzz {

inline const std::array<StateEncoder, 3>& everyEncoder() {
    static const SimulationParams defaults;
    static const std::array<StateEncoder, 3> encoders{
        StateEncoder(StateEncoding::Rank, defaults.subHealthMm, defaults.farMm),
        StateEncoder(StateEncoding::RankHealth, defaults.subHealthMm, defaults.farMm),
        StateEncoder(StateEncoding::Binned, defaults.subHealthMm, defaults.farMm)};
    return encoders;
}

}  // namespace qnav::fuzz
