#include "wind/aero.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/model/superelement_force.hpp"
#include "src/pointing/paraboloid_fit.hpp"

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

std::vector<DishPanel> makePointPanels(const model::AeroSpec& a, const std::vector<Vec3>& p_A,
                                       const std::vector<double>& areas) {
    const std::size_t n = p_A.size();
    if (areas.size() != n) throw std::invalid_argument("one aperture area per point is needed");
    double A = 0, cy = 0, cz = 0;
    for (std::size_t i = 0; i < n; ++i) {
        A += areas[i];
        cy += areas[i] * p_A[i][1];
        cz += areas[i] * p_A[i][2];
    }
    if (!(A > 0)) throw std::invalid_argument("the points have no aperture area");
    const double by = cy / A, bz = cz / A;   // area centroid rbar
    double jyy = 0, jzz = 0, jyz = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double y = p_A[i][1] - by, z = p_A[i][2] - bz;
        jyy += areas[i] * y * y;
        jzz += areas[i] * z * z;
        jyz += areas[i] * y * z;
    }
    const double det = jyy * jzz - jyz * jyz;
    if (!(det > 1e-12 * (jyy + jzz) * (jyy + jzz)))
        throw std::invalid_argument("the points do not span the aperture plane (they lie on a line): the moment "
                                    "cannot be carried by their forces");
    std::vector<DishPanel> panels(n);
    double H = 0;   // sum a_i h_i
    for (std::size_t i = 0; i < n; ++i) {
        DishPanel& p = panels[i];
        const double y = p_A[i][1] - by, z = p_A[i][2] - bz;
        const Vec3 m = areas[i] / det * Vec3(0, jzz * y - jyz * z, -jyz * y + jyy * z);   // m_i, 1/m
        p.p_AP = p_A[i];
        p.apertureArea = areas[i];
        p.area = areas[i] - (m[1] * cy + m[2] * cz);
        p.w_A = a.area * a.length * m;
        p.u_A = m;   // scaled by H below
        H += p.area * p_A[i][0];
    }
    for (DishPanel& p : panels) p.u_A *= H;
    return panels;
}

