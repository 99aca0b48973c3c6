#include "src/sim/run_directory.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {

/// A run's own timeseries.h5 may exceed the input limit (2e7 samples of dozens of signals).
constexpr std::uint64_t kMaxRunFileBytes = std::uint64_t(1) << 40;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- summary.json

/// Checked access to the keys of summary.json; errors name the file and the key path.
class SummaryReader {
public:
    SummaryReader(const nlohmann::json& j, std::string file) : root_(j), file_(std::move(file)) {}

    const nlohmann::json& at(const nlohmann::json& obj, const std::string& key, const std::string& path) const {
        if (!obj.is_object()) throw InputError(file_, path, "expected an object");
        auto it = obj.find(key);
        if (it == obj.end()) throw InputError(file_, join(path, key), "missing");
        return *it;
    }
    std::string string(const std::string& key, bool nullable) const {
        const nlohmann::json& v = at(root_, key, "");
        if (nullable && v.is_null()) return "";
        if (!v.is_string()) throw InputError(file_, key, nullable ? "expected a string or null" : "expected a string");
        return v.get<std::string>();
    }
    /// A number; null (how NaN is written) reads as NaN.
    double number(const nlohmann::json& obj, const std::string& key, const std::string& path) const {
        const nlohmann::json& v = at(obj, key, path);
        if (v.is_null()) return kNaN;
        if (!v.is_number()) throw InputError(file_, join(path, key), "expected a number or null");
        return v.get<double>();
    }
    /// {xel, el} x {static, dynamic, peak} in arcsec, as rad.
    RunSummary::Axes axes(const std::string& key) const {
        const nlohmann::json& g = at(root_, key, "");
        RunSummary::Axes a;
        for (const char* axis : {"xel", "el"}) {
            const std::string path = key + "." + axis;
            const nlohmann::json& s = at(g, axis, key);
            SeriesStats& out = std::string(axis) == "xel" ? a.xel : a.el;
            out.staticValue = units::arcsecToRad(number(s, "static", path));
            out.dynamic = units::arcsecToRad(number(s, "dynamic", path));
            out.peak = units::arcsecToRad(number(s, "peak", path));
        }
        return a;
    }
private:
    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    const nlohmann::json& root_;
    std::string file_;
};

RunSummary parseSummary(const std::string& path) {
    RunSummary s;
    try {
        s.json = nlohmann::json::parse(readFile(path));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, "", std::string("not valid JSON: ") + e.what());
    }
    if (!s.json.is_object()) throw InputError(path, "", "expected a JSON object");
    const SummaryReader r(s.json, path);
    s.caseName = r.string("case", false);
    s.type = r.string("type", false);
    s.status = r.string("status", false);
    s.error = r.string("error", true);
    const nlohmann::json& warnings = r.at(s.json, "warnings", "");
    if (!warnings.is_array()) throw InputError(path, "warnings", "expected a list of strings");
    for (const auto& w : warnings) {
        if (!w.is_string()) throw InputError(path, "warnings", "expected a list of strings");
        s.warnings.push_back(w.get<std::string>());
    }
    s.total = r.axes("pe_arcsec");
    s.control = r.axes("control_arcsec");
    s.residual = r.axes("residual_arcsec");
    auto optionalAxes = [&](const char* key) {
        if (s.json.contains(key)) return r.axes(key);
        RunSummary::Axes a;
        for (SeriesStats* st : {&a.xel, &a.el}) st->staticValue = st->dynamic = st->peak = kNaN;
        return a;
    };
    s.totalCorrected = optionalAxes("pe_corrected_arcsec");
    s.residualCorrected = optionalAxes("residual_corrected_arcsec");
    const nlohmann::json& window = r.at(s.json, "statistics_window_s", "");
    if (!window.is_array() || window.size() != 2)
        throw InputError(path, "statistics_window_s", "expected [start, end] in seconds");
    for (std::size_t i = 0; i < 2; ++i)
        if (!window[i].is_number() && !window[i].is_null())
            throw InputError(path, "statistics_window_s", "expected [start, end] in seconds");
    s.statsStart = window[0].is_null() ? kNaN : window[0].get<double>();
    s.statsEnd = window[1].is_null() ? kNaN : window[1].get<double>();
    s.simulatedS = r.number(s.json, "sim_s", "");
    s.wallS = r.number(s.json, "wall_s", "");
    if (auto it = s.json.find("modes"); it != s.json.end()) {
        if (!it->is_array()) throw InputError(path, "modes", "expected a list of modes");
        for (std::size_t i = 0; i < it->size(); ++i) {
            const nlohmann::json& m = (*it)[i];
            const std::string where = "modes." + std::to_string(i);
            RunMode mode;
            mode.frequencyHz = r.number(m, "frequency_hz", where);
            mode.dampingRatio = r.number(m, "damping_ratio", where);
            const nlohmann::json& label = r.at(m, "label", where);
            if (!label.is_string()) throw InputError(path, where + ".label", "expected a string");
            mode.label = label.get<std::string>();
            s.modes.push_back(mode);
        }
    }
    return s;
}

