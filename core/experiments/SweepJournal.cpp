#include "core/experiments/SweepJournal.h"

#include "core/common/Fingerprint.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace qnav {

namespace {

/// Lines between two flushes to the disk: a flush per line would cost more than the runs.
constexpr std::size_t kLinesPerSync = 256;

template <typename T>
std::optional<T> parseWhole(std::string_view text) {
    T value{};
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

}  // namespace

std::string sweepJournalLine(const SweepUnitResult& result) {
    std::string line = std::to_string(result.unit) + "," + std::to_string(result.seed) + ",";
    for (std::size_t e = 0; e < result.episodes.size(); ++e) {
        const EpisodeOutcome& o = result.episodes[e];
        line += (e ? ";" : "") + std::string(o.escaped ? "1" : "0") + ":" +
                std::to_string(o.steps) + ":" + std::to_string(o.collisions) + ":" +
                std::to_string(o.backwardMoves);
    }
    return line + "," + fingerprintHex(line) + "\n";
}

std::optional<SweepUnitResult> parseSweepJournalLine(std::string_view line) {
    const auto lastComma = line.rfind(',');
    if (lastComma == std::string_view::npos ||
        line.substr(lastComma + 1) != fingerprintHex(line.substr(0, lastComma)))
        return std::nullopt;
    const std::string_view body = line.substr(0, lastComma);
    const auto first = body.find(','), second = body.find(',', first + 1);
    if (first == std::string_view::npos || second == std::string_view::npos)
        return std::nullopt;
    SweepUnitResult result;
    const auto unit = parseWhole<std::size_t>(body.substr(0, first));
    const auto seed = parseWhole<std::uint64_t>(body.substr(first + 1, second - first - 1));
    if (!unit || !seed)
        return std::nullopt;
    result.unit = *unit;
    result.seed = *seed;
    std::string_view episodes = body.substr(second + 1);
    while (!episodes.empty()) {
        const auto end = episodes.find(';');
        std::string_view item = episodes.substr(0, end);
        int fields[4];
        for (int& field : fields) {
            const auto colon = item.find(':');
            const auto value = parseWhole<int>(item.substr(0, colon));
            if (!value)
                return std::nullopt;
            field = *value;
            item = colon == std::string_view::npos ? std::string_view() : item.substr(colon + 1);
        }
        result.episodes.push_back({fields[0] == 1, fields[1], fields[2], fields[3]});
        episodes = end == std::string_view::npos ? std::string_view() : episodes.substr(end + 1);
    }
    return result;
}

std::map<std::size_t, SweepUnitResult> readSweepJournal(const std::filesystem::path& path,
                                                        std::size_t unitCount) {
    std::map<std::size_t, SweepUnitResult> results;
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return results;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t start = 0;
    for (auto end = text.find('\n'); end != std::string::npos;
         start = end + 1, end = text.find('\n', start)) {
        auto result = parseSweepJournalLine(std::string_view(text).substr(start, end - start));
        if (result && result->unit < unitCount)
            results.emplace(result->unit, std::move(*result));
    }
    return results;  // what follows the last newline is a line the writer did not finish
}

SweepJournalWriter::SweepJournalWriter(const std::filesystem::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error(path.string() +
                                 ": cannot open the journal: " + std::strerror(errno));
    // Opened for reading too, to look at the last byte. A line the last writer left unfinished
    // would run into the next one: end it, so that it
    // stays one damaged line of its own.
    const off_t size = ::lseek(fd_, 0, SEEK_END);
    if (size > 0) {
        char last = '\n';
        if (::pread(fd_, &last, 1, size - 1) == 1 && last != '\n' && ::write(fd_, "\n", 1) != 1)
            throw std::runtime_error(path.string() + ": cannot write the journal");
    }
}

SweepJournalWriter::~SweepJournalWriter() {
    if (fd_ >= 0) {
        ::fsync(fd_);
        ::close(fd_);
    }
}

void SweepJournalWriter::append(const SweepUnitResult& result) {
    const std::string line = sweepJournalLine(result);
    std::size_t written = 0;
    while (written < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throw std::runtime_error(path_.string() + ": cannot write the journal (" +
                                     std::strerror(errno) +
                                     "); the finished runs are kept: resume with --resume");
        written += static_cast<std::size_t>(n);
    }
    if (++unsynced_ >= kLinesPerSync)
        sync();
}

void SweepJournalWriter::sync() {
    ::fsync(fd_);
    unsynced_ = 0;
}

}  // namespace qnav
