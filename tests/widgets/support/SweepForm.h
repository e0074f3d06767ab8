#pragma once
// The sweep dialog as the shell tests fill it: one axis, the seeds, and a sweep run to its end.
#include "widgets/shell/ParameterSweepDialog.h"

#include <QtTest>

namespace qnav::testing {

/// Parameters whose runs are short: one episode of at most `maxSteps` steps.
inline SimulationParams shortRuns(int maxSteps) {
    SimulationParams params;
    params.episodes = 1;
    params.maxSteps = maxSteps;
    return params;
}

/// Axis 1 `key` over `values`, the other axes left out, and the seeds `seeds`.
inline void fillOneAxis(ParameterSweepDialog& dialog, const QString& key, const QString& values,
                        const QString& seeds) {
    dialog.setRow(0, key, values);
    for (int row = 1; row < static_cast<int>(kMaxSweepKeys); ++row)
        dialog.setRow(row, "", "");
    dialog.setSeeds(seeds);
}

/// Starts the sweep and waits for it to end; true when it ran to the end within two minutes.
inline bool sweepToTheEnd(ParameterSweepDialog& dialog) {
    QSignalSpy ended(&dialog, &ParameterSweepDialog::sweepEnded);
    QString error;
    return dialog.start(&error) && ended.wait(120000) && ended.at(0).at(0).toBool();
}

}  // namespace qnav::testing
