#include "core/formats/SavedRun.h"

#include "core/common/NameTable.h"
#include "core/common/ParallelWork.h"
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "core/runner/Simulation.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace qnav {

namespace {

using json = nlohmann::json;

constexpr auto kInputKinds = makeNameTable<RunInput::Kind>(
    std::pair{RunInput::Kind::Params, "params"},
    std::pair{RunInput::Kind::RestartEpisode, "restart_episode"},
    std::pair{RunInput::Kind::QTable, "q_table"}, std::pair{RunInput::Kind::Tau, "tau"});

/// Reads the members of one JSON object, each with its place, the first problem kept.
class ObjectReader {
  public:
    ObjectReader(const json& value, std::string place) : value_(value), place_(std::move(place)) {
        if (!value_.is_object())
            fail("", "expected an object");
    }
    bool ok() const { return !problem_; }
    const Issue& problem() const { return *problem_; }

    const json* member(const char* key) {
        if (problem_)
            return nullptr;
        const auto it = value_.find(key);
        if (it == value_.end()) {
            fail(std::string("/") + key, "missing");
            return nullptr;
        }
        return &*it;
    }
    std::size_t count(const char* key) {
        const json* v = member(key);
        // Unsigned as parsed from text; signed as built in memory (an int member).
        if (v &&
            (v->is_number_unsigned() || (v->is_number_integer() && v->get<std::int64_t>() >= 0)))
            return v->get<std::size_t>();
        if (v)
            fail(std::string("/") + key, "expected a whole number of 0 or more");
        return 0;
    }
    double real(const char* key) {
        const json* v = member(key);
        if (v && v->is_number())
            return v->get<double>();
        if (v)
            fail(std::string("/") + key, "expected a number");
        return 0.0;
    }
    std::vector<double> reals(const char* key) {
        std::vector<double> out;
        const json* v = member(key);
        if (!v)
            return out;
        if (!v->is_array()) {
            fail(std::string("/") + key, "expected an array of numbers");
            return out;
        }
        for (std::size_t i = 0; i < v->size(); ++i) {
            if (!(*v)[i].is_number()) {
                fail(std::string("/") + key + "/" + std::to_string(i), "expected a number");
                return {};
            }
            out.push_back((*v)[i].get<double>());
        }
        return out;
    }
    SimulationParams params(const char* key) {
        const json* v = member(key);
        if (!v)
            return {};
        auto read = applyConfigJson(SimulationParams{}, *v);
        if (!read.ok()) {
            fail(std::string("/") + key + read.firstError()->place, read.firstError()->message);
            return {};
        }
        return *read;
    }
    void fail(const std::string& where, std::string message) {
        if (!problem_)
            problem_ = errorAt(place_ + where, std::move(message));
    }