// ---- case.resolved.yaml

ResolvedCase parseResolved(const std::string& path) {
    ResolvedCase c;
    const YamlNode root = YamlNode::loadFile(path);
    const YamlNode prov = root.at("provenance");
    Provenance& p = c.provenance;
    p.version = prov.getString("boresight_version");
    p.gitCommit = prov.getString("git_commit");
    p.startedUtc = prov.getString("started_utc");
    p.host = prov.getString("host");
    p.modelFile = prov.getString("model_file");
    p.modelSha256 = prov.getString("model_sha256");
    p.controlFile = prov.getString("control_file");
    p.controlSha256 = prov.getString("control_sha256");
    const YamlNode seed = prov.at("seed");
    try {
        c.seed = seed.raw().as<unsigned long long>();
    } catch (const YAML::Exception&) {
        seed.fail("expected a seed (an integer >= 0)");
    }
    c.integrator = prov.getString("integrator");
    c.wallS = prov.getDouble("wall_s");
    c.status = prov.getString("status");
    c.caseFile = root.getString("case_file");
    c.caseText = root.getString("case");
    const YamlNode caseRoot = YamlNode::loadString(c.caseText, path + " (case:)");
    if (auto ov = caseRoot.find("overrides")) {
        if (!ov->isSequence()) ov->fail("expected a list of ELEMENT[NAME]/...@ATTRIBUTE=VALUE strings");
        for (std::size_t i = 0; i < ov->size(); ++i) c.overrides.push_back((*ov)[i].asString());
    }
    return c;
}

// ---- timeseries.h5

std::string readStringAttr(const H5::H5Object& obj, const std::string& name) {
    H5::Attribute a = obj.openAttribute(name);
    std::string v;
    a.read(a.getStrType(), v);
    return v;
}

/// A one-dimensional double dataset `name` of a file or group (InputError
/// naming `where` if it is missing or has another shape).
std::vector<double> readVector(const H5::Group& g, const std::string& name, const std::string& h5path,
                               const std::string& where) {
    if (!g.nameExists(name)) throw InputError(h5path, where, "missing");
    H5::DataSet ds = g.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) throw InputError(h5path, where, "expected a one-dimensional dataset");
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    std::vector<double> v(n);
    if (n) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
}

}  // namespace

const std::vector<std::string>& runDirectoryFiles() {
    static const std::vector<std::string> files = {"summary.json", "timeseries.h5", "case.resolved.yaml", "psd.csv",
                                                   "psd.png",      "psd.svg",       "psd.gp",             "psd.dat"};
    return files;
}

std::vector<ChannelInfo> readChannelList(const std::string& h5path) {
    std::vector<ChannelInfo> out;
    std::string where = "";
    try {
        H5::Exception::dontPrint();
        checkInputFile(h5path, kMaxRunFileBytes);  // a regular file (a FIFO would block HDF5)
        H5::H5File file(h5path, H5F_ACC_RDONLY);
        where = "/timeseries";
        if (!file.nameExists("/timeseries"))
            throw InputError(h5path, "/timeseries", "missing: not a boresight run time-series file");
        H5::Group g = file.openGroup("/timeseries");
        std::vector<std::string> names;
        if (g.attrExists("columns")) {
            std::istringstream in(readStringAttr(g, "columns"));
            for (std::string n; std::getline(in, n, ',');) names.push_back(n);
        } else {
            for (hsize_t i = 0; i < g.getNumObjs(); ++i) names.push_back(g.getObjnameByIdx(i));
        }
        for (const auto& n : names) {
            where = "/timeseries/" + n;
            if (!g.nameExists(n)) throw InputError(h5path, where, "listed in /timeseries@columns but missing");
            H5::DataSet ds = g.openDataSet(n);
            out.push_back({n, ds.attrExists("units") ? readStringAttr(ds, "units") : ""});
        }
    } catch (const H5::Exception& e) {
        throw InputError(h5path, where, "not a boresight time-series file: " + e.getDetailMsg());
    }
    return out;
}

