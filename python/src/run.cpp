// boresight.run and boresight.load_run: one case run as `boresight run` runs
// it (sim::runCase), its result in memory (summary as summary.json, signals as
// numpy arrays in SI units), the run directory written by the one writer
// (sim::writeRunDirectory) and read back by the one reader
// (sim::readRunDirectory).
//
// Runs release the GIL. Between progress chunks (at most 1 s simulated, see
// sim::Run::advanceTo) the GIL is taken back to call the progress callback
// and PyErr_CheckSignals(): Ctrl-C (KeyboardInterrupt) or an exception of the
// callback stops the run by throwing StopRun out of the progress callback
// (the runner ends the run with it, or lets it through); the Python exception
// is then raised and nothing is written.
#include <filesystem>
#include <memory>
#include <optional>

#include "python/src/bindings.hpp"

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_directory.hpp"
#include "src/sim/run_output.hpp"

namespace fs = std::filesystem;

namespace boresight::python {
namespace {

/// Label of a case given as a dict (stands in for its file name in messages).
constexpr const char* kDictCaseLabel = "case dict";

sim::CaseSpec caseArg(const py::handle& c, const py::handle& baseDir) {
    if (!py::isinstance<py::dict>(c)) return sim::loadCase(pathArg(c));
    const nlohmann::json j = toJson(c, "");
    const std::string text = j.dump(2) + "\n";  // JSON is YAML: the case text as read
    const std::string base = baseDir.is_none() ? fs::current_path().string() : pathArg(baseDir);
    sim::CaseSpec spec = sim::parseCase(YamlNode::loadString(text, kDictCaseLabel), base);
    spec.yamlText = text;
    if (!j.contains("name")) spec.name = "case";
    return spec;
}

/// Thrown from the progress callback to end a run that Python wants stopped.
struct StopRun : std::exception {
    const char* what() const noexcept override { return "stopped from Python (KeyboardInterrupt or callback error)"; }
};

py::dict signalsDict(const sim::Recording& rec) {
    py::dict d;
    for (std::size_t i = 0; i < rec.names.size(); ++i) d[py::str(rec.names[i])] = toNumpy(rec.channels[i]);
    return d;
}

py::array_t<double> framesQ(const std::vector<double>& q, std::size_t frames, int nq) {
    py::array_t<double> a({static_cast<py::ssize_t>(frames), static_cast<py::ssize_t>(nq)});
    std::copy(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(frames * nq), a.mutable_data());
    return a;
}

/// The result of boresight.run().
struct RunResultHandle {
    std::shared_ptr<const sim::CaseRun> run;

    const sim::RunResult& result() const { return run->result; }
    const sim::CaseSpec& spec() const { return run->prepared.spec; }

