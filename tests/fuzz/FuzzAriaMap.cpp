// Fuzz target: the ARIA .map importer (qnav-cli convert, File > Import maze), at scale 1.
#include "core/maze/MazeImporters.h"
#include "tests/fuzz/FuzzCheck.h"
#include "tests/fuzz/FuzzImportedMaze.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    qnav::fuzz::requireImported(importAriaMap(fuzz::textOf(data, size)));
    return 0;
}
