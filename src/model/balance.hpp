#pragma once
// <bs:balance>: a counterweight whose mass follows from the rest of the model
// when it is loaded (docs/model-format.md, "bs:balance").
#include "src/model/spec.hpp"

namespace boresight::model {

/// Residual offset of the balanced mass centre from the axis above which the
/// model loads with a warning: the counterweight's position cannot cancel the
/// first moment by its mass alone.
inline constexpr double kBalanceWarnOffset = 1e-3;  // m

/// Set the mass of each <bs:balance> link so that the mass centre of the
/// links, beams and superelements carried by the axis's joint lies as close
/// to the axis as possible: the mass cancels the first moment along the
/// link's arm (least squares), and with adjust="mass_and_position" the link's
/// mass centre moves across the arm (perpendicular to it and to the axis) to
/// cancel the rest exactly. The link's inertia is scaled with its mass. Fills
/// the results in spec.balances. Throws InputError (file, element, reason).
void applyBalances(ModelSpec& spec);

}  // namespace boresight::model