    std::string save(const py::handle& dir) const {
        const std::string d = pathArg(dir);
        sim::checkRunDirectory(d, "save");
        py::gil_scoped_release release;
        return sim::writeRunDirectory(d, spec(), result(), run->provenance);
    }
};

RunResultHandle runArg(const py::handle& c, py::object duration, py::object solver, py::object out,
                       py::object baseDir, py::object progress) {
    const sim::CaseSpec spec = caseArg(c, baseDir);
    sim::PrepareOptions po;
    if (!duration.is_none()) po.durationS = duration.cast<double>();
    if (!solver.is_none()) {  // as --solver of `boresight run`
        const std::string name = solver.cast<std::string>();
        sim::Solver sv;
        if (!sim::parseSolverName(name, sv))
            throw InputError("", "solver", "must be nonlinear or modal, got '" + name + "'");
        po.solver = sv;
    }
    std::optional<std::string> outDir;
    if (!out.is_none()) {
        outDir = pathArg(out);
        sim::checkRunDirectory(*outDir, "out");  // before the run, so that no run is wasted
    }
    std::optional<py::error_already_set> stopped;  // touched with the GIL held only
    auto run = std::make_shared<sim::CaseRun>();
    {
        py::gil_scoped_release release;
        try {
            *run = sim::runCase(spec, [&](double t, double total, double wallS) {
                py::gil_scoped_acquire acquire;
                try {
                    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
                    if (!progress.is_none()) progress(t, total, wallS);
                } catch (py::error_already_set& e) {
                    stopped = std::move(e);
                    throw StopRun();
                }
            }, po);
        } catch (const StopRun&) {
            // A runner that lets the callback's exception through (rather than
            // ending the run with it): the same outcome, `stopped` is raised below.
        }
    }
    if (stopped) throw *stopped;
    RunResultHandle h{run};
    if (outDir) h.save(py::str(*outDir));
    return h;
}

/// A run directory as read (boresight.load_run()).
struct RunDirectoryHandle {
    std::shared_ptr<const sim::RunDirectory> dir;
};

RunDirectoryHandle loadRun(const py::handle& dir) {
    const std::string d = pathArg(dir);
    py::gil_scoped_release release;
    return RunDirectoryHandle{std::make_shared<const sim::RunDirectory>(sim::readRunDirectory(d))};
}

py::dict provenanceDict(const sim::Provenance& p) {
    py::dict d;
    d["boresight_version"] = p.version;
    d["git_commit"] = p.gitCommit;
    d["started_utc"] = p.startedUtc;
    d["host"] = p.host;
    d["model_file"] = p.modelFile;
    d["model_sha256"] = p.modelSha256;
    d["control_file"] = p.controlFile;
    d["control_sha256"] = p.controlSha256;
    return d;
}

}  // namespace

void bindRun(py::module_& m) {
    py::class_<RunResultHandle>(m, "RunResult", "A finished run (boresight.run()): summary, signals, save().")
        .def_property_readonly(
            "summary", [](const RunResultHandle& h) { return toPython(sim::summaryJson(h.spec(), h.result())); },
            "summary.json as a dict (pointing statistics in arcsec, timings, status)")
        .def_property_readonly("name", [](const RunResultHandle& h) { return h.spec().name; })
        .def_property_readonly("status", [](const RunResultHandle& h) { return sim::runStatusName(h.result().status); },
                               "'ok' or 'diverged' (a diverged run keeps its partial recording)")
        .def_property_readonly("ok", [](const RunResultHandle& h) { return h.result().ok(); })
        .def_property_readonly("error", [](const RunResultHandle& h) { return h.result().error; })
        .def_property_readonly("warnings", [](const RunResultHandle& h) { return h.result().warnings; })
        .def_property_readonly("t", [](const RunResultHandle& h) { return toNumpy(h.result().recording.channel("t")); },
                               "Sample times, s")
        .def_property_readonly("signals", [](const RunResultHandle& h) { return signalsDict(h.result().recording); },
                               "Recorded signals by name (numpy, SI: rad, rad/s, N m, s), as timeseries.h5")
        .def_property_readonly(
            "units",
            [](const RunResultHandle& h) {
                const auto& rec = h.result().recording;
                py::dict d;
                for (std::size_t i = 0; i < rec.names.size(); ++i) d[py::str(rec.names[i])] = rec.units[i];
                return d;
            },
            "Unit of each signal")
        .def_property_readonly("frame_t",
                               [](const RunResultHandle& h) { return toNumpy(h.result().recording.frameTime); },
                               "Times of the recorded frames, s")
        .def_property_readonly(
            "frame_q",
            [](const RunResultHandle& h) {
                const auto& rec = h.result().recording;
                return framesQ(rec.frameQ, rec.frames(), rec.frameNq);
            },
            "Generalized coordinates at each frame (frames x nq, Simbody order; rad, m)")
        .def_property_readonly("case_text", [](const RunResultHandle& h) { return h.spec().yamlText; },
                               "The case as read (YAML; a dict case as JSON)")
        .def_property_readonly("provenance", [](const RunResultHandle& h) { return provenanceDict(h.run->provenance); })
        .def("save", &RunResultHandle::save, py::arg("dir"),
             "Write the run directory (summary.json, timeseries.h5, case.resolved.yaml) as `boresight run --out` "
             "does: built beside the target and renamed into place when complete. Returns the directory.")
        .def("__repr__", [](const RunResultHandle& h) {
            return "<boresight.RunResult '" + h.spec().name + "' " + sim::runStatusName(h.result().status) + ", " +
                   std::to_string(h.result().simulatedS) + " s>";
        });

    m.def("run", &runArg, py::arg("case"), py::arg("duration") = py::none(), py::arg("solver") = py::none(),
          py::arg("out") = py::none(),
          py::arg("base_dir") = py::none(), py::arg("progress") = py::none(),
          "Run a case (a case file path, or a dict with the case-file keys; relative paths in a dict resolve "
          "against base_dir, default the current folder). duration: replaces duration_s (as --duration). solver: "
          "'nonlinear' or 'modal', replaces the case's solver (as --solver). out: "
          "also write the run directory there (checked before the run). progress(t, total, wall_s) is called "
          "between chunks. Ctrl-C raises KeyboardInterrupt and writes nothing.");

    py::class_<RunDirectoryHandle>(m, "RunDirectory", "A run directory as read (boresight.load_run()).")
        .def_property_readonly("dir", [](const RunDirectoryHandle& h) { return h.dir->dir; })
        .def_property_readonly("summary", [](const RunDirectoryHandle& h) { return toPython(h.dir->summary.json); },
                               "summary.json as a dict")
        .def_property_readonly("name", [](const RunDirectoryHandle& h) { return h.dir->summary.caseName; })
        .def_property_readonly("status", [](const RunDirectoryHandle& h) { return h.dir->summary.status; })
        .def_property_readonly("ok", [](const RunDirectoryHandle& h) { return h.dir->summary.status == "ok"; })
        .def_property_readonly("error", [](const RunDirectoryHandle& h) { return h.dir->summary.error; })
        .def_property_readonly("warnings", [](const RunDirectoryHandle& h) { return h.dir->summary.warnings; })
        .def_property_readonly("t", [](const RunDirectoryHandle& h) { return toNumpy(h.dir->readChannel("t")); })
        .def_property_readonly(
            "signals",
            [](const RunDirectoryHandle& h) {
                py::dict d;
                for (const auto& c : h.dir->channels) d[py::str(c.name)] = toNumpy(h.dir->readChannel(c.name));
                return d;
            },
            "Recorded signals by name (numpy, SI), read from timeseries.h5")
        .def_property_readonly(
            "units",
            [](const RunDirectoryHandle& h) {
                py::dict d;
                for (const auto& c : h.dir->channels) d[py::str(c.name)] = c.unit;
                return d;
            })
        .def_property_readonly("frame_t", [](const RunDirectoryHandle& h) { return toNumpy(h.dir->readFrames().time); })
        .def_property_readonly("frame_q",
                               [](const RunDirectoryHandle& h) {
                                   const sim::RecordedFrames f = h.dir->readFrames();
                                   return framesQ(f.q, f.count(), f.nq);
                               })
        .def_property_readonly("case_text", [](const RunDirectoryHandle& h) { return h.dir->resolved.caseText; })
        .def_property_readonly("provenance",
                               [](const RunDirectoryHandle& h) { return provenanceDict(h.dir->resolved.provenance); })
        .def("__repr__", [](const RunDirectoryHandle& h) {
            return "<boresight.RunDirectory '" + h.dir->summary.caseName + "' " + h.dir->summary.status + " in " +
                   h.dir->dir + ">";
        });

    m.def("load_run", &loadRun, py::arg("dir"),
          "Read a run directory (written by boresight run, a campaign or RunResult.save()). InputError naming the "
          "file and the reason if it is not a complete run directory.");
}

}  // namespace boresight::python
