// JSON <-> Python conversions and small argument helpers of the bindings.
#include <cmath>

#include "python/src/bindings.hpp"

namespace boresight::python {

py::object toPython(const nlohmann::json& j) {
    switch (j.type()) {
        case nlohmann::json::value_t::null: return py::none();
        case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
        case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
        case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
        case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
        case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
        case nlohmann::json::value_t::array: {
            py::list l;
            for (const auto& e : j) l.append(toPython(e));
            return std::move(l);
        }
        case nlohmann::json::value_t::object: {
            py::dict d;
            for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = toPython(it.value());
            return std::move(d);
        }
        default: return py::none();  // binary, discarded: never produced by the library
    }
}

nlohmann::json toJson(const py::handle& o, const std::string& where) {
    if (o.is_none()) return nullptr;
    if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
    if (py::isinstance<py::int_>(o)) return o.cast<long long>();
    if (py::isinstance<py::float_>(o)) return o.cast<double>();
    if (py::isinstance<py::str>(o)) return o.cast<std::string>();
    if (py::isinstance<py::dict>(o)) {
        nlohmann::json j = nlohmann::json::object();
        for (auto item : o.cast<py::dict>()) {
            const std::string key = py::str(item.first).cast<std::string>();
            j[key] = toJson(item.second, where.empty() ? key : where + "." + key);
        }
        return j;
    }
    if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
        nlohmann::json j = nlohmann::json::array();
        std::size_t i = 0;
        for (auto e : o) j.push_back(toJson(e, where + "[" + std::to_string(i++) + "]"));
        return j;
    }
    // numpy scalars and other number-like objects: their Python value.
    if (py::hasattr(o, "item") && !py::isinstance<py::array>(o)) return toJson(o.attr("item")(), where);
    if (py::hasattr(o, "__fspath__")) return pathArg(o);
    throw py::type_error("'" + where + "': cannot convert a " +
                         py::str(o.get_type().attr("__name__")).cast<std::string>() +
                         " to a case value (use dict, list, str, int, float, bool or None)");
}

py::array_t<double> toNumpy(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

std::string pathArg(const py::handle& o) {
    return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

}  // namespace boresight::python
