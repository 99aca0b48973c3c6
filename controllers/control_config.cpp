#include "controllers/control_config.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Plausible ranges of controller values (docs/control.md, docs/reliability.md).
constexpr double kMaxFrequencyHz = 1e6;    // filter frequencies and widths
constexpr double kMaxPositionKp = 1e6;     // 1/s
constexpr double kMaxPositionKi = 1e9;     // 1/s^2
constexpr double kMaxRateDegS = 1e5;       // deg/s
constexpr double kMaxVelocityGain = 1e15;  // kp N m s/rad, ki 1/s
constexpr double kMinInertiaError = -0.9;  // feedforward inertia (1 + e) J stays positive
constexpr double kMaxInertiaError = 1.0;
constexpr double kMaxLatencyS = 1.0;       // trajectory-to-drive latency
constexpr double kMaxTorqueNm = 1e12;      // friction, ripple and noise torques
constexpr double kMaxViscous = 1e15;       // N m s/rad
constexpr double kMaxVelocityDegS = 1e3;   // Stribeck and smoothing velocities
// Smoothing velocity of the Coulomb term: well below the sidereal rate
// (0.0042 deg/s), so that tracking is in full sliding friction, and not so
// small that the friction's slope at rest, F/w_e, makes the integrator crawl.
constexpr double kDefaultSmoothingDegS = 1e-4;
constexpr int kMaxEncoderBits = 40;

FrictionConfig parseFriction(const YamlNode& n) {
    n.rejectUnknownKeys({"coulomb_nm", "breakaway_nm", "stribeck_velocity_deg_s", "viscous_nm_s_per_rad",
                         "smoothing_velocity_deg_s"});
    FrictionConfig f;
    f.coulombNm = n.getDoubleIn("coulomb_nm", 0.0, 0.0, kMaxTorqueNm);
    f.breakawayNm = n.getDoubleIn("breakaway_nm", f.coulombNm, 0.0, kMaxTorqueNm);
    if (f.breakawayNm < f.coulombNm)
        n.at("breakaway_nm").fail("must be >= coulomb_nm (" + formatGeneral(f.coulombNm) + " N m): the static torque is the larger");
    f.viscous = n.getDoubleIn("viscous_nm_s_per_rad", 0.0, 0.0, kMaxViscous);
    f.smoothingVelocity = units::degToRad(n.getDoubleIn("smoothing_velocity_deg_s", kDefaultSmoothingDegS, 1e-9, kMaxVelocityDegS));
    if (f.breakawayNm > f.coulombNm) {
        f.stribeckVelocity = units::degToRad(n.getDoubleIn("stribeck_velocity_deg_s", 1e-9, kMaxVelocityDegS));
        if (!(f.smoothingVelocity < f.stribeckVelocity))
            n.at("stribeck_velocity_deg_s")
                .fail("must be above smoothing_velocity_deg_s (" + formatGeneral(units::radToDeg(f.smoothingVelocity)) +
                      " deg/s), or the breakaway peak is smoothed away");
    } else if (n.has("stribeck_velocity_deg_s")) {
        n.at("stribeck_velocity_deg_s").fail("applies only with breakaway_nm above coulomb_nm");
    }
    return f;
}

RippleConfig parseRipple(const YamlNode& n) {
    n.rejectUnknownKeys({"amplitude_nm", "fraction", "per_revolution", "frequency_hz", "phase_deg"});
    RippleConfig r;
    r.amplitudeNm = n.getDoubleIn("amplitude_nm", 0.0, 0.0, kMaxTorqueNm);
    r.fraction = n.getDoubleIn("fraction", 0.0, 0.0, 1.0);
    const bool perRev = n.has("per_revolution"), perTime = n.has("frequency_hz");
    if (perRev == perTime) n.fail("give exactly one of per_revolution (cycles per motor revolution) and frequency_hz");
    if (perRev) r.perRevolution = n.getDoubleIn("per_revolution", 1e-6, 1e9);
    else r.frequencyHz = n.getDoubleIn("frequency_hz", 1e-6, kMaxFrequencyHz);
    r.phase = units::degToRad(n.getDoubleIn("phase_deg", 0.0, -360.0, 360.0));
    return r;
}

