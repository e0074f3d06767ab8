#include "app/cli/SweepCommands.h"

#include "app/cli/CliCommands.h"
#include "app/cli/CliSupport.h"
#include "app/cli/FigureCommands.h"
#include "app/cli/ProgressBar.h"
#include "core/common/AtomicFileSet.h"
#include "core/experiments/SweepJournal.h"
#include "core/experiments/SweepResults.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <map>

namespace qnav::cli {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The sweep.json of `dir`, or BadInput naming the file and the place.
SweepFile readSweepFile(const fs::path& dir) {
    const fs::path path = dir / kSweepFileName;
    std::error_code error;
    if (!fs::is_regular_file(path, error))
        throw BadInput(dir.string() + ": not a sweep's folder (no " + kSweepFileName + ")");
    auto file = sweepFileFromJson(readText(path));
    if (!file.ok())
        throw BadInput(path.string() + ": " + file.errorText());
    return std::move(*file);
}

/// Every unit's result once all are in `results`, in unit order.
std::vector<SweepUnitResult> inUnitOrder(const std::map<std::size_t, SweepUnitResult>& results) {
    std::vector<SweepUnitResult> ordered;
    ordered.reserve(results.size());
    for (const auto& [unit, result] : results)
        ordered.push_back(result);
    return ordered;
}

/// What a finished sweep writes into its folder.
enum class SweepFolder {
    Results,  ///< sweep.csv, cells.csv, summary.json and the heat maps (sweep.json is there)
    Whole,    ///< also sweep.json and the journal of the whole sweep (merge)
};

/// The finished sweep's files (see SweepFolder), the CSV and JSON files together or none.
void writeOutputs(const fs::path& dir, const SweepSpec& spec,
                  const std::vector<SweepUnitResult>& results, SweepFolder folder) {
    const auto cells = summariseSweep(spec, results);
    AtomicFileSet files;
    for (const auto& [name, bytes] : folder == SweepFolder::Whole
                                         ? finishedSweepFolderFiles(spec, results, cells)
                                         : sweepResultFiles(spec, results, cells))
        files.stage(dir / name, bytes);
    files.commit();
    std::string figures;
    if (figureCommandsAvailable()) {
        std::string error;
        if (!writeSweepHeatMaps(spec, cells, dir.string(), &error))
            throw std::runtime_error(error);
        figures = ", " + sweepHeatMapFileNames();
    }
    const SweepCellSummary* best = &cells.front();
    for (const auto& c : cells)
        if (c.escape.estimate > best->escape.estimate ||
            (c.escape.estimate == best->escape.estimate && c.steps.median < best->steps.median))
            best = &c;
    std::string bestValues;
    for (std::size_t k = 0; k < spec.grid.axes().size(); ++k)
        bestValues += (k ? " " : "") + spec.grid.axes()[k].key + "=" + best->values[k];
    std::cout << "qnav-cli sweep: " << spec.grid.cellCount() << " cells x " << spec.seedCount()
              << " seeds; best cell " << bestValues << " (escape rate " << best->escape.estimate
              << ", median " << best->steps.median << " steps); wrote "
              << (dir / "sweep.csv").string() << ", cells.csv, summary.json" << figures << "\n";
}

SweepFile sweepFromOptions(const SweepOptions& o) {
    if (o.maze.empty())
        throw BadInput("sweep: --maze is required (or --resume DIR)");
    if (o.out.empty())
        throw BadInput("sweep: --out is required (or --resume DIR)");
    SweepFile file;
    file.spec.mazeFile = o.maze;
    file.spec.maze = loadMazeOrThrow(o.maze);
    file.spec.params = resolveParams(o.layers);
    std::vector<SweepAxis> axes;
    for (const auto& text : o.grid) {
        auto axis = parseSweepAxis(text);
        if (!axis.ok())
            throw BadInput("--grid " + text + ": " + axis.errorText());
        axes.push_back(std::move(*axis));
    }
    auto grid = SweepGrid::make(std::move(axes));
    if (!grid.ok())
        throw BadInput("--grid: " + grid.errorText());
    file.spec.grid = std::move(*grid);
    const auto [first, last] = parseSeedRange(o.seeds.empty() ? "1..100" : o.seeds, "--seeds");
    file.spec.firstSeed = first;
    file.spec.lastSeed = last;
    if (!o.shard.empty()) {
        auto shard = parseSweepShard(o.shard);
        if (!shard.ok())
            throw BadInput("--shard: " + shard.errorText());
        file.shard = *shard;
    }
    const std::size_t units = file.spec.unitCount();
    if (units > kLargeSweepUnits && !o.yes)
        throw BadInput("--grid, --seeds: " + std::to_string(file.spec.grid.cellCount()) +
                       " cells x " + std::to_string(file.spec.seedCount()) + " seeds is " +
                       std::to_string(units) + " runs, more than " +
                       std::to_string(kLargeSweepUnits) + "; add --yes if that is meant");
    file.id = sweepId(file.spec);
    return file;
}

}  // namespace

