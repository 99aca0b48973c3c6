#pragma once
// Shared pieces of the Python bindings (module boresight._core): conversions
// between nlohmann::json and Python objects, numpy arrays from vectors, and the
// registration functions of each part of the module.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "src/model/spec.hpp"

namespace boresight::python {

namespace py = pybind11;

/// JSON -> Python: objects -> dict (key order kept), arrays -> list, numbers
/// -> int/float (doubles exactly), null -> None.
py::object toPython(const nlohmann::json& j);
/// Python -> JSON for dicts, lists, tuples, str, bool, int, float (numpy
/// scalars through their Python value), None and os.PathLike (as str).
/// TypeError for anything else, naming `where`.
nlohmann::json toJson(const py::handle& o, const std::string& where);

/// A 1-D float64 numpy array holding a copy of v.
py::array_t<double> toNumpy(const std::vector<double>& v);

/// A path argument: str or os.PathLike.
std::string pathArg(const py::handle& o);

/// A loaded model (boresight.Model): the spec, immutable, and its systems,
/// built once per gravity setting on first use (thread-safe).
class Model {
public:
    explicit Model(model::ModelSpec spec) : spec_(std::move(spec)) {}
    const model::ModelSpec& spec() const { return spec_; }
    const model::BuiltSystem& system(bool gravity);

private:
    model::ModelSpec spec_;
    std::mutex mutex_;
    std::map<bool, std::unique_ptr<model::BuiltSystem>> systems_;
};

/// load_model(path, overrides, missing_meshes, allow_nonphysical_inertia).
std::shared_ptr<Model> loadModelArg(const py::handle& path, const std::vector<std::string>& overrides,
                                    const std::string& missingMeshes, bool allowNonphysicalInertia);
/// A model argument: a boresight.Model, or a path loaded with `overrides`.
std::shared_ptr<Model> modelArg(const py::handle& model, const std::vector<std::string>& overrides);

void bindErrors(py::module_& m);
void bindModel(py::module_& m);
void bindLinear(py::module_& m);
void bindRun(py::module_& m);
void bindWind(py::module_& m);
void bindCampaign(py::module_& m);

}  // namespace boresight::python
