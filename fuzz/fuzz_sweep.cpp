// Sweep expander: any bytes as a sweep file in cases/ (base cases and
// models resolve against the shipped files).
#include "fuzz/fuzz_support.hpp"
#include "src/campaign/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace boresight;
    BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS({
        campaign::Sweep sw = campaign::parseSweep(fuzz::asText(data, size), fuzz::sourcePath("cases/fuzz-sweep.yaml"),
                                                  fuzz::sourcePath("cases"));
        // The case text each expanded case becomes, read back like a worker does.
        for (std::size_t i = 0; i < sw.cases.size() && i < 16; ++i) campaign::makeCaseSpec(sw, sw.cases[i]);
    });
    return 0;
}