EncoderConfig parseEncoder(const YamlNode& n) {
    n.rejectUnknownKeys({"bits", "noise_arcsec", "rate_noise_deg_s"});
    EncoderConfig e;
    if (auto b = n.find("bits")) {
        const long long bits = b->asInt();
        if (bits < 1 || bits > kMaxEncoderBits)
            b->fail("must be a whole number of bits per turn in [1, " + std::to_string(kMaxEncoderBits) + "] (got " +
                    std::to_string(bits) + "); leave the key out for an ideal encoder");
        e.bits = static_cast<int>(bits);
    }
    e.noise = units::arcsecToRad(n.getDoubleIn("noise_arcsec", 0.0, 0.0, 1e6));
    e.rateNoise = units::degToRad(n.getDoubleIn("rate_noise_deg_s", 0.0, 0.0, kMaxVelocityDegS));
    return e;
}

FilterConfig parseFilter(const YamlNode& n, double nyquistHz) {
    n.rejectUnknownKeys({"type", "frequency_hz", "damping", "width_hz", "depth_db"});
    FilterConfig f;
    const std::string type = n.getString("type");
    if (type == "lowpass") f.type = FilterType::LowPass;
    else if (type == "notch") f.type = FilterType::Notch;
    else n.at("type").fail("unknown filter type '" + type + "' (lowpass or notch)");
    f.frequencyHz = n.getDoubleIn("frequency_hz", 1e-6, kMaxFrequencyHz);
    if (f.frequencyHz >= nyquistHz)
        n.at("frequency_hz").fail("must be below the Nyquist frequency " + formatGeneral(nyquistHz) + " Hz");
    if (f.type == FilterType::LowPass) {
        f.damping = n.getDoubleIn("damping", 0.7, 1e-3, 10.0);
        if (n.has("width_hz") || n.has("depth_db")) n.fail("width_hz/depth_db apply to notch filters only");
    } else {
        f.widthHz = n.getDoubleIn("width_hz", 1e-6, kMaxFrequencyHz);
        f.depthDb = n.getDoubleIn("depth_db", 1e-3, 200.0);
        if (n.has("damping")) n.at("damping").fail("a notch is given by width_hz and depth_db");
    }
    return f;
}

