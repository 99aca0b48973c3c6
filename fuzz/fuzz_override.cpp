// Override parser and application: each input line is one PATH=VALUE
// override of the mini model (as in a case's `overrides:` or `--set`).
#include <sstream>
#include <vector>

#include "fuzz/fuzz_support.hpp"
#include "src/common/input_file.hpp"
#include "src/model/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace boresight;
    static const std::string mini = readInputFile(fuzz::sourcePath("models/mini/mini.urdf"));
    std::vector<std::string> lines;
    std::istringstream in(fuzz::asText(data, size));
    for (std::string l; std::getline(in, l) && lines.size() < 64;) lines.push_back(l);
    BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS({
        model::ParseOptions opt;
        for (std::size_t i = 0; i < lines.size(); ++i)
            opt.overrides.push_back(model::parseOverride(lines[i], "fuzz.yaml: overrides[" + std::to_string(i) + "]"));
        model::loadModelSpecFromString(mini, fuzz::sourcePath("models/mini/mini.urdf"), fuzz::sourcePath("models/mini"),
                                       opt);
    });
    return 0;
}
