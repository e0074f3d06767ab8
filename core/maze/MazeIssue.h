#pragma once
#include <string>
#include <vector>

namespace qnav {

/// One problem found in a maze file: where it is and what is wrong.
struct MazeIssue {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    /// A JSON pointer ("/walls/3/to") or "line L, column C" for syntax errors; empty when the
    /// problem concerns the whole file.
    std::string place;
    std::string message;
};

/// Formats issues as "FILE: PLACE: error: MESSAGE", one per line.
std::string formatIssues(const std::string& fileName, const std::vector<MazeIssue>& issues);
bool hasErrors(const std::vector<MazeIssue>& issues);

}  // namespace qnav
