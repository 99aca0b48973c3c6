// boresight.campaign and boresight.results: a sweep run as `boresight campaign`
// runs it (campaign::runCampaign, worker processes of the boresight
// executable), and the rows of its results database.
#include "python/src/bindings.hpp"

#include "src/campaign/database.hpp"
#include "src/campaign/executor.hpp"
#include "src/campaign/folder.hpp"
#include "src/campaign/sweep.hpp"
#include "src/common/error.hpp"

namespace fs = std::filesystem;

namespace boresight::python {
namespace {

py::object optionalNumber(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); }
py::object optionalText(const std::string& s) { return s.empty() ? py::none() : py::object(py::str(s)); }

py::object jsonText(const std::string& text) {
    if (text.empty()) return py::none();
    return toPython(nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false));
}

py::list results(const py::handle& out) {
    const std::string dir = pathArg(out);
    const fs::path db = campaign::databasePath(dir);
    if (!fs::exists(db)) throw InputError(dir, "", "no campaign database (" + db.string() + ")");
    std::vector<campaign::CaseRow> rows;
    {
        py::gil_scoped_release release;
        campaign::Database d(db.string(), /*readOnly=*/true);
        rows = d.loadCases();
    }
    py::list l;
    const auto& figures = campaign::figureColumns();
    for (const campaign::CaseRow& r : rows) {
        py::dict d;  // the columns of the `cases` table (docs/campaigns.md), JSON columns parsed
        d["id"] = r.id;
        d["name"] = r.name;
        d["sweep"] = r.group;
        d["seq"] = r.seq;
        d["parameters"] = jsonText(r.parameters);
        d["status"] = campaign::caseStatusName(r.status);
        d["attempts"] = r.attempts;
        d["run_status"] = optionalText(r.runStatus);
        d["error"] = optionalText(r.error);
        d["case_type"] = optionalText(r.caseType);
        d["elevation_deg"] = optionalNumber(r.elevationDeg);
        d["azimuth_deg"] = optionalNumber(r.azimuthDeg);
        d["wind_speed_ms"] = optionalNumber(r.windSpeedMs);
        d["wind_aoa_deg"] = optionalNumber(r.windAoaDeg);
        d["scan_pattern"] = optionalText(r.scanPattern);
        d["scan_feedforward"] = r.scanFeedforward ? py::object(py::bool_(*r.scanFeedforward)) : py::none();
        d["duration_s"] = optionalNumber(r.durationS);
        for (std::size_t i = 0; i < figures.size(); ++i)
            d[py::str(figures[i])] = i < r.figures.size() ? optionalNumber(r.figures[i]) : py::none();
        d["wall_s"] = optionalNumber(r.wallS);
        d["elapsed_s"] = optionalNumber(r.elapsedS);
        d["sim_s"] = optionalNumber(r.simS);
        d["real_time_factor"] = optionalNumber(r.realTimeFactor);
        d["worker"] = optionalText(r.worker);
        d["host"] = optionalText(r.host);
        d["started_utc"] = optionalText(r.startedUtc);
        d["finished_utc"] = optionalText(r.finishedUtc);
        d["run_dir"] = optionalText(r.runDir);
        d["summary"] = jsonText(r.summary);
        d["case"] = jsonText(r.caseJson);
        l.append(d);
    }
    return l;
}

int runSweep(const py::handle& sweep, const py::handle& out, int workers, int maxAttempts, double caseTimeoutS,
             bool prune, bool quiet, const std::string& executable) {
    if (workers < 0) throw InputError("", "workers", "must be 0 (one per CPU) or a positive number");
    campaign::RunOptions o;
    o.outDir = pathArg(out);
    o.workers = workers;
    o.maxAttempts = maxAttempts;
    o.caseTimeoutS = caseTimeoutS;
    o.prune = prune;
    o.quiet = quiet;
    o.workerExecutable = executable;  // this process is Python: the workers are the boresight executable
    const std::string path = pathArg(sweep);
    int rc = 0;
    {
        py::gil_scoped_release release;
        const campaign::Sweep sw = campaign::loadSweep(path);
        rc = campaign::runCampaign(sw, o);  // SIGINT/SIGTERM: cases in flight back to pending, 130
    }
    if (rc == 130) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    return rc;
}

}  // namespace

void bindCampaign(py::module_& m) {
    m.def("_campaign", &runSweep, py::arg("sweep"), py::arg("out"), py::arg("workers"), py::arg("max_attempts"),
          py::arg("case_timeout_s"), py::arg("prune"), py::arg("quiet"), py::arg("executable"));
    m.def("_results", &results, py::arg("out"));
}

}  // namespace boresight::python
