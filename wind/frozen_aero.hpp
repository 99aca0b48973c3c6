#pragma once
// The aerodynamic loads of a model on its frozen (undeformed) geometry, for
// linear models (the modal solver, docs/modal.md): the formulas of AeroForce
// (wind/aero.hpp) with the body poses of one state, the wind at fixed points
// and given station velocities, as loads at a list of stations.
//
// Stations: one per link element (dish, bluff, drag) at the reference point
// of its aero frame, carrying the element's force and moment; one per node of
// every member (beam) element, carrying half the drag of each adjacent
// segment (moment 0). Per station six load components, site frame G:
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
    };

    /// The geometry of `s` (realized to Position) is frozen. InputError for an
    /// aero element on an unknown beam (as AeroForce).
    FrozenAeroLoads(const model::BuiltSystem& sys, const SimTK::State& s);

    const std::vector<Station>& stations() const { return stations_; }
    int numLoads() const { return 6 * static_cast<int>(stations_.size()); }

    /// The loads at time t into `loads` (numLoads() values, fx fy fz mx my mz
    /// per station). `stationVelocity` (one per station, site frame; null =
    /// all at rest) is subtracted from the wind if settings.relativeVelocity.
    /// Allocates nothing.
    void calcLoads(const WindField& wind, double t, const AeroSettings& settings,
                   const SimTK::Vec3* stationVelocity, double* loads) const;
    /// The same with the mean wind of the field (WindField::meanVelocity).
    void calcMeanLoads(const WindField& wind, const AeroSettings& settings, const SimTK::Vec3* stationVelocity,
                       double* loads) const;

private:
    struct LinkElement {
        const model::AeroSpec* spec;
        int station;
        SimTK::Rotation R_GA;
    };
    struct Segment {
        const model::AeroSpec* spec;
        int station0, station1;
    };
    template <class WindAt>
    void calc(const WindAt& windAt, const AeroSettings& settings, const SimTK::Vec3* stationVelocity,
              double* loads) const;
    std::vector<Station> stations_;
    std::vector<LinkElement> links_;
    std::vector<Segment> segments_;
};

}  // namespace boresight::wind
