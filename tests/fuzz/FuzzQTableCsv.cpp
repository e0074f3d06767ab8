// Fuzz target: a Q-table CSV (File > Import Q-table, qtable.csv), read for each state encoding
// (the GUI reads it for the encoding of the run). A table it accepts must be written and read
// back unchanged.
#include "core/formats/QTableFiles.h"
#include "tests/fuzz/FuzzCheck.h"
#include "tests/fuzz/FuzzEncoders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const std::string text(fuzz::textOf(data, size));
    for (const StateEncoder& encoder : fuzz::everyEncoder()) {
        const Result<QTable> table = qTableFromCsv(text, encoder);
        fuzz::requireReaderContract(table);
        if (table.ok()) {
            const Result<QTable> again = qTableFromCsv(qTableCsv(*table, encoder), encoder);
            fuzz::require(again.ok() && *again == *table, "a written Q-table reads back unchanged");
        }
    }
    return 0;
}
