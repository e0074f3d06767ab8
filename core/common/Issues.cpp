#include "core/common/Issues.h"

#include <algorithm>

namespace qnav {

std::string formatIssues(const std::string& fileName, const Issues& issues) {
    std::string out;
    for (const auto& issue : issues) {
        out += fileName;
        if (!issue.place.empty())
            out += ": " + issue.place;
        out += issue.severity == Issue::Severity::Error ? ": error: " : ": warning: ";
        out += issue.message;
        out += '\n';
    }
    return out;
}

Issue templatedIssue(Issue::Severity severity, std::string place, std::string messageTemplate,
                     std::vector<std::string> arguments) {
    std::string message;
    for (std::size_t i = 0; i < messageTemplate.size(); ++i) {
        const char next = i + 1 < messageTemplate.size() ? messageTemplate[i + 1] : '\0';
        if (messageTemplate[i] == '%' && next >= '1' && next <= '9' &&
            static_cast<std::size_t>(next - '1') < arguments.size()) {
            message += arguments[static_cast<std::size_t>(next - '1')];
            ++i;
        } else {
            message += messageTemplate[i];
        }
    }
    return {severity, std::move(place), std::move(message), std::move(messageTemplate),
            std::move(arguments)};
}

bool hasErrors(const Issues& issues) {
    return std::any_of(issues.begin(), issues.end(),
                       [](const Issue& issue) { return issue.severity == Issue::Severity::Error; });
}

}  // namespace qnav
