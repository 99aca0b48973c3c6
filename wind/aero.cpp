#include "wind/aero.hpp"

#include <algorithm>
#include <cmath>

#include "src/common/error.hpp"

namespace boresight::wind {

using SimTK::Vec3;

namespace {

/// Dish geometry for the air moving along `dir` (unit, site frame): the dish
/// axis x (x of the aero frame), the unit part n of dir normal to it (zero
/// when the wind is along the axis), and the angle theta between -dir and x.
double calcDishAngle(const SimTK::Rotation& R_GA, const Vec3& dir, Vec3& x, Vec3& n) {
    x = R_GA.col(0).asVec3();
    const double cosTheta = std::max(-1.0, std::min(1.0, -(~dir * x)));
    n = dir - (~dir * x) * x;
    const double nn = n.norm();
    n = nn > 1e-12 ? n / nn : Vec3(0);
    return std::acos(cosTheta);
}

}  // namespace

std::vector<double> interpolateCoefficients(const model::AeroSpec& a, double angle) {
    std::vector<double> out(a.c.size());
    interpolateCoefficients(a, angle, out.data());
    return out;
}

void interpolateCoefficients(const model::AeroSpec& a, double angle, double* out) {
    const std::vector<double>& x = a.angle;
    if (a.kind == model::AeroKind::Bluff) {
        angle = std::fmod(angle, 2 * M_PI);
        if (angle < 0) angle += 2 * M_PI;
    } else {
        angle = std::min(M_PI, std::max(0.0, angle));
    }
    std::size_t i = 0;
    while (i + 2 < x.size() && angle > x[i + 1]) ++i;
    const double f = std::min(1.0, std::max(0.0, (angle - x[i]) / (x[i + 1] - x[i])));
    for (std::size_t k = 0; k < a.c.size(); ++k) out[k] = a.c[k][i] + f * (a.c[k][i + 1] - a.c[k][i]);
}

Vec3 calcMemberSegmentForce(const model::AeroSpec& a, const Vec3& p0, const Vec3& p1, const Vec3& v, double rho) {
    const Vec3 axis = p1 - p0;
    const double len = axis.norm();
    if (!(len > 0)) return Vec3(0);
    const Vec3 tt = axis / len;
    const Vec3 vn = v - (~v * tt) * tt;
    return 0.5 * rho * a.dragCoefficient * a.width * len * vn.norm() * vn;
}

std::vector<DishPanel> makeDishPanels(const model::AeroSpec& a) {
    const int rings = std::max(1, a.rings), sectors = std::max(1, a.sectors);
    const int n = rings * sectors;
    std::vector<DishPanel> panels(static_cast<std::size_t>(n));
    if (n == 1) {
        panels[0].area = a.area;
        return panels;
    }
    const double R = std::sqrt(a.area / M_PI);
    const double dphi = 2 * M_PI / sectors;
    const double sinc = std::sin(0.5 * dphi) / (0.5 * dphi);
    double jyy = 0, jzz = 0, jyz = 0;
    for (int k = 0; k < rings; ++k) {
        const double r0 = R * std::sqrt(double(k) / rings), r1 = R * std::sqrt(double(k + 1) / rings);
        // Centroid radius of an annular sector.
        const double rc = 2.0 / 3.0 * (r1 * r1 * r1 - r0 * r0 * r0) / (r1 * r1 - r0 * r0) * sinc;
        for (int j = 0; j < sectors; ++j) {
            DishPanel& p = panels[static_cast<std::size_t>(k * sectors + j)];
            const double phi = j * dphi;   // the first sector centred at +y_A
            p.p_AP = Vec3(0, rc * std::cos(phi), rc * std::sin(phi));
            p.area = a.area / n;
            jyy += p.area * p.p_AP[1] * p.p_AP[1];
            jzz += p.area * p.p_AP[2] * p.p_AP[2];
            jyz += p.area * p.p_AP[1] * p.p_AP[2];
        }
    }
    // w_i = A L A_i J^-1 r_i with the 2 x 2 in-plane J of the panel centroids.
    const double det = jyy * jzz - jyz * jyz;
    for (DishPanel& p : panels) {
        const double y = p.p_AP[1], z = p.p_AP[2];
        p.w_A = a.area * a.length * p.area / det * Vec3(0, jzz * y - jyz * z, -jyz * y + jyy * z);
    }
    return panels;
}

Vec3 calcDishPanelForce(const model::AeroSpec& a, const DishPanel& panel, const SimTK::Rotation& R_GA, const Vec3& v,
                        double rho) {
    const double speed = v.norm();
    if (!(speed > 1e-9)) return Vec3(0);
    const double q = 0.5 * rho * speed * speed;
    const Vec3 dir = v / speed;
    Vec3 x, n;
    const double theta = calcDishAngle(R_GA, dir, x, n);
    double c[kMaxAeroCoefficients];
    interpolateCoefficients(a, theta, c);
    const Vec3 w = R_GA * panel.w_A;
    return q * (panel.area * c[0] - c[2] * (~w * n)) * x + q * panel.area * c[1] * n;
}

void calcElementLoad(const model::AeroSpec& a, const SimTK::Rotation& R_GA, const Vec3& v, double rho, Vec3& force,
                     Vec3& torque) {
    force = Vec3(0);
    torque = Vec3(0);
    const double speed = v.norm();
    if (!(speed > 1e-9)) return;
    const double q = 0.5 * rho * speed * speed;
    const Vec3 dir = v / speed;
    if (a.kind == model::AeroKind::Drag) {
        force = q * a.area * a.dragCoefficient * dir;
    } else if (a.kind == model::AeroKind::Dish) {
        Vec3 x, n;
        const double theta = calcDishAngle(R_GA, dir, x, n);
        double c[kMaxAeroCoefficients];
        interpolateCoefficients(a, theta, c);
        force = q * a.area * (c[0] * x + c[1] * n);
        torque = q * a.area * a.length * c[2] * SimTK::cross(x, n);
    } else {
        const Vec3 dA = ~R_GA * dir;
        const double beta = std::atan2(-dA[1], -dA[0]);
        double c[kMaxAeroCoefficients];
        interpolateCoefficients(a, beta, c);
        force = R_GA * (q * a.area * Vec3(c[0], c[1], c[2]));
        torque = R_GA * (q * a.area * a.length * Vec3(c[3], c[4], c[5]));
    }
}

AeroForce::AeroForce(const model::BuiltSystem& sys, std::shared_ptr<const WindField> wind, const AeroSettings& settings)
    : sys_(sys), fixedWind_(std::move(wind)) {
    fixed_.wind = fixedWind_.get();
    fixed_.settings = settings;
    source_ = [this](const SimTK::State&) { return &fixed_; };
    addElements();
}

AeroForce::AeroForce(const model::BuiltSystem& sys, AeroInputSource source) : sys_(sys), source_(std::move(source)) {
    addElements();
}

void AeroForce::addElements() {
    const model::ModelSpec& spec = sys_.spec();
    for (const auto& a : spec.aero) {
        if (a.c.size() > static_cast<std::size_t>(kMaxAeroCoefficients))
            throw InputError(spec.file, "line " + std::to_string(a.line), "more than 6 coefficient columns");
        Element e;
        e.spec = &a;
        const std::string& owner = a.kind == model::AeroKind::Member ? a.beam : a.link;
        Group g;
        if (a.kind == model::AeroKind::Member) {
            for (const auto& b : sys_.beams)
                if (b.beam == a.beam) e.beam = &b;
            if (!e.beam) throw InputError(spec.file, "line " + std::to_string(a.line), "unknown beam '" + a.beam + "'");
            if (e.beam->nodes.empty())
                throw InputError(spec.file, "line " + std::to_string(a.line), "beam '" + a.beam + "' has no nodes");
            g.body = e.beam->nodes[0].body;
            g.p_BR = e.beam->nodes[0].station;
        } else {
            e.body = sys_.linkBodies.at(a.link);
            e.X_BA = a.X_LA;
            g.body = e.body;
            if (a.kind == model::AeroKind::Dish && a.rings * a.sectors > 1) {
                e.panels = makeDishPanels(a);
                for (const DishPanel& p : e.panels) e.p_BP.push_back(e.X_BA * p.p_AP);
            }
        }
        const auto found = std::find(groupNames_.begin(), groupNames_.end(), owner);
        e.group = static_cast<int>(found - groupNames_.begin());
        if (found == groupNames_.end()) {
            groupNames_.push_back(owner);
            groups_.push_back(g);
        }
        elements_.push_back(std::move(e));
    }
}

template <class Point, class Torque>
void AeroForce::visitLoads(const SimTK::State& s, const AeroInput& in, Point&& point, Torque&& torque) const {
    const WindField& wind = *in.wind;
    const AeroSettings& settings = in.settings;
    const double t = s.getTime();
    const double rho = settings.airDensity;
    for (const Element& e : elements_) {
        const model::AeroSpec& a = *e.spec;
        if (a.kind == model::AeroKind::Member) {
            const auto& nodes = e.beam->nodes;
            for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
                const SimTK::MobilizedBody& b0 = sys_.matter.getMobilizedBody(nodes[k].body);
                const SimTK::MobilizedBody& b1 = sys_.matter.getMobilizedBody(nodes[k + 1].body);
                const Vec3 p0 = b0.findStationLocationInGround(s, nodes[k].station);
                const Vec3 p1 = b1.findStationLocationInGround(s, nodes[k + 1].station);
                Vec3 v = wind.velocity(0.5 * (p0 + p1), t);
                if (settings.relativeVelocity)
                    v -= 0.5 * (b0.findStationVelocityInGround(s, nodes[k].station) +
                                b1.findStationVelocityInGround(s, nodes[k + 1].station));
                const Vec3 f = calcMemberSegmentForce(a, p0, p1, v, rho);
                point(e.group, b0, nodes[k].station, p0, 0.5 * f);
                point(e.group, b1, nodes[k + 1].station, p1, 0.5 * f);
            }
            continue;
        }
        const SimTK::MobilizedBody& mb = sys_.matter.getMobilizedBody(e.body);
        const SimTK::Transform X_GA = mb.getBodyTransform(s) * e.X_BA;
        if (!e.panels.empty()) {
            // Each panel with the wind and the body velocity (v + w x r) at its centroid.
            const SimTK::Transform& X_GB = mb.getBodyTransform(s);
            for (std::size_t i = 0; i < e.panels.size(); ++i) {
                const Vec3 p_G = X_GB * e.p_BP[i];
                Vec3 v = wind.velocity(p_G, t);
                if (settings.relativeVelocity) v -= mb.findStationVelocityInGround(s, e.p_BP[i]);
                point(e.group, mb, e.p_BP[i], p_G, calcDishPanelForce(a, e.panels[i], X_GA.R(), v, rho));
            }
            continue;
        }
        Vec3 v = wind.velocity(X_GA.p(), t);
        if (settings.relativeVelocity) v -= mb.findStationVelocityInGround(s, e.X_BA.p());
        Vec3 force(0), moment(0);
        calcElementLoad(a, X_GA.R(), v, rho, force, moment);
        point(e.group, mb, e.X_BA.p(), X_GA.p(), force);
        torque(e.group, mb, moment);
    }
}

void AeroForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& F, SimTK::Vector_<Vec3>&,
                          SimTK::Vector&) const {
    const AeroInput* in = source_(s);
    if (!in || !in->wind) return;
    visitLoads(
        s, *in,
        [&](int, const SimTK::MobilizedBody& mb, const Vec3& p_B, const Vec3&, const Vec3& f) {
            mb.applyForceToBodyPoint(s, p_B, f, F);
        },
        [&](int, const SimTK::MobilizedBody& mb, const Vec3& m) { mb.applyBodyTorque(s, m, F); });
}

void AeroForce::calcGroupLoads(const SimTK::State& s, Vec3* force, Vec3* moment) const {
    for (std::size_t g = 0; g < groups_.size(); ++g) force[g] = moment[g] = Vec3(0);
    const AeroInput* in = source_(s);
    if (!in || !in->wind) return;
    visitLoads(
        s, *in,
        [&](int g, const SimTK::MobilizedBody&, const Vec3&, const Vec3& p_G, const Vec3& f) {
            const Group& gr = groups_[static_cast<std::size_t>(g)];
            const Vec3 p_GR = sys_.matter.getMobilizedBody(gr.body).findStationLocationInGround(s, gr.p_BR);
            force[g] += f;
            moment[g] += SimTK::cross(p_G - p_GR, f);
        },
        [&](int g, const SimTK::MobilizedBody&, const Vec3& m) { moment[g] += m; });
}

Vec3 AeroForce::totalForce(const SimTK::State& s) const {
    SimTK::Vector_<SimTK::SpatialVec> F(sys_.matter.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particles;
    SimTK::Vector mob;
    calcForce(s, F, particles, mob);
    Vec3 total(0);
    for (int i = 0; i < F.size(); ++i) total += F[i][1];
    return total;
}

}  // namespace boresight::wind