SweepCommands::SweepCommands(CLI::App& app) {
    SweepOptions& s = sweepOptions_;
    sweep_ = app.add_subcommand(
        "sweep",
        "A grid of parameter values times seeds: DIR/sweep.csv, cells.csv, summary.json and heat "
        "maps; journaled, so --resume DIR continues where it stopped");
    sweep_->add_option("--maze", s.maze, "Maze file (qnav-maze JSON)");
    sweep_
        ->add_option("--grid", s.grid,
                     "KEY=A:B:STEP (inclusive) or KEY=v1,v2,...; one to three, repeatable")
        ->allow_extra_args(false);
    sweep_->add_option("--seeds", s.seeds, "Seeds A..B of every cell (default 1..100)");
    addParamOptions(sweep_, s.layers, "Preset or scenario under the grid");
    sweep_->add_option("--threads", s.threads, "Worker threads (default: all cores)");
    sweep_->add_option("--out", s.out, "Output directory (created if missing)");
    sweep_->add_option("--shard", s.shard,
                       "K/N: run the K-th of N balanced parts (combine them with merge)");
    sweep_->add_option("--resume", s.resume,
                       "Continue the sweep in this folder (its inputs are in its sweep.json)");
    sweep_->add_flag("--yes", s.yes, "Run a sweep of more than 10^6 runs");
    sweep_->add_flag("--progress", s.progress,
                     "Progress and ETA on stderr also when it is not a terminal (a line a second)");

    MergeOptions& m = mergeOptions_;
    merge_ = app.add_subcommand(
        "merge", "Combine the shards of one sweep into the files of the sweep run whole");
    merge_->add_option("--out", m.out, "Output directory (created if missing)")->required();
    merge_->add_option("shards", m.shards, "The shards' output folders")->required();
}

std::optional<int> SweepCommands::runParsed() {
    if (sweep_->parsed())
        return runSweepCommand(sweepOptions_);
    if (merge_->parsed())
        return runMergeCommand(mergeOptions_);
    return std::nullopt;
}

