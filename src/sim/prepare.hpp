#pragma once
// The one compile step of a case (as MuJoCo compiles a spec into a model):
// everything a run needs, resolved and checked, before anything is simulated.
// `boresight run`, campaigns (run and --dry-run), the wind and scan sweeps,
// the campaign report, the renderer and the tour all go through
// prepareCase(); nothing else checks cases, so a case the dry run accepts is a
// case the run accepts, with the same message when it is refused.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/control_config.hpp"
#include "src/model/spec.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/provenance.hpp"
#include "src/sim/scan_case.hpp"
#include "src/sim/servo.hpp"
#include "src/sim/telescope.hpp"
#include "wind/wind_case.hpp"

namespace boresight::sim {

/// Parsed models, controller files and built telescope systems kept for the
/// cases a process runs one after another (a campaign worker): a case whose
/// model file (same path and SHA-256 of the content, the hash the run's
/// provenance records) and overrides, or controller file, were read before
/// (and control overrides) reuses the immutable copy instead of parsing and building again.
class ModelCache {
public:
    /// `sha256`: of the model file's content as it is now ("" = do not cache).
    std::shared_ptr<const model::ModelSpec> model(const CaseSpec& c, const std::string& sha256);
    /// The controller file of `c` with its control_overrides (`sha256`: of the file's content).
    std::shared_ptr<const control::ControlConfig> control(const CaseSpec& c, const std::string& sha256);
    /// The built system of the model of `c` (as model() identifies it).
    std::shared_ptr<const TelescopeSystem> telescope(const CaseSpec& c, const std::string& sha256);
    long hits() const { return hits_; }
    long misses() const { return misses_; }
    long systemsBuilt() const { return systemsBuilt_; }

private:
    template <class T>
    struct Entry {
        std::string stamp;  // SHA-256 of the file's content when it was read
        std::shared_ptr<const T> value;
    };
    std::map<std::string, Entry<model::ModelSpec>> models_;         // key: path + overrides
    std::map<std::string, Entry<TelescopeSystem>> systems_;         // key: path + overrides
    std::map<std::string, Entry<control::ControlConfig>> controls_;  // key: path + control overrides
    long hits_ = 0, misses_ = 0, systemsBuilt_ = 0;
    static constexpr std::size_t kMaxModels = 16;  // entries kept; more distinct models start the cache afresh
};

enum class PrepareMode {
    Run,    // everything built, for a run
    Check   // every check of a run, but a synthetic wind series is built for 1 s only (dry runs, sweeps)
};

struct PrepareOptions {
    PrepareMode mode = PrepareMode::Run;
    /// --duration of `boresight run`: replaces the case's duration_s; its
    /// refusals name the option.
    std::optional<double> durationS;
    /// --solver: replaces the case's solver.
    std::optional<Solver> solver;
    ModelCache* cache = nullptr;   // optional: reuse models, controller files and systems
};

/// A case ready to run. Immutable; one PreparedCase may be run many times.
struct PreparedCase {
    CaseSpec spec;                                    // with durationS resolved (scan's duration, --duration)
    Provenance provenance;
    std::shared_ptr<const model::ModelSpec> model;
    std::shared_ptr<const control::ControlConfig> control;  // the case's feedforward applied
    std::shared_ptr<const TelescopeSystem> telescope;
    std::optional<ScanCase> scan;
    std::optional<wind::WindCase> wind;               // Check mode: a synthetic series covers 1 s only
    CommandSource commands;                           // pose held (+ scan) + command excitations
    long outputEvery = 1;                             // record every n-th control sample
    long frameEvery = 0;                              // frames every n-th sample (0: none)
    std::vector<std::string> warnings;                // known before the run
    double samplePeriod() const { return control->samplePeriod(); }
};

/// Compile a case. Throws InputError (file, key or line, reason) for anything a
/// run would refuse: the model with its overrides, the controller file and
/// its storage bounds, the pose within the joint limits, the scan trajectory
/// within the axis limits and its duration, the wind section (and that the
/// model has aero elements), torque steps on existing links, the output rate
/// against the control rate, the statistics window, --duration.
PreparedCase prepareCase(const CaseSpec& c, const PrepareOptions& options = {});

/// The commands of a tracking case: the pose held, plus its command
/// excitations (sines, steps).
CommandSource caseCommands(const CaseSpec& c);

/// prepareCase for a model and controller already in memory (specs built in
/// code, tests): c.modelPath/controlPath are not read; every other check is
/// made. The provenance names no files.
PreparedCase prepareCase(const CaseSpec& c, std::shared_ptr<const model::ModelSpec> model,
                         const control::ControlConfig& control, const PrepareOptions& options = {});

/// prepareCase in Check mode: "" if the case is valid, else the InputError
/// message; *durationS (if given) gets the resolved duration.
std::string checkCase(const CaseSpec& c, ModelCache* cache = nullptr, double* durationS = nullptr);

}  // namespace boresight::sim
