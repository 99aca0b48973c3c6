// Case parser + compile step: any bytes as a case file in cases/ (so that
// `model: ../models/...` finds the shipped models), then prepareCase in
// check mode, as `boresight campaign --dry-run` checks each case.
#include "fuzz/fuzz_support.hpp"
#include "src/common/yaml_util.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/prepare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace boresight;
    static sim::ModelCache cache;  // each model built once, as a campaign worker keeps them
    BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS({
        const YamlNode root = YamlNode::loadString(fuzz::asText(data, size), fuzz::sourcePath("cases/fuzz.yaml"));
        const sim::CaseSpec c = sim::parseCase(root, fuzz::sourcePath("cases"));
        sim::PrepareOptions o;
        o.mode = sim::PrepareMode::Check;
        o.cache = c.overrides.empty() ? &cache : nullptr;  // overridden models would grow the cache without bound
        sim::prepareCase(c, o);
    });
    return 0;
}
