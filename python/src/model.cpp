// boresight.load_model and the Model class: a parsed model file with its
// overrides, built Simbody systems (with and without gravity, on demand),
// modes as `boresight modes` computes them.
#include <map>
#include <memory>

#include "python/src/bindings.hpp"

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/modal_plant.hpp"
#include "src/linear/modes.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"

namespace boresight::python {

std::shared_ptr<Model> loadModelArg(const py::handle& path, const std::vector<std::string>& overrides,
                                    const std::string& missingMeshes, bool allowNonphysicalInertia) {
    model::ParseOptions o;
    if (missingMeshes == "warn") o.missingMeshes = model::MissingMeshPolicy::Warn;
    else if (missingMeshes == "skip") o.missingMeshes = model::MissingMeshPolicy::Skip;
    else if (missingMeshes != "error")
        throw InputError("", "missing_meshes", "must be 'error', 'warn' or 'skip', got '" + missingMeshes + "'");
    if (allowNonphysicalInertia) o.inertia = model::InertiaCheck::Warn;
    const std::string file = pathArg(path);
    model::ModelSpec spec;
    {
        py::gil_scoped_release release;
        spec = model::loadModel(file, overrides, "overrides", o);
    }
    return std::make_shared<Model>(std::move(spec));
}

std::shared_ptr<Model> modelArg(const py::handle& model, const std::vector<std::string>& overrides) {
    if (py::isinstance<Model>(model)) {
        if (!overrides.empty())
            throw InputError("", "overrides", "give overrides to load_model(), not with a loaded Model");
        return model.cast<std::shared_ptr<Model>>();
    }
    return loadModelArg(model, overrides, "error", false);
}

const model::BuiltSystem& Model::system(bool gravity) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& s = systems_[gravity];
    if (!s) {
        model::BuildOptions bo;
        bo.gravity = gravity;
        s = model::buildSystem(spec_, bo);
    }
    return *s;
}

namespace {

py::list calcModes(Model& m, double elevationDeg, double azimuthDeg, bool gravity, const std::string& drives,
                   py::object count) {
    if (drives != "locked" && drives != "free")
        throw InputError("", "drives", "must be 'locked' or 'free', got '" + drives + "'");
    linear::ModalOptions opt;
    opt.pose.azimuth = units::degToRad(azimuthDeg);
    opt.pose.elevation = units::degToRad(elevationDeg);
    opt.drives = drives == "free" ? linear::DriveCondition::Free : linear::DriveCondition::Locked;
    opt.gravity = gravity;
    linear::ModalResult r;
    Eigen::MatrixXd losRows;  // 2 x nu: d(los.xel, los.el)/dp, if the model has optics
    {
        py::gil_scoped_release release;
        const model::BuiltSystem& sys = m.system(gravity);
        r = linear::computeModes(sys, opt);
        if (m.spec().isTelescope()) {
            linear::PlantRequest req;
            req.pose = opt.pose;
            const linear::SecondOrderPlant plant =
                linear::makeSecondOrderPlant(sys, r.equilibrium, r.mechanics, req);
            losRows.resize(2, plant.dofs());
            losRows.row(0) = plant.Cq.row(plant.output("los.xel"));
            losRows.row(1) = plant.Cq.row(plant.output("los.el"));
        }
    }
    const std::size_t n =
        count.is_none() ? r.modes.size() : std::min<std::size_t>(r.modes.size(), std::max(0, count.cast<int>()));
    py::list out;
    py::object modeClass = py::module_::import("boresight._types").attr("Mode");
    for (std::size_t i = 0; i < n; ++i) {
        const linear::Mode& md = r.modes[i];
        std::vector<double> shape(md.shape.data(), md.shape.data() + md.shape.size());
        py::object gain = py::none();
        if (losRows.size() > 0) {
            const Eigen::Vector2d g = losRows * md.shape;
            gain = py::make_tuple(g(0), g(1));
        }
        out.append(modeClass(py::arg("index") = i + 1, py::arg("frequency_hz") = md.frequencyHz,
                             py::arg("damping_ratio") = md.dampingRatio, py::arg("dominant_part") = md.dominantPart,
                             py::arg("label") = md.label, py::arg("energy_share") = md.energyShare,
                             py::arg("shape") = toNumpy(shape), py::arg("pointing_gain") = gain));
    }
    return out;
}

}  // namespace

void bindModel(py::module_& m) {
    py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                              "A model file as loaded (with its overrides); see load_model().")
        .def_property_readonly("file", [](const Model& md) { return md.spec().file; }, "Path as given")
        .def_property_readonly("name", [](const Model& md) { return md.spec().name; }, "<robot name>")
        .def_property_readonly(
            "links",
            [](const Model& md) {
                std::vector<std::string> names;
                for (const auto& l : md.spec().links) names.push_back(l.name);
                return names;
            },
            "Link names of the model file, in file order")
        .def_property_readonly(
            "bodies",
            [](Model& md) {
                std::vector<std::string> names;
                for (const auto& b : md.system(true).bodies) names.push_back(b.name);
                return names;
            },
            "Bodies of the built system except ground: links, beam nodes ('beam/nodeK'), motor rotors "
            "('joint/motor'), superelement modes")
        .def_property_readonly(
            "dof", [](Model& md) { return md.system(true).defaultState().getNU(); },
            "Degrees of freedom (mobilities) of the built system")
        .def_property_readonly(
            "mass_kg", [](Model& md) { return md.system(true).totalMass(); }, "Total mass, kg")
        .def_property_readonly("is_telescope", [](const Model& md) { return md.spec().isTelescope(); },
                               "Whether the model has optics (a line of sight)")
        .def("modes", &calcModes, py::arg("elevation_deg") = 90.0, py::arg("azimuth_deg") = 0.0,
             py::arg("gravity") = true, py::arg("drives") = "locked", py::arg("count") = py::none(),
             "Modes about the static equilibrium at the pose (as `boresight modes`), ascending frequency. "
             "drives: 'locked' (locked-rotor modes) or 'free'. count: the lowest `count` modes (None: all).")
        .def("__repr__", [](Model& md) {
            return "<boresight.Model '" + md.spec().name + "' from " + md.spec().file + ">";
        });

    m.def("load_model", &loadModelArg, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
          py::arg("missing_meshes") = "error", py::arg("allow_nonphysical_inertia") = false,
          "Read a model file (URDF with bs: extensions) with what-if overrides "
          "('ELEMENT[NAME]/CHILD@ATTR=VALUE', as --set). InputError naming the file, element and reason.");
}

}  // namespace boresight::python
