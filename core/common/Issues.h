#pragma once
// The one way core reports bad input: a value, or the located issues that prevented it. Every
// reader of a file, a parameter or a configuration returns a Result; an issue names its place (a
// JSON pointer such as "/walls/3/to", "line L, column C", "byte offset N", a parameter key, or
// nothing for the input as a whole) and says what is wrong, so that the CLI can print
// "FILE: PLACE: message" and exit 2, and the GUI show it in a dialog with the session unchanged.
// Exceptions are kept for broken preconditions (a programming error, such as a Q-table of the
// wrong size) and for failures to write.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// One problem found in an input: where it is and what is wrong.
struct Issue {
    enum class Severity { Error, Warning };

    Issue() = default;
    Issue(Severity kind, std::string where, std::string text, std::string textTemplate = {},
          std::vector<std::string> values = {})
        : severity(kind),
          place(std::move(where)),
          message(std::move(text)),
          messageTemplate(std::move(textTemplate)),
          arguments(std::move(values)) {}

    Severity severity = Severity::Error;
    /// A JSON pointer ("/walls/3/to"), "line L, column C", "byte offset N" or a key; empty when
    /// the problem concerns the whole input.
    std::string place;
    std::string message;
    /// For a message the GUI translates although it carries values: the English text with %1,
    /// %2... for `arguments` (marked QNAV_TRANSLATABLE where it is written); `message` is that
    /// text filled in. Empty when the message is fixed text or not translated.
    std::string messageTemplate;
    std::vector<std::string> arguments;

    /// "PLACE: message", or the message alone when there is no place.
    std::string text() const { return place.empty() ? message : place + ": " + message; }
    bool operator==(const Issue&) const = default;
};

using Issues = std::vector<Issue>;

/// An error at `place`.
inline Issue errorAt(std::string place, std::string message) {
    return {Issue::Severity::Error, std::move(place), std::move(message)};
}

/// A warning or error whose message is `messageTemplate` with %1, %2... replaced by `arguments`.
Issue templatedIssue(Issue::Severity severity, std::string place, std::string messageTemplate,
                     std::vector<std::string> arguments);

/// Formats issues as "FILE: PLACE: error: MESSAGE" (or warning), one per line.
std::string formatIssues(const std::string& fileName, const Issues& issues);
bool hasErrors(const Issues& issues);

/// A value, or the errors that prevented it; warnings may come with a value.
template <typename T>
struct Result {
    std::optional<T> value;  ///< present when there is no error
    Issues issues;           ///< errors and warnings, in the order they were found

    Result() = default;
    Result(T v) : value(std::move(v)) {}  // NOLINT: a value converts, as std::optional does
    Result(Issue error) { issues.push_back(std::move(error)); }  // NOLINT: as an error
    bool ok() const { return value.has_value(); }
    const T& operator*() const { return *value; }
    T& operator*() { return *value; }
    const T* operator->() const { return &*value; }
    T* operator->() { return &*value; }
    /// The first error, or nothing.
    const Issue* firstError() const {
        for (const auto& issue : issues)
            if (issue.severity == Issue::Severity::Error)
                return &issue;
        return nullptr;
    }
    /// The first error as "PLACE: message" ("" when there is none).
    std::string errorText() const { return firstError() ? firstError()->text() : std::string(); }
    /// The same issues with `prefix` put before each place: an input inside another one (the
    /// maze of an experiment file is at "/maze").
    template <typename U>
    static Result nestedIn(const std::string& prefix, const Result<U>& inner) {
        Result out;
        for (Issue issue : inner.issues) {
            issue.place = prefix + issue.place;
            out.issues.push_back(std::move(issue));
        }
        return out;
    }
};

}  // namespace qnav
