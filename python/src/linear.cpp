// boresight.margins, .bode and .linearize: the loop analyses of `boresight
// margins`, `bode` and `linearize` on the same library functions.
#include <complex>

#include "python/src/bindings.hpp"

#include "controllers/control_config.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/linear/loop_report.hpp"

namespace boresight::python {
namespace {

/// The controller file: `control` or control.yaml next to the model file (as the CLI).
control::ControlConfig controlArg(const Model& m, const py::handle& control) {
    const std::string path = control.is_none() ? control::defaultControlPath(m.spec().file) : pathArg(control);
    return control::loadControlConfig(path);
}

void checkAxis(const std::string& axis) {
    if (axis != "az" && axis != "el") throw InputError("", "axis", "must be 'az' or 'el', got '" + axis + "'");
}

py::array_t<std::complex<double>> complexArray(const std::vector<std::complex<double>>& v) {
    py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

py::list margins(const py::handle& model, const py::handle& control, const std::vector<double>& elevationsDeg,
                 double azimuthDeg, const std::vector<std::string>& overrides) {
    std::shared_ptr<Model> m = modelArg(model, overrides);
    const control::ControlConfig ctl = controlArg(*m, control);
    nlohmann::json all = nlohmann::json::array();
    {
        py::gil_scoped_release release;
        linear::LoopAnalysisOptions lo;
        lo.points = 10;  // as `boresight margins`: the curves are not returned
        const linear::MarginsTable t = linear::calcMarginsTable(m->system(true), ctl, elevationsDeg, azimuthDeg, lo);
        for (const char* axis : {"az", "el"})
            for (std::size_t i = 0; i < elevationsDeg.size(); ++i)
                all.push_back(linear::marginsJson(t.at(axis, i), elevationsDeg[i]));
    }
    return toPython(all);
}

py::dict bode(const py::handle& model, const std::string& axis, double elevationDeg, const py::handle& control,
              double azimuthDeg, const std::vector<std::string>& overrides) {
    checkAxis(axis);
    std::shared_ptr<Model> m = modelArg(model, overrides);
    const control::ControlConfig ctl = controlArg(*m, control);
    linear::LoopAnalysis an;
    {
        py::gil_scoped_release release;
        an = linear::analyzeAxisLoop(m->system(true), ctl,
                                     {units::degToRad(azimuthDeg), units::degToRad(elevationDeg)}, axis);
    }
    py::dict d;
    d["axis"] = axis;
    d["elevation_deg"] = elevationDeg;
    d["frequency_hz"] = toNumpy(an.frequencyHz);
    d["open_loop"] = complexArray(an.openLoop);
    d["closed_loop"] = complexArray(an.closedLoop);
    d["margins"] = toPython(linear::marginsJson(an, elevationDeg));
    return d;
}

py::array_t<double> matrix(const Eigen::MatrixXd& x) {
    py::array_t<double> a({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(x.cols())});
    auto w = a.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < x.rows(); ++i)
        for (Eigen::Index k = 0; k < x.cols(); ++k) w(i, k) = x(i, k);
    return a;
}

py::object linearize(const py::handle& model, const std::string& axis, double elevationDeg, const std::string& loop,
                     const py::handle& control, double azimuthDeg, const std::vector<std::string>& overrides) {
    checkAxis(axis);
    if (loop != "open" && loop != "closed")
        throw InputError("", "loop", "must be 'open' or 'closed', got '" + loop + "'");
    std::shared_ptr<Model> m = modelArg(model, overrides);
    const control::ControlConfig ctl = controlArg(*m, control);
    linear::AxisLoopModel lm;
    {
        py::gil_scoped_release release;
        lm = linear::calcAxisLoopModel(m->system(true), ctl,
                                       {units::degToRad(azimuthDeg), units::degToRad(elevationDeg)}, axis,
                                       loop == "open");
    }
    py::object cls = py::module_::import("boresight._types").attr("LinearModel");
    return cls(matrix(lm.system.A), matrix(lm.system.B), matrix(lm.system.C), matrix(lm.system.D), lm.system.dt,
               lm.input, lm.output);
}

}  // namespace

void bindLinear(py::module_& m) {
    m.def("margins", &margins, py::arg("model"), py::arg("control") = py::none(),
          py::arg("elevations") = std::vector<double>{20, 60, 90}, py::arg("azimuth_deg") = 0.0,
          py::arg("overrides") = std::vector<std::string>{},
          "Phase margin, gain margin, bandwidth and crossover of both axes at each elevation (deg), as "
          "`boresight margins --json`: a list of dicts, az first.");
    m.def("bode", &bode, py::arg("model"), py::arg("axis"), py::arg("elevation_deg"), py::arg("control") = py::none(),
          py::arg("azimuth_deg") = 0.0, py::arg("overrides") = std::vector<std::string>{},
          "Frequency response of one axis's position loop (as `boresight bode`): frequency_hz, complex open_loop "
          "L and closed_loop T (numpy), margins.");
    m.def("linearize", &linearize, py::arg("model"), py::arg("axis"), py::arg("elevation_deg"),
          py::arg("loop") = "open", py::arg("control") = py::none(), py::arg("azimuth_deg") = 0.0,
          py::arg("overrides") = std::vector<std::string>{},
          "One axis's SISO discrete state-space model (as `boresight linearize`): LinearModel with A, B, C, D, "
          "dt, input, output; unpacks as (A, B, C, D, dt) for control.ss(A, B, C, D, dt).");
}

}  // namespace boresight::python
