#include "wind/wind_case.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "wind/coherent_field.hpp"
#include "wind/wind_blocks.hpp"
#include "wind/wind_reader.hpp"
#include "wind/wind_synth.hpp"

namespace fs = std::filesystem;

namespace boresight::wind {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Synthetic series are made a little longer than the run so that frozen-
// turbulence delays (up to ~50 m / U) never run off the end.
constexpr double kSynthMarginS = 30.0;

double rmsHorizontal(const WindSeries& s) {
    double acc = 0;
    for (std::size_t i = 0; i < s.size(); ++i) acc += s.u[i] * s.u[i] + s.v[i] * s.v[i];
    return std::sqrt(acc / s.size());
}
}  // namespace

WindCase makeWindCase(const YamlNode& n, double telescopeAzimuth, double durationS, unsigned long long seed,
                      const std::string& baseDir) {
    n.rejectUnknownKeys({"source", "speed_ms", "spectrum", "turbulence_intensity", "length_scale_m", "files", "columns",
                         "block", "class_ms", "block_s", "speed_scale", "rescale_to_ms", "angle_of_attack_deg",
                         "reference_height_m", "shear_exponent", "frozen_turbulence", "air_density_kg_m3", "ramp_s",
                         "aerodynamic_damping", "field", "profile", "roughness_length_m", "shear_fluctuations",
                         "length_scale_law", "coherence_decay", "coherence_scale_m", "grid_spacing_m", "grid_width_m",
                         "grid_bottom_m", "grid_top_m", "direction"});
    WindCase wc;
    SeriesWindSettings ws;
    const std::string fieldKind = n.getString("field", "series");
    if (fieldKind != "series" && fieldKind != "coherent")
        n.at("field").fail("field must be 'series' or 'coherent', got '" + fieldKind + "'");
    const bool coherent = fieldKind == "coherent";
    wc.angleOfAttackRad = units::degToRad(n.getDouble("angle_of_attack_deg", 0.0));
    ws.fromAzimuth = telescopeAzimuth + wc.angleOfAttackRad;
    ws.referenceHeightM = n.getDoubleIn("reference_height_m", 10.0, 0.1, 1000.0);
    ws.shearExponent = n.getDoubleIn("shear_exponent", 0.15, 0.0, 1.0);
    try {
        ws.profile = parseProfileLaw(n.getString("profile", coherent ? "log" : "power"), n.keyPath() + ".profile");
    } catch (const InputError& e) {
        n.at("profile").fail(e.reason());
    }
    ws.roughnessM = n.getDoubleIn("roughness_length_m", 0.01, 1e-5, 10.0);
    if (ws.roughnessM >= ws.referenceHeightM)
        n.at("roughness_length_m").fail("the roughness length must be below reference_height_m");
    if (n.has("shear_exponent") && ws.profile == ProfileLaw::Log)
        n.at("shear_exponent").fail("'shear_exponent' applies to profile: power");
    if (coherent && n.has("shear_fluctuations"))
        n.at("shear_fluctuations").fail("'shear_fluctuations' applies to field: series (the coherent field generates "
                                        "the fluctuations at each height)");
    ws.shearFluctuations = n.getBool("shear_fluctuations", true);
    if (!coherent)
        for (const char* k : {"coherence_decay", "coherence_scale_m", "grid_spacing_m", "grid_width_m", "grid_bottom_m",
                              "grid_top_m"})
            if (n.has(k)) n.at(k).fail(std::string("'") + k + "' applies to field: coherent");
    LengthScaleLaw lengthLaw = coherent ? LengthScaleLaw::En1991 : LengthScaleLaw::Iec;
    if (n.has("length_scale_law")) {
        try {
            lengthLaw = parseLengthScaleLaw(n.getString("length_scale_law"), n.keyPath() + ".length_scale_law");
        } catch (const InputError& e) {
            n.at("length_scale_law").fail(e.reason());
        }
    }
    const std::string direction = n.getString("direction", "measured");
    if (direction != "measured" && direction != "mean")
        n.at("direction").fail("direction must be 'measured' (the series' own direction about its mean) or 'mean' "
                               "(fixed along the mean), got '" + direction + "'");
    if (coherent && n.has("direction")) n.at("direction").fail("'direction' applies to field: series");
    ws.measuredDirection = direction == "measured";
    ws.frozenTurbulence = n.getBool("frozen_turbulence", true);
    ws.rampS = n.getDoubleIn("ramp_s", 5.0, 0.0, 1e4);
    wc.aero.airDensity = n.getDoubleIn("air_density_kg_m3", 0.74, 0.01, 2.0);
    wc.aero.relativeVelocity = n.getBool("aerodynamic_damping", true);

    const std::string source = n.getString("source");
    WindSeries series;
    std::ostringstream desc;
    if (coherent && source != "synthetic")
        n.at("field").fail("field: coherent needs source: synthetic (a measured block is one point in space)");
    if (source == "synthetic") {
        for (const char* k : {"files", "columns", "block", "class_ms", "block_s", "speed_scale", "rescale_to_ms"})
            if (n.has(k)) n.at(k).fail(std::string("'") + k + "' applies to source: file");
        SynthOptions o;
        o.speedMs = n.getDoubleIn("speed_ms", 0.01, 100.0);
        o.durationS = durationS + kSynthMarginS;
        try {
            o.kind = parseSpectrumKind(n.getString("spectrum", "kaimal"), n.keyPath() + ".spectrum");
        } catch (const InputError& e) {
            n.at("spectrum").fail(e.reason());
        }
        if (n.has("turbulence_intensity")) o.turbulenceIntensity = n.getDoubleIn("turbulence_intensity", 0.0, 1.0);
        if (n.has("length_scale_m")) o.lengthScaleM = n.getDoubleIn("length_scale_m", 1e-3, kInf);
        o.heightM = ws.referenceHeightM;
        o.roughnessM = ws.roughnessM;
        o.lengthLaw = lengthLaw;
        o.seed = seed;
        if (coherent) {
            CoherentOptions co;
            co.synth = o;
            co.profile = ws.profile;
            co.shearExponent = ws.shearExponent;
            if (n.has("coherence_decay")) {
                const YamlNode d = n.at("coherence_decay");
                std::vector<double> v;
                if (d.isScalar()) v.assign(3, d.asDouble());
                else v = d.asDoubleList();
                if (v.size() != 3) d.fail("coherence_decay is one number or a list of three (u, v, w)");
                for (int c = 0; c < 3; ++c) {
                    if (!std::isfinite(v[c]) || v[c] <= 0 || v[c] > 1000)
                        d.fail("each coherence decay must be positive and at most 1000");
                    co.coherence.decay[c] = v[c];
                }
            }
            co.coherence.scaleM = n.getDoubleIn("coherence_scale_m", 0.0, 1e-3, 1e6);
            CoherentWindSettings cs;
            cs.fromAzimuth = ws.fromAzimuth;
            cs.groundZ = ws.groundZ;
            cs.frozenTurbulence = ws.frozenTurbulence;
            cs.rampS = ws.rampS;
            cs.spacingM = n.getDoubleIn("grid_spacing_m", cs.spacingM, 0.1, 1000.0);
            cs.widthM = n.getDoubleIn("grid_width_m", cs.widthM, 0.1, 1e4);
            cs.bottomM = n.getDoubleIn("grid_bottom_m", cs.bottomM, 1e-3, 1e4);
            cs.topM = n.getDoubleIn("grid_top_m", cs.topM, 1e-3, 1e4);
            if (cs.bottomM <= ws.roughnessM) n.at("grid_bottom_m").fail("must be above the roughness length");
            if (cs.topM <= cs.bottomM) n.at("grid_top_m").fail("must be above grid_bottom_m");
            if (n.has("grid_spacing_m")) {
                const double cells = std::ceil(cs.widthM / cs.spacingM + 1) * std::ceil((cs.topM - cs.bottomM) / cs.spacingM + 1);
                if (cells > 2000) n.at("grid_spacing_m").fail("the grid would have more than 2000 nodes");
            }
            auto field = std::make_shared<CoherentWind>(co, cs);
            const SimTK::Vec3 ref(0, 0, ws.groundZ + ws.referenceHeightM);
            wc.rmsSpeedMs = field->calcRmsHorizontalSpeed(ref);
            wc.meanSpeedMs = field->meanSpeedRef();
            wc.meanDirection = field->meanDirection();
            desc << "coherent synthetic " << spectrumName(o.kind) << " wind field (" << field->gridColumns() << " x "
                 << field->gridRows() << " nodes every " << cs.spacingM << " m), RMS " << o.speedMs << " m/s at "
                 << ws.referenceHeightM << " m, seed " << seed << ", angle of attack "
                 << units::radToDeg(wc.angleOfAttackRad) << " deg";
            wc.description = desc.str();
            wc.field = field;
            return wc;
        }
        SynthResult r = synthesizeWind(o);
        series = std::move(r.series);
        desc << "synthetic " << spectrumName(o.kind) << " wind, RMS " << o.speedMs << " m/s, seed " << seed;
    } else if (source == "file") {
        for (const char* k : {"speed_ms", "spectrum", "turbulence_intensity", "length_scale_m", "length_scale_law"})
            if (n.has(k)) n.at(k).fail(std::string("'") + k + "' applies to source: synthetic");
        const YamlNode files = n.at("files");
        std::vector<std::string> paths;
        if (files.isScalar()) paths.push_back(files.asString());
        else
            for (std::size_t i = 0; i < files.size(); ++i) paths.push_back(files[i].asString());
        for (auto& p : paths)
            if (fs::path(p).is_relative() && !baseDir.empty()) p = (fs::path(baseDir) / p).lexically_normal().string();
        ReadOptions ro;
        if (n.has("columns")) {
            try {
                ro.columns = parseColumnMap(n.getString("columns"), n.keyPath() + ".columns");
            } catch (const InputError& e) {
                n.at("columns").fail(e.reason());
            }
        }
        WindSeries all = readWindFiles(paths, ro);
        BlockOptions bo;
        bo.blockS = n.getDoubleIn("block_s", 1000.0, 1.0, 1e6);
        std::size_t block = 0;
        if (n.has("block") && n.has("class_ms")) n.fail("give either 'block' or 'class_ms'");
        if (n.has("class_ms")) {
            const double cls = n.getDouble("class_ms");
            BlockCatalog cat = calcBlockCatalog(all, bo);
            bool found = false;
            for (const auto& c : cat.classes)
                if (cls >= c.lowMs && cls < c.highMs) {
                    block = c.representative;
                    found = true;
                }
            if (!found) {
                std::ostringstream ss;
                ss << "no " << bo.blockS << " s block of these files falls in the class of " << cls << " m/s (classes:";
                for (const auto& c : cat.classes) ss << " " << c.centreMs;
                ss << " m/s)";
                n.at("class_ms").fail(ss.str());
            }
        } else {
            const long long b = n.getInt("block", 0);
            const std::size_t count = calcBlockCount(all, bo.blockS);
            if (b < 0 || static_cast<unsigned long long>(b) >= count) {
                std::ostringstream ss;
                ss << "block " << b << " does not exist: these files hold " << count << " block(s) of " << bo.blockS
                   << " s, numbered 0.." << (count ? count - 1 : 0);
                n.at("block").fail(ss.str());
            }
            block = static_cast<std::size_t>(b);
        }
        series = selectBlock(all, bo.blockS, block);
        double ratio = 1.0;
        if (n.has("rescale_to_ms")) {
            if (n.has("speed_scale")) n.fail("give either 'speed_scale' or 'rescale_to_ms'");
            // f L / U similarity: amplitudes x r, time / r. A run of D seconds needs
            // D r seconds of the original data: the block, continued by the data
            // after it when the block alone is too short.
            const double target = n.getDoubleIn("rescale_to_ms", 0.01, 100.0);
            const double blockRms = rmsHorizontal(series);
            ratio = target / blockRms;
            if (!(ratio > 0) || ratio > 100)
                n.at("rescale_to_ms").fail("the block's RMS speed " + formatGeneral(blockRms) +
                                           " m/s cannot be rescaled to " + formatGeneral(target) + " m/s");
            const std::size_t needed =
                static_cast<std::size_t>(std::ceil(durationS * ratio * series.rateHz - 1e-9));
            if (needed > series.size()) {
                const SampleRange range = calcBlockRange(all, bo.blockS, block);
                if (range.first + needed > all.size())
                    n.at("rescale_to_ms").fail(
                        "rescaled by " + formatGeneral(ratio) + " the run of " + formatGeneral(durationS) +
                        " s needs " + formatGeneral(needed / series.rateHz) + " s of data from the start of block " +
                        std::to_string(block) + ", but the files hold " +
                        formatGeneral((all.size() - range.first) / series.rateHz) + " s from there");
                series = extractSamples(all, range.first, needed, true);
            }
            series = calcRescaledSeries(series, ratio);
        }
        const double scale = n.getDoubleIn("speed_scale", 1.0, 1e-3, 100.0);
        if (scale != 1.0)
            for (std::size_t i = 0; i < series.size(); ++i) {
                series.u[i] *= scale;
                series.v[i] *= scale;
                series.w[i] *= scale;
            }
        // N samples at rate r cover N / r seconds: a 1000 s block drives a
        // 1000 s run (its last sample held for the final interval).
        const double covered = series.t.back() + 1.0 / series.rateHz;
        if (covered < durationS - 1e-9)
            n.fail("the wind block covers " + formatGeneral(covered) + " s, shorter than the run (" +
                   formatGeneral(durationS) + " s)");
        desc << "measured wind, block " << block << " of " << paths.size() << " file(s)";
        if (ratio != 1.0) desc << ", rescaled by f L / U similarity (speed and 1 / time x " << ratio << ")";
        if (scale != 1.0) desc << ", scaled by " << scale;
    } else {
        n.at("source").fail("source must be 'synthetic' or 'file', got '" + source + "'");
    }
    wc.rmsSpeedMs = rmsHorizontal(series);
    auto field = std::make_shared<SeriesWind>(std::move(series), ws);
    wc.meanSpeedMs = field->meanSpeed();
    wc.meanDirection = field->meanDirection();
    desc << ", angle of attack " << units::radToDeg(wc.angleOfAttackRad) << " deg";
    wc.description = desc.str();
    wc.field = field;
    return wc;
}

}  // namespace boresight::wind
