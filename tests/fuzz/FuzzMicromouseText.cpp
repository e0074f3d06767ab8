// Fuzz target: the micromouse text importer (qnav-cli convert, File > Import maze), at the
// default cell size. What it imports must be a maze that saves and reloads unchanged.
#include "core/maze/MazeImporters.h"
#include "tests/fuzz/FuzzCheck.h"
#include "tests/fuzz/FuzzImportedMaze.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    qnav::fuzz::requireImported(importMicromouseText(fuzz::textOf(data, size)));
    return 0;
}
