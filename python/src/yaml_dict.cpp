// Python values to YAML text, so that an experiment given as a dict goes through the same parser (and
// the same validation and messages) as a file.

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "bindings.hpp"

namespace sylva::python {
namespace {

bool is_scalar(py::handle v) {
  return v.is_none() || py::isinstance<py::bool_>(v) || py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v) ||
         py::isinstance<py::str>(v);
}

// numpy arrays and scalars, and os.PathLike values, as plain Python values.
py::object plain(py::handle v) {
  // Looked up each time (both modules are imported once and cached): a static py::object would be
  // released after the interpreter has finalized.
  const py::module_ np = py::module_::import("numpy"), os = py::module_::import("os");
  const py::object generic = np.attr("generic"), ndarray = np.attr("ndarray");
  const py::object path_like = os.attr("PathLike"), fspath = os.attr("fspath");
  if (py::isinstance(v, generic) || py::isinstance(v, ndarray)) return v.attr("tolist")();
  if (py::isinstance(v, path_like)) return fspath(v);
  return py::reinterpret_borrow<py::object>(v);
}

std::string float_text(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  return py::repr(py::float_(d)).cast<std::string>();
}

void emit(YAML::Emitter& out, py::handle value, const std::string& where) {
  const py::object v = plain(value);
  if (v.is_none()) {
    out << YAML::Null;
  } else if (py::isinstance<py::bool_>(v)) {
    out << v.cast<bool>();
  } else if (py::isinstance<py::int_>(v)) {
    out << py::str(v).cast<std::string>();
  } else if (py::isinstance<py::float_>(v)) {
    out << float_text(v.cast<double>());
  } else if (py::isinstance<py::str>(v)) {
    out << YAML::DoubleQuoted << v.cast<std::string>();
  } else if (py::isinstance<py::dict>(v) || py::hasattr(v, "keys")) {
    out << YAML::BeginMap;
    for (py::handle key : v.attr("keys")()) {
      if (!py::isinstance<py::str>(key))
        throw py::type_error(where + ": the key " + py::repr(key).cast<std::string>() + " is not a string");
      const std::string k = key.cast<std::string>();
      out << YAML::Key << k << YAML::Value;
      emit(out, v[key], where.empty() ? k : where + "." + k);
    }
    out << YAML::EndMap;
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    bool flat = true;
    for (py::handle item : v) flat = flat && is_scalar(plain(item));
    if (flat) out << YAML::Flow;
    out << YAML::BeginSeq;
    std::size_t i = 0;
    for (py::handle item : v) emit(out, item, where + "[" + std::to_string(i++) + "]");
    out << YAML::EndSeq;
  } else {
    throw py::type_error((where.empty() ? std::string("the value") : where) + ": cannot write a " +
                         py::str(py::type::of(v).attr("__name__")).cast<std::string>() + " in an experiment");
  }
}

}  // namespace

std::string to_yaml(py::handle value) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, value, "");
  if (!out.good()) throw py::value_error("cannot write YAML: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

Vec3 to_vec3(py::handle value, const char* what) {
  const auto v = py::cast<std::vector<double>>(plain(value));
  if (v.size() != 3) throw py::value_error(std::string(what) + " needs three numbers (x, y, z)");
  return {v[0], v[1], v[2]};
}

void bind_yaml(py::module_& m) {
  m.def("to_yaml", &to_yaml, py::arg("value"),
        "The YAML text of a dict in the form of an experiment or scene file (docs/experiment.md).\n\n"
        "parse_experiment and build_scene go through this text, so the line and column of their\n"
        "error messages refer to it: print(sylva.to_yaml(d)) to read them. Floats are written as their\n"
        "shortest round-trip repr, numpy arrays as lists, strings quoted.");
}

}  // namespace sylva::python
