#include "core/common/Rng.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace qnav {

std::string Rng::State::engineText() const {
    std::string text;
    text.reserve(engineWords.size() * 21);
    for (std::size_t i = 0; i < engineWords.size(); ++i) {
        if (i > 0)
            text += ' ';
        text += std::to_string(engineWords[i]);
    }
    return text;
}

std::optional<std::vector<std::uint64_t>> Rng::State::parseEngineText(std::string_view text) {
    std::vector<std::uint64_t> words;
    words.reserve(313);  // std::mt19937_64: 312 words and its position
    const char* at = text.data();
    const char* const end = text.data() + text.size();
    auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    for (;;) {
        while (at != end && isSpace(*at))
            ++at;
        if (at == end)
            return words;
        std::uint64_t word = 0;
        const auto [next, error] = std::from_chars(at, end, word);
        if (error != std::errc() || (next != end && !isSpace(*next)))
            return std::nullopt;
        words.push_back(word);
        at = next;
    }
}

Rng::State Rng::state() const {
    std::ostringstream out;
    out << engine_;
    // The words of the library's own text: whatever it writes, setState reads back.
    return {*State::parseEngineText(out.str()), hasSpareNormal_, spareNormal_};
}

bool Rng::setState(const State& state) {
    std::istringstream in(state.engineText());
    std::mt19937_64 engine;
    in >> engine;
    if (in.fail())
        return false;
    in >> std::ws;
    if (!in.eof())
        return false;
    engine_ = engine;
    hasSpareNormal_ = state.hasSpareNormal;
    spareNormal_ = state.spareNormal;
    return true;
}

double Rng::standardNormal() {
    if (hasSpareNormal_) {
        hasSpareNormal_ = false;
        return spareNormal_;
    }
    double u = 0.0, v = 0.0, s = 0.0;
    do {
        u = 2.0 * uniform01() - 1.0;
        v = 2.0 * uniform01() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spareNormal_ = v * factor;
    hasSpareNormal_ = true;
    return u * factor;
}

std::size_t Rng::categorical(std::span<const double> probabilities) {
    double total = 0.0;
    for (double p : probabilities)
        total += p;
    const double u = uniform01() * total;
    double cumulative = 0.0;
    std::size_t lastPositive = 0;
    for (std::size_t i = 0; i < probabilities.size(); ++i) {
        if (probabilities[i] <= 0.0)
            continue;
        lastPositive = i;
        cumulative += probabilities[i];
        if (u < cumulative)
            return i;
    }
    return lastPositive;
}

}  // namespace qnav