std::vector<double> readChannel(const std::string& h5path, const std::string& name) {
    const std::string where = "/timeseries/" + name;
    try {
        H5::Exception::dontPrint();
        checkInputFile(h5path, kMaxRunFileBytes);  // a regular file (a FIFO would block HDF5)
        H5::H5File file(h5path, H5F_ACC_RDONLY);
        if (!file.nameExists("/timeseries") || !file.nameExists(where))
            throw InputError(h5path, where, "missing: the run did not record this channel");
        return readVector(file, where, h5path, where);
    } catch (const H5::Exception& e) {
        throw InputError(h5path, where, "cannot read: " + e.getDetailMsg());
    }
}

RecordedFrames readRecordedFrames(const std::string& h5path) {
    RecordedFrames f;
    std::string where = "";
    try {
        H5::Exception::dontPrint();
        checkInputFile(h5path, kMaxRunFileBytes);  // a regular file (a FIFO would block HDF5)
        H5::H5File file(h5path, H5F_ACC_RDONLY);
        if (!file.nameExists("/frames"))
            throw InputError(h5path, "/frames", "missing: not a boresight run time-series file, or one written "
                                                "before frames were recorded");
        where = "/frames/t";
        if (!file.nameExists("/frames/t")) throw InputError(h5path, where, "missing");
        H5::DataSet ts = file.openDataSet("/frames/t");
        H5::DataSpace tspace = ts.getSpace();
        if (tspace.getSimpleExtentNdims() != 1) throw InputError(h5path, where, "expected a one-dimensional dataset");
        hsize_t n = 0;
        tspace.getSimpleExtentDims(&n);
        where = "/frames/q";
        if (!file.nameExists("/frames/q")) throw InputError(h5path, where, "missing");
        H5::DataSet qs = file.openDataSet("/frames/q");
        H5::DataSpace qspace = qs.getSpace();
        if (qspace.getSimpleExtentNdims() != 2)
            throw InputError(h5path, where, "expected a two-dimensional dataset (frames x coordinates)");
        hsize_t dims[2] = {0, 0};
        qspace.getSimpleExtentDims(dims);
        if (n == 0 || dims[0] == 0 || dims[1] == 0)
            throw InputError(h5path, "/frames",
                             "the run recorded no frames (output.frames_hz: 0 in the case?); rerun it with "
                             "output.frames_hz > 0 to render it");
        if (dims[0] != n)
            throw InputError(h5path, where,
                             "has " + std::to_string(dims[0]) + " rows but /frames/t has " + std::to_string(n) +
                                 " times");
        f.time.resize(n);
        where = "/frames/t";
        ts.read(f.time.data(), H5::PredType::NATIVE_DOUBLE);
        f.nq = static_cast<int>(dims[1]);
        f.q.resize(n * dims[1]);
        where = "/frames/q";
        qs.read(f.q.data(), H5::PredType::NATIVE_DOUBLE);
    } catch (const H5::Exception& e) {
        throw InputError(h5path, where, "cannot read: " + e.getDetailMsg());
    }
    for (std::size_t i = 0; i < f.time.size(); ++i) {
        if (!std::isfinite(f.time[i]))
            throw InputError(h5path, "/frames/t", "frame " + std::to_string(i) + " has a non-finite time");
        if (i > 0 && !(f.time[i] > f.time[i - 1]))
            throw InputError(h5path, "/frames/t",
                             "frame times are not strictly increasing at frame " + std::to_string(i));
    }
    return f;
}

