// GOMS, the geometric-optical mutual shadowing model (Li & Strahler 1992; docs/goms.md), over numpy
// arrays of sun and view angles, and GOMS files as `sylva goms` runs them.

#include <sylva/core/angles.hpp>
#include <sylva/models/goms.hpp>
#include <sylva/models/goms_file.hpp>

#include "bindings.hpp"

namespace sylva::python {
namespace {

using Angles = py::array_t<double, py::array::c_style | py::array::forcecast>;

Vec3 toward(double zenith_deg, double azimuth_deg) {
  return direction_from_angles(radians(zenith_deg), radians(azimuth_deg));
}

py::dict proportions_dict(const std::vector<GomsProportions>& k, const py::object& shape) {
  std::vector<double> kc, kt, kg, kz;
  for (const GomsProportions& p : k) {
    kc.push_back(p.kc);
    kt.push_back(p.kt);
    kg.push_back(p.kg);
    kz.push_back(p.kz);
  }
  py::dict d;
  d["kc"] = to_array<double>(kc).attr("reshape")(shape);
  d["kt"] = to_array<double>(kt).attr("reshape")(shape);
  d["kg"] = to_array<double>(kg).attr("reshape")(shape);
  d["kz"] = to_array<double>(kz).attr("reshape")(shape);
  return d;
}

}  // namespace

void bind_goms(py::module_& m) {
  py::class_<GomsParameters>(m, "GomsParameters",
                             "The stand in LS92's dimensionless parameters; the defaults are the paper's Table 3.")
      .def(py::init([](double lambda_r2, double b_over_r, double h_over_b, double dh_over_b, bool mutual_shadowing) {
             return GomsParameters{lambda_r2, b_over_r, h_over_b, dh_over_b, mutual_shadowing};
           }),
           py::arg("lambda_r2") = 0.08, py::arg("b_over_r") = 3.0, py::arg("h_over_b") = 2.6,
           py::arg("dh_over_b") = 0.01, py::arg("mutual_shadowing") = true)
      .def_readwrite("lambda_r2", &GomsParameters::lambda_r2,
                     "lambda R^2: crowns per m^2 of ground times the crown radius squared (m^2); >= 0")
      .def_readwrite("b_over_r", &GomsParameters::b_over_r, "vertical half-axis over horizontal radius; > 0")
      .def_readwrite("h_over_b", &GomsParameters::h_over_b, "mean crown-centre height over b")
      .def_readwrite("dh_over_b", &GomsParameters::dh_over_b, "spread of the centre heights over b")
      .def_readwrite("mutual_shadowing", &GomsParameters::mutual_shadowing,
                     "LS92's mutual shadowing between crowns; False gives Kc = F (1 - Kg)")
      .def(
          "validate", [](const GomsParameters& p) { validate(p); }, "Raises InputError for invalid parameters.")
      .def("__repr__", [](const GomsParameters& p) {
        return "GomsParameters(lambda_r2=" + py::repr(py::float_(p.lambda_r2)).cast<std::string>() +
               ", b_over_r=" + py::repr(py::float_(p.b_over_r)).cast<std::string>() +
               ", h_over_b=" + py::repr(py::float_(p.h_over_b)).cast<std::string>() +
               ", dh_over_b=" + py::repr(py::float_(p.dh_over_b)).cast<std::string>() +
               ", mutual_shadowing=" + (p.mutual_shadowing ? "True" : "False") + ")";
      });

  m.def(
      "_goms_proportions",
      [](const GomsParameters& p, const Angles& sun_zenith, const Angles& sun_azimuth, const Angles& view_zenith,
         const Angles& view_azimuth) {
        const py::object np = py::module_::import("numpy");
        const py::tuple b = np.attr("broadcast_arrays")(sun_zenith, sun_azimuth, view_zenith, view_azimuth);
        const py::object shape = b[0].attr("shape");
        std::vector<Angles> a;
        for (py::handle x : b) a.push_back(np.attr("ascontiguousarray")(x, "float64").cast<Angles>());
        const std::size_t n = std::size_t(a[0].size());
        std::vector<GomsProportions> k(n);
        const bool one_sun = sun_zenith.size() == 1 && sun_azimuth.size() == 1;
        {
          py::gil_scoped_release release;
          std::vector<Vec3> views(n);
          for (std::size_t i = 0; i < n; ++i) views[i] = toward(a[2].data()[i], a[3].data()[i]);
          if (one_sun && n > 0) {
            goms_proportions(p, toward(sun_zenith.data()[0], sun_azimuth.data()[0]), views, k);
          } else {
            for (std::size_t i = 0; i < n; ++i)
              k[i] = goms_proportions(p, toward(a[0].data()[i], a[1].data()[i]), views[i]);
          }
        }
        return proportions_dict(k, shape);
      },
      py::arg("parameters"), py::arg("sun_zenith_deg"), py::arg("sun_azimuth_deg"), py::arg("view_zenith_deg"),
      py::arg("view_azimuth_deg"));

  m.def(
      "goms_terms",
      [](const GomsParameters& p, double sun_zenith_deg, double sun_azimuth_deg, double view_zenith_deg,
         double view_azimuth_deg) {
        const GomsTerms t =
            goms_terms(p, toward(sun_zenith_deg, sun_azimuth_deg), toward(view_zenith_deg, view_azimuth_deg));
        py::dict d;
        d["theta_i"] = t.theta_i;
        d["theta_v"] = t.theta_v;
        d["cos_phi"] = t.cos_phi;
        d["cos_xi"] = t.cos_xi;
        d["overlap"] = t.overlap;
        d["gamma"] = t.gamma;
        d["gamma_i"] = t.gamma_i;
        d["gamma_v"] = t.gamma_v;
        d["gamma_c"] = t.gamma_c;
        d["f_big"] = t.f_big;
        d["m"] = t.m;
        d["m_i"] = t.m_i;
        d["m_v"] = t.m_v;
        d["pv_mv"] = t.pv_mv;
        d["pi_mi"] = t.pi_mi;
        d["beta"] = t.beta;
        d["kc"] = t.k.kc;
        d["kt"] = t.k.kt;
        d["kg"] = t.k.kg;
        d["kz"] = t.k.kz;
        return d;
      },
      py::arg("parameters"), py::arg("sun_zenith_deg"), py::arg("sun_azimuth_deg"), py::arg("view_zenith_deg"),
      py::arg("view_azimuth_deg"),
      "Every intermediate quantity of the model for one sun and one view (degrees; azimuth clockwise from\n"
      "north), as a dict: theta_i, theta_v (radians, equivalent sphere), cos_phi, cos_xi, overlap, gamma,\n"
      "gamma_i, gamma_v, gamma_c (per R^2), f_big, m, m_i, m_v, pv_mv, pi_mi, beta, kc, kt, kg, kz.");

  py::class_<GomsSweep>(m, "GomsSweep", "A GOMS file: sun, a view sweep in one plane, the stand and the bands.")
      .def_readonly("sun_zenith_deg", &GomsSweep::sun_zenith_deg)
      .def_readonly("sun_azimuth_deg", &GomsSweep::sun_azimuth_deg, "degrees, clockwise from north")
      .def_readonly("plane_azimuth_deg", &GomsSweep::plane_azimuth_deg)
      .def_readonly("parameters", &GomsSweep::parameters)
      .def_property_readonly("vza_deg",
                             [](const GomsSweep& s) {
                               std::vector<double> v;
                               for (const auto& d : s.views) v.push_back(d.vza_deg);
                               return to_array<double>(v);
                             })
      .def_property_readonly("vaa_deg",
                             [](const GomsSweep& s) {
                               std::vector<double> v;
                               for (const auto& d : s.views) v.push_back(d.vaa_deg);
                               return to_array<double>(v);
                             })
      .def_property_readonly("band_names", [](const GomsSweep& s) {
        std::vector<std::string> v;
        for (const auto& b : s.bands) v.push_back(b.name);
        return v;
      });

  m.def("load_goms_file", &load_goms_file, py::arg("file"),
        "Reads a GOMS file (docs/goms.md); InputError names file:line:column, the key and the value.");
  m.def(
      "load_goms_string",
      [](py::handle source, const std::string& name) {
        const std::string text = py::isinstance<py::str>(source) ? source.cast<std::string>() : to_yaml(source);
        return load_goms_string(text, name);
      },
      py::arg("source"), py::arg("name") = "<dict>",
      "A GOMS sweep from YAML text or a dict with the keys of a GOMS file.");
  m.def(
      "run_goms",
      [](const GomsSweep& sweep) {
        const std::vector<GomsRow> rows = run_goms(sweep);
        std::vector<std::string> band;
        std::vector<double> vza, vaa, kc, kt, kg, kz, brf;
        for (const GomsRow& r : rows) {
          band.push_back(r.band);
          vza.push_back(r.vza_deg);
          vaa.push_back(r.vaa_deg);
          kc.push_back(r.k.kc);
          kt.push_back(r.k.kt);
          kg.push_back(r.k.kg);
          kz.push_back(r.k.kz);
          brf.push_back(r.brf);
        }
        py::dict d;
        d["band"] = band;
        d["vza_deg"] = to_array<double>(vza);
        d["vaa_deg"] = to_array<double>(vaa);
        d["kc"] = to_array<double>(kc);
        d["kt"] = to_array<double>(kt);
        d["kg"] = to_array<double>(kg);
        d["kz"] = to_array<double>(kz);
        d["brf"] = to_array<double>(brf);
        return d;
      },
      py::arg("sweep"),
      "The table `sylva goms` writes to goms.csv, one row per band and view (bands in file order, view\n"
      "zenith ascending), as a dict of arrays: band, vza_deg, vaa_deg, kc, kt, kg, kz, brf.");
}

}  // namespace sylva::python
