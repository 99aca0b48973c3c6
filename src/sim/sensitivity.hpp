#pragma once
// What-if sensitivities of a case's pointing error to model parameters
// (docs/case-format.md, "Sensitivities: boresight sensitivity"): the case run
// with each parameter scaled down and up by a step through the model's
// override mechanism (`PATH*=FACTOR`, docs/model-format.md), and the
// elasticities d ln(PE) / d ln(p) by central difference, ranked.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/sim/case_spec.hpp"
#include "src/sim/spectra.hpp"

namespace boresight::sim {

/// Channels whose dynamic value in the case as it is lies below this
/// fraction of the larger of the XEL and EL PE have no elasticity (null):
/// their value is rounding noise.
inline constexpr double kNegligibleDynamic = 1e-6;

struct SensitivityOptions {
    /// Model override paths ELEMENT[NAME]/...@ATTRIBUTE (numeric attributes),
    /// or `control:KEYPATH` for a number of the controller file
    /// (axes.el.position.kp, controllers/control_overrides.hpp).
    std::vector<std::string> params;
    double step = 0.1;                 // relative: p (1 - step) and p (1 + step), 0 < step < 1
    Solver solver = Solver::Modal;
    std::optional<double> durationS;   // --duration
};

struct SensitivityRow {
    std::string param;
    /// Dynamic value (rad) of each statistics channel (spectrumChannelNames) down and up.
    std::array<double, kSpectrumChannels> down{}, up{};
    /// (ln up - ln down) / (ln(1 + step) - ln(1 - step)) per channel (NaN:
    /// a value is 0, or the channel is negligible, kNegligibleDynamic).
    std::array<double, kSpectrumChannels> elasticity{};
    double rankKey() const;            // max |elasticity| of pe_xel, pe_el
};

struct SensitivityResult {
    std::string caseName;
    Solver solver = Solver::Modal;
    double step = 0.1;
    std::array<double, kSpectrumChannels> base{};   // dynamic values of the case as it is (rad)
    std::vector<SensitivityRow> rows;               // ranked: largest rankKey first
};

/// The prefix of a controller parameter: `control:axes.el.position.kp`.
inline constexpr const char* kControlParamPrefix = "control:";
/// The controller key path of a `control:KEYPATH` parameter; "" for a model parameter.
std::string controlParamPath(const std::string& param);

/// One of the 2N+1 runs of a sensitivity: the case as it is (overrides
/// empty), or with one parameter scaled: a model parameter by `PATH*=FACTOR`
/// appended to the case's overrides, a controller parameter by
/// `KEYPATH*=FACTOR` appended to its control_overrides.
struct SensitivityVariant {
    std::string what;        // "the case as it is", "PATH x 0.9"
    std::string override;    // "" or PATH*=FACTOR (model)
    std::string controlOverride;  // "" or KEYPATH*=FACTOR (controller file)
    int param = -1;          // index into SensitivityOptions::params (-1: the case as it is)
    double factor = 1;
};

/// The runs in their order: the case as it is, then per parameter down and
/// up. InputError (exit 2) for a bad step or an empty or malformed
/// parameter (a path that matches nothing is found when the scaled case is
/// prepared).
std::vector<SensitivityVariant> sensitivityVariants(const SensitivityOptions& options);

/// The case with a variant's override (model or controller) appended.
CaseSpec applyVariant(const CaseSpec& c, const SensitivityVariant& v);

/// The elasticities from the dynamic values (rad, per statistics channel) of
/// the runs of sensitivityVariants, in that order; ranked. The serial path
/// (calcSensitivity) and the campaign path (campaign/studies) both end here.
SensitivityResult assembleSensitivity(const std::string& caseName, const SensitivityOptions& options,
                                      const std::vector<std::array<double, kSpectrumChannels>>& values);

/// Called before each run: its number (from 1), how many, what it is.
using SensitivityProgress = std::function<void(int run, int runs, const std::string& what)>;

/// Run the case as it is and with each parameter scaled by (1 -+ step), one
/// run after the other in this process.
/// InputError (exit 2) for a bad step, an empty or malformed parameter, a path
/// that matches no element or no numeric attribute (naming it; found when the
/// scaled model is prepared, before the runs); RunError if a run diverges.
SensitivityResult calcSensitivity(const CaseSpec& c, const SensitivityOptions& options,
                                  const SensitivityProgress& progress = {});

nlohmann::json sensitivityJson(const SensitivityResult& r);
std::string sensitivityMarkdown(const SensitivityResult& r);

}  // namespace boresight::sim
