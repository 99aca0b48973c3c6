// boresight.InputError (.file, .where, .reason; a ValueError) and
// boresight.RunError (a RuntimeError) from the library's exceptions.
#include "python/src/bindings.hpp"

#include "src/common/error.hpp"

namespace boresight::python {

void bindErrors(py::module_& m) {
    static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
    static py::exception<RunError> runError(m, "RunError", PyExc_RuntimeError);
    inputError.doc() =
        "Bad input (model, case, controller, wind or sweep file, or an argument): .file, .where (element, key "
        "or line) and .reason as the library reports them; str() is the CLI's message.";
    runError.doc() = "Valid input but the computation failed (no equilibrium, integrator failure, ...).";
    // Defaults for errors raised from Python code.
    inputError.attr("file") = "";
    inputError.attr("where") = "";
    inputError.attr("reason") = "";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            py::object err = py::handle(inputError.ptr())(e.what());
            err.attr("file") = e.file();
            err.attr("where") = e.where();
            err.attr("reason") = e.reason();
            PyErr_SetObject(inputError.ptr(), err.ptr());
        } catch (const RunError& e) {
            runError(e.what());
        }
    });
}

}  // namespace boresight::python