OutputPointPanels resolveOutputPointPanels(const model::BuiltSystem& sys, const model::AeroSpec& a) {
    const model::ModelSpec& spec = sys.spec();
    const std::string where = "line " + std::to_string(a.line) + ": <bs:aero link=\"" + a.link + "\" superelement=\"" +
                              a.superelement + "\">";
    OutputPointPanels r;
    r.superelement = sys.superelements.size();
    std::string known;
    for (std::size_t i = 0; i < sys.superelements.size(); ++i) {
        if (sys.superelements[i].name == a.superelement && r.superelement == sys.superelements.size())
            r.superelement = i;
        known += (known.empty() ? "" : ", ") + sys.superelements[i].name;
    }
    if (r.superelement == sys.superelements.size())
        throw InputError(spec.file, where,
                         "no superelement named '" + a.superelement + "'" +
                             (known.empty() ? " (the model has none)" : " (known: " + known + ")"));
    const model::SuperelementInfo& se = sys.superelements[r.superelement];
    if (se.link != a.link)
        throw InputError(spec.file, where,
                         "superelement '" + se.name + "' has the reference link '" + se.link +
                             "' but the dish element is on link '" + a.link +
                             "': its output points must deform relative to the aero frame's link");
    if (se.modeBodies.size() > static_cast<std::size_t>(kMaxOutputPanelModes))
        throw InputError(spec.file, where,
                         "superelement '" + se.name + "' keeps " + std::to_string(se.modeBodies.size()) +
                             " modes; output-point wind loads support at most " + std::to_string(kMaxOutputPanelModes));
    const SimTK::Transform X_AF = ~a.X_LA * se.X_LF;
    const double R = std::sqrt(a.area / M_PI);
    std::vector<Vec3> p_A, inPlane;
    for (std::size_t k = 0; k < se.realisation.outputNames.size(); ++k) {
        const std::string& name = se.realisation.outputNames[k];
        if (fnmatch(a.outputs.c_str(), name.c_str(), 0) != 0) continue;
        const Vec3 p = X_AF * se.realisation.outputPositions_F[k];
        const double rho = std::sqrt(p[1] * p[1] + p[2] * p[2]);
        if (rho > R * (1 + 1e-9))
            throw InputError(spec.file, where,
                             "output point '" + name + "' lies " + formatGeneral(rho) +
                                 " m from the dish axis x_A, outside the aperture (radius sqrt(area/pi) = " +
                                 formatGeneral(R) + " m)");
        r.outputs.push_back(static_cast<int>(k));
        r.names.push_back(name);
        p_A.push_back(p);
        inPlane.push_back(Vec3(p[1], p[2], 0));
    }
    if (r.outputs.empty())
        throw InputError(spec.file, where, "no output point of superelement '" + se.name + "' matches outputs=\"" +
                                               a.outputs + "\"");
    std::vector<double> w = pointing::apertureAreaWeights(inPlane, 2 * R);
    double sum = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (!(w[i] > 0))
            throw InputError(spec.file, where,
                             "output point '" + r.names[i] +
                                 "' gets no share of the aperture (another point at the same place in the aperture "
                                 "plane?); narrow outputs=\"" + a.outputs + "\"");
        sum += w[i];
    }
    for (double& x : w) x *= a.area / sum;   // the shares sum to the dish area exactly
    try {
        r.panels = makePointPanels(a, p_A, w);
    } catch (const std::invalid_argument& e) {
        throw InputError(spec.file, where, e.what());
    }
    return r;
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
    const Vec3 w = R_GA * panel.w_A, u = R_GA * panel.u_A;
    return q * (panel.area * c[0] - c[2] * (~w * n) + c[1] * (~u * n)) * x + q * panel.area * c[1] * n;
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
            if (a.kind == model::AeroKind::Dish && !a.superelement.empty()) {
                OutputPointPanels op = resolveOutputPointPanels(sys_, a);
                const model::SuperelementInfo& se = sys_.superelements[op.superelement];
                e.superelement = static_cast<int>(op.superelement);
                e.outputs = std::move(op.outputs);
                e.panels = std::move(op.panels);
                for (int k : e.outputs) e.p_BP.push_back(se.X_LF * se.realisation.outputPositions_F[k]);
            } else if (a.kind == model::AeroKind::Dish && a.rings * a.sectors > 1) {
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

template <class Point, class Torque, class Output, class EndOutputs>
void AeroForce::visitLoads(const SimTK::State& s, const AeroInput& in, Point&& point, Torque&& torque, Output&& output,
                           EndOutputs&& endOutputs) const {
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
        if (e.superelement >= 0) {
            // Each output point at its deformed place, with the wind there and
            // its velocity: the reference body's (v + w x r) plus the elastic
            // velocity T_k zeta' of the Craig-Bampton recovery.
            const model::SuperelementInfo& se = sys_.superelements[static_cast<std::size_t>(e.superelement)];
            const int nm = static_cast<int>(se.modeBodies.size());
            double z[kMaxOutputPanelModes], zd[kMaxOutputPanelModes];
            for (int j = 0; j < nm; ++j) {
                const SimTK::MobilizedBody& m = sys_.matter.getMobilizedBody(se.modeBodies[static_cast<std::size_t>(j)]);
                const double scale = se.realisation.modes[static_cast<std::size_t>(j)].scale;
                z[j] = scale * m.getOneQ(s, 0);
                zd[j] = scale * m.getOneU(s, 0);
            }
            const Eigen::MatrixXd& T = se.realisation.outputShapes;
            const SimTK::Transform& X_GB = mb.getBodyTransform(s);
            const SimTK::Rotation& R_BF = se.X_LF.R();
            const SimTK::Rotation R_GF = X_GB.R() * R_BF;
            // The body's velocity once per element (findStationVelocityInGround's
            // v + w x (R_GB p), without its cache look-ups per point).
            const Vec3& w_GB = mb.getBodyAngularVelocity(s);
            const Vec3& v_GB = mb.getBodyOriginVelocity(s);
            for (std::size_t i = 0; i < e.panels.size(); ++i) {
                const int k = e.outputs[i];
                Vec3 u_F(0), ud_F(0);
                for (int j = 0; j < nm; ++j)
                    for (int c = 0; c < 3; ++c) {
                        u_F[c] += T(6 * k + c, j) * z[j];
                        ud_F[c] += T(6 * k + c, j) * zd[j];
                    }
                const Vec3 p_B = e.p_BP[i] + R_BF * u_F;
                const Vec3 p_G = X_GB * p_B;
                Vec3 v = wind.velocity(p_G, t);
                if (settings.relativeVelocity) v -= (v_GB + w_GB % (X_GB.R() * p_B)) + R_GF * ud_F;
                output(e.group, se, k, e.p_BP[i], X_GB.R(), p_G, calcDishPanelForce(a, e.panels[i], X_GA.R(), v, rho));
            }
            endOutputs(se);
            continue;
        }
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
                          SimTK::Vector& mobilityForces) const {
    const AeroInput* in = source_(s);
    if (!in || !in->wind) return;
    double Qz[kMaxOutputPanelModes] = {};   // generalized forces on one superelement's modal coordinates
    visitLoads(
        s, *in,
        [&](int, const SimTK::MobilizedBody& mb, const Vec3& p_B, const Vec3&, const Vec3& f) {
            mb.applyForceToBodyPoint(s, p_B, f, F);
        },
        [&](int, const SimTK::MobilizedBody& mb, const Vec3& m) { mb.applyBodyTorque(s, m, F); },
        // As model::applyOutputPointForce, with the generalized forces of all
        // the element's points summed before they are applied (once per mode).
        // The rigid part as applyForceToBodyPoint on the reference body (the
        // element's body) at the undeformed point, with its rotation R_GB.
        [&](int, const model::SuperelementInfo& se, int k, const Vec3& p_B, const SimTK::Rotation& R_GB, const Vec3&,
            const Vec3& f) {
            F[se.reference] += SimTK::SpatialVec((R_GB * p_B) % f, f);
            model::addOutputPointModalForces(sys_.matter, se, s, k, f, Qz);
        },
        [&](const model::SuperelementInfo& se) {
            model::applyModalForces(sys_.matter, se, s, Qz, mobilityForces);
            std::fill(Qz, Qz + se.modeBodies.size(), 0.0);
        });
}

void AeroForce::calcGroupLoads(const SimTK::State& s, Vec3* force, Vec3* moment) const {
    for (std::size_t g = 0; g < groups_.size(); ++g) force[g] = moment[g] = Vec3(0);
    const AeroInput* in = source_(s);
    if (!in || !in->wind) return;
    // The group's reference point, looked up once per run of loads of one group.
    int lastGroup = -1;
    Vec3 p_GR(0);
    auto findReference = [&](int g) -> const Vec3& {
        if (g != lastGroup) {
            const Group& gr = groups_[static_cast<std::size_t>(g)];
            p_GR = sys_.matter.getMobilizedBody(gr.body).findStationLocationInGround(s, gr.p_BR);
            lastGroup = g;
        }
        return p_GR;
    };
    visitLoads(
        s, *in,
        [&](int g, const SimTK::MobilizedBody&, const Vec3&, const Vec3& p_G, const Vec3& f) {
            force[g] += f;
            moment[g] += SimTK::cross(p_G - findReference(g), f);
        },
        [&](int g, const SimTK::MobilizedBody&, const Vec3& m) { moment[g] += m; },
        [&](int g, const model::SuperelementInfo&, int, const Vec3&, const SimTK::Rotation&, const Vec3& p_G,
            const Vec3& f) {
            force[g] += f;
            moment[g] += SimTK::cross(p_G - findReference(g), f);
        },
        [&](const model::SuperelementInfo&) {});
}

Vec3 AeroForce::totalForce(const SimTK::State& s) const {
    SimTK::Vector_<SimTK::SpatialVec> F(sys_.matter.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particles;
    SimTK::Vector mob(s.getNU(), 0.0);
    calcForce(s, F, particles, mob);
    Vec3 total(0);
    for (int i = 0; i < F.size(); ++i) total += F[i][1];
    return total;
}

}  // namespace boresight::wind
