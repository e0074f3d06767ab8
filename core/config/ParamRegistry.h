#pragma once
// The one list of parameter keys: their unit, meaning in the paper, bounds and how to read and
// write them as text. The CLI's --set and config files, summary.json's "params",
// docs/parameters.md's table and the GUI's parameter dock all come from it, so a key cannot exist
// in one and not the others.

#include "core/common/Issues.h"
#include "core/params/SimulationParams.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace qnav {

/// When a change of a parameter acts on a running simulation (Simulation::updateParams). Each key
/// declares its own, and tests/core/config/ParamTimingTest.cpp checks every key's by running a
/// simulation with and without the change.
enum class ParamTiming {
    Now,          ///< from the next decision, sensing or move
    NextEpisode,  ///< from the next episode's fresh physics world (the current one keeps its own)
    AfterReset,   ///< only a new learning run reads it (Reset learning)
};

struct ParamSpec {
    enum class Kind { Real, Integer, Choice, Boolean };
    std::string key;
    /// The name a student reads, e.g. "Learning rate η" (UTF-8).
    std::string displayName;
    Kind kind = Kind::Real;
    std::string unit;   ///< "mm", "deg", "" ...
    std::string group;  ///< "learning", "states and rewards", "actions", "sensing", "episodes"
    std::string description;  ///< what it means, with the paper's value where it has one
    double minimum = 0.0;     ///< Real/Integer bounds
    double maximum = 0.0;
    bool minimumInclusive = true;
    bool maximumInclusive = true;
    std::vector<std::string> choices;  ///< for Choice
    /// Digits after the decimal point that show a Real's usual values (0 for millimetres).
    int decimals = 0;
    ParamTiming timing = ParamTiming::Now;
    std::function<std::string(const SimulationParams&)> get;
    /// `params` with `text` parsed and stored, or an error placed at the key.
    std::function<Result<SimulationParams>(SimulationParams params, const std::string& text)> set;
    /// The value as JSON (number, string or boolean).
    std::function<nlohmann::json(const SimulationParams&)> toJson;
    /// The bounds as an interval or set, "(0, 1]" (the CLI's form).
    std::string boundsText() const;
    /// The bounds in words, with the unit: "above 0, up to 1", "0 to 100000 mm",
    /// "a whole number from 1 to 15", "one of boltzmann, epsilon_greedy".
    std::string rangeText() const;
};

/// The words of a timing: "now", "from the next episode", "after Reset learning".
std::string timingText(ParamTiming timing);

const std::vector<ParamSpec>& parameterSpecs();
/// The keys of `timing` in which `edited` differs from `applied`, in registry order: e.g. the
/// AfterReset keys edited since the learning run began (Simulation::learningRunParams()), or the
/// NextEpisode keys edited since the episode began (Simulation::episodeParams()).
std::vector<const ParamSpec*> changedKeys(const SimulationParams& applied,
                                          const SimulationParams& edited, ParamTiming timing);
const ParamSpec* findParameter(const std::string& key);

/// `params` with `key` set from `text`, or the error: "unknown parameter ..." (no place), or the
/// value's problem placed at the key.
Result<SimulationParams> setParameter(SimulationParams params, const std::string& key,
                                      const std::string& text);
/// Same from a JSON value (numbers, strings and booleans accepted where they fit).
Result<SimulationParams> setParameterJson(SimulationParams params, const std::string& key,
                                          const nlohmann::json& value);

/// Every key with its value, in registry order, plus "rewards".
nlohmann::json paramsToJson(const SimulationParams& params);

/// Rewards as {"health": {"123": [L, R, F], ...}, "sub_health": {...}}.
nlohmann::json rewardsToJson(const RewardTables& tables);
/// `tables` with the rewards of `value` (that form) read over them; rows that are absent keep
/// their value. Errors are placed by JSON pointer within `value` ("/health/123/1").
Result<RewardTables> rewardsFromJson(const nlohmann::json& value, RewardTables tables);

}  // namespace qnav
