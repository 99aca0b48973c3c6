#include "src/pointing/optics.hpp"

#include <fnmatch.h>

#include <array>
#include <cmath>
#include <iostream>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::pointing {

using SimTK::Transform;
using SimTK::Vec3;

namespace {

/// Most distance along the axis of an M1 surface point from the nominal
/// paraboloid, as a fraction of the diameter (support nodes sit behind the
/// panels; more than this is a frame error).
constexpr double kSurfacePointTolerance = 0.05;

Surface makeSurface(const model::BuiltSystem& sys, const model::OpticalFrameSpec& f) {
    Surface s;
    s.body = sys.linkBodies.at(f.link);
    s.X_BS = f.X_LS;
    return s;
}

Transform surfacePose(const model::BuiltSystem& sys, const Surface& s, const SimTK::State& st) {
    return sys.matter.getMobilizedBody(s.body).getBodyTransform(st) * s.X_BS;
}

Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2.0 * (~d * n) * n; }

struct Ray {
    Vec3 p, d;
};

/// Intersect a ray with a conic surface in its vertex frame; returns false if it misses.
bool hitConic(const Transform& X_GS, double c, double K, Ray& ray, Vec3& hit) {
    const Vec3 p = ~X_GS * ray.p;
    const Vec3 d = ~X_GS.R() * ray.d;
    const double e = 1.0 + K;
    const double a = c * (d[0] * d[0] + d[1] * d[1]) + e * c * d[2] * d[2];
    const double b = 2 * c * (p[0] * d[0] + p[1] * d[1]) - 2 * d[2] + 2 * e * c * p[2] * d[2];
    const double c0 = c * (p[0] * p[0] + p[1] * p[1]) - 2 * p[2] + e * c * p[2] * p[2];
    double t = -1;
    if (std::abs(a) < 1e-15 * std::max(1.0, std::abs(b))) {
        if (b == 0) return false;
        t = -c0 / b;
    } else {
        const double disc = b * b - 4 * a * c0;
        if (disc < 0) return false;
        const double sq = std::sqrt(disc);
        // Numerically stable roots; pick the positive one nearest the vertex sheet.
        const double q = -0.5 * (b + std::copysign(sq, b));
        const double r1 = q / a, r2 = q != 0 ? c0 / q : r1;
        double best = -1, bestZ = 1e300;
        for (double r : {r1, r2}) {
            if (r <= 0) continue;
            const double z = std::abs(p[2] + r * d[2]);
            if (z < bestZ) {
                bestZ = z;
                best = r;
            }
        }
        t = best;
    }
    if (!(t > 0)) return false;
    const Vec3 h = p + t * d;
    Vec3 n(2 * c * h[0], 2 * c * h[1], -2 + 2 * e * c * h[2]);
    n = n / n.norm();
    const Vec3 dr = d - 2.0 * (~d * n) * n;
    hit = X_GS * h;
    ray.p = hit;
    ray.d = X_GS.R() * dr;
    return true;
}

/// Poses of the optical surfaces at a state; fixed storage (traced at every
/// control sample, no allocation).
struct SurfacesNow {
    Transform m1, m2;
    std::array<Transform, kMaxFolds> foldPoses;
    std::size_t foldCount = 0;
    Vec3 receiver;
    const Transform* begin() const { return foldPoses.data(); }
    const Transform* end() const { return foldPoses.data() + foldCount; }
};

/// BFP parameters of the deformed M1 (zero without a surface); no allocation.
ParaboloidParameters m1FitParameters(const model::BuiltSystem& sys, const Optics& o, const SimTK::State& s) {
    ParaboloidParameters b = ParaboloidParameters::Zero();
    if (!o.m1Surface.present) return b;
    const model::SuperelementInfo& se = sys.superelements[o.m1Surface.superelement];
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
        const double zeta = se.realisation.modes[j].scale * sys.matter.getMobilizedBody(se.modeBodies[j]).getOneQ(s, 0);
        b += o.m1Surface.fitPerMode.col(static_cast<int>(j)) * zeta;
    }
    return b;
}

SurfacesNow posesAt(const model::BuiltSystem& sys, const Optics& o, const SimTK::State& s) {
    SurfacesNow n;
    n.m1 = surfacePose(sys, o.m1, s);
    if (o.m1Surface.present)
        n.m1 = n.m1 * chiefRayEquivalentMotion(toMotion(m1FitParameters(sys, o, s)), o.m1FocalLength, o.m1Surface.bdf);
    n.m2 = surfacePose(sys, o.m2, s);
    for (const auto& f : o.folds) n.foldPoses[n.foldCount++] = surfacePose(sys, f, s);
    n.receiver = sys.matter.getMobilizedBody(o.receiverBody).getBodyTransform(s) * o.p_BR;
    return n;
}

