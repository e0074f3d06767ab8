// Fuzz target: the 256-byte .maz importer (qnav-cli convert, File > Import maze).
#include "core/maze/MazeImporters.h"
#include "tests/fuzz/FuzzCheck.h"
#include "tests/fuzz/FuzzImportedMaze.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    qnav::fuzz::requireImported(importMazBytes(fuzz::textOf(data, size)));
    return 0;
}
