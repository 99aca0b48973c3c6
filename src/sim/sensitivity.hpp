#pragma once
// What-if sensitivities of a case's pointing error to model parameters
// (docs/case-format.md, "Sensitivities: boresight sensitivity"): the case run
// with each parameter scaled down and up by a step through the model's
// override mechanism (`PATH*=FACTOR`, docs/model-format.md), and the
// elasticities d ln(PE) / d ln(p) by central difference, ranked.
#include <array>
#include <functional>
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
    std::vector<std::string> params;   // override paths ELEMENT[NAME]/...@ATTRIBUTE (numeric attributes)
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

/// Called before each run: its number (from 1), how many, what it is.
using SensitivityProgress = std::function<void(int run, int runs, const std::string& what)>;

/// Run the case as it is and with each parameter scaled by (1 -+ step).
/// InputError (exit 2) for a bad step, an empty or malformed parameter, a path
/// that matches no element or no numeric attribute (naming it; found when the
/// scaled model is prepared, before the runs); RunError if a run diverges.
SensitivityResult calcSensitivity(const CaseSpec& c, const SensitivityOptions& options,
                                  const SensitivityProgress& progress = {});

nlohmann::json sensitivityJson(const SensitivityResult& r);
std::string sensitivityMarkdown(const SensitivityResult& r);

}  // namespace boresight::sim
