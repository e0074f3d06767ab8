#include "core/maze/MazeIssue.h"

#include <algorithm>

namespace qnav {

std::string formatIssues(const std::string& fileName, const std::vector<MazeIssue>& issues) {
    std::string out;
    for (const auto& issue : issues) {
        out += fileName;
        if (!issue.place.empty())
            out += ": " + issue.place;
        out += issue.severity == MazeIssue::Severity::Error ? ": error: " : ": warning: ";
        out += issue.message;
        out += '\n';
    }
    return out;
}

bool hasErrors(const std::vector<MazeIssue>& issues) {
    return std::any_of(issues.begin(), issues.end(), [](const MazeIssue& issue) {
        return issue.severity == MazeIssue::Severity::Error;
    });
}

}  // namespace qnav