  private:
    const json& value_;
    std::string place_;
    std::optional<Issue> problem_;
};

json inputToJson(const RunInput& input) {
    json out = {{"step", input.step}, {"kind", std::string(kInputKinds.name(input.kind))}};
    switch (input.kind) {
        case RunInput::Kind::Params:
            out["params"] = paramsToJson(input.params);
            break;
        case RunInput::Kind::RestartEpisode:
            break;
        case RunInput::Kind::QTable:
            out["q_table"] = input.qTable;
            break;
        case RunInput::Kind::Tau:
            out["tau"] = input.tau;
            break;
    }
    return out;
}

json checkpointToJson(const RunCheckpoint& c) {
    return {{"step", c.step},
            {"episode", c.episode},
            {"inputs", c.inputs},
            {"params", paramsToJson(c.params)},
            {"pose",
             {{"x_m", c.pose.positionM.x()},
              {"y_m", c.pose.positionM.y()},
              {"heading_rad", c.pose.headingRad}}},
            {"q_table", c.qTable},
            {"tau", c.tau},
            {"rng",
             {{"engine", c.rng.engineText()},
              {"has_spare_normal", c.rng.hasSpareNormal},
              {"spare_normal", c.rng.spareNormal}}}};
}

std::optional<Issue> readInput(const json& value, const std::string& place, RunInput& input) {
    ObjectReader in(value, place);
    input.step = in.count("step");
    const json* kind = in.member("kind");
    const auto parsed =
        kind && kind->is_string() ? kInputKinds.find(kind->get<std::string>()) : std::nullopt;
    if (kind && !parsed)
        in.fail("/kind", "expected params, restart_episode, q_table or tau");
    if (parsed) {
        input.kind = *parsed;
        if (input.kind == RunInput::Kind::Params)
            input.params = in.params("params");
        else if (input.kind == RunInput::Kind::QTable)
            input.qTable = in.reals("q_table");
        else if (input.kind == RunInput::Kind::Tau)
            input.tau = in.real("tau");
    }
    return in.ok() ? std::nullopt : std::optional<Issue>(in.problem());
}

std::optional<Issue> readCheckpoint(const json& value, const std::string& place, RunCheckpoint& c) {
    ObjectReader in(value, place);
    c.step = in.count("step");
    const std::size_t episode = in.count("episode");
    if (in.ok() &&
        (episode < 1 || episode > static_cast<std::size_t>(std::numeric_limits<int>::max())))
        in.fail("/episode", "expected an episode number from 1");
    c.episode = static_cast<int>(episode);
    c.inputs = in.count("inputs");
    c.params = in.params("params");
    if (const json* pose = in.member("pose")) {
        ObjectReader at(*pose, place + "/pose");
        c.pose.positionM = {at.real("x_m"), at.real("y_m")};
        c.pose.headingRad = at.real("heading_rad");
        if (!at.ok())
            return at.problem();
    }
    c.qTable = in.reals("q_table");
    c.tau = in.real("tau");
    if (const json* rng = in.member("rng")) {
        ObjectReader state(*rng, place + "/rng");
        const json* engine = state.member("engine");
        const auto words = engine && engine->is_string()
                               ? Rng::State::parseEngineText(engine->get<std::string>())
                               : std::nullopt;
        if (words)
            c.rng.engineWords = *words;
        else if (engine)
            state.fail("/engine", "expected the generator's state as text of whole numbers");
        const json* spare = state.member("has_spare_normal");
        if (spare && spare->is_boolean())
            c.rng.hasSpareNormal = spare->get<bool>();
        else if (spare)
            state.fail("/has_spare_normal", "expected true or false");
        c.rng.spareNormal = state.real("spare_normal");
        if (!state.ok())
            return state.problem();
    }
    return in.ok() ? std::nullopt : std::optional<Issue>(in.problem());
}

/// The most steps a run can make from one checkpoint to the next (or to its end) with this
/// journal: a checkpoint is taken where an episode begins once the spacing has passed, so a gap
/// is at most the spacing plus one episode (of at most max_steps steps), and each thinning merges
/// two gaps (spacing doubled, episodes doubled).
std::size_t mostStepsBetweenCheckpoints(const RunJournal& journal) {
    int longestEpisode = journal.learningRun.maxSteps;
    for (const RunCheckpoint& c : journal.checkpoints)
        longestEpisode = std::max(longestEpisode, c.params.maxSteps);
    for (const RunInput& input : journal.inputs)
        if (input.kind == RunInput::Kind::Params)
            longestEpisode = std::max(longestEpisode, input.params.maxSteps);
    const std::size_t thinnings = journal.checkpointSpacingSteps / RunJournal::kCheckpointSteps;
    return journal.checkpointSpacingSteps +
           thinnings * static_cast<std::size_t>(std::max(longestEpisode, 1));
}

/// A step count no journal of this shape can lead to (such as "steps": 1e11 with one checkpoint)
/// is refused here rather than replayed for hours.
std::optional<Issue> stepsBeyondTheCheckpoints(const SavedRun& run) {
    const std::size_t most = mostStepsBetweenCheckpoints(run.journal);
    const auto& checkpoints = run.journal.checkpoints;
    for (std::size_t i = 1; i < checkpoints.size(); ++i)
        if (checkpoints[i].step - checkpoints[i - 1].step > most)
            return errorAt("/checkpoints/" + std::to_string(i) + "/step",
                           "more than " + std::to_string(most) +
                               " steps after the checkpoint before it; a run of these parameters "
                               "takes a checkpoint sooner");
    if (run.steps - checkpoints.back().step > most)
        return errorAt("/steps", std::to_string(run.steps) +
                                     " steps, but a run of these "
                                     "parameters would have taken a checkpoint after step " +
                                     std::to_string(checkpoints.back().step + most) +
                                     "; the file is damaged");
    return std::nullopt;
}

}  // namespace

