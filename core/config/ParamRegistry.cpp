#include "core/config/ParamRegistry.h"

#include "core/common/NumberFormat.h"
#include "core/common/Translatable.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace qnav {

namespace {

using json = nlohmann::json;

std::optional<double> parseReal(const std::string& text) {
    double value = 0.0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<long long> parseInteger(const std::string& text) {
    long long value = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end)
        return std::nullopt;
    return value;
}

bool withinBounds(const ParamSpec& spec, double v) {
    const bool lowOk = spec.minimumInclusive ? v >= spec.minimum : v > spec.minimum;
    const bool highOk = spec.maximumInclusive ? v <= spec.maximum : v < spec.maximum;
    return lowOk && highOk;
}

/// What every kind of key shares: its names, group, meaning and when it acts.
struct Names {
    std::string key;
    std::string displayName;
    std::string group;
    std::string description;
    ParamTiming timing = ParamTiming::Now;
};

ParamSpec named(Names names, ParamSpec::Kind kind) {
    ParamSpec spec;
    spec.key = std::move(names.key);
    spec.displayName = std::move(names.displayName);
    spec.group = std::move(names.group);
    spec.description = std::move(names.description);
    spec.timing = names.timing;
    spec.kind = kind;
    return spec;
}

ParamSpec real(Names names, std::string unit, int decimals, double lo, bool loIn, double hi,
               bool hiIn, double SimulationParams::*member) {
    ParamSpec spec = named(std::move(names), ParamSpec::Kind::Real);
    spec.unit = std::move(unit);
    spec.decimals = decimals;
    spec.minimum = lo;
    spec.minimumInclusive = loIn;
    spec.maximum = hi;
    spec.maximumInclusive = hiIn;
    spec.get = [member](const SimulationParams& p) { return formatNumber(p.*member); };
    spec.toJson = [member](const SimulationParams& p) { return json(p.*member); };
    spec.set = [member, spec](SimulationParams p,
                              const std::string& text) -> Result<SimulationParams> {
        const auto value = parseReal(text);
        if (!value)
            return errorAt(spec.key, "expected a finite number, got \"" + text + "\"");
        if (!withinBounds(spec, *value))
            return errorAt(spec.key, "value " + text + " is outside " + spec.boundsText());
        p.*member = *value;
        return p;
    };
    return spec;
}

template <typename Int>
ParamSpec integer(Names names, std::string unit, double lo, double hi,
                  Int SimulationParams::*member) {
    ParamSpec spec = named(std::move(names), ParamSpec::Kind::Integer);
    spec.unit = std::move(unit);
    spec.minimum = lo;
    spec.maximum = hi;
    spec.get = [member](const SimulationParams& p) { return std::to_string(p.*member); };
    spec.toJson = [member](const SimulationParams& p) { return json(p.*member); };
    spec.set = [member, spec](SimulationParams p,
                              const std::string& text) -> Result<SimulationParams> {
        if constexpr (std::is_same_v<Int, std::uint64_t>) {
            std::uint64_t value = 0;
            const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
            if (result.ec != std::errc() || result.ptr != text.data() + text.size())
                return errorAt(
                    spec.key,
                    "expected a whole number from 0 to 18446744073709551615, got \"" + text + "\"");
            p.*member = value;
        } else {
            const auto value = parseInteger(text);
            if (!value)
                return errorAt(spec.key, "expected a whole number, got \"" + text + "\"");
            if (!withinBounds(spec, static_cast<double>(*value)))
                return errorAt(spec.key, "value " + text + " is outside " + spec.boundsText());
            p.*member = static_cast<Int>(*value);
        }
        return p;
    };
    return spec;
}

template <typename Enum>
ParamSpec choice(Names names, std::vector<Enum> values, std::string_view (*nameOf)(Enum),
                 Enum SimulationParams::*member) {
    ParamSpec spec = named(std::move(names), ParamSpec::Kind::Choice);
    for (Enum v : values)
        spec.choices.emplace_back(nameOf(v));
    spec.get = [member, nameOf](const SimulationParams& p) {
        return std::string(nameOf(p.*member));
    };
    spec.toJson = [member, nameOf](const SimulationParams& p) {
        return json(std::string(nameOf(p.*member)));
    };
    spec.set = [member, nameOf, values, spec](SimulationParams p,
                                              const std::string& text) -> Result<SimulationParams> {
        for (Enum v : values)
            if (nameOf(v) == text) {
                p.*member = v;
                return p;
            }
        return errorAt(spec.key, "\"" + text + "\" is not one of " + spec.boundsText());
    };
    return spec;
}

ParamSpec boolean(Names names, bool SimulationParams::*member) {
    ParamSpec spec = named(std::move(names), ParamSpec::Kind::Boolean);
    spec.choices = {"0", "1"};
    spec.get = [member](const SimulationParams& p) { return std::string(p.*member ? "1" : "0"); };
    spec.toJson = [member](const SimulationParams& p) { return json(p.*member); };
    spec.set = [member, name = spec.key](SimulationParams p,
                                         const std::string& text) -> Result<SimulationParams> {
        if (text == "1" || text == "true" || text == "on")
            p.*member = true;
        else if (text == "0" || text == "false" || text == "off")
            p.*member = false;
        else
            return errorAt(name, "expected 0 or 1 (or true/false), got \"" + text + "\"");
        return p;
    };
    return spec;
}

// Each key's timing is what the code does (Agent::setSettings keeps the run's encoding, far_mm
// and tau0; NavigationEnv builds each episode's physics world with the physics settings of its
// start; everything else is read at the next decision, sensing or move), and
// tests/core/config/ParamTimingTest.cpp checks each one by running a simulation.
std::vector<ParamSpec> buildSpecs() {
    using P = SimulationParams;
    using T = ParamTiming;
    const double inf = std::numeric_limits<double>::infinity();
    const std::string learning = QNAV_TRANSLATABLE("Parameters", "learning"),
                      states = QNAV_TRANSLATABLE("Parameters", "states and rewards"),
                      actions = QNAV_TRANSLATABLE("Parameters", "actions"),
                      sensing = QNAV_TRANSLATABLE("Parameters", "sensing and physics"),
                      episodes = QNAV_TRANSLATABLE("Parameters", "episodes");
    std::vector<ParamSpec> specs;
    specs.push_back(
        real({"eta", QNAV_TRANSLATABLE("Parameters", "Learning rate \u03B7"), learning,
              QNAV_TRANSLATABLE("Parameters",
                                "Learning rate eta in Q <- (1-eta) Q + eta (r + beta max Q'). The "
                                "paper requires 0 < eta <= 1 and gives no value.")},
             "", 2, 0, false, 1, true, &P::eta));
    specs.push_back(real(
        {"beta", QNAV_TRANSLATABLE("Parameters", "Discount \u03B2"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "Discount factor beta. The paper requires 0 < beta <= 1 and gives no "
                           "value; a large beta lets turning in place collect reward forever.")},
        "", 2, 0, true, 1, true, &P::beta));
    specs.push_back(
        real({"tau0", QNAV_TRANSLATABLE("Parameters", "Initial temperature \u03C4\u2080"), learning,
              QNAV_TRANSLATABLE("Parameters", "Initial Boltzmann temperature tau (paper: 0.9)."),
              T::AfterReset},
             "", 2, 0, false, 1e6, true, &P::tau0));
    specs.push_back(real(
        {"tau_decay", QNAV_TRANSLATABLE("Parameters", "Temperature decay"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "tau is multiplied by this after every learning step (paper: 0.9).")},
        "", 2, 0, false, 1, true, &P::tauDecay));
    specs.push_back(
        real({"tau_min", QNAV_TRANSLATABLE("Parameters", "Temperature floor \u03C4min"), learning,
              QNAV_TRANSLATABLE("Parameters",
                                "Floor of tau. 0 is the paper taken literally: after ~50 steps the "
                                "choice is greedy.")},
             "", 2, 0, true, 1e6, true, &P::tauMin));
    specs.push_back(choice<ExplorationKind>(
        {"exploration", QNAV_TRANSLATABLE("Parameters", "Exploration"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "How the learned policy explores: boltzmann (the paper's softmax over "
                           "Q/tau) or epsilon_greedy.")},
        {ExplorationKind::Boltzmann, ExplorationKind::EpsilonGreedy}, explorationName,
        &P::exploration));
    specs.push_back(
        real({"epsilon", QNAV_TRANSLATABLE("Parameters", "Exploration rate \u03B5"), learning,
              QNAV_TRANSLATABLE("Parameters",
                                "Exploration probability of epsilon_greedy (not in the paper).")},
             "", 2, 0, true, 1, true, &P::epsilon));
    specs.push_back(choice<LearnerKind>(
        {"learner", QNAV_TRANSLATABLE("Parameters", "Update rule"), learning,
         QNAV_TRANSLATABLE(
             "Parameters",
             "Update rule: q_learning (the paper), sarsa, expected_sarsa, q_lambda or "
             "sarsa_lambda (eligibility traces over the table), linear_q (weights over radial "
             "features of the distances instead of a table) or dqn (a small neural network with "
             "experience replay and a target network)."),
         T::AfterReset},
        {LearnerKind::QLearning, LearnerKind::Sarsa, LearnerKind::ExpectedSarsa,
         LearnerKind::QLambda, LearnerKind::SarsaLambda, LearnerKind::LinearQ, LearnerKind::Dqn},
        learnerName, &P::learner));
    specs.push_back(real(
        {"lambda", QNAV_TRANSLATABLE("Parameters", "Trace decay \u03BB"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "q_lambda, sarsa_lambda: traces decay by beta * lambda per learning "
                           "step, so a reward also moves the values of the steps before it; 0 "
                           "is one-step learning (not in the paper)."),
         T::NextEpisode},
        "", 2, 0, true, 1, true, &P::lambda));
    specs.push_back(choice<TraceKind>(
        {"traces", QNAV_TRANSLATABLE("Parameters", "Trace kind"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "q_lambda, sarsa_lambda: a visit sets its trace to 1 (replacing) or "
                           "adds 1 to it (accumulating)."),
         T::AfterReset},
        {TraceKind::Replacing, TraceKind::Accumulating}, traceKindName, &P::traces));
    specs.push_back(integer<int>(
        {"rbf_centres", QNAV_TRANSLATABLE("Parameters", "Radial features per distance"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "linear_q: Gaussian features on each of left, right and front, "
                           "evenly spaced from 0 to rbf_max_mm."),
         T::AfterReset},
        "", 2, 16, &P::rbfCentres));
    specs.push_back(
        real({"rbf_max_mm", QNAV_TRANSLATABLE("Parameters", "Last radial centre"), learning,
              QNAV_TRANSLATABLE("Parameters",
                                "linear_q: the farthest feature centre; longer distances count as "
                                "this far."),
              T::AfterReset},
             "mm", 0, 0, false, 1e5, true, &P::rbfMaxMm));
    specs.push_back(boolean(
        {"linear_rank_features", QNAV_TRANSLATABLE("Parameters", "Rank features"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "linear_q: 1 adds a feature per rank state (which distance is "
                           "largest), which no sum of per-distance features can tell; 0 leaves "
                           "the distances alone."),
         T::AfterReset},
        &P::linearRankFeatures));
    specs.push_back(integer<int>(
        {"dqn_hidden", QNAV_TRANSLATABLE("Parameters", "Network width"), learning,
         QNAV_TRANSLATABLE("Parameters", "dqn: units in each hidden layer (ReLU)."), T::AfterReset},
        "", 2, 512, &P::dqnHidden));
    specs.push_back(integer<int>(
        {"dqn_layers", QNAV_TRANSLATABLE("Parameters", "Hidden layers"), learning,
         QNAV_TRANSLATABLE("Parameters", "dqn: hidden layers between the inputs and Q."),
         T::AfterReset},
        "", 1, 6, &P::dqnLayers));
    specs.push_back(real(
        {"dqn_learning_rate", QNAV_TRANSLATABLE("Parameters", "Network learning rate"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "dqn: Adam's step size on the Huber loss of the TD error (eta is the "
                           "table's).")},
        "", 4, 0, false, 1, true, &P::dqnLearningRate));
    specs.push_back(integer<int>(
        {"dqn_batch", QNAV_TRANSLATABLE("Parameters", "Minibatch"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "dqn: transitions drawn from the replay ring for each training step.")},
        "", 1, 1024, &P::dqnBatch));
    specs.push_back(integer<int>(
        {"dqn_replay", QNAV_TRANSLATABLE("Parameters", "Replay capacity"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "dqn: the last transitions kept for replay (the run's checkpoints keep "
                           "them too)."),
         T::AfterReset},
        "", 1, 100000, &P::dqnReplay));
    specs.push_back(integer<int>(
        {"dqn_target_steps", QNAV_TRANSLATABLE("Parameters", "Target network sync"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "dqn: training steps between two copies of the network to the target "
                           "network its TD targets come from.")},
        "steps", 1, 1e6, &P::dqnTargetSteps));
    specs.push_back(choice<PolicyKind>(
        {"policy", QNAV_TRANSLATABLE("Parameters", "Policy"), learning,
         QNAV_TRANSLATABLE("Parameters",
                           "learned (Q-learning as in the paper) or a non-learning baseline: "
                           "random, or largest_distance (head toward the largest distance, the "
                           "behaviour-based rule the paper contrasts).")},
        {PolicyKind::Learned, PolicyKind::Random, PolicyKind::LargestDistance}, policyName,
        &P::policy));
    specs.push_back(choice<StateEncoding>(
        {"encoding", QNAV_TRANSLATABLE("Parameters", "State encoding"), states,
         QNAV_TRANSLATABLE(
             "Parameters",
             "State: rank (the paper's [left right front] ranks, 6 states), rank_health (12: rank "
             "and health), binned (60: near/mid/far per direction, and the ranks where levels "
             "tie)."),
         T::AfterReset},
        {StateEncoding::Rank, StateEncoding::RankHealth, StateEncoding::Binned}, encodingName,
        &P::encoding));
    specs.push_back(
        real({"far_mm", QNAV_TRANSLATABLE("Parameters", "Far distance (binned)"), states,
              QNAV_TRANSLATABLE("Parameters",
                                "binned encoding: distances from this up are 'far' (below it and "
                                "from subhealth_mm up, 'mid')."),
              T::AfterReset},
             "mm", 0, 0, false, 1e5, true, &P::farMm));
    specs.push_back(
        real({"protect_mm", QNAV_TRANSLATABLE("Parameters", "Protection distance"), states,
              QNAV_TRANSLATABLE("Parameters",
                                "Below this distance the robot backs up instead of choosing "
                                "(paper: 170 mm, the robot's rear length).")},
             "mm", 0, 0, true, 1e5, true, &P::protectMm));
    specs.push_back(real(
        {"subhealth_mm", QNAV_TRANSLATABLE("Parameters", "Sub-health distance"), states,
         QNAV_TRANSLATABLE(
             "Parameters",
             "A step is sub-health when any distance after it is below this (paper: 300 mm).")},
        "mm", 0, 0, true, 1e5, true, &P::subHealthMm));
    specs.push_back(boolean(
        {"protection", QNAV_TRANSLATABLE("Parameters", "Protective backward move"), states,
         QNAV_TRANSLATABLE(
             "Parameters",
             "1: the paper's protective backward move; 0: none (the robot may hit walls).")},
        &P::protection));
    specs.push_back(real({"forward_mm", QNAV_TRANSLATABLE("Parameters", "Forward move F"), actions,
                          QNAV_TRANSLATABLE("Parameters", "Length of action F (paper: 100 mm).")},
                         "mm", 0, 0, false, 1e4, true, &P::forwardMm));
    specs.push_back(
        real({"backward_mm", QNAV_TRANSLATABLE("Parameters", "Backward move"), actions,
              QNAV_TRANSLATABLE("Parameters",
                                "Length of the protective backward move (paper: 100 mm).")},
             "mm", 0, 0, false, 1e4, true, &P::backwardMm));
    specs.push_back(
        real({"turn_deg", QNAV_TRANSLATABLE("Parameters", "Turn L and R"), actions,
              QNAV_TRANSLATABLE("Parameters", "Angle of actions L and R (paper: 15 deg).")},
             "deg", 0, 0, false, 180, true, &P::turnDeg));
    specs.push_back(
        real({"sonar_noise_mm", QNAV_TRANSLATABLE("Parameters", "Sonar noise \u03C3"), sensing,
              QNAV_TRANSLATABLE("Parameters",
                                "Standard deviation of Gaussian noise on each front sonar reading "
                                "(the paper's real sonar is noisy; 0 is ideal).")},
             "mm", 0, 0, true, 1e4, true, &P::sonarNoiseMm));
    specs.push_back(integer<int>(
        {"sonar_rays", QNAV_TRANSLATABLE("Parameters", "Rays per sonar cone"), sensing,
         QNAV_TRANSLATABLE("Parameters",
                           "Rays cast across each 30 deg sonar cone; the closest echo counts.")},
        "", 1, 15, &P::sonarRays));
    specs.push_back(
        real({"drive_speed_mm_s", QNAV_TRANSLATABLE("Parameters", "Drive speed"), sensing,
              QNAV_TRANSLATABLE(
                  "Parameters",
                  "Speed of forward and backward moves (MobileSim's AmigoBot: 500; max 1000)."),
              T::NextEpisode},
             "mm/s", 0, 0, false, 5000, true, &P::driveSpeedMmPerS));
    specs.push_back(real(
        {"turn_speed_deg_s", QNAV_TRANSLATABLE("Parameters", "Turn speed"), sensing,
         QNAV_TRANSLATABLE("Parameters", "Turn-in-place rate (AmigoBot max 300)."), T::NextEpisode},
        "deg/s", 0, 0, false, 2000, true, &P::turnSpeedDegPerS));
    specs.push_back(real(
        {"physics_hz", QNAV_TRANSLATABLE("Parameters", "Physics rate"), sensing,
         QNAV_TRANSLATABLE("Parameters", "Fixed physics sub-step rate; never varies during a run."),
         T::NextEpisode},
        "Hz", 0, 10, true, 2000, true, &P::physicsHz));
    specs.push_back(integer<int>(
        {"max_steps", QNAV_TRANSLATABLE("Parameters", "Step limit per episode"), episodes,
         QNAV_TRANSLATABLE("Parameters", "Step limit of each episode (protection moves count).")},
        "steps", 1, 1e8, &P::maxSteps));
    specs.push_back(integer<int>(
        {"episodes", QNAV_TRANSLATABLE("Parameters", "Episodes"), episodes,
         QNAV_TRANSLATABLE("Parameters",
                           "Episodes per run; the Q-table is kept from one to the next.")},
        "", 1, 1e6, &P::episodes));
    specs.push_back(integer<std::uint64_t>(
        {"seed", QNAV_TRANSLATABLE("Parameters", "Random seed"), episodes,
         QNAV_TRANSLATABLE("Parameters",
                           "Seed of the run's one random generator: same seed, same bytes."),
         T::AfterReset},
        "", 0, inf, &P::seed));
    return specs;
}

}  // namespace