AxisConfig parseAxis(const YamlNode& n, const std::string& name, double nyquistHz) {
    n.rejectUnknownKeys({"position", "velocity", "filters", "feedforward", "drive", "encoder"});
    AxisConfig a;
    a.axis = name;
    const YamlNode pos = n.at("position");
    pos.rejectUnknownKeys({"kp", "ki", "rate_limit_deg_s"});
    a.positionKp = pos.getDoubleIn("kp", 0.0, kMaxPositionKp);
    a.positionKi = pos.getDoubleIn("ki", 0.0, 0.0, kMaxPositionKi);
    a.rateLimit = units::degToRad(pos.getDoubleIn("rate_limit_deg_s", 0.0, 0.0, kMaxRateDegS));
    const YamlNode vel = n.at("velocity");
    vel.rejectUnknownKeys({"kp", "ki"});
    a.velocityKp = vel.getDoubleIn("kp", 0.0, kMaxVelocityGain);
    a.velocityKi = vel.getDoubleIn("ki", 0.0, 0.0, kMaxVelocityGain);
    if (auto f = n.find("filters")) {
        if (!f->isSequence()) f->fail("expected a list of filters");
        for (std::size_t i = 0; i < f->size(); ++i) a.filters.push_back(parseFilter((*f)[i], nyquistHz));
    }
    if (auto ff = n.find("feedforward")) {
        ff->rejectUnknownKeys({"velocity", "acceleration", "inertia_kgm2", "inertia_error", "latency_s",
                               "velocity_only", "inertia_follows_elevation", "prefilter"});
        a.ffVelocity = ff->getDoubleIn("velocity", 0.0, 0.0, 10.0);
        a.ffAcceleration = ff->getDoubleIn("acceleration", 0.0, 0.0, 10.0);
        a.ffInertiaError = ff->getDoubleIn("inertia_error", 0.0, kMinInertiaError, kMaxInertiaError);
        a.ffLatencyS = ff->getDoubleIn("latency_s", 0.0, 0.0, kMaxLatencyS);
        a.ffVelocityOnly = ff->getBool("velocity_only", false);
        a.ffInertiaFollowsElevation = ff->getBool("inertia_follows_elevation", false);
        if (a.ffInertiaFollowsElevation && name != "az")
            ff->at("inertia_follows_elevation").fail("applies to the azimuth axis only (its inertia depends on the elevation)");
        if (a.ffInertiaFollowsElevation && a.inertia)
            ff->at("inertia_follows_elevation").fail("needs inertia_kgm2: auto (the inertia is computed from the model)");
        if (auto pf = ff->find("prefilter")) {
            if (!pf->isSequence()) pf->fail("expected a list of filters");
            for (std::size_t i = 0; i < pf->size(); ++i) a.prefilter.push_back(parseFilter((*pf)[i], nyquistHz));
        }
        if (auto in = ff->find("inertia_kgm2")) {
            if (in->isScalar() && in->asString() == "auto") {
            } else {
                double v = in->asDouble();
                if (!(v > 0)) in->fail("must be > 0 kg m^2 or 'auto'");
                a.inertia = v;
            }
        }
    }
    const YamlNode drive = n.at("drive");
    drive.rejectUnknownKeys({"lag_s", "delay_s", "torque_limit_nm", "friction", "ripple", "torque_noise_nm"});
    if (auto fr = drive.find("friction")) a.friction = parseFriction(*fr);
    if (auto rp = drive.find("ripple")) {
        if (!rp->isSequence()) rp->fail("expected a list of ripple terms");
        for (std::size_t i = 0; i < rp->size(); ++i) a.ripple.push_back(parseRipple((*rp)[i]));
    }
    a.torqueNoiseNm = drive.getDoubleIn("torque_noise_nm", 0.0, 0.0, kMaxTorqueNm);
    if (auto en = n.find("encoder")) a.encoder = parseEncoder(*en);
    a.lagS = drive.getDoubleIn("lag_s", 0.0, 0.0, 10.0);
    a.delayS = drive.getDoubleIn("delay_s", 0.0, 0.0, 10.0);
    if (auto tl = drive.find("torque_limit_nm")) {
        if (tl->isScalar() && tl->asString() == "model") {
        } else {
            double v = tl->asDouble();
            if (!(v > 0)) tl->fail("must be > 0 N m or 'model'");
            a.torqueLimit = v;
        }
    }
    return a;
}

std::string num(double v) {
    std::ostringstream ss;
    ss.precision(8);
    ss << v;
    return ss.str();
}

std::string filterYaml(const FilterConfig& f) {
    if (f.type == FilterType::LowPass)
        return "{type: lowpass, frequency_hz: " + num(f.frequencyHz) + ", damping: " + num(f.damping) + "}";
    return "{type: notch, frequency_hz: " + num(f.frequencyHz) + ", width_hz: " + num(f.widthHz) +
           ", depth_db: " + num(f.depthDb) + "}";
}

}  // namespace

const AxisConfig& ControlConfig::axis(const std::string& name) const {
    if (name == "az") return az;
    if (name == "el") return el;
    throw InputError(file, "", "unknown axis '" + name + "' (az or el)");
}

AxisConfig& ControlConfig::updAxis(const std::string& name) {
    return const_cast<AxisConfig&>(static_cast<const ControlConfig*>(this)->axis(name));
}

ControlConfig parseControlConfig(const YamlNode& root) {
    root.rejectUnknownKeys({"sample_rate_hz", "axes"});
    ControlConfig c;
    c.file = root.file();
    c.sampleRateHz = root.getDoubleIn("sample_rate_hz", 1.0, 1e6);
    const YamlNode axes = root.at("axes");
    axes.rejectUnknownKeys({"az", "el"});
    c.az = parseAxis(axes.at("az"), "az", 0.5 * c.sampleRateHz);
    c.el = parseAxis(axes.at("el"), "el", 0.5 * c.sampleRateHz);
    return c;
}

ControlConfig loadControlConfig(const std::string& path) { return parseControlConfig(YamlNode::loadFile(path)); }

