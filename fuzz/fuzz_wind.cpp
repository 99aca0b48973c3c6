// Measured-wind readers (TOA5 and CSV, format detection, cleaning): any
// bytes as a wind file. The readers take paths, so the input is written to
// a file first (in $TMPDIR, one per process).
#include <unistd.h>

#include <cstdio>

#include "fuzz/fuzz_support.hpp"
#include "wind/wind_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace boresight;
    static const std::string path = [] {
        const char* tmp = std::getenv("TMPDIR");
        return std::string(tmp && *tmp ? tmp : "/tmp") + "/boresight-fuzz-wind." + std::to_string(::getpid()) + ".dat";
    }();
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS({ wind::readWindFiles({path}); });
    return 0;
}