std::string ParamSpec::boundsText() const {
    switch (kind) {
        case Kind::Choice:
        case Kind::Boolean: {
            std::string out = "{";
            for (std::size_t i = 0; i < choices.size(); ++i)
                out += (i ? ", " : "") + choices[i];
            return out + "}";
        }
        default: {
            auto bound = [](double v) {
                return std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : formatNumber(v);
            };
            return std::string(minimumInclusive ? "[" : "(") + bound(minimum) + ", " +
                   bound(maximum) + (maximumInclusive ? "]" : ")");
        }
    }
}

namespace {
/// A bound as a reader writes it: whole numbers in plain digits ("1000000", not "1e+06").
std::string readableNumber(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
        return std::to_string(static_cast<long long>(v));
    return formatNumber(v);
}
}  // namespace

std::string ParamSpec::rangeText() const {
    const std::string suffix = unit.empty() ? "" : " " + unit;
    switch (kind) {
        case Kind::Choice: {
            std::string out = "one of ";
            for (std::size_t i = 0; i < choices.size(); ++i)
                out += (i ? ", " : "") + choices[i];
            return out;
        }
        case Kind::Boolean:
            return "on or off";
        case Kind::Integer:
            if (std::isinf(maximum))
                return "a whole number from " + readableNumber(minimum);
            return "a whole number from " + readableNumber(minimum) + " to " +
                   readableNumber(maximum) + suffix;
        case Kind::Real:
            break;
    }
    const std::string low = readableNumber(minimum), high = readableNumber(maximum);
    if (minimumInclusive && maximumInclusive)
        return low + " to " + high + suffix;
    return std::string(minimumInclusive ? "from " : "above ") + low + suffix +
           (maximumInclusive ? ", up to " : ", below ") + high + suffix;
}