int runSweepCommand(const SweepOptions& o) {
    SweepFile file;
    fs::path dir;
    if (!o.resume.empty()) {
        const ParamLayers& l = o.layers;
        const bool others = !o.maze.empty() || !o.grid.empty() || !o.seeds.empty() || l.episodes ||
                            l.maxSteps || !l.preset.empty() || !l.configFile.empty() ||
                            !l.settings.empty() || !o.out.empty() || !o.shard.empty() || o.yes;
        if (others)
            throw BadInput(
                "--resume: the sweep's inputs are in its folder; give no other option "
                "but --threads and --progress");
        dir = o.resume;
        file = readSweepFile(dir);
    } else {
        file = sweepFromOptions(o);  // every input checked before any work starts
        dir = prepareOutputDir(o.out);
        std::error_code error;
        if (fs::exists(dir / kSweepFileName, error)) {
            const SweepFile there = readSweepFile(dir);
            if (there.id != file.id || !(there.shard == file.shard))
                throw BadInput("--out " + o.out + ": holds another sweep (id " + there.id +
                               ", shard " + std::to_string(there.shard.index) + "/" +
                               std::to_string(there.shard.count) +
                               "); choose another folder, or --resume it");
        } else {
            writeFileAtomically(dir / kSweepFileName,
                                sweepFileJson(file.spec, file.shard).dump(2) + "\n");
        }
    }
    const SweepSpec& spec = file.spec;
    const UnitRange range = shardUnits(spec.unitCount(), file.shard);
    auto done = readSweepJournal(dir / kSweepJournalName, spec.unitCount());
    std::vector<std::size_t> pending;
    for (std::size_t unit = range.first; unit < range.last; ++unit)
        if (!done.count(unit))
            pending.push_back(unit);
    {
        SweepJournalWriter journal(dir / kSweepJournalName);
        ProgressBar progress(
            "sweep", o.progress ? ProgressBar::Show::Always : ProgressBar::Show::OnTerminal);
        std::size_t finished = range.size() - pending.size();
        progress.startAt(finished);
        progress.update(finished, range.size());
        runSweepUnits(spec, pending, o.threads, [&](const SweepUnitResult& result) {
            journal.append(result);
            done.emplace(result.unit, result);
            progress.update(++finished, range.size());
        });
        progress.finish();
    }
    if (file.shard.count > 1) {
        std::cout << "qnav-cli sweep: shard " << file.shard.index << "/" << file.shard.count
                  << " complete (" << range.size() << " runs in "
                  << (dir / kSweepJournalName).string()
                  << "); combine the shards with qnav-cli merge --out DIR SHARD_DIR...\n";
        return kExitSuccess;
    }
    writeOutputs(dir, spec, inUnitOrder(done), SweepFolder::Results);
    return kExitSuccess;
}

int runMergeCommand(const MergeOptions& o) {
    std::vector<SweepFile> files;
    for (const auto& dir : o.shards)
        files.push_back(readSweepFile(dir));
    const SweepFile& first = files.front();
    std::map<std::size_t, std::string> byIndex;  // shard index -> its folder
    for (std::size_t i = 0; i < files.size(); ++i) {
        const SweepFile& f = files[i];
        if (f.id != first.id)
            throw BadInput(o.shards[i] + ": a shard of another sweep (id " + f.id + ", not " +
                           first.id + " as " + o.shards[0] + ")");
        if (f.shard.count != first.shard.count)
            throw BadInput(o.shards[i] + ": a shard of " + std::to_string(f.shard.count) +
                           " parts, not " + std::to_string(first.shard.count));
        const auto [it, added] = byIndex.emplace(f.shard.index, o.shards[i]);
        if (!added)
            throw BadInput(it->second + " and " + o.shards[i] + " are both shard " +
                           std::to_string(f.shard.index) + "/" + std::to_string(f.shard.count));
    }
    std::string missing;
    for (std::size_t k = 1; k <= first.shard.count; ++k)
        if (!byIndex.count(k))
            missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" +
                       std::to_string(first.shard.count);
    if (!missing.empty())
        throw BadInput("merge: shard " + missing + " missing");
    const SweepSpec& spec = first.spec;
    std::map<std::size_t, SweepUnitResult> all;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const UnitRange range = shardUnits(spec.unitCount(), files[i].shard);
        auto results =
            readSweepJournal(fs::path(o.shards[i]) / kSweepJournalName, spec.unitCount());
        std::size_t have = 0;
        for (std::size_t unit = range.first; unit < range.last; ++unit)
            if (const auto it = results.find(unit); it != results.end()) {
                all.emplace(unit, it->second);
                ++have;
            }
        if (have != range.size())
            throw BadInput(o.shards[i] + ": shard " + std::to_string(files[i].shard.index) + "/" +
                           std::to_string(files[i].shard.count) + " is unfinished (" +
                           std::to_string(have) + " of " + std::to_string(range.size()) +
                           " runs); finish it with qnav-cli sweep --resume " + o.shards[i]);
    }
    const fs::path dir = prepareOutputDir(o.out);
    // The merged folder is the whole sweep, finished: its sweep.json and journal make a later
    // --resume of it a no-op.
    writeOutputs(dir, spec, inUnitOrder(all), SweepFolder::Whole);
    return kExitSuccess;
}

}  // namespace qnav::cli