/// Trace from the receiver with direction d0 through folds and M2; returns the
/// ray leaving M2 (false on a miss).
bool traceToM1(const Optics& o, const SurfacesNow& g, const Vec3& d0, Ray& out, Vec3& hitM2) {
    Ray r{g.receiver, d0};
    for (const Transform& f : g) {
        const Vec3 n = f.R().col(2).asVec3();
        const double dn = ~r.d * n;
        if (std::abs(dn) < 1e-12) return false;
        const double t = (~(f.p() - r.p) * n) / dn;
        if (!(t > 0)) return false;
        r.p = r.p + t * r.d;
        r.d = reflect(r.d, n);
    }
    if (!hitConic(g.m2, o.m2.curvature, o.m2.conic, r, hitM2)) return false;
    out = r;
    return true;
}

/// Resolve <m1><surface>: points, weights, the fit and its per-mode matrix.
ReflectorSurface resolveSurface(const model::BuiltSystem& sys, const model::OpticsSpec& os,
                                const std::string& file) {
    const model::ReflectorSurfaceSpec& rs = os.m1Surface;
    const std::string where = "line " + std::to_string(rs.line) + ": <m1><surface superelement=\"" +
                              rs.superelement + "\">";
    ReflectorSurface r;
    r.present = true;
    r.superelement = sys.superelements.size();
    for (std::size_t i = 0; i < sys.superelements.size() && r.superelement == sys.superelements.size(); ++i)
        if (sys.superelements[i].name == rs.superelement) r.superelement = i;
    if (r.superelement == sys.superelements.size()) {
        std::string known;
        for (const model::SuperelementInfo& se : sys.superelements) known += (known.empty() ? "" : ", ") + se.name;
        throw InputError(file, where,
                         "no superelement named '" + rs.superelement + "'" +
                             (known.empty() ? " (the model has none)" : " (known: " + known + ")"));
    }
    const model::SuperelementInfo& se = sys.superelements[r.superelement];
    if (se.link != os.m1.link)
        throw InputError(file, where,
                         "the superelement's reference link is '" + se.link + "' but M1 is on link '" + os.m1.link +
                             "': the surface must deform relative to the frame that carries M1's vertex");
    const Transform X_SF = ~os.m1.X_LS * se.X_LF;  // F (interface frame) in M1's vertex frame S
    const double f = os.m1FocalLength, D = os.m1Diameter;
    std::vector<Vec3> points;
    for (std::size_t k = 0; k < se.realisation.outputNames.size(); ++k) {
        const std::string& name = se.realisation.outputNames[k];
        if (fnmatch(rs.outputs.c_str(), name.c_str(), 0) != 0) continue;
        const Vec3 p = X_SF * se.realisation.outputPositions_F[k];
        const double rr = p[0] * p[0] + p[1] * p[1];
        if (std::sqrt(rr) > 0.5 * D * (1 + 1e-9))
            throw InputError(file, where,
                             "output point '" + name + "' lies " + formatGeneral(std::sqrt(rr)) +
                                 " m from M1's axis, outside the aperture (diameter " + formatGeneral(D) + " m)");
        const double zNominal = rr / (4 * f);
        if (std::abs(p[2] - zNominal) > kSurfacePointTolerance * D)
            throw InputError(file, where,
                             "output point '" + name + "' lies " + formatGeneral(p[2] - zNominal) +
                                 " m off M1's nominal surface along the axis (more than " +
                                 formatGeneral(kSurfacePointTolerance * D) +
                                 " m): is the superelement's frame the one M1's <origin> is given in?");
        r.outputs.push_back(static_cast<int>(k));
        r.names.push_back(name);
        points.push_back(Vec3(p[0], p[1], zNominal));  // projected along the axis onto the surface
    }
    if (r.outputs.empty())
        throw InputError(file, where, "no output point of superelement '" + se.name + "' matches outputs=\"" +
                                          rs.outputs + "\"");
    std::vector<double> w(points.size(), 1.0);
    if (rs.areaWeights) {
        w = apertureAreaWeights(points, D);
        for (std::size_t i = 0; i < w.size(); ++i)
            if (!(w[i] > 0))
                throw InputError(file, where,
                                 "output point '" + r.names[i] +
                                     "' gets no aperture area with weighting=\"area\" (another point at the same "
                                     "place?); use weighting=\"equal\" or remove it");
    }
    double sum = 0;
    for (double x : w) sum += x;
    for (double& x : w) x /= sum;
    try {
        r.fit = std::make_shared<const ParaboloidFit>(points, w, f);
    } catch (const std::invalid_argument& e) {
        throw InputError(file, where, std::string("best-fit paraboloid: ") + e.what());
    }
    const ParaboloidFit& fit = *r.fit;
    r.normalPerMode.resize(fit.pointCount(), static_cast<int>(se.modeBodies.size()));
    const SimTK::Rotation& R_SF = X_SF.R();
    for (int i = 0; i < fit.pointCount(); ++i) {
        const Vec3 n_F = ~R_SF * fit.normal(i);
        const Eigen::RowVector3d nrow(n_F[0], n_F[1], n_F[2]);
        r.normalPerMode.row(i) = nrow * se.realisation.outputShapes.middleRows(6 * r.outputs[i], 3);
    }
    r.fitPerMode = fit.projector() * r.normalPerMode;
    r.bdf = beamDeviationFactor(f, D, rs.taperK);
    return r;
}

}  // namespace

