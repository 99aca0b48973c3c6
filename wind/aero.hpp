#pragma once
// Aerodynamic loads on the structure from the bs:aero coefficients of the
// model (docs/wind-loads.md), as one force element.
//
// For each element, with V the air velocity relative to the body at the
// reference point (wind minus the body's own velocity: aerodynamic damping
// comes with it), q = rho |V|^2 / 2 and e = V / |V| the direction the air
// moves:
//   dish   : theta = angle between -e and the axis x_A; n = unit part of e
//            normal to x_A;  F = q A (cx(theta) x_A + cn(theta) n),
//            M = q A L cm(theta) (x_A x n); with rings x sectors panels each
//            panel takes its share with its own wind (DishPanel); on a
//            superelement's output points (superelement="...") each point
//            is a panel that moves with the deformed structure and loads
//            its modes (the split of applyOutputPointForce)
//   bluff  : beta = direction the wind comes from in the aero frame's x-y
//            plane; F_A = q A (cx, cy, cz)(beta), M_A = q A L (cmx, cmy, cmz)(beta)
//   member : per beam element of length l, cross-flow drag of the velocity
//            component normal to it, 0.5 rho cd w l |V_n| V_n, half on each end node
//   drag   : F = q A cd e at the reference point (isotropic)
#include <Simbody.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "wind/wind_field.hpp"

namespace boresight::wind {

struct AeroSettings {
    double airDensity = 0.74;   // kg/m^3, about 5050 m altitude
    bool relativeVelocity = true;  // subtract the body velocity (aerodynamic damping)
};

/// Most coefficients a table has (bluff: cx, cy, cz, cmx, cmy, cmz).
inline constexpr int kMaxAeroCoefficients = 6;

/// Interpolated coefficients of a table at an angle (rad, linear; periodic
/// for bluff tables).
std::vector<double> interpolateCoefficients(const model::AeroSpec& a, double angle);
/// Same into `out` (a.c.size() <= kMaxAeroCoefficients values), no allocation.
void interpolateCoefficients(const model::AeroSpec& a, double angle, double* out);

/// Load of a link element (dish, bluff, drag) for the air velocity v (site
/// frame, relative to the element's reference point) with the aero frame at
/// orientation R_GA: the force at the reference point and the moment (site
/// frame, N and N m). Allocates nothing.
void calcElementLoad(const model::AeroSpec& a, const SimTK::Rotation& R_GA, const SimTK::Vec3& v, double rho,
                     SimTK::Vec3& force, SimTK::Vec3& torque);
/// One panel of a dish element (docs/wind-loads.md, "Panels"). The panels
/// lie in the plane x_A = 0 through the reference point, on the aperture disc
/// of area A. A panel with the relative wind v (q, e, theta, n as for the
/// whole dish) carries, at its centroid,
///   F_i = q (A_i cx(theta) - cm(theta) (w_i . n)) x_A + q A_i cn(theta) n
/// with the moment weight w_i = A L A_i J^-1 r_i (J = sum A_j r_j r_j^T over
/// the panels, in the aperture plane): in a uniform wind the panel forces add
/// up to the dish force and their moment about the reference point to the
/// dish moment q A L cm (x_A x n), exactly.
///
/// Panels at the output points of a superelement (makePointPanels) follow
/// the same rule with two generalised weights, so that the sums stay exact
/// for points that are neither centred nor in one plane:
///   F_i = q (a_i cx(theta) - cm(theta) (w_i . n) + cn(theta) (u_i . n)) x_A + q a_i cn(theta) n
/// (rings x sectors panels: a_i = A_i, u_i = 0).
struct DishPanel {
    SimTK::Vec3 p_AP{0};   // load point r_i, aero frame, m (rings x sectors: x = 0)
    double area = 0;       // a_i, m^2 (rings x sectors: A_i)
    SimTK::Vec3 w_A{0};    // moment weight w_i, aero frame, m^2
    SimTK::Vec3 u_A{0};    // normal-force lever weight u_i, aero frame, m^2 (rings x sectors: 0)
    double apertureArea = 0;  // A_i, the point's share of the aperture, m^2
};
/// The rings x sectors equal-area panels of a dish element (annuli of equal
/// area, each cut into equal sectors, the first sector centred at +y_A).
/// rings = sectors = 1: one panel, the whole disc at the reference point,
/// w = 0 (the moment is then applied as a torque: calcElementLoad).
std::vector<DishPanel> makeDishPanels(const model::AeroSpec& a);
/// Panels at the points p_A (aero frame; any x_A) with the aperture areas
/// A_i (> 0, summing to the dish area A): with r_i the in-plane (y_A, z_A)
/// part of p_A, h_i its x_A part, c = sum A_i r_i, rbar = c / A,
/// J_c = sum A_i (r_i - rbar)(r_i - rbar)^T and m_i = A_i J_c^-1 (r_i - rbar):
///   a_i = A_i - m_i . c,  w_i = A L m_i,  u_i = (sum_j a_j h_j) m_i
/// (docs/wind-loads.md, "Panels on a superelement"). In a uniform wind the
/// panel forces at p_A add up to the dish force and their moment about the
/// reference point to the dish moment, exactly. std::invalid_argument if the
/// points do not span the aperture plane (J_c singular) or the sizes differ.
std::vector<DishPanel> makePointPanels(const model::AeroSpec& a, const std::vector<SimTK::Vec3>& p_A,
                                       const std::vector<double>& apertureAreas);

/// The load points of a dish element with superelement="..." (AeroSpec::
/// superelement): the matching output points of that superelement, each a
/// panel at its undeformed position, with its share of the aperture by the
/// area weighting of the deformed-M1 fit (pointing::apertureAreaWeights).
struct OutputPointPanels {
    std::size_t superelement = 0;      // index in BuiltSystem::superelements
    std::vector<int> outputs;          // output point of each panel
    std::vector<std::string> names;    // their names
    std::vector<DishPanel> panels;     // makePointPanels of the undeformed points
};
/// Most modes of a superelement that carries output-point loads (the force
/// element keeps its modal coordinates on the stack).
inline constexpr int kMaxOutputPanelModes = 512;
/// InputError (model file, the bs:aero line, reason) for an unknown
/// superelement (the known ones listed), one on another link, no output
/// matching `outputs`, a point outside the aperture disc or without aperture
/// area, points that do not span the aperture, too many modes.
OutputPointPanels resolveOutputPointPanels(const model::BuiltSystem& sys, const model::AeroSpec& a);

/// Force (N, site frame, at the panel centroid) of one panel of a dish with
/// more than one panel, for the relative air velocity v (site frame) at the
/// centroid. Allocates nothing.
SimTK::Vec3 calcDishPanelForce(const model::AeroSpec& a, const DishPanel& panel, const SimTK::Rotation& R_GA,
                               const SimTK::Vec3& v, double rho);

/// Cross-flow drag (N, site frame) of a member segment from p0 to p1 for the
/// relative air velocity v at its midpoint; half acts on each end node.
SimTK::Vec3 calcMemberSegmentForce(const model::AeroSpec& a, const SimTK::Vec3& p0, const SimTK::Vec3& p1,
                                   const SimTK::Vec3& v, double rho);

/// The wind that loads the structure at a state, and how: a run keeps it in
/// its per-run data so that one built system serves many runs.
struct AeroInput {
    const WindField* wind = nullptr;   // null: no wind, no force
    AeroSettings settings;
};
/// Finds the AeroInput of a state (null: no wind). Must not allocate.
using AeroInputSource = std::function<const AeroInput*(const SimTK::State&)>;

class AeroForce : public SimTK::Force::Custom::Implementation {
public:
    /// One wind for every state (tests, fixed cases).
    AeroForce(const model::BuiltSystem& sys, std::shared_ptr<const WindField> wind, const AeroSettings& settings);
    /// The wind of each state from `source` (a run's data).
    AeroForce(const model::BuiltSystem& sys, AeroInputSource source);
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

