#include "core/experiments/Statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace qnav {

namespace {
double sortedQuantile(const std::vector<double>& sorted, double p) {
    if (sorted.empty())
        return 0.0;
    const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
    const auto below = static_cast<std::size_t>(std::floor(h));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}
}  // namespace

Proportion wilsonInterval(std::size_t successes, std::size_t trials, double z) {
    Proportion p;
    p.successes = successes;
    p.trials = trials;
    if (trials == 0) {
        p.high = 1.0;  // nothing observed: anything is possible
        return p;
    }
    const double n = static_cast<double>(trials);
    const double phat = static_cast<double>(successes) / n;
    const double z2 = z * z;
    const double denominator = 1.0 + z2 / n;
    const double centre = (phat + z2 / (2.0 * n)) / denominator;
    const double half = z * std::sqrt(phat * (1.0 - phat) / n + z2 / (4.0 * n * n)) / denominator;
    p.estimate = phat;
    p.low = std::max(0.0, centre - half);
    p.high = std::min(1.0, centre + half);
    return p;
}

Quartiles quartiles(std::vector<double> values) {
    Quartiles q;
    q.count = values.size();
    if (values.empty())
        return q;
    std::sort(values.begin(), values.end());
    q.minimum = values.front();
    q.maximum = values.back();
    q.lower = sortedQuantile(values, 0.25);
    q.median = sortedQuantile(values, 0.5);
    q.upper = sortedQuantile(values, 0.75);
    q.lowDecile = sortedQuantile(values, 0.1);
    q.highDecile = sortedQuantile(values, 0.9);
    q.mean =
        std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    return q;
}

}  // namespace qnav