ParaboloidMotion calcM1BestFit(const model::BuiltSystem& sys, const Optics& o, const SimTK::State& s,
                               double* surfaceRms) {
    const ParaboloidParameters b = m1FitParameters(sys, o, s);
    if (surfaceRms) {
        *surfaceRms = 0;
        if (o.m1Surface.present) {
            const Eigen::VectorXd z =
                model::superelementCoordinates(sys.matter, sys.superelements[o.m1Surface.superelement], s);
            const ParaboloidFit& fit = *o.m1Surface.fit;
            const Eigen::VectorXd e = o.m1Surface.normalPerMode * z;
            double acc = 0;
            for (int i = 0; i < fit.pointCount(); ++i) {
                const double res = e(i) - fit.modelNormal(i, b);
                acc += fit.weights()[i] * res * res;
            }
            *surfaceRms = std::sqrt(acc);  // weights sum to 1
        }
    }
    return toMotion(b);
}

SimTK::Vec3 skyDirection(double az, double el) {
    return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

SkyOffset pointingError(const Vec3& d, double az, double el) {
    const Vec3 b = skyDirection(az, el);
    const Vec3 eAz(-std::sin(az), std::cos(az), 0);
    const Vec3 eEl(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
    const double n = d.norm();
    SkyOffset o;
    o.xel = std::asin(std::max(-1.0, std::min(1.0, (~d * eAz) / n)));
    o.el = std::atan2(~d * eEl, ~d * b);
    return o;
}

ChiefRay traceChiefRay(const model::BuiltSystem& sys, const Optics& o, const SimTK::State& s) {
    const SurfacesNow g = posesAt(sys, o, s);
    const Vec3 v1 = g.m1.p();
    // Initial guess: towards the first fold, or M2's vertex.
    const Vec3 aim = g.foldCount == 0 ? g.m2.p() : g.foldPoses[0].p();
    Vec3 d = aim - g.receiver;
    d = d / d.norm();
    const Vec3 u1 = SimTK::UnitVec3(d).perp().asVec3();
    const Vec3 u2 = SimTK::cross(d, u1);
    // Residual basis perpendicular to the nominal M2 -> M1 ray.
    Ray r0;
    Vec3 h;
    if (!traceToM1(o, g, d, r0, h))
        throw RunError("line of sight: the chief ray from the receiver misses M2 (structure grossly deformed?)");
    const Vec3 w1 = SimTK::UnitVec3(r0.d).perp().asVec3();
    const Vec3 w2 = SimTK::cross(r0.d / r0.d.norm(), w1);

    auto residual = [&](double a, double b, SimTK::Vec2& res, Ray& ray, Vec3& hit) {
        Vec3 dd = d + a * u1 + b * u2;
        dd = dd / dd.norm();
        if (!traceToM1(o, g, dd, ray, hit)) return false;
        const Vec3 w = v1 - ray.p;
        const Vec3 perp = w - (~w * ray.d) * ray.d;
        res = SimTK::Vec2(~perp * w1, ~perp * w2);
        return true;
    };
    ChiefRay out;
    double a = 0, b = 0;
    const double scale = std::max(1.0, (v1 - g.receiver).norm());
    for (int it = 0; it < 30; ++it) {
        SimTK::Vec2 r;
        Ray ray;
        Vec3 hit;
        if (!residual(a, b, r, ray, hit)) throw RunError("line of sight: the chief ray misses M2 during the solve");
        out.iterations = it;
        if (r.norm() < 1e-13 * scale) {
            out.converged = true;
            const Vec3 n1 = g.m1.R().col(2).asVec3();
            Vec3 sky = reflect(ray.d, n1);
            if (~sky * n1 < 0) throw RunError("line of sight: the chief ray leaves M1 away from the sky");
            out.direction = sky / sky.norm();
            out.hitM2 = hit;
            return out;
        }
        const double h0 = 1e-7;
        SimTK::Vec2 ra, rb;
        Ray tmp;
        Vec3 th;
        if (!residual(a + h0, b, ra, tmp, th) || !residual(a, b + h0, rb, tmp, th))
            throw RunError("line of sight: the chief ray misses M2 during the solve");
        const double j11 = (ra[0] - r[0]) / h0, j21 = (ra[1] - r[1]) / h0;
        const double j12 = (rb[0] - r[0]) / h0, j22 = (rb[1] - r[1]) / h0;
        const double det = j11 * j22 - j12 * j21;
        if (std::abs(det) < 1e-300) break;
        a -= (j22 * r[0] - j12 * r[1]) / det;
        b -= (-j21 * r[0] + j11 * r[1]) / det;
    }
    throw RunError("line of sight: the chief-ray solve did not converge");
}

Optics resolveOptics(const model::BuiltSystem& sys) {
    const model::ModelSpec& spec = sys.spec();
    const model::OpticsSpec& os = spec.optics;
    const std::string where = "line " + std::to_string(os.line) + ": <bs:optics>";
    if (!os.present) throw InputError(spec.file, "", "the model has no <bs:optics>: no line of sight");
    Optics o;
    o.m1 = makeSurface(sys, os.m1);
    o.m2 = makeSurface(sys, os.m2);
    if (os.folds.size() > kMaxFolds)
        throw InputError(spec.file, where,
                         std::to_string(os.folds.size()) + " fold mirrors; at most " + std::to_string(kMaxFolds) +
                             " are supported");
    for (const auto& f : os.folds) o.folds.push_back(makeSurface(sys, f));
    o.receiverBody = sys.linkBodies.at(os.receiver.link);
    o.p_BR = os.receiver.X_LS.p();
    o.m1FocalLength = os.m1FocalLength;
    o.m1.curvature = 1.0 / (2.0 * os.m1FocalLength);
    o.m1.conic = os.m1Conic;
    if (os.m1Surface.present) o.m1Surface = resolveSurface(sys, os, spec.file);

    // Reference configuration: every coordinate zero.
    SimTK::State s = sys.defaultState();
    sys.system.realize(s, SimTK::Stage::Position);
    const SurfacesNow g = posesAt(sys, o, s);
    const Vec3 n1 = g.m1.R().col(2).asVec3(), n2 = g.m2.R().col(2).asVec3();
    const Vec3 v12 = g.m2.p() - g.m1.p();
    o.spacing = v12.norm();
    auto deg = [](double rad) { return units::radToDeg(rad); };
    if (o.spacing <= 0) throw InputError(spec.file, where, "M1 and M2 vertices coincide");
    const double offAxis = std::acos(std::min(1.0, (~v12 * n1) / o.spacing));
    if (offAxis > 1e-6)
        throw InputError(spec.file, where,
                         "M2's vertex is not on M1's axis (" + formatGeneral(deg(offAxis)) +
                             " deg off); M1's vertex frame z must point along the optical axis towards M2");
    if (~n1 * n2 > -1 + 1e-9)
        throw InputError(spec.file, where,
                         "M2's vertex frame z must point back along the optical axis towards M1 (angle " +
                             formatGeneral(deg(std::acos(std::max(-1.0, std::min(1.0, ~n1 * n2))))) + " deg)");
    if (os.spacing > 0 && std::abs(os.spacing - o.spacing) > 1e-3)
        throw InputError(spec.file, where,
                         "spacing=\"" + formatGeneral(os.spacing) + "\" but the frames place M2 " +
                             formatGeneral(o.spacing) + " m from M1");
    // Path from M2 to the receiver through the fold origins.
    double path = 0;
    Vec3 prev = g.m2.p();
    for (const Transform& f : g) {
        path += (f.p() - prev).norm();
        prev = f.p();
    }
    path += (g.receiver - prev).norm();
    o.m2ToFocus = path;
    const double p = o.m1FocalLength - o.spacing;  // M2 to the prime focus
    if (!(p > 0) || !(path > p))
        throw InputError(spec.file, where,
                         "not a Cassegrain-type system: M2 must sit inside the prime focus (f1 - spacing = " +
                             formatGeneral(p) + " m > 0) and image it onto the receiver farther away (" +
                             formatGeneral(path) + " m)");
    o.m2Radius = 2.0 * path * p / (path - p);
    o.m2.curvature = -1.0 / o.m2Radius;  // convex towards M1 (its +z)
    const double m = path / p;
    o.m2.conic = os.m2ConicGiven ? os.m2Conic : -std::pow((m + 1) / (m - 1), 2);  // classical Cassegrain

    // The nominal line of sight must be M1's axis: the receiver at the focus.
    const ChiefRay ray = traceChiefRay(sys, o, s);
    const double err = std::acos(std::min(1.0, ~ray.direction * n1));
    if (units::radToArcsec(err) > 1.0)
        std::cerr << "boresight: warning: " << spec.file << ": " << where << ": the receiver is not on the optical "
                  << "axis: the undeformed line of sight is " << units::radToArcsec(err)
                  << " arcsec off M1's axis (it appears as a static pointing offset)\n";
    return o;
}

}  // namespace boresight::pointing
