// qnav-cli: the headless front end of the QNav core (DESIGN.md section 6).
#include "app/cli/CliCommands.h"

int main(int argc, char** argv) {
    return qnav::cli::runCli(argc, argv);
}
