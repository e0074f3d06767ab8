#pragma once
// The maze file formats QNav reads (docs/mazes.md), and how a file's format is told: by the
// name given on the command line or in the import dialog, else by the file's extension.
//
//   format           name          extension
//   QnavJson         "json"/"qnav" .json
//   MicromouseText   "micromouse"  .txt
//   MazBinary        "maz"         .maz
//   AriaMap          "aria"        .map

#include <filesystem>
#include <optional>
#include <string_view>

namespace qnav {

/// The maze file formats QNav reads.
enum class MazeFileFormat { QnavJson, MicromouseText, MazBinary, AriaMap };

/// The format's name on the command line: "json", "micromouse", "maz", "aria".
std::string_view mazeFileFormatName(MazeFileFormat format);
/// The format named `name` (as mazeFileFormatName gives, or "qnav" for JSON).
std::optional<MazeFileFormat> mazeFileFormatFromName(std::string_view name);
/// The format implied by the file's extension, in any case: .json, .txt (micromouse), .maz,
/// .map (ARIA).
std::optional<MazeFileFormat> mazeFileFormatFromExtension(const std::filesystem::path& path);

}  // namespace qnav
