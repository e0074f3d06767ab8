#pragma once
// A run's whole steps.csv as text, written as qnav-cli writes it (writeStepsCsv), for the tests
// that compare or pin its bytes.

#include "core/formats/StepsCsv.h"
#include "core/runner/Simulation.h"

#include <sstream>
#include <string>

namespace qnav::testing {

inline std::string stepsCsvOf(const Simulation& simulation) {
    std::ostringstream out;
    writeStepsCsv(out, simulation.history(), simulation.encoder());
    return out.str();
}

}  // namespace qnav::testing