std::string timingText(ParamTiming timing) {
    switch (timing) {
        case ParamTiming::Now:
            return QNAV_TRANSLATABLE("Parameters", "now");
        case ParamTiming::NextEpisode:
            return QNAV_TRANSLATABLE("Parameters", "from the next episode");
        case ParamTiming::AfterReset:
            return QNAV_TRANSLATABLE("Parameters", "after Reset learning");
    }
    return {};
}

const std::vector<ParamSpec>& parameterSpecs() {
    static const std::vector<ParamSpec> specs = buildSpecs();
    return specs;
}

std::vector<const ParamSpec*> changedKeys(const SimulationParams& applied,
                                          const SimulationParams& edited, ParamTiming timing) {
    std::vector<const ParamSpec*> changed;
    for (const auto& spec : parameterSpecs())
        if (spec.timing == timing && spec.get(edited) != spec.get(applied))
            changed.push_back(&spec);
    return changed;
}

const ParamSpec* findParameter(const std::string& key) {
    for (const auto& spec : parameterSpecs())
        if (spec.key == key)
            return &spec;
    return nullptr;
}

Result<SimulationParams> setParameter(SimulationParams params, const std::string& key,
                                      const std::string& text) {
    const ParamSpec* spec = findParameter(key);
    if (!spec)
        return errorAt("", "unknown parameter \"" + key + "\" (see qnav-cli params for the list)");
    return spec->set(std::move(params), text);
}

