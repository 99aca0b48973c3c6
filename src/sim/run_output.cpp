#include "src/sim/run_output.hpp"

#include <H5Cpp.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "boresight/version.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/common/utc_time.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {
namespace {

nlohmann::json statsJson(const PointingStats& p) {
    auto one = [](const SeriesStats& s) {
        return nlohmann::json{{"static", units::radToArcsec(s.staticValue)},
                              {"dynamic", units::radToArcsec(s.dynamic)},
                              {"peak", units::radToArcsec(s.peak)}};
    };
    return {{"xel", one(p.xel)}, {"el", one(p.el)}};
}

void writeAttr(H5::H5Object& obj, const std::string& name, const std::string& value) {
    H5::StrType type(H5::PredType::C_S1, value.size() + 1);
    H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
    a.write(type, value.c_str());
}

void writeVector(H5::Group& g, const std::string& name, const std::vector<double>& v, const std::string& unit) {
    hsize_t dims[1] = {v.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space);
    if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    writeAttr(ds, "units", unit);
}

void writeAttr(H5::H5Object& obj, const std::string& name, double value) {
    H5::Attribute a = obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

/// The spectra group /psd (SI units): frequencies, PSD and cumulative RMS
/// per channel, the marked modes, the Welch settings as attributes.
void writeSpectraGroup(H5::H5File& file, const RunResult& r) {
    const RunSpectra& sp = r.spectra;
    H5::Group g = file.createGroup("/psd");
    writeAttr(g, "method", "Welch: periodic Hann window, 50 % overlap, mean of the statistics window removed (not "
                           "per segment), one-sided, scaled to the window's mean square (welch_scale)");
    writeAttr(g, "sample_rate_hz", sp.sampleRateHz);
    writeAttr(g, "segment_length", static_cast<double>(sp.segmentLength));
    writeAttr(g, "segments", static_cast<double>(sp.segments));
    writeAttr(g, "samples", static_cast<double>(sp.samples));
    writeVector(g, "freq_hz", sp.freqHz, "Hz");
    const auto& names = spectrumChannelNames();
    std::string order = "freq_hz";
    for (int c = 0; c < kSpectrumChannels; ++c) {
        writeVector(g, names[c], sp.psd[c], "rad^2/Hz");
        writeVector(g, names[c] + "_cumulative_rms", sp.cumulativeRms[c], "rad");
        writeAttr(g, "welch_scale_" + names[c], sp.empty() ? 0.0 : sp.welchScale[c]);
        order += "," + names[c];
    }
    writeAttr(g, "columns", order);
    std::vector<double> f, zeta;
    for (const RunMode& m : r.modes) {
        f.push_back(m.frequencyHz);
        zeta.push_back(m.dampingRatio);
    }
    writeVector(g, "mode_frequency_hz", f, "Hz");
    writeVector(g, "mode_damping_ratio", zeta, "1");
}

}  // namespace

std::string spectraCsv(const RunResult& r) {
    const RunSpectra& sp = r.spectra;
    const auto& names = spectrumChannelNames();
    std::string out = "freq_hz";
    for (int c = 0; c < kSpectrumChannels; ++c) out += "," + names[c] + "_psd_arcsec2_per_hz";
    for (int c = 0; c < kSpectrumChannels; ++c) out += "," + names[c] + "_cumulative_rms_arcsec";
    out += "\n";
    const double a = units::radToArcsec(1.0);
    for (std::size_t k = 0; k < sp.freqHz.size(); ++k) {
        out += formatShortest(sp.freqHz[k]);
        for (int c = 0; c < kSpectrumChannels; ++c) out += "," + formatGeneral(sp.psd[c][k] * a * a, 10);
        for (int c = 0; c < kSpectrumChannels; ++c) out += "," + formatGeneral(sp.cumulativeRms[c][k] * a, 10);
        out += "\n";
    }
    return out;
}

Provenance collectProvenance(const CaseSpec& c) {
    Provenance p;
    p.modelFile = fs::absolute(c.modelPath).string();
    p.modelSha256 = sha256File(c.modelPath);
    p.controlFile = fs::absolute(c.controlPath).string();
    p.controlSha256 = sha256File(c.controlPath);
    p.version = kVersion;
    p.gitCommit = kGitCommit;
    p.startedUtc = utcNow();
    char host[256] = {0};
    ::gethostname(host, sizeof host - 1);
    p.host = host;
    return p;
}

nlohmann::json summaryJson(const CaseSpec& c, const RunResult& r) {
    nlohmann::json j;
    j["case"] = c.name;
    j["type"] = caseTypeName(c.type);
    j["status"] = runStatusName(r.status);
    j["solver"] = solverName(r.solver);
    j["error"] = r.error.empty() ? nlohmann::json() : nlohmann::json(r.error);
    j["warnings"] = r.warnings;
    // Degrees as given (60, not 59.99999999999999 after deg -> rad -> deg).
    auto deg = [](double rad) { return std::round(units::radToDeg(rad) * 1e9) / 1e9 + 0.0; };
    j["pose_deg"] = {{"azimuth", deg(c.azimuth)}, {"elevation", deg(c.elevation)}};
    j["pe_arcsec"] = statsJson(r.total);
    j["control_arcsec"] = statsJson(r.control);
    j["residual_arcsec"] = statsJson(r.residual);
    // After the pointing model (docs/pointing.md, "Pointing model"); the
    // control contribution is the same with and without it.
    j["pe_corrected_arcsec"] = statsJson(r.totalCorrected);
    j["residual_corrected_arcsec"] = statsJson(r.residualCorrected);
    {
        const PointingModel& pm = r.pointingModel;
        auto terms = [](const std::array<double, 3>& c) {
            return nlohmann::json{{"constant", units::radToArcsec(c[0])},
                                  {"cos_el", units::radToArcsec(c[1])},
                                  {"sin_el", units::radToArcsec(c[2])}};
        };
        nlohmann::json nodes = nlohmann::json::array();
        for (std::size_t i = 0; i < pm.nodeElevation.size(); ++i)
            nodes.push_back({{"elevation_deg", units::radToDeg(pm.nodeElevation[i])},
                             {"xel", units::radToArcsec(pm.nodePe[i].xel)},
                             {"el", units::radToArcsec(pm.nodePe[i].el)}});
        j["pointing_model"] = {{"terms_arcsec", {{"xel", terms(pm.xel)}, {"el", terms(pm.el)}}},
                               {"max_fit_residual_arcsec", units::radToArcsec(pm.maxFitResidual)},
                               {"azimuth_deg", units::radToDeg(pm.azimuth)},
                               {"nodes_arcsec", nodes}};
    }
    j["statistics_window_s"] = {r.statsStart, r.statsEnd};
    j["initial_pe_arcsec"] = {{"xel", units::radToArcsec(r.initialPeXel)}, {"el", units::radToArcsec(r.initialPeEl)}};
    j["holding_torque_nm"] = {{"az", r.holdingTorque[0]}, {"el", r.holdingTorque[1]}};
    j["sim_s"] = r.simulatedS;
    j["wall_s"] = r.wallS;
    j["real_time_factor"] = r.wallS > 0 ? r.simulatedS / r.wallS : 0.0;
    j["samples"] = r.samples;
    j["integrator"] = {{"settings", r.integratorDescription},
                       {"steps", r.integratorSteps},
                       {"rejected_steps", r.integratorRejected}};
    if (r.solver == Solver::Modal) {
        const ModalRunInfo& m = r.modal;
        j["modal"] = {{"cutoff_hz", m.cutoffHz},
                      {"modes", m.modes},
                      {"rigid_body_modes", m.rigidBodyModes},
                      {"truncated_modes", m.truncatedModes},
                      {"highest_kept_hz", m.highestKeptHz},
                      {"lowest_truncated_hz", m.lowestTruncatedHz > 0 ? nlohmann::json(m.lowestTruncatedHz)
                                                                      : nlohmann::json()},
                      {"load_stations", m.loadStations},
                      {"max_eigenvalue_shift", m.maxEigenvalueShift},
                      {"linearize_s", m.linearizeS}};
    }
    {
        const RunSpectra& sp = r.spectra;
        nlohmann::json spec;
        if (sp.empty()) spec = nullptr;
        else {
            nlohmann::json scale;
            const auto& names = spectrumChannelNames();
            for (int c = 0; c < kSpectrumChannels; ++c) scale[names[c]] = sp.welchScale[c];
            spec = {{"file", "psd.csv"},
                    {"sample_rate_hz", sp.sampleRateHz},
                    {"samples", sp.samples},
                    {"segment_length", sp.segmentLength},
                    {"segment_s", double(sp.segmentLength) / sp.sampleRateHz},
                    {"segments", sp.segments},
                    {"resolution_hz", sp.sampleRateHz / double(sp.segmentLength)},
                    {"window", "hann"},
                    {"overlap", 0.5},
                    {"welch_scale", scale}};
        }
        j["spectra"] = spec;
        nlohmann::json modes = nlohmann::json::array();
        for (const RunMode& m : r.modes)
            modes.push_back({{"frequency_hz", m.frequencyHz}, {"damping_ratio", m.dampingRatio}, {"label", m.label}});
        j["modes"] = modes;
    }
    j["seed"] = c.seed;
    if (!r.windDescription.empty())
        j["wind"] = {{"description", r.windDescription}, {"rms_speed_ms", r.windRmsSpeedMs}};
    return j;
}

void writeTimeseries(const std::string& path, const CaseSpec& c, const RunResult& r) {
    AtomicFile out(path);
    try {
        H5::Exception::dontPrint();
        H5::H5File file(out.tempPath().string(), H5F_ACC_TRUNC);
        writeAttr(file, "boresight_version", std::string(kVersion) + " (" + kGitCommit + ")");
        writeAttr(file, "case", c.name);
        writeAttr(file, "status", std::string(runStatusName(r.status)));
        writeAttr(file, "solver", std::string(solverName(r.solver)));
        H5::Group ts = file.createGroup("/timeseries");
        const Recording& rec = r.recording;
        for (std::size_t i = 0; i < rec.names.size(); ++i) writeVector(ts, rec.names[i], rec.channels[i], rec.units[i]);
        // HDF5 lists a group's members alphabetically; keep the recording order for readers.
        std::string order;
        for (std::size_t i = 0; i < rec.names.size(); ++i) order += (i ? "," : "") + rec.names[i];
        writeAttr(ts, "columns", order);
        H5::Group fr = file.createGroup("/frames");
        writeVector(fr, "t", rec.frameTime, "s");
        const hsize_t nf = rec.frames(), nq = rec.frames() ? static_cast<hsize_t>(rec.frameNq) : 0;
        hsize_t dims[2] = {nf, nq};
        H5::DataSpace space(2, dims);
        H5::DataSet q = fr.createDataSet("q", H5::PredType::NATIVE_DOUBLE, space);
        if (nf > 0 && nq > 0) q.write(rec.frameQ.data(), H5::PredType::NATIVE_DOUBLE);
        writeAttr(q, "units", "generalized coordinates of the model (rad, m), Simbody order");
        writeSpectraGroup(file, r);
        file.close();
    } catch (const H5::Exception& e) {
        throw RunError("cannot write " + path + ": HDF5: " + e.getDetailMsg());
    }
    out.commit();
}

void checkRunDirectory(const std::string& dirIn, const std::string& option) {
    const fs::path dir(dirIn);
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st))
        throw InputError(option, dirIn, "exists and is not a directory; a run writes a directory there");
    bool empty = true, isRun = false;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        empty = false;
        const std::string n = e.path().filename().string();
        if (n == "summary.json" || n == "case.resolved.yaml") isRun = true;
    }
    if (ec) throw InputError(option, dirIn, "cannot read the directory: " + ec.message());
    if (!empty && !isRun)
        throw InputError(option, dirIn,
                         "is a folder that is not a boresight run directory (no summary.json or case.resolved.yaml); "
                         "a run replaces its directory, so choose another --out or empty this folder yourself");
}

