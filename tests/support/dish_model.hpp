#pragma once
// The small superelement dish shared by the tests (deformed M1, superelement
// runs, output-point wind loads): a Cassegrain with f1 = 4 m, D = 8 m, M2 at
// 3 m, focus 1 m behind M1, on an elevation structure. The dish is an inline
// superelement on the elevation link: 8 radial ribs with nodes on the
// paraboloid at r = 1..4 m (outputs m1_<rib>_<ring>), hoops joining the ribs
// at each ring, clamped at a hub 0.5 m below the vertex; 12 modes, 7.5 t.
// The dish axis is x of the elevation link (the superelement frame S is
// turned by 90 deg about y: S z = link x); the vertex is the link origin.
#include <string>

namespace boresight::testing {

inline constexpr double kDishFocalLength = 4.0, kDishDiameter = 8.0;
inline constexpr int kDishRibs = 8, kDishRings = 4;

struct DishModelOptions {
    double elevationMass = 1e5;       // kg, the elevation structure without the dish
    double elevationInertia = 1e6;    // kg m^2, each principal moment
    double motorInertia = 1e3;        // kg m^2 (bs:drive motor_inertia, both axes)
    double driveStiffness = 1e10;     // N m/rad (bs:drive stiffness)
    double torqueLimit = 0;           // N m (bs:drive torque_limit); 0: none
    double stiffness = 1;             // scales the sections (EA, EI, GJ) at constant mass
    double dampingRatio = -1;         // modal damping (<damping ratio>); < 0: none
    bool hubOutput = false;           // an output point "hub" at the clamp
    bool surface = true;              // <m1><surface> on the dish's outputs
    std::string surfaceXml;           // replaces the default <surface superelement="bus" outputs="m1_*"/>
    std::string extraXml;             // inserted before </robot> (e.g. bs:aero elements)
};

/// The URDF text of the dish model.
std::string dishModel(const DishModelOptions& o = {});

/// The dish under servo loops, as the time-domain tests and the benchmark run
/// it: a 5 t elevation structure (5e4 kg m^2), drives of 1e5 kg m^2 motor
/// inertia on 1e11 N m/rad with a 1e8 N m limit, 1 % modal damping.
DishModelOptions servoDishOptions();

/// The controller file (YAML) for servoDishOptions(): 200 Hz cascaded loops.
extern const char* const kDishControl;

}  // namespace boresight::testing
