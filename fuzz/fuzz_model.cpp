// Model parser + validator + builder: any bytes as a model file in the
// folder of the mini model (so meshes resolve as for a real file).
#include "fuzz/fuzz_support.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace boresight;
    const std::string text = fuzz::asText(data, size);
    BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS({
        model::ParseOptions opt;
        opt.missingMeshes = model::MissingMeshPolicy::Skip;
        const model::ModelSpec spec =
            model::loadModelSpecFromString(text, "fuzz.urdf", fuzz::sourcePath("models/mini"), opt);
        // Small models only: the builder's cost grows with the body count, not its correctness.
        if (spec.links.size() <= 64) model::buildSystem(spec);
    });
    return 0;
}