int removeStaleRunFolders(const std::string& dirIn) {
    const fs::path dir = fs::path(dirIn).lexically_normal();
    const std::string name = dir.filename().string();
    if (name.empty() || name == "." || name == "..") return 0;
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) return 0;
    struct Stale {
        fs::path path;
        bool old;
    };
    std::vector<Stale> stale;
    for (const auto& e : fs::directory_iterator(parent, ec)) {
        const std::string n = e.path().filename().string();
        for (const char* kind : {".partial.", ".old."}) {
            const std::string prefix = "." + name + kind;
            if (n.size() <= prefix.size() || n.compare(0, prefix.size(), prefix) != 0) continue;
            const std::string pidText = n.substr(prefix.size());
            if (pidText.size() > 9 || !std::all_of(pidText.begin(), pidText.end(), ::isdigit)) continue;
            const pid_t pid = static_cast<pid_t>(std::stol(pidText));
            // Ours to remove only if the process that made it is gone.
            if (pid <= 0 || pid == ::getpid() || !(::kill(pid, 0) != 0 && errno == ESRCH)) continue;
            std::error_code dec;
            if (!fs::is_directory(e.symlink_status(dec)) || dec) continue;
            stale.push_back({e.path(), std::string(kind) == ".old."});
        }
    }
    std::sort(stale.begin(), stale.end(), [](const Stale& a, const Stale& b) { return a.path < b.path; });
    int n = 0;
    for (const Stale& s : stale) {
        std::error_code rec;
        if (s.old && !fs::exists(dir, rec) && fs::exists(s.path / "summary.json", rec)) fs::rename(s.path, dir, rec);
        else fs::remove_all(s.path, rec);
        if (!rec) ++n;
    }
    return n;
}

