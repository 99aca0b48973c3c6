#include "src/sim/case_spec.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/units.hpp"
#include "src/sim/case_keys.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {
namespace {

// Plausible ranges of case values (docs/case-format.md).
constexpr double kMaxDurationS = 1e7;            // s: duration_s, settling_s, excitation times
constexpr double kMaxAzimuthDeg = 720;           // deg: pose.azimuth_deg
constexpr double kMaxAmplitudeArcsec = 3.6e6;    // arcsec (1000 deg): command excitations
constexpr double kMaxFrequencyHz = 1e4;          // Hz: command_sine
constexpr double kMaxTorqueNm = 1e12;            // N m: torque_step
constexpr double kMaxAccuracy = 0.1;             // integrator.accuracy

std::string resolvePath(const std::string& p, const std::string& baseDir) {
    fs::path path(p);
    if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
    return path.lexically_normal().string();
}

/// The file a key names must be a regular input file (src/common/input_file);
/// the refusal names the key and the file.
void requireInputFile(const YamlNode& key, const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!fs::exists(fs::path(path), ec) && !ec) key.fail(what + " '" + path + "' does not exist");
    try {
        checkInputFile(path);
    } catch (const InputError& e) {
        key.fail(what + " " + quoteForMessage(path, 200) + ": " + e.reason());
    }
}

Excitation parseExcitation(const YamlNode& n) {
    Excitation e;
    const std::string type = n.getString("type");
    if (type == "command_sine") {
        n.rejectUnknownKeys(excitationKeysOf(type));
        e.kind = Excitation::Kind::CommandSine;
        e.amplitude = units::arcsecToRad(n.getDoubleIn("amplitude_arcsec", -kMaxAmplitudeArcsec, kMaxAmplitudeArcsec));
        e.frequencyHz = n.getDoubleIn("frequency_hz", 1e-6, kMaxFrequencyHz);
        e.timeS = n.getDoubleIn("start_s", 0.0, 0.0, kMaxDurationS);
    } else if (type == "command_step") {
        n.rejectUnknownKeys(excitationKeysOf(type));
        e.kind = Excitation::Kind::CommandStep;
        e.amplitude = units::arcsecToRad(n.getDoubleIn("amplitude_arcsec", -kMaxAmplitudeArcsec, kMaxAmplitudeArcsec));
        e.timeS = n.getDoubleIn("time_s", 0.0, kMaxDurationS);
    } else if (type == "torque_step") {
        n.rejectUnknownKeys(excitationKeysOf(type));
        e.kind = Excitation::Kind::TorqueStep;
        e.link = n.getString("link");
        std::vector<double> a = n.at("axis").asDoubleList();
        if (a.size() != 3) n.at("axis").fail("expected three numbers (torque direction in the link frame)");
        const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        if (!(norm > 0)) n.at("axis").fail("the torque direction has zero length");
        for (int i = 0; i < 3; ++i) e.axisVector[i] = a[i] / norm;
        e.amplitude = n.getDoubleIn("torque_nm", -kMaxTorqueNm, kMaxTorqueNm);
        e.timeS = n.getDoubleIn("time_s", 0.0, kMaxDurationS);
        return e;
    } else {
        n.at("type").fail("unknown excitation type '" + type + "' (command_sine, command_step, torque_step)");
    }
    e.axis = n.getString("axis");
    if (e.axis != "az" && e.axis != "el") n.at("axis").fail("axis must be 'az' or 'el'");
    return e;
}

}  // namespace

const char* caseTypeName(CaseType t) {
    switch (t) {
        case CaseType::Tracking: return "tracking";
        case CaseType::Scan: return "scan";
        case CaseType::Both: return "both";
    }
    return "?";
}

const char* solverName(Solver s) { return s == Solver::Modal ? "modal" : "nonlinear"; }

bool parseSolverName(const std::string& name, Solver& out) {
    if (name == "nonlinear") out = Solver::Nonlinear;
    else if (name == "modal") out = Solver::Modal;
    else return false;
    return true;
}

