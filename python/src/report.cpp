// The report of a run folder (docs/report.md): report.html, one self-contained page for a browser.

#include <sylva/report/report.hpp>

#include "bindings.hpp"

namespace sylva::python {

void bind_report(py::module_& m) {
  py::class_<ReportResult>(m, "ReportResult", "What write_report wrote: report.html in the run folder.")
      .def_readonly("path", &ReportResult::path, "the report's path")
      .def_readonly("bytes", &ReportResult::bytes, "its size in bytes")
      .def_readonly("patches_total", &ReportResult::patches_total, "patches of scene.ply (0 without one)")
      .def_readonly("patches_shown", &ReportResult::patches_shown, "patches the 3D view shows (at most max_patches)")
      .def_readonly("notes", &ReportResult::notes, "what the page says is missing (no scene.ply, no three.js)")
      .def_readonly("seconds", &ReportResult::seconds, "time taken to write it")
      .def("__repr__", [](const ReportResult& r) {
        return "ReportResult(path='" + r.path.string() + "', bytes=" + std::to_string(r.bytes) +
               ", patches_shown=" + std::to_string(r.patches_shown) + ")";
      });
  m.def(
      "_write_report",
      [](const std::filesystem::path& dir, std::size_t max_patches) {
        ReportOptions o;
        o.max_patches = max_patches;
        py::gil_scoped_release release;
        return write_report(dir, o);
      },
      py::arg("run_dir"), py::arg("max_patches"));
}

}  // namespace sylva::python
