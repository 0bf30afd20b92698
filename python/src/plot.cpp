// The library's line plots (cairo, PNG and SVG), so that a BRF plot needs numpy alone.

#include <sylva/experiment/output/plot.hpp>

#include "bindings.hpp"

namespace sylva::python {

void bind_plot(py::module_& m) {
  m.def(
      "write_plot",
      [](const std::filesystem::path& png, py::list series, const std::string& title, const std::string& x_label,
         const std::string& y_label, std::optional<double> marker_x, const std::string& marker_label,
         const std::filesystem::path& svg, int width, int height) {
        PlotSpec p;
        p.title = title;
        p.x_label = x_label;
        p.y_label = y_label;
        p.marker_x = marker_x;
        p.marker_label = marker_label;
        p.width = width;
        p.height = height;
        for (py::handle h : series) {
          const py::dict d = py::reinterpret_borrow<py::dict>(h);
          PlotSeries s;
          s.label = d.contains("label") ? d["label"].cast<std::string>() : std::string();
          s.x = py::cast<std::vector<double>>(
              py::module_::import("numpy").attr("asarray")(d["x"], "float64").attr("tolist")());
          s.y = py::cast<std::vector<double>>(
              py::module_::import("numpy").attr("asarray")(d["y"], "float64").attr("tolist")());
          if (d.contains("error") && !d["error"].is_none())
            s.error = py::cast<std::vector<double>>(
                py::module_::import("numpy").attr("asarray")(d["error"], "float64").attr("tolist")());
          if (s.x.size() != s.y.size()) throw py::value_error("series '" + s.label + "': x and y differ in length");
          if (!s.error.empty() && s.error.size() != s.y.size())
            throw py::value_error("series '" + s.label + "': error and y differ in length");
          p.series.push_back(std::move(s));
        }
        py::gil_scoped_release release;
        write_plot(p, png, svg);
      },
      py::arg("png"), py::arg("series"), py::kw_only(), py::arg("title") = "", py::arg("x_label") = "",
      py::arg("y_label") = "", py::arg("marker_x") = py::none(), py::arg("marker_label") = "",
      py::arg("svg") = std::filesystem::path(), py::arg("width") = 900, py::arg("height") = 600,
      "A line plot as `sylva run` draws brf.png: `series` is a list of dicts with 'label', 'x', 'y' and\n"
      "optionally 'error' (+- error bars); marker_x draws a dashed vertical line (the sun's zenith).\n"
      "Written to `png` and, when given, `svg` (width and height in pixels or points).");
}

}  // namespace sylva::python