SavedRun savedRunOf(const Simulation& simulation) {
    return {simulation.journal(), simulation.stepIndex(), simulation.qTable().values(),
            simulation.tau()};
}

json savedRunToJson(const SavedRun& run) {
    json inputs = json::array(), checkpoints = json::array();
    for (const RunInput& input : run.journal.inputs)
        inputs.push_back(inputToJson(input));
    for (const RunCheckpoint& c : run.journal.checkpoints)
        checkpoints.push_back(checkpointToJson(c));
    json out = {{"steps", run.steps},
                {"q_table", run.qTable},
                {"tau", run.tau},
                {"learning_run", paramsToJson(run.journal.learningRun)},
                {"inputs", std::move(inputs)},
                {"checkpoints", std::move(checkpoints)}};
    // Only a journal thinned out says so (the files of shorter runs keep their bytes).
    if (run.journal.checkpointSpacingSteps != RunJournal::kCheckpointSteps)
        out["checkpoint_spacing_steps"] = run.journal.checkpointSpacingSteps;
    return out;
}

Result<SavedRun> savedRunFromJson(const json& value) {
    SavedRun run;
    ObjectReader in(value, "");
    run.steps = in.count("steps");
    run.qTable = in.reals("q_table");
    run.tau = in.real("tau");
    run.journal.learningRun = in.params("learning_run");
    if (value.is_object() && value.contains("checkpoint_spacing_steps")) {
        const std::size_t spacing = in.count("checkpoint_spacing_steps");
        // kCheckpointSteps times a power of two, as a journal thins out.
        const std::size_t times = spacing / RunJournal::kCheckpointSteps;
        if (in.ok() && (spacing % RunJournal::kCheckpointSteps != 0 || times == 0 ||
                        (times & (times - 1)) != 0))
            in.fail("/checkpoint_spacing_steps", "expected 4096 times a power of two");
        run.journal.checkpointSpacingSteps = spacing;
    }
    const json* inputs = in.member("inputs");
    const json* checkpoints = in.member("checkpoints");
    if (!in.ok())
        return in.problem();
    if (!inputs->is_array())
        return errorAt("/inputs", "expected an array");
    if (!checkpoints->is_array() || checkpoints->empty())
        return errorAt("/checkpoints", "expected an array with the run's first checkpoint");
    for (std::size_t i = 0; i < inputs->size(); ++i) {
        const std::string place = "/inputs/" + std::to_string(i);
        RunInput input;
        if (auto problem = readInput((*inputs)[i], place, input))
            return *problem;
        const std::size_t previous =
            run.journal.inputs.empty() ? 0 : run.journal.inputs.back().step;
        if (input.step < previous || input.step > run.steps)
            return errorAt(place + "/step", "out of order, or after the run's last step");
        run.journal.inputs.push_back(std::move(input));
    }
    for (std::size_t i = 0; i < checkpoints->size(); ++i) {
        const std::string place = "/checkpoints/" + std::to_string(i);
        RunCheckpoint c;
        if (auto problem = readCheckpoint((*checkpoints)[i], place, c))
            return *problem;
        const bool first = run.journal.checkpoints.empty();
        if (first ? c.step != 0 : c.step <= run.journal.checkpoints.back().step)
            return errorAt(place + "/step",
                           first ? "the first checkpoint must be at step 0" : "out of order");
        if (c.step > run.steps || c.inputs > run.journal.inputs.size())
            return errorAt(place, "beyond the run's steps or inputs");
        run.journal.checkpoints.push_back(std::move(c));
    }
    if (run.journal.checkpoints.size() > RunJournal::kMaxCheckpoints)
        return errorAt("/checkpoints", "more than " + std::to_string(RunJournal::kMaxCheckpoints) +
                                           " checkpoints; a run keeps at most that many");
    if (auto problem = stepsBeyondTheCheckpoints(run))
        return *problem;
    return run;
}

