#pragma once
// Search controller gains of one axis that meet position-loop targets on the
// flexible model: -3 dB bandwidth, phase margin and (optionally) gain margin.
#include <optional>
#include <string>

#include "src/linear/loop_analysis.hpp"

namespace boresight::linear {

struct TuneTargets {
    double bandwidthHz = 0;
    double phaseMarginDeg = 0;
    std::optional<double> gainMarginDb;
    std::vector<double> elevationsDeg = {60.0};  // the targets are met on average over these
};

struct TuneResult {
    control::ControlConfig control;     // the input with the tuned gains of the axis
    std::vector<LoopAnalysis> analyses; // at each elevation
    double cost = 0;
    int evaluations = 0;
    bool met = false;                   // every target within its tolerance at every elevation
};

/// Tunes position kp, position ki and velocity kp of `axis` (velocity ki,
/// filters, feedforward and drive stage keep the values of `start`). Tolerances for "met": bandwidth 10 %, phase margin
/// 5 deg, gain margin 2 dB.
TuneResult tuneAxis(const model::BuiltSystem& sys, const control::ControlConfig& start, const std::string& axis,
                    const TuneTargets& targets);

}  // namespace boresight::linear
