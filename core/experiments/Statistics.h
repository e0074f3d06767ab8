#pragma once
// Summaries of many runs: a proportion with its Wilson score interval, and a sample's quartiles.

#include <cstddef>
#include <vector>

namespace qnav {

/// A proportion k / n with its Wilson score interval (Wilson 1927), which unlike the normal
/// approximation stays inside [0, 1] and is not empty at k = 0 or k = n.
struct Proportion {
    std::size_t successes = 0;
    std::size_t trials = 0;
    double estimate = 0.0;  ///< k / n (0 when n = 0)
    double low = 0.0;
    double high = 0.0;
};
/// `z` is the normal quantile of the confidence level (1.959964 for 95%).
Proportion wilsonInterval(std::size_t successes, std::size_t trials, double z = 1.959963984540054);

/// Minimum, quartiles, maximum, the 10th and 90th percentiles and the mean. Quartiles interpolate
/// linearly between order statistics (Hyndman and Fan type 7, the default of R and NumPy): q(p) =
/// x[h] + (h - floor h)(x[h+1] - x[h]) with h = (n - 1) p on the sorted 0-based sample.
struct Quartiles {
    std::size_t count = 0;
    double minimum = 0.0;
    double lower = 0.0;  ///< 25th percentile
    double median = 0.0;
    double upper = 0.0;  ///< 75th percentile
    double maximum = 0.0;
    double lowDecile = 0.0;   ///< 10th percentile (the comparison's box plot whiskers)
    double highDecile = 0.0;  ///< 90th percentile
    double mean = 0.0;
};
Quartiles quartiles(std::vector<double> values);

}  // namespace qnav
