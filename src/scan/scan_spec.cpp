#include "src/scan/scan_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"

namespace boresight::scan {

using units::degToRad;

namespace {

const std::vector<std::string> kCommonKeys = {"pattern",        "repetitions",   "duration_s", "ramp_s",
                                              "centre_xel_deg", "centre_el_deg", "limits",     "feedforward"};

std::vector<std::string> allowedKeys(PatternKind k) {
    std::vector<std::string> a = kCommonKeys;
    std::vector<std::string> extra;
    switch (k) {
        case PatternKind::LissajousDaisy:
            extra = {"amplitude_xel_deg", "amplitude_el_deg", "frequency_xel", "frequency_el",
                     "phase_deg",         "angle_deg",        "precession_deg"};
            break;
        case PatternKind::Lissajous:
            extra = {"amplitude_xel_deg", "amplitude_el_deg", "frequency_xel", "frequency_el", "phase_deg",
                     "angle_deg"};
            break;
        case PatternKind::CvDaisy:
            extra = {"radius_deg", "turn_radius_deg", "avoidance_radius_deg", "transition_deg", "angle_deg"};
            break;
        case PatternKind::Pong:
            extra = {"width_deg", "height_deg", "spacing_deg", "turn_deg", "angle_deg", "precession_deg"};
            break;
        case PatternKind::File: extra = {"file", "fit_to_limits"}; break;
    }
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

double degIn(const YamlNode& n, const std::string& key, double fallbackDeg, double lo, double hi) {
    return degToRad(n.getDoubleIn(key, fallbackDeg, lo, hi));
}

/// Positive value strictly below hiDeg (exclusive bounds where 0 is meaningless).
double positiveDeg(const YamlNode& n, const std::string& key, double fallbackDeg, double hiDeg) {
    const double v = n.getDoubleIn(key, fallbackDeg, 0.0, hiDeg);
    if (!(v > 0)) n.at(key).fail("must be > 0 (got " + formatGeneral(v) + ")");
    return degToRad(v);
}

int intIn(const YamlNode& n, const std::string& key, int fallback, int lo, int hi) {
    if (!n.has(key)) return fallback;
    const YamlNode c = n.at(key);
    const long long v = c.asInt();
    if (v < lo || v > hi)
        c.fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
               std::to_string(v) + ")");
    return static_cast<int>(v);
}

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

}  // namespace

std::string getPatternName(PatternKind kind) {
    switch (kind) {
        case PatternKind::LissajousDaisy: return "lissajous_daisy";
        case PatternKind::Lissajous: return "lissajous";
        case PatternKind::CvDaisy: return "cv_daisy";
        case PatternKind::Pong: return "pong";
        case PatternKind::File: return "file";
    }
    return "?";
}

FileTrajectoryData readTrajectoryFile(const std::string& path) {
    const std::string text = readFile(path);
    FileTrajectoryData d;
    d.path = path;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const auto cells = splitCsv(t);
        const std::string where = "line " + std::to_string(lineNo);
        if (!header) {
            std::vector<std::string> h = cells;
            for (auto& c : h) std::transform(c.begin(), c.end(), c.begin(), ::tolower);
            auto is = [&](std::initializer_list<const char*> a, std::initializer_list<const char*> b,
                          std::initializer_list<const char*> c) {
                auto in = [](const std::string& s, std::initializer_list<const char*> l) {
                    return std::any_of(l.begin(), l.end(), [&](const char* x) { return s == x; });
                };
                return h.size() == 3 && in(h[0], a) && in(h[1], b) && in(h[2], c);
            };
            if (is({"time_s", "time"}, {"az_deg", "az"}, {"el_deg", "el"}))
                d.frame = FileTrajectoryData::Frame::AxisAngles;
            else if (is({"time_s", "time"}, {"xel_deg", "xel"}, {"el_offset_deg", "el_offset"}))
                d.frame = FileTrajectoryData::Frame::Offsets;
            else
                throw InputError(path, where,
                                 "expected the header 'time_s,az_deg,el_deg' (axis angles) or "
                                 "'time_s,xel_deg,el_offset_deg' (offsets about the scan centre), got '" +
                                     t + "'");
            header = true;
            continue;
        }
        if (cells.size() != 3)
            throw InputError(path, where, "expected 3 comma-separated values, got " + std::to_string(cells.size()));
        double v[3];
        for (int i = 0; i < 3; ++i) {
            char* end = nullptr;
            v[i] = std::strtod(cells[i].c_str(), &end);
            if (cells[i].empty() || end != cells[i].c_str() + cells[i].size() || !std::isfinite(v[i]))
                throw InputError(path, where + ", column " + std::to_string(i + 1),
                                 "expected a number, got '" + cells[i] + "'");
        }
        if (!d.time.empty() && !(v[0] > d.time.back()))
            throw InputError(path, where,
                             "time must increase strictly (" + cells[0] + " s after " +
                                 formatGeneral(d.time.back()) + " s)");
        if (d.frame == FileTrajectoryData::Frame::AxisAngles && !(v[2] > -90 && v[2] < 90))
            throw InputError(path, where + ", column 3", "elevation must be within (-90, 90) deg");
        d.time.push_back(v[0]);
        d.a.push_back(degToRad(v[1]));
        d.b.push_back(degToRad(v[2]));
    }
    if (!header) throw InputError(path, "", "the file has no header line");
    if (d.time.size() < 6)
        throw InputError(path, "", "a trajectory file needs at least 6 samples (got " + std::to_string(d.time.size()) +
                                       ")");
    return d;
}

