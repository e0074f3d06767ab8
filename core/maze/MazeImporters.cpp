// importMazeFile: a maze file of any format QNav reads, read and handed to its importer.

#include "core/maze/MazeImporters.h"
#include "core/common/FileBytes.h"
#include "core/maze/ImportIssueList.h"

#include <string>

namespace qnav {

namespace {

using importing::ImportIssueList;

/// Reads at most kMaxMazeFileBytes + 1 bytes of `path` (enough to tell that it is too large).
std::optional<std::string> readMazeFileBytes(const std::filesystem::path& path,
                                             ImportIssueList& issues) {
    auto bytes = readFileBytes(path, kMaxMazeFileBytes);
    if (!bytes.ok()) {
        issues.error("", bytes.firstError()->message);
        return std::nullopt;
    }
    return std::move(bytes.value);
}

}  // namespace

Result<Maze> importMazeFile(const std::filesystem::path& path, const MazeImportOptions& options) {
    const auto format = options.format ? options.format : mazeFileFormatFromExtension(path);
    if (format == MazeFileFormat::QnavJson)
        return loadMazeFile(path);
    ImportIssueList issues;
    if (!format) {
        issues.error("", "cannot tell the maze format from the extension \"" +
                             path.extension().string() +
                             "\" (.json, .txt micromouse, .maz, .map ARIA)");
        return issues.failed();
    }
    const auto bytes = readMazeFileBytes(path, issues);
    if (!bytes)
        return issues.failed();
    Result<Maze> result;
    switch (*format) {
        case MazeFileFormat::MicromouseText:
            result = importMicromouseText(*bytes, options.cellMm);
            break;
        case MazeFileFormat::MazBinary:
            result = importMazBytes(*bytes, options.cellMm);
            break;
        case MazeFileFormat::AriaMap:
            result = importAriaMap(*bytes, options.scale);
            break;
        case MazeFileFormat::QnavJson:
            break;
    }
    if (result.value) {
        result.value->name = path.stem().string();
        result.value->extraKeys["description"] =
            "Imported from " + path.filename().string() + ": " +
            result.value->extraKeys.value("description", std::string());
    }
    return result;
}

}  // namespace qnav