std::string defaultControlPath(const std::string& modelPath) {
    std::filesystem::path dir = std::filesystem::path(modelPath).parent_path();
    return (dir.empty() ? std::filesystem::path("control.yaml") : dir / "control.yaml").string();
}

std::string toYaml(const ControlConfig& c) {
    std::ostringstream y;
    y << "# Cascaded main-axis controllers (format: docs/control.md)\n";
    y << "sample_rate_hz: " << num(c.sampleRateHz) << "\n";
    y << "axes:\n";
    for (const AxisConfig* a : {&c.az, &c.el}) {
        y << "  " << a->axis << ":\n";
        y << "    position:\n      kp: " << num(a->positionKp) << "        # 1/s\n";
        y << "      ki: " << num(a->positionKi) << "        # 1/s^2\n";
        if (a->rateLimit > 0) y << "      rate_limit_deg_s: " << num(units::radToDeg(a->rateLimit)) << "\n";
        y << "    velocity:\n      kp: " << num(a->velocityKp) << "        # N m s/rad\n";
        y << "      ki: " << num(a->velocityKi) << "        # 1/s\n";
        if (!a->filters.empty()) {
            y << "    filters:\n";
            for (const auto& f : a->filters) y << "      - " << filterYaml(f) << "\n";
        }
        y << "    feedforward:\n      velocity: " << num(a->ffVelocity) << "\n      acceleration: " << num(a->ffAcceleration)
          << "\n      inertia_kgm2: " << (a->inertia ? num(*a->inertia) : std::string("auto")) << "\n";
        if (a->ffInertiaError != 0) y << "      inertia_error: " << num(a->ffInertiaError) << "\n";
        if (a->ffLatencyS != 0) y << "      latency_s: " << num(a->ffLatencyS) << "\n";
        if (a->ffVelocityOnly) y << "      velocity_only: true\n";
        if (a->ffInertiaFollowsElevation) y << "      inertia_follows_elevation: true\n";
        if (!a->prefilter.empty()) {
            y << "      prefilter:\n";
            for (const auto& f : a->prefilter) y << "        - " << filterYaml(f) << "\n";
        }
        y << "    drive:\n      lag_s: " << num(a->lagS) << "\n      delay_s: " << num(a->delayS)
          << "\n      torque_limit_nm: " << (a->torqueLimit ? num(*a->torqueLimit) : std::string("model")) << "\n";
        const FrictionConfig& f = a->friction;
        if (f.enabled()) {
            y << "      friction: {coulomb_nm: " << num(f.coulombNm) << ", breakaway_nm: " << num(f.breakawayNm);
            if (f.breakawayNm > f.coulombNm)
                y << ", stribeck_velocity_deg_s: " << num(units::radToDeg(f.stribeckVelocity));
            y << ", viscous_nm_s_per_rad: " << num(f.viscous)
              << ", smoothing_velocity_deg_s: " << num(units::radToDeg(f.smoothingVelocity)) << "}\n";
        }
        if (!a->ripple.empty()) {
            y << "      ripple:\n";
            for (const RippleConfig& r : a->ripple) {
                y << "        - {amplitude_nm: " << num(r.amplitudeNm) << ", fraction: " << num(r.fraction) << ", ";
                if (r.perRevolution > 0) y << "per_revolution: " << num(r.perRevolution);
                else y << "frequency_hz: " << num(r.frequencyHz);
                y << ", phase_deg: " << num(units::radToDeg(r.phase)) << "}\n";
            }
        }
        if (a->torqueNoiseNm > 0) y << "      torque_noise_nm: " << num(a->torqueNoiseNm) << "\n";
        const EncoderConfig& e = a->encoder;
        if (e.bits > 0 || e.noise > 0 || e.rateNoise > 0) {
            y << "    encoder:\n";
            if (e.bits > 0) y << "      bits: " << e.bits << "\n";
            y << "      noise_arcsec: " << num(units::radToArcsec(e.noise)) << "\n";
            y << "      rate_noise_deg_s: " << num(units::radToDeg(e.rateNoise)) << "\n";
        }
    }
    return y.str();
}

}  // namespace boresight::control
