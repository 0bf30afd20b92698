#pragma once
// The pieces of the Python module `sylva._sylva`, one function per concept (module.cpp calls them), and
// the small conversions they share. The module is thin: it converts arguments, calls the library, and
// returns numpy arrays; every computation is the library's.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <sylva/core/vec.hpp>
#include <vector>

namespace sylva::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_yaml(py::module_& m);
void bind_scene(py::module_& m);
void bind_experiment(py::module_& m);
void bind_goms(py::module_& m);
void bind_lsystem(py::module_& m);
void bind_plot(py::module_& m);
void bind_report(py::module_& m);

// YAML text of a Python value made of dicts (string keys), lists, tuples, strings, numbers, booleans,
// None and numpy arrays or scalars. Floats are written as Python's shortest round-trip repr, so the
// library reads back exactly the same doubles. Throws TypeError naming the key path of a value it cannot
// write.
std::string to_yaml(py::handle value);

// A new C-contiguous array of the given shape, to be filled.
template <typename T>
py::array_t<T> new_array(std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape);
}

// A 1-D array copied from any range of values convertible to T.
template <typename T, typename Range>
py::array_t<T> to_array(const Range& values) {
  py::array_t<T> a(py::ssize_t(std::size(values)));
  T* out = a.mutable_data();
  std::size_t i = 0;
  for (const auto& v : values) out[i++] = T(v);
  return a;
}

// An (n, 3) array of points or vectors.
template <typename T, typename Range>
py::array_t<T> to_xyz_array(const Range& values) {
  py::array_t<T> a({py::ssize_t(std::size(values)), py::ssize_t(3)});
  T* out = a.mutable_data();
  std::size_t i = 0;
  for (const auto& v : values) {
    out[3 * i] = T(v.x);
    out[3 * i + 1] = T(v.y);
    out[3 * i + 2] = T(v.z);
    ++i;
  }
  return a;
}

// A point or vector from any Python sequence of three numbers.
Vec3 to_vec3(py::handle value, const char* what);

}  // namespace sylva::python
