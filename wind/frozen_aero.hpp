#pragma once
// The aerodynamic loads of a model on its frozen (undeformed) geometry, for
// linear models (the modal solver, docs/modal.md): the formulas of AeroForce
// (wind/aero.hpp) with the body poses of one state, the wind at fixed points
// and given station velocities, as loads at a list of stations.
//
// Stations: one per link element (dish, bluff, drag) at the reference point
// of its aero frame, carrying the element's force and moment (a dish with
// panels: the resultant of its panel forces about that point, the body being
// rigid; each panel with the wind at its centroid); one per node of
// every member (beam) element, carrying half the drag of each adjacent
// segment (moment 0); one per output point of a dish on a superelement
// (superelement="..."), on the reference body at the undeformed point,
// carrying that point's force (moment 0): the elastic part of the load is
// the caller's to add (the station's generalized force through the
// superelement's output shapes, as applyOutputPointForce; `superelement`,
// `output` name the point). Per station six load components, site frame G:
// fx fy fz (N, at the station) and mx my mz (N m).
#include <Simbody.h>

#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "wind/aero.hpp"
#include "wind/wind_field.hpp"

namespace boresight::wind {

class FrozenAeroLoads {
public:
    struct Station {
        std::string name;                 // "<link>/aero<i>" or "<beam>/node<k>"
        SimTK::MobilizedBodyIndex body;
        SimTK::Vec3 p_BS{0};              // on the body, body frame
        SimTK::Vec3 p_GS{0};              // at the frozen pose, site frame
        bool moment = false;              // its moment components can be nonzero (dish, bluff)
        double leverArm = 0;              // largest distance of its load points from it (dish panels), m
        int group = 0;                    // its index in loadGroups()
        int superelement = -1;            // an output point: index in BuiltSystem::superelements, else -1
        int output = -1;                  // and the output point's index
    };

    /// The geometry of `s` (realized to Position) is frozen. InputError for an
    /// aero element on an unknown beam (as AeroForce).
    FrozenAeroLoads(const model::BuiltSystem& sys, const SimTK::State& s);

    const std::vector<Station>& stations() const { return stations_; }
    int numLoads() const { return 6 * static_cast<int>(stations_.size()); }

    /// The loads at time t into `loads` (numLoads() values, fx fy fz mx my mz
    /// per station). `stationVelocity` (one per station, site frame; null =
    /// all at rest) is subtracted from the wind if settings.relativeVelocity;
    /// with `stationAngularVelocity` (one per station, rad/s, site frame; null
    /// = none) a dish panel at r from its station moves with v + w x r.
    /// Allocates nothing.
    void calcLoads(const WindField& wind, double t, const AeroSettings& settings,
                   const SimTK::Vec3* stationVelocity, double* loads,
                   const SimTK::Vec3* stationAngularVelocity = nullptr) const;
    /// The points the wind is sampled at (site frame): the reference point of
    /// every link element (every panel centroid of a dish with panels, every
    /// output point of a dish on a superelement), the midpoint of every
    /// member segment.
    const std::vector<SimTK::Vec3>& windPoints() const { return windPoints_; }
    /// The loaded bodies, as AeroForce::loadGroups (links, beams, model order).
    const std::vector<std::string>& loadGroups() const { return groupNames_; }
    /// Per load group, from station loads (numLoads() values): fx fy fz (N)
    /// and mx my mz (N m, about the group's reference point: the link frame
    /// origin or a beam's first node, at the frozen pose), site frame, into
    /// `groupLoads` (6 per group). Allocates nothing.
    void calcGroupLoads(const double* loads, double* groupLoads) const;
    /// The loads for the wind at windPoints() (one velocity per point, e.g.
    /// from WindField::makeSampler(windPoints())). Allocates nothing.
    void calcLoadsFromWind(const SimTK::Vec3* windAtPoints, const AeroSettings& settings,
                           const SimTK::Vec3* stationVelocity, double* loads,
                           const SimTK::Vec3* stationAngularVelocity = nullptr) const;
    /// The same with the mean wind of the field (WindField::meanVelocity).
    void calcMeanLoads(const WindField& wind, const AeroSettings& settings, const SimTK::Vec3* stationVelocity,
                       double* loads, const SimTK::Vec3* stationAngularVelocity = nullptr) const;

private:
    struct LinkElement {
        const model::AeroSpec* spec;
        int station;
        SimTK::Rotation R_GA;
        int windPoint;                    // the first of its wind points (one per panel)
        std::vector<DishPanel> panels;    // dish with more than one panel, else empty
        std::vector<SimTK::Vec3> d_G;     // panel centroids from the station, site frame
    };
    struct PointElement {                 // a dish on output points: one station and wind point per panel
        const model::AeroSpec* spec;
        int station;                      // the first of its stations
        SimTK::Rotation R_GA;
        int windPoint;                    // the first of its wind points
        std::vector<DishPanel> panels;
    };
    struct Segment {
        const model::AeroSpec* spec;
        int station0, station1;
        int windPoint;
    };
    template <class WindAt>
    void calc(const WindAt& windAt, const AeroSettings& settings, const SimTK::Vec3* stationVelocity,
              const SimTK::Vec3* stationAngularVelocity, double* loads) const;
    std::vector<Station> stations_;
    std::vector<std::string> groupNames_;
    std::vector<SimTK::Vec3> groupRef_;   // reference point of each group, site frame
    std::vector<SimTK::Vec3> windPoints_;
    std::vector<LinkElement> links_;
    std::vector<PointElement> points_;
    std::vector<Segment> segments_;
};

}  // namespace boresight::wind
