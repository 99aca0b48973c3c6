// boresight.wind: synthetic wind (`boresight wind synth`), measured wind files
// and their blocks and classes (`boresight wind blocks`).
#include "python/src/bindings.hpp"

#include "src/common/units.hpp"
#include "wind/wind_blocks.hpp"
#include "wind/wind_reader.hpp"
#include "wind/wind_synth.hpp"

namespace boresight::python {
namespace {

py::dict seriesDict(const wind::WindSeries& s) {
    py::dict d;
    d["t"] = toNumpy(s.t);
    d["u"] = toNumpy(s.u);
    d["v"] = toNumpy(s.v);
    d["w"] = toNumpy(s.w);
    d["rate_hz"] = s.rateHz;
    d["start_time"] = s.startTime;
    d["source_files"] = s.sourceFiles;
    return d;
}

py::dict synth(double speedMs, double durationS, double rateHz, const std::string& spectrum,
               py::object turbulenceIntensity, py::object lengthScaleM, double heightM, double directionDeg,
               std::uint64_t seed) {
    wind::SynthOptions o;
    o.speedMs = speedMs;
    o.durationS = durationS;
    o.rateHz = rateHz;
    o.kind = wind::parseSpectrumKind(spectrum, "spectrum");
    if (!turbulenceIntensity.is_none()) o.turbulenceIntensity = turbulenceIntensity.cast<double>();
    if (!lengthScaleM.is_none()) o.lengthScaleM = lengthScaleM.cast<double>();
    o.heightM = heightM;
    o.directionRad = units::degToRad(directionDeg);
    o.seed = seed;
    wind::SynthResult r;
    {
        py::gil_scoped_release release;
        r = wind::synthesizeWind(o);
    }
    py::dict d = seriesDict(r.series);
    d["description"] = wind::describeSynth(o, r);
    d["mean_speed_ms"] = r.model.meanSpeedMs;
    d["turbulence_intensity"] = r.model.turbulenceIntensity;
    d["sigma_ms"] = py::make_tuple(r.model.sigma[0], r.model.sigma[1], r.model.sigma[2]);
    d["length_m"] = py::make_tuple(r.model.lengthM[0], r.model.lengthM[1], r.model.lengthM[2]);
    d["scale"] = r.scale;
    return d;
}

wind::ReadOptions readOptions(const std::string& format, const std::string& columns) {
    wind::ReadOptions ro;
    ro.format = wind::parseFileFormat(format, "format");
    ro.columns = wind::parseColumnMap(columns, "columns");
    return ro;
}

std::vector<std::string> pathList(const py::handle& files) {
    std::vector<std::string> out;
    if (py::isinstance<py::str>(files) || py::hasattr(files, "__fspath__")) out.push_back(pathArg(files));
    else
        for (auto f : files) out.push_back(pathArg(f));
    return out;
}

py::dict read(const py::handle& files, const std::string& format, const std::string& columns) {
    const std::vector<std::string> paths = pathList(files);
    const wind::ReadOptions ro = readOptions(format, columns);
    wind::WindSeries s;
    {
        py::gil_scoped_release release;
        s = wind::readWindFiles(paths, ro);
    }
    return seriesDict(s);
}

py::object blocks(const py::handle& files, double blockS, double classStepMs, double maxMissing,
                  const std::string& format, const std::string& columns) {
    const std::vector<std::string> paths = pathList(files);
    const wind::ReadOptions ro = readOptions(format, columns);
    wind::BlockOptions bo;
    bo.blockS = blockS;
    bo.classStepMs = classStepMs;
    bo.maxMissingFraction = maxMissing;
    nlohmann::json j;
    {
        py::gil_scoped_release release;
        const wind::WindSeries s = wind::readWindFiles(paths, ro);
        j = wind::catalogToJson(s, wind::calcBlockCatalog(s, bo));
    }
    return toPython(j);
}

}  // namespace

void bindWind(py::module_& m) {
    py::module_ w = m.def_submodule("wind", "Wind: synthetic series, measured files, blocks and classes");
    w.def("synth", &synth, py::arg("speed_ms"), py::arg("duration_s"), py::arg("rate_hz") = 20.0,
          py::arg("spectrum") = "kaimal", py::arg("turbulence_intensity") = py::none(),
          py::arg("length_scale_m") = py::none(), py::arg("height_m") = 10.0, py::arg("direction_deg") = 270.0,
          py::arg("seed") = 1,
          "Synthetic turbulent wind as `boresight wind synth`: dict with t, u, v, w (numpy, m/s; x east, y north, "
          "z up), rate_hz, the resolved spectrum model and the description lines of the CSV header.");
    w.def("read", &read, py::arg("files"), py::arg("format") = "auto", py::arg("columns") = "",
          "Read measured wind files (TOA5 or CSV, joined in the order given), cleaned as `boresight wind blocks` "
          "does: dict with t, u, v, w (numpy, m/s; NaN where missing), rate_hz, start_time.");
    w.def("blocks", &blocks, py::arg("files"), py::arg("block_s") = 1000.0, py::arg("class_step_ms") = 1.0,
          py::arg("max_missing") = 0.05, py::arg("format") = "auto", py::arg("columns") = "",
          "Blocks and wind classes of measured files: the catalog of `boresight wind blocks --json` as a dict "
          "('blocks': list of blocks, 'classes', 'sources', ...).");
}

}  // namespace boresight::python