Result<SimulationParams> setParameterJson(SimulationParams params, const std::string& key,
                                          const json& value) {
    std::string text;
    if (value.is_string())
        text = value.get<std::string>();
    else if (value.is_boolean())
        text = value.get<bool>() ? "1" : "0";
    else if (value.is_number_integer())
        text = value.dump();
    else if (value.is_number()) {
        const double v = value.get<double>();
        if (!std::isfinite(v))
            return errorAt(key, "the number is not finite");
        text = formatNumber(v);
    } else {
        if (!findParameter(key))
            return errorAt("", "unknown parameter \"" + key + "\"");
        return errorAt(key, "expected a number or a string, found " + value.dump());
    }
    return setParameter(std::move(params), key, text);
}

json rewardsToJson(const RewardTables& tables) {
    json health = json::object(), sub = json::object();
    for (int s = 0; s < kRankStateCount; ++s) {
        const auto row = static_cast<std::size_t>(s);
        const std::string label(kRankStateLabels[row]);
        health[label] = tables.health[row];
        sub[label] = tables.subHealth[row];
    }
    return {{"health", health}, {"sub_health", sub}};
}

Result<RewardTables> rewardsFromJson(const json& value, RewardTables tables) {
    if (!value.is_object())
        return errorAt("", "expected an object");
    for (auto it = value.begin(); it != value.end(); ++it) {
        RewardTable* table = it.key() == "health"       ? &tables.health
                             : it.key() == "sub_health" ? &tables.subHealth
                                                        : nullptr;
        const std::string tablePlace = "/" + it.key();
        if (!table)
            return errorAt(tablePlace, "expected \"health\" or \"sub_health\"");
        if (!it.value().is_object())
            return errorAt(tablePlace, "expected an object of rows");
        for (auto row = it.value().begin(); row != it.value().end(); ++row) {
            const std::string place = tablePlace + "/" + row.key();
            const auto state = rankStateFromLabel(row.key());
            if (!state)
                return errorAt(place, "not a state (use 123, 132, 213, 231, 312, 321)");
            if (!row.value().is_array() || row.value().size() != 3)
                return errorAt(place, "expected [L, R, F]");
            for (std::size_t a = 0; a < 3; ++a) {
                const auto& cell = row.value()[a];
                if (!cell.is_number() || !std::isfinite(cell.get<double>()))
                    return errorAt(place + "/" + std::to_string(a), "expected a finite number");
                (*table)[static_cast<std::size_t>(*state)][a] = cell.get<double>();
            }
        }
    }
    return tables;
}

json paramsToJson(const SimulationParams& params) {
    json out = json::object();
    for (const auto& spec : parameterSpecs())
        out[spec.key] = spec.toJson(params);
    out["rewards"] = rewardsToJson(params.rewards);
    return out;
}

}  // namespace qnav