    /// Total aerodynamic force (site frame) at a state realized to Velocity.
    SimTK::Vec3 totalForce(const SimTK::State& s) const;

    /// The loaded bodies, in model order: each link with a dish, bluff or
    /// drag element (its name), each beam with a member element (its name).
    const std::vector<std::string>& loadGroups() const { return groupNames_; }
    /// Per load group, the total aerodynamic force (N, site frame) and its
    /// moment (N m, site frame) about the group's reference point: the link
    /// frame origin, or a beam's first node. `force` and `moment` hold
    /// loadGroups().size() values each. State realized to Velocity; zero
    /// without wind. Allocates nothing.
    void calcGroupLoads(const SimTK::State& s, SimTK::Vec3* force, SimTK::Vec3* moment) const;

private:
    struct Element {
        const model::AeroSpec* spec;
        SimTK::MobilizedBodyIndex body;
        SimTK::Transform X_BA;
        const model::BeamLayout* beam = nullptr;
        std::vector<DishPanel> panels;        // dish with more than one panel, else empty
        std::vector<SimTK::Vec3> p_BP;        // their centroids on the body (output points: undeformed), body frame
        int superelement = -1;                // dish on output points: index in BuiltSystem::superelements
        std::vector<int> outputs;             // and the output point of each panel
        int group = 0;
    };
    struct Group {
        SimTK::MobilizedBodyIndex body;
        SimTK::Vec3 p_BR{0};                  // reference point on the body, body frame
    };
    void addElements();
    /// Calls point(body, station p_B, p_G, force) for every point force,
    /// torque(body, torque) for every torque and output(superelement, output
    /// point k, its undeformed station p_B on the reference body, that body's
    /// rotation R_GB, p_G, force) for every force at a superelement's output
    /// point (p_G deformed), with the element's group; endOutputs(superelement)
    /// after the last point of each element on output points.
    template <class Point, class Torque, class Output, class EndOutputs>
    void visitLoads(const SimTK::State& s, const AeroInput& in, Point&& point, Torque&& torque, Output&& output,
                    EndOutputs&& endOutputs) const;
    const model::BuiltSystem& sys_;
    std::shared_ptr<const WindField> fixedWind_;  // the one-wind constructor's
    AeroInput fixed_;
    AeroInputSource source_;
    std::vector<Element> elements_;
    std::vector<Group> groups_;
    std::vector<std::string> groupNames_;
};

}  // namespace boresight::wind
