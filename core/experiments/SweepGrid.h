#pragma once
// The grid of a parameter sweep: one to three parameter keys, each with its values, as
// `qnav-cli sweep --grid KEY=A:B:STEP` (an inclusive range) or `--grid KEY=v1,v2,...` (a list)
// gives them. A cell is one value of each key; cells are numbered with the first key varying
// slowest:
//
//   --grid eta=0.1:0.5:0.2 --grid beta=0,0.5   ->   cell 0: eta 0.1 beta 0    cell 1: eta 0.1 beta
//   0.5
//                                                   cell 2: eta 0.3 beta 0    ...  cell 5: eta 0.5
//                                                   beta 0.5

#include "core/common/Issues.h"
#include "core/params/SimulationParams.h"

#include <cstddef>
#include <string>
#include <vector>

namespace qnav {

/// Most keys a sweep varies at once (a heat map, with one panel per value of a third).
inline constexpr std::size_t kMaxSweepKeys = 3;
/// Most values one key takes.
inline constexpr std::size_t kMaxSweepValues = 1000;

/// One varied parameter: its registry key and its values as the registry reads them.
struct SweepAxis {
    std::string key;
    std::vector<std::string> values;
    bool operator==(const SweepAxis&) const = default;
};

/// Reads "KEY=A:B:STEP" or "KEY=v1,v2,...". Every value is checked against the parameter
/// registry (unknown key, a value outside the key's range, a word for a number: an error). Range
/// values are A, A + STEP, ... up to B, written with the decimals the text gives, so 0.1:0.9:0.2
/// is 0.1, 0.3, 0.5, 0.7, 0.9 and never 0.30000000000000004.
Result<SweepAxis> parseSweepAxis(const std::string& text);

class SweepGrid {
  public:
    SweepGrid() = default;
    /// Checks the keys are distinct and at most kMaxSweepKeys.
    static Result<SweepGrid> make(std::vector<SweepAxis> axes);

    const std::vector<SweepAxis>& axes() const { return axes_; }
    std::size_t cellCount() const;
    /// The value index of each axis in cell `cell`.
    std::vector<std::size_t> valueIndices(std::size_t cell) const;
    /// The value of each axis in cell `cell`.
    std::vector<std::string> cellValues(std::size_t cell) const;
    /// `base` with the cell's values set (each checked when the grid was made).
    SimulationParams cellParams(const SimulationParams& base, std::size_t cell) const;

  private:
    std::vector<SweepAxis> axes_;
};

}  // namespace qnav
