// The compiled part of the Python package `boresight` (python/boresight/):
// thin bindings over the library, the same functions the CLI commands call.
// Python API and examples: docs/python.md.
#include "python/src/bindings.hpp"

#include "boresight/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
    m.doc() = "boresight: dynamic pointing simulator (compiled core; use the package boresight)";
    m.attr("__version__") = boresight::kVersion;
    m.attr("git_commit") = boresight::kGitCommit;
    boresight::python::bindErrors(m);
    boresight::python::bindModel(m);
    boresight::python::bindLinear(m);
    boresight::python::bindRun(m);
    boresight::python::bindWind(m);
    boresight::python::bindCampaign(m);
}
