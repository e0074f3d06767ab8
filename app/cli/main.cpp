// qnav-cli: the headless front end of the QNav core (docs/cli.md).
#include "app/cli/CliCommands.h"

int main(int argc, char** argv) {
    return qnav::cli::runCli(argc, argv);
}