Result<std::unique_ptr<Simulation>> recreateRun(const Maze& maze, const SavedRun& saved,
                                                const RecreateOptions& options) {
    const auto doesNotReplay = [&](const std::string& why) {
        return errorAt("/run", "the saved run does not replay (" + why +
                                   "); was it saved by another version of QNav?");
    };
    const auto cancelled = [&] { return options.cancelRequested && options.cancelRequested(); };
    const RunJournal& journal = saved.journal;
    if (journal.checkpoints.empty())
        return doesNotReplay("it has no checkpoint");
    // Each stretch between two checkpoints begins an episode on a fresh world, so the stretches
    // replay independently, on every core; the last one goes on to the saved step in the
    // simulation that is returned, its history the stretches' put together.
    const std::size_t stretches = journal.checkpoints.size() - 1;
    History before;
    if (options.prepareHistory)
        options.prepareHistory(before);
    // A run longer than the prepared store lets its oldest steps go as they are put together,
    // as a live run does; they are made again once the run exists (Simulation::restore connects
    // its StepRecreator). Nothing reads them before.
    before.setStepRefill([](std::size_t, std::span<StepRecord>) {
        throw std::logic_error("a step let go was read before its run was re-created");
    });
    // A stretch is begun only while fewer than two per thread are ahead of the one put
    // together next, so that their histories are never all held at once.
    constexpr std::size_t kStretchesAheadPerThread = 2;
    std::vector<std::unique_ptr<Simulation>> pieces(stretches);
    std::vector<std::string> failures(stretches);
    const auto replayStretch = [&](std::size_t k) {
        try {
            auto piece = Simulation::restore(maze, journal, k);
            const std::size_t until = journal.checkpoints[k + 1].step;
            if (!piece->replayInputs(journal, until) || piece->stepIndex() != until)
                failures[k] = "its inputs are out of step with its steps";
            else
                pieces[k] = std::move(piece);
        } catch (const std::exception& e) {
            failures[k] = e.what();
        }
    };
    std::optional<Issue> stopped;
    const auto putTogether = [&](std::size_t k) {
        if (cancelled()) {
            stopped = errorAt("/run", kRecreateCancelled);
            return false;
        }
        if (!pieces[k]) {
            stopped = doesNotReplay(failures[k]);
            return false;
        }
        before.appendEpisodesOf(pieces[k]->history());
        pieces[k].reset();
        if (options.progress)
            options.progress(journal.checkpoints[k + 1].step, saved.steps);
        return true;
    };
    forEachInParallelInOrder(stretches, 0, kStretchesAheadPerThread, replayStretch, putTogether);
    if (stopped)
        return *stopped;

    std::unique_ptr<Simulation> sim;
    try {
        sim = Simulation::restore(maze, journal, stretches, std::move(before));
    } catch (const std::invalid_argument& e) {
        return doesNotReplay(e.what());
    }
    // In slices, so that a caller can show how far it has got.
    constexpr std::size_t kSliceSteps = 20'000;
    while (sim->stepIndex() < saved.steps) {
        if (cancelled())
            return errorAt("/run", kRecreateCancelled);
        const std::size_t until = std::min(saved.steps, sim->stepIndex() + kSliceSteps);
        if (!sim->replayInputs(journal, until))
            return doesNotReplay("its inputs are out of step with its steps");
        if (options.progress)
            options.progress(sim->stepIndex(), saved.steps);
    }
    if (!sim->replayInputs(journal, saved.steps))  // the inputs that came at the last step
        return doesNotReplay("its inputs are out of step with its steps");
    if (sim->journal().inputs.size() != journal.inputs.size() ||
        sim->journal().checkpoints.size() != journal.checkpoints.size())
        return doesNotReplay("inputs or checkpoints after its last step");
    if (sim->qTable().values() != saved.qTable || sim->tau() != saved.tau)
        return doesNotReplay("step " + std::to_string(saved.steps) +
                             " has another Q-table or temperature than the one saved");
    return sim;
}

}  // namespace qnav
