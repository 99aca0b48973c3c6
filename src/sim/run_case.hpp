#pragma once
// Run a loaded case end to end: model (with the case's overrides), controller
// file, excitation modules, simulation, provenance. Shared by `boresight run`,
// campaigns and the tour.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/control_config.hpp"
#include "src/sim/run_output.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

/// Parsed, validated models and controller files kept for the cases a process
/// runs one after another (a campaign worker): a case whose model file (same
/// path and SHA-256 of the content, the hash the run's provenance records) and
/// overrides, or controller file, were read before reuses the immutable copy
/// instead of parsing again. The Simbody system is still built per case: its
/// force elements (wind loads) belong to the case.
class ModelCache {
public:
    /// `sha256`: of the model file's content as it is now.
    std::shared_ptr<const model::ModelSpec> model(const CaseSpec& c, const std::string& sha256);
    std::shared_ptr<const control::ControlConfig> control(const std::string& path, const std::string& sha256);
    long hits() const { return hits_; }
    long misses() const { return misses_; }

private:
    template <class T>
    struct Entry {
        std::string stamp;  // SHA-256 of the file's content when it was read
        std::shared_ptr<const T> value;
    };
    std::map<std::string, Entry<model::ModelSpec>> models_;       // key: path + overrides
    std::map<std::string, Entry<control::ControlConfig>> controls_;  // key: path
    long hits_ = 0, misses_ = 0;
    static constexpr std::size_t kMaxModels = 16;  // entries kept; more distinct models start the cache afresh
};

struct CaseRun {
    RunResult result;
    Provenance provenance;
};

/// `cache` (optional) supplies the model and controller file when they were
/// read before.
CaseRun runCase(const CaseSpec& c, const ProgressCallback& progress = {}, ModelCache* cache = nullptr);

}  // namespace boresight::sim
