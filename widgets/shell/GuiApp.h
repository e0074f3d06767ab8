#pragma once

namespace qnav {

/// The qnav program: `qnav [MAZE] [options]` (qnav --help lists them; docs/gui.md). It opens the
/// window on MAZE (else the last maze, else the bundled spiral), applies the options, and with
/// --screenshot makes the decisions asked for, saves the whole window to the file and exits 0.
/// Bad arguments or files: a message on stderr naming the option or the file, and exit status 2.
int runGui(int argc, char** argv);

}  // namespace qnav