std::string writeRunDirectory(const std::string& dirIn, const CaseSpec& c, const RunResult& r, const Provenance& p) {
    checkRunDirectory(dirIn);
    removeStaleRunFolders(dirIn);
    const fs::path dir = fs::path(dirIn).lexically_normal();
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    fs::create_directories(parent);
    const fs::path tmp = parent / ("." + dir.filename().string() + ".partial." + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp);

    writeTimeseries((tmp / "timeseries.h5").string(), c, r);
    writeFileAtomic(tmp / "psd.csv", spectraCsv(r));

    // Emitted by yaml-cpp, so paths and host names with quotes, colons or
    // non-ASCII characters stay valid YAML. The case text as a literal block
    // when that reads back as exactly the text (not for a first line that is
    // indented, CRLF line ends or several trailing newlines), else as a
    // double-quoted string, which is always exact.
    const bool literal = [&] {
        try {
            YAML::Emitter t;
            t << YAML::BeginMap << YAML::Key << "case" << YAML::Value << YAML::Literal << c.yamlText << YAML::EndMap;
            return t.good() && YAML::Load(t.c_str())["case"].as<std::string>() == c.yamlText;
        } catch (const YAML::Exception&) {
            return false;
        }
    }();
    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "boresight_version" << YAML::Value << YAML::DoubleQuoted << p.version;
    y << YAML::Key << "git_commit" << YAML::Value << YAML::DoubleQuoted << p.gitCommit;
    y << YAML::Key << "started_utc" << YAML::Value << YAML::DoubleQuoted << p.startedUtc;
    y << YAML::Key << "host" << YAML::Value << YAML::DoubleQuoted << p.host;
    y << YAML::Key << "model_file" << YAML::Value << YAML::DoubleQuoted << p.modelFile;
    y << YAML::Key << "model_sha256" << YAML::Value << YAML::DoubleQuoted << p.modelSha256;
    y << YAML::Key << "control_file" << YAML::Value << YAML::DoubleQuoted << p.controlFile;
    y << YAML::Key << "control_sha256" << YAML::Value << YAML::DoubleQuoted << p.controlSha256;
    y << YAML::Key << "seed" << YAML::Value << c.seed;
    y << YAML::Key << "integrator" << YAML::Value << YAML::DoubleQuoted << r.integratorDescription;
    y << YAML::Key << "wall_s" << YAML::Value << r.wallS;
    y << YAML::Key << "status" << YAML::Value << YAML::DoubleQuoted << runStatusName(r.status);
    y << YAML::EndMap;
    y << YAML::Key << "case_file" << YAML::Value << YAML::DoubleQuoted << fs::absolute(c.file).string();
    y << YAML::Key << "case" << YAML::Value << (literal ? YAML::Literal : YAML::DoubleQuoted) << c.yamlText;
    y << YAML::EndMap;
    std::ostringstream resolved;
    resolved << "# Resolved case written by boresight " << p.version << " (" << p.gitCommit << ")\n"
             << "# The case file as read follows under 'case:'; paths resolved below.\n"
             << y.c_str() << "\n";
    writeFileAtomic(tmp / "case.resolved.yaml", resolved.str());
    // summary.json last: its presence marks a complete directory.
    writeFileAtomic(tmp / "summary.json", summaryJson(c, r).dump(2) + "\n");

    // Swap into place: an older run of the same name goes only once the new one is complete.
    const fs::path old = parent / ("." + dir.filename().string() + ".old." + std::to_string(::getpid()));
    if (fs::exists(dir)) {
        // Keep what the user put there (renders, notes): moved into the new run.
        const auto& own = runDirectoryFiles();
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string n = e.path().filename().string();
            if (std::find(own.begin(), own.end(), n) == own.end()) fs::rename(e.path(), tmp / n);
        }
        fs::rename(dir, old);
    }
    fs::rename(tmp, dir);
    fs::remove_all(old, ec);
    return dir.string();
}

}  // namespace boresight::sim
