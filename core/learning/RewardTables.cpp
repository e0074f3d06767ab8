#include "core/learning/RewardTables.h"

namespace qnav {

RewardTables RewardTables::paper() {
    RewardTables tables;
    // The paper lists its rows as 123, 321, 132, 312, 213, 231; placed here in canonical order.
    auto set = [&](const char* label, std::array<double, 3> health, std::array<double, 3> sub) {
        const auto row = static_cast<std::size_t>(*rankStateFromLabel(label));
        tables.health[row] = health;
        tables.subHealth[row] = sub;
    };
    set("123", {0, 1, 5}, {-3, -1, 0});
    set("321", {5, 1, 0}, {0, -1, -3});
    set("132", {0, 5, 1}, {-3, 0, -1});
    set("312", {5, 0, 1}, {0, -3, -1});
    set("213", {1, 0, 5}, {-1, -3, 0});
    set("231", {1, 5, 0}, {-1, 0, -3});
    return tables;
}

}  // namespace qnav
