// Fuzz target: a Q-table JSON file (File > Import Q-table, format qnav-qtable), read for each
// state encoding. A table it accepts must be written and read back unchanged.
#include "core/formats/QTableFiles.h"
#include "tests/fuzz/FuzzCheck.h"
#include "tests/fuzz/FuzzEncoders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const std::string_view text = fuzz::textOf(data, size);
    for (const StateEncoder& encoder : fuzz::everyEncoder()) {
        const Result<QTable> table = qTableFromJsonText(text, encoder);
        fuzz::requireReaderContract(table);
        if (table.ok()) {
            const Result<QTable> again =
                qTableFromJsonText(qTableToJson(*table, encoder).dump(2), encoder);
            fuzz::require(again.ok() && *again == *table, "a written Q-table reads back unchanged");
        }
    }
    return 0;
}