CaseSpec parseCase(const YamlNode& root, const std::string& baseDir) {
    root.rejectUnknownKeys(caseKeyNames());
    CaseSpec c;
    c.file = root.file();
    c.name = root.getString("name", fs::path(c.file).stem().string());
    c.modelPath = resolvePath(root.getString("model"), baseDir);
    requireInputFile(root.at("model"), c.modelPath, "model file");
    if (auto ctl = root.find("control")) {
        c.controlPath = resolvePath(ctl->asString(), baseDir);
        requireInputFile(*ctl, c.controlPath, "controller file");
    } else {
        fs::path dir = fs::path(c.modelPath).parent_path();
        c.controlPath = (dir / "control.yaml").string();
        std::error_code ec;
        if (!fs::exists(c.controlPath, ec))
            root.fail("no 'control' key and no control.yaml next to the model (" + c.controlPath + ")");
        requireInputFile(root, c.controlPath, "controller file");
    }
    if (auto ov = root.find("overrides")) {
        if (!ov->isSequence()) ov->fail("expected a list of ELEMENT[NAME]/...@ATTRIBUTE=VALUE strings");
        for (std::size_t i = 0; i < ov->size(); ++i) c.overrides.push_back((*ov)[i].asString());
    }
    if (auto ov = root.find("control_overrides")) {
        if (!ov->isSequence()) ov->fail("expected a list of KEYPATH=VALUE or KEYPATH*=FACTOR strings of the controller file");
        for (std::size_t i = 0; i < ov->size(); ++i) c.controlOverrides.push_back((*ov)[i].asString());
    }
    const std::string type = root.getString("type", "tracking");
    if (type == "tracking") c.type = CaseType::Tracking;
    else if (type == "scan") c.type = CaseType::Scan;
    else if (type == "both") c.type = CaseType::Both;
    else root.at("type").fail("type must be tracking, scan or both, got '" + type + "'");

    const YamlNode pose = root.at("pose");
    pose.rejectUnknownKeys(caseSectionKeys("pose"));
    c.azimuth = units::degToRad(pose.getDoubleIn("azimuth_deg", 0.0, -kMaxAzimuthDeg, kMaxAzimuthDeg));
    c.elevation = units::degToRad(pose.getDoubleIn("elevation_deg", -90.0, 90.0));
    const bool scanType = c.type == CaseType::Scan || c.type == CaseType::Both;
    // Scan cases may leave the duration to the scan (0 here, resolved by the run).
    c.durationS = scanType && !root.has("duration_s") ? 0.0 : root.getDoubleIn("duration_s", 1e-3, kMaxDurationS);
    c.settlingS = root.getDoubleIn("settling_s", 0.0, 0.0, kMaxDurationS);
    if (c.durationS > 0 && c.settlingS >= c.durationS)
        root.at("settling_s").fail("the settling window must be shorter than duration_s, or no time is left for the "
                                   "statistics");
    if (auto out = root.find("output")) {
        out->rejectUnknownKeys(caseSectionKeys("output"));
        c.output.rateHz = out->getDoubleIn("rate_hz", 0.0, 0.0, 1e6);
        c.output.framesHz = out->getDoubleIn("frames_hz", 25.0, 0.0, 1e4);
        c.output.aeroChannels = out->getBool("aero_channels", true);
    }
    if (auto in = root.find("integrator")) {
        in->rejectUnknownKeys(caseSectionKeys("integrator"));
        c.integrator.method = in->getString("method", c.integrator.method);
        static const std::vector<std::string> methods = {"rk3", "rk-merson", "rk-feldberg", "semi-explicit-euler2",
                                                         "verlet", "cpodes"};
        if (std::find(methods.begin(), methods.end(), c.integrator.method) == methods.end())
            in->at("method").fail("unknown integrator '" + c.integrator.method +
                                  "' (rk3, rk-merson, rk-feldberg, semi-explicit-euler2, verlet, cpodes)");
        // Simbody asserts 0 < accuracy < 1 (Integrator.cpp); above 0.1 no error control is left.
        c.integrator.accuracy = in->getDoubleIn("accuracy", c.integrator.accuracy, 1e-14, kMaxAccuracy);
        c.integrator.maxStepS = in->getDoubleIn("max_step_s", 0.0, 0.0, 10.0);
    }
    if (auto sv = root.find("solver")) {
        const std::string name = sv->asString();
        if (!parseSolverName(name, c.solver)) sv->fail("solver must be nonlinear or modal, got '" + name + "'");
    }
    if (auto md = root.find("modal")) {
        md->rejectUnknownKeys(caseSectionKeys("modal"));
        c.modal.cutoffHz = md->getDoubleIn("cutoff_hz", c.modal.cutoffHz, 1e-3, 1e6);
    }
    {
        const long long seed = root.getInt("seed", 1);
        if (seed < 0) root.at("seed").fail("the seed must be a non-negative integer, got " + std::to_string(seed));
        c.seed = static_cast<unsigned long long>(seed);
    }
    if (auto ex = root.find("excitation")) {
        if (!ex->isSequence()) ex->fail("expected a list of excitations");
        for (std::size_t i = 0; i < ex->size(); ++i) c.excitations.push_back(parseExcitation((*ex)[i]));
    }
    c.wind = root.find("wind");
    c.scan = root.find("scan");
    if ((c.type == CaseType::Scan || c.type == CaseType::Both) && !c.scan)
        root.fail("type '" + type + "' needs a 'scan:' section");
    if (c.type == CaseType::Tracking && c.scan) root.at("scan").fail("a 'scan:' section needs type: scan or both");
    if (c.type == CaseType::Scan && c.wind)
        root.at("wind").fail("a scan with wind is type: both (type: scan is the scan alone)");
    if (c.type == CaseType::Both && !c.wind)
        root.fail("type 'both' is a scan under wind and needs a 'wind:' section (type: scan for the scan alone)");
    return c;
}

CaseSpec loadCase(const std::string& path) {
    const std::string text = readFile(path);
    YamlNode root = YamlNode::loadString(text, path);
    fs::path dir = fs::path(path).parent_path();
    CaseSpec c = parseCase(root, dir.string());
    c.yamlText = text;
    return c;
}

}  // namespace boresight::sim
