#include "wind/aero.hpp"

#include <cmath>

#include "src/common/error.hpp"

namespace boresight::wind {

using SimTK::Vec3;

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
        const Vec3 x = R_GA.col(0).asVec3();
        const double cosTheta = std::max(-1.0, std::min(1.0, -(~dir * x)));
        const double theta = std::acos(cosTheta);
        Vec3 n = dir - (~dir * x) * x;
        const double nn = n.norm();
        n = nn > 1e-12 ? n / nn : Vec3(0);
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
        if (a.kind == model::AeroKind::Member) {
            for (const auto& b : sys_.beams)
                if (b.beam == a.beam) e.beam = &b;
            if (!e.beam) throw InputError(spec.file, "line " + std::to_string(a.line), "unknown beam '" + a.beam + "'");
        } else {
            e.body = sys_.linkBodies.at(a.link);
            e.X_BA = a.X_LA;
        }
        elements_.push_back(e);
    }
}

void AeroForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& F, SimTK::Vector_<Vec3>&,
                          SimTK::Vector&) const {
    const AeroInput* in = source_(s);
    if (!in || !in->wind) return;
    const WindField& wind = *in->wind;
    const AeroSettings& settings = in->settings;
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
                b0.applyForceToBodyPoint(s, nodes[k].station, 0.5 * f, F);
                b1.applyForceToBodyPoint(s, nodes[k + 1].station, 0.5 * f, F);
            }
            continue;
        }
        const SimTK::MobilizedBody& mb = sys_.matter.getMobilizedBody(e.body);
        const SimTK::Transform X_GA = mb.getBodyTransform(s) * e.X_BA;
        Vec3 v = wind.velocity(X_GA.p(), t);
        if (settings.relativeVelocity) v -= mb.findStationVelocityInGround(s, e.X_BA.p());
        Vec3 force(0), torque(0);
        calcElementLoad(a, X_GA.R(), v, rho, force, torque);
        mb.applyForceToBodyPoint(s, e.X_BA.p(), force, F);
        mb.applyBodyTorque(s, torque, F);
    }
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