RunSpectra readRunSpectra(const std::string& h5path) {
    RunSpectra sp;
    std::string where = "/psd";
    try {
        H5::Exception::dontPrint();
        checkInputFile(h5path, kMaxRunFileBytes);  // a regular file (a FIFO would block HDF5)
        H5::H5File file(h5path, H5F_ACC_RDONLY);
        if (!file.nameExists("/psd"))
            throw InputError(h5path, "/psd", "missing: a run written before spectra were recorded; rerun the case");
        H5::Group g = file.openGroup("/psd");
        auto vec = [&](const std::string& name) {
            where = "/psd/" + name;
            return readVector(g, name, h5path, where);
        };
        auto attr = [&](const std::string& name) {
            where = "/psd@" + name;
            if (!g.attrExists(name)) throw InputError(h5path, where, "missing");
            H5::Attribute a = g.openAttribute(name);
            double v = 0;
            a.read(H5::PredType::NATIVE_DOUBLE, &v);
            return v;
        };
        auto count = [&](const std::string& name) {
            const double v = attr(name);
            if (!(v >= 0 && v <= 9e15 && v == std::floor(v)))
                throw InputError(h5path, where, "expected a whole number >= 0");
            return static_cast<std::size_t>(v);
        };
        sp.freqHz = vec("freq_hz");
        const auto& names = spectrumChannelNames();
        for (int c = 0; c < kSpectrumChannels; ++c) {
            sp.psd[c] = vec(names[c]);
            sp.cumulativeRms[c] = vec(names[c] + "_cumulative_rms");
            for (const std::vector<double>* v : {&sp.psd[c], &sp.cumulativeRms[c]})
                if (v->size() != sp.freqHz.size())
                    throw InputError(h5path, where,
                                     "has " + std::to_string(v->size()) + " values but /psd/freq_hz has " +
                                         std::to_string(sp.freqHz.size()));
            sp.welchScale[c] = attr("welch_scale_" + names[c]);
        }
        sp.sampleRateHz = attr("sample_rate_hz");
        sp.segmentLength = count("segment_length");
        sp.segments = count("segments");
        sp.samples = count("samples");
    } catch (const H5::Exception& e) {
        throw InputError(h5path, where, "cannot read: " + e.getDetailMsg());
    }
    return sp;
}

std::size_t firstNonFiniteFrame(const RecordedFrames& frames) {
    for (std::size_t i = 0; i < frames.count(); ++i) {
        const double* r = frames.row(i);
        for (int k = 0; k < frames.nq; ++k)
            if (!std::isfinite(r[k])) return i;
    }
    return frames.count();
}

std::string timeseriesToCsv(const std::string& h5path) {
    std::vector<std::string> names;
    for (const ChannelInfo& c : readChannelList(h5path)) names.push_back(c.name);
    // Keep t first.
    std::stable_partition(names.begin(), names.end(), [](const std::string& n) { return n == "t"; });
    std::vector<std::vector<double>> cols;
    for (const auto& n : names) cols.push_back(readChannel(h5path, n));
    std::ostringstream csv;
    csv.precision(12);
    for (std::size_t i = 0; i < names.size(); ++i) csv << (i ? "," : "") << names[i];
    csv << "\n";
    const std::size_t rows = cols.empty() ? 0 : cols[0].size();
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t i = 0; i < cols.size(); ++i) csv << (i ? "," : "") << cols[i][r];
        csv << "\n";
    }
    return csv.str();
}

// ---- the directory

bool RunDirectory::hasChannel(const std::string& name) const {
    return std::any_of(channels.begin(), channels.end(), [&](const ChannelInfo& c) { return c.name == name; });
}

std::vector<double> RunDirectory::readChannel(const std::string& name) const {
    return sim::readChannel(timeseriesPath, name);
}

RecordedFrames RunDirectory::readFrames() const { return readRecordedFrames(timeseriesPath); }

RunSpectra RunDirectory::readSpectra() const { return readRunSpectra(timeseriesPath); }

RunDirectory readRunDirectory(const std::string& dirIn) {
    RunDirectory r;
    r.dir = dirIn;
    const fs::path dir(dirIn);
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw InputError(dirIn, "", "no such run directory");
    if (!fs::is_directory(dir, ec))
        throw InputError(dirIn, "", "not a directory: give a run directory written by `boresight run CASE --out DIR`");
    const fs::path summaryPath = dir / "summary.json", resolvedPath = dir / "case.resolved.yaml",
                   h5Path = dir / "timeseries.h5";
    r.summaryPath = summaryPath.string();
    r.resolvedPath = resolvedPath.string();
    r.timeseriesPath = h5Path.string();
    if (!fs::exists(summaryPath)) {
        if (fs::exists(h5Path) || fs::exists(resolvedPath))
            throw InputError(dirIn, "summary.json",
                             "missing: the run is incomplete (it did not finish, or is still being written); "
                             "rerun the case");
        throw InputError(dirIn, "",
                         "not a run directory: it has no summary.json, case.resolved.yaml or timeseries.h5 "
                         "(written by `boresight run CASE --out DIR`)");
    }
    for (const fs::path& p : {resolvedPath, h5Path})
        if (!fs::exists(p))
            throw InputError(dirIn, p.filename().string(), "missing: the run directory is incomplete or damaged");
    r.summary = parseSummary(r.summaryPath);
    r.resolved = parseResolved(r.resolvedPath);
    r.channels = readChannelList(r.timeseriesPath);
    return r;
}

}  // namespace boresight::sim