ScanSpec parseScanSpec(const YamlNode& n) {
    if (!n.isMap()) n.fail("the scan section must be a mapping with at least 'pattern'");
    ScanSpec s;
    s.sourceFile = n.file();
    s.where = n.where();

    const YamlNode pn = n.at("pattern");
    const std::string name = pn.asString();
    const std::vector<std::pair<std::string, PatternKind>> kinds = {{"lissajous_daisy", PatternKind::LissajousDaisy},
                                                                    {"lissajous", PatternKind::Lissajous},
                                                                    {"cv_daisy", PatternKind::CvDaisy},
                                                                    {"pong", PatternKind::Pong},
                                                                    {"file", PatternKind::File}};
    auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.first == name; });
    if (it == kinds.end())
        pn.fail("unknown pattern '" + name + "' (allowed: lissajous_daisy, lissajous, cv_daisy, pong, file)");
    s.pattern = it->second;
    n.rejectUnknownKeys(allowedKeys(s.pattern));

    // Pattern parameters (degrees in the file, radians inside).
    double defaultRepetitions = 1;
    switch (s.pattern) {
        case PatternKind::LissajousDaisy:
        case PatternKind::Lissajous: {
            const bool daisy = s.pattern == PatternKind::LissajousDaisy;
            LissajousParams& p = s.lissajous;
            p.amplitudeXel = degIn(n, "amplitude_xel_deg", 5.0, 0.0, 60.0);
            p.amplitudeEl = degIn(n, "amplitude_el_deg", daisy ? 10.0 : 5.0, 0.0, 60.0);
            if (p.amplitudeXel + p.amplitudeEl <= 0) n.fail("amplitude_xel_deg and amplitude_el_deg are both zero");
            p.frequencyXel = intIn(n, "frequency_xel", daisy ? 2 : 3, 1, 1000);
            p.frequencyEl = intIn(n, "frequency_el", daisy ? 1 : 2, 1, 1000);
            p.phase = degIn(n, "phase_deg", 0.0, -360.0, 360.0);
            p.angle = degIn(n, "angle_deg", 0.0, -360.0, 360.0);
            if (daisy) {
                p.precession = degIn(n, "precession_deg", 15.0, -360.0, 360.0);
                if (p.precession != 0)
                    defaultRepetitions = std::max(1.0, std::round(units::kPi / std::abs(p.precession)));
            }
            break;
        }
        case PatternKind::CvDaisy: {
            CvDaisyParams& p = s.cvDaisy;
            p.radius = positiveDeg(n, "radius_deg", 4.0, 30.0);
            p.turnRadius = positiveDeg(n, "turn_radius_deg", 2.0, 30.0);
            p.avoidanceRadius = degIn(n, "avoidance_radius_deg", 1.5, 0.0, 30.0);
            if (p.avoidanceRadius >= p.radius)
                (n.has("avoidance_radius_deg") ? n.at("avoidance_radius_deg") : n)
                    .fail("avoidance_radius_deg must be below radius_deg");
            p.transition = degToRad(n.getDoubleIn("transition_deg", 0.25 * units::radToDeg(p.turnRadius), 0.0, 30.0));
            if (!(p.transition > 0) || p.transition > units::kPi / 2 * p.turnRadius)
                (n.has("transition_deg") ? n.at("transition_deg") : n)
                    .fail("transition_deg must be > 0 and at most pi/2 times turn_radius_deg");
            p.angle = degIn(n, "angle_deg", 0.0, -360.0, 360.0);
            defaultRepetitions = 12;
            break;
        }
        case PatternKind::Pong: {
            PongParams& p = s.pong;
            p.width = positiveDeg(n, "width_deg", 10.0, 120.0);
            p.height = positiveDeg(n, "height_deg", 10.0, 120.0);
            p.spacing = positiveDeg(n, "spacing_deg", 1.0, 60.0);
            p.turn = positiveDeg(n, "turn_deg", units::radToDeg(p.spacing), 60.0);
            p.angle = degIn(n, "angle_deg", 0.0, -360.0, 360.0);
            p.precession = degIn(n, "precession_deg", 0.0, -360.0, 360.0);
            break;
        }
        case PatternKind::File: {
            const YamlNode f = n.at("file");
            std::filesystem::path path(f.asString());
            if (path.is_relative() && !n.file().empty())
                path = std::filesystem::path(n.file()).parent_path() / path;
            s.file = readTrajectoryFile(path.string());
            s.fitFileToLimits = n.getBool("fit_to_limits", false);
            break;
        }
    }

    // Length of the scan.
    if (n.has("repetitions") && n.has("duration_s")) n.at("duration_s").fail("give repetitions or duration_s, not both");
    if (s.pattern == PatternKind::File) {
        for (const char* k : {"repetitions", "duration_s"})
            if (n.has(k)) n.at(k).fail(std::string(k) + " is set by the trajectory file's times");
    } else if (n.has("duration_s")) {
        s.duration = n.getDoubleIn("duration_s", 0.0, 1e7);
        if (!(*s.duration > 0)) n.at("duration_s").fail("must be > 0");
    } else {
        s.repetitions = n.getDoubleIn("repetitions", defaultRepetitions, 0.0, 1e6);
        if (!(*s.repetitions > 0)) n.at("repetitions").fail("must be > 0");
        if (s.pattern == PatternKind::CvDaisy && *s.repetitions != std::round(*s.repetitions))
            n.at("repetitions").fail("must be a whole number of petals for cv_daisy");
    }

    if (n.has("ramp_s")) {
        const YamlNode r = n.at("ramp_s");
        if (!(r.isScalar() && r.asString() == "auto")) {
            const double v = n.getDoubleIn("ramp_s", 0.0, 1e5);
            if (!(v > 0)) r.fail("must be > 0 or 'auto' (the ramp brings the scan from rest)");
            s.rampTime = v;
        }
    }
    s.centreXel = degIn(n, "centre_xel_deg", 0.0, -30.0, 30.0);
    s.centreEl = degIn(n, "centre_el_deg", 0.0, -30.0, 30.0);
    if (auto l = n.find("limits")) {
        if (!l->isMap()) l->fail("expected a mapping with speed_deg_s and/or acceleration_deg_s2");
        l->rejectUnknownKeys({"speed_deg_s", "acceleration_deg_s2"});
        s.skyLimits.speed = degToRad(l->getDoubleIn("speed_deg_s", 3.0, 0.0, 30.0));
        s.skyLimits.acceleration = degToRad(l->getDoubleIn("acceleration_deg_s2", 1.0, 0.0, 30.0));
        if (!(s.skyLimits.speed > 0)) l->at("speed_deg_s").fail("must be > 0");
        if (!(s.skyLimits.acceleration > 0)) l->at("acceleration_deg_s2").fail("must be > 0");
    }
    s.feedforward = n.getBool("feedforward", false);
    return s;
}

}  // namespace boresight::scan
