// The compiled part of the Python package `sylva` (python/sylva/__init__.py is the public face).

#include "bindings.hpp"

PYBIND11_MODULE(_sylva, m) {
  using namespace sylva::python;
  m.doc() = "sylva's library bound for Python; import sylva, not this module.";
  bind_errors(m);
  bind_yaml(m);
  bind_scene(m);
  bind_experiment(m);
  bind_goms(m);
  bind_plot(m);
  bind_report(m);
  py::module_ ls = m.def_submodule("lsystem", "L-system grammars and their derivation into scenes (docs/lsystem.md).");
  bind_lsystem(ls);
}
