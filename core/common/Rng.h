#pragma once
// The one random source of a run. Every draw is derived from std::mt19937_64's raw 64-bit output
// by our own code, because the standard distributions (uniform_real_distribution,
// normal_distribution, ...) are allowed to differ between library implementations, and QNav
// promises the same bytes for the same seed.

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace qnav {

class Rng {
  public:
    explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

    void reseed(std::uint64_t seed) {
        engine_.seed(seed);
        hasSpareNormal_ = false;
    }

    /// Everything the generator will draw from: the engine's state as the C++ standard library
    /// writes a std::mt19937_64 (operator<<: libstdc++ writes its 312 state words and its
    /// position), word by word, and the spare normal variate. A run's checkpoints keep it, so
    /// that the run goes on from there exactly. Kept as numbers (2.5 KB) rather than the text
    /// (about 6 KB), since a long run keeps many.
    struct State {
        std::vector<std::uint64_t> engineWords;
        bool hasSpareNormal = false;
        double spareNormal = 0.0;
        bool operator==(const State&) const = default;
        /// The engine's words as operator<< writes them (decimal, one space between): the
        /// form files keep.
        std::string engineText() const;
        /// The words of such a text; nullopt when it is not whole numbers separated by spaces.
        static std::optional<std::vector<std::uint64_t>> parseEngineText(std::string_view text);
    };
    State state() const;
    /// Puts back a state() (of the same standard library); false, and nothing changes, when
    /// `state.engineWords` are not one.
    bool setState(const State& state);

    /// Raw 64 bits.
    std::uint64_t next() { return engine_(); }

    /// Uniform in [0, 1) with 53 random bits.
    double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    /// Uniform integer in [0, n) for 0 < n <= 2^53 (scaled from 53 random bits; the bias is
    /// below 2^-40 for the small n used here).
    std::uint64_t uniformIndex(std::uint64_t n) {
        return static_cast<std::uint64_t>(uniform01() * static_cast<double>(n));
    }

    /// Standard normal variate (Marsaglia polar method; spare value kept).
    double standardNormal();

    /// Index drawn with the given probabilities (they need not sum exactly to 1; the last
    /// index with a positive weight absorbs rounding).
    std::size_t categorical(std::span<const double> probabilities);

  private:
    std::mt19937_64 engine_;
    bool hasSpareNormal_ = false;
    double spareNormal_ = 0.0;
};

}  // namespace qnav
