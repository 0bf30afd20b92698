// Experiments: loading and parsing them (from a file, YAML text or a dict), running them, sweeps, and
// their results as numpy arrays: BRF with its coordinates and standard errors, view fractions, the
// energy budget, and per-patch irradiance, sunlit fraction and absorbed flux.

#include <memory>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/solvers.hpp>
#include <sylva/experiment/output/lut_netcdf.hpp>
#include <sylva/experiment/output/netcdf_output.hpp>
#include <sylva/experiment/run/sweep.hpp>
#include <sylva/formats/outputs.hpp>
#include <sylva/version_info.hpp>

#include "bindings.hpp"

namespace sylva::python {
namespace {

using ExperimentPtr = std::shared_ptr<Experiment>;

// A run together with the experiment it ran (its scene, bands and optics give the results meaning).
struct Run {
  ExperimentPtr experiment;
  RunResult result;
};

// A sweep solved in memory as lut.nc would hold it (SweepResult.to_xarray writes it and reads it back).
struct SweepCube {
  ExperimentSpec spec;
  SweepPlan plan;
  std::vector<LutCell> cells;
};

py::list sweep_axes(const std::vector<SweepAxis>& axes) {
  py::list out;
  for (const SweepAxis& a : axes) out.append(py::make_tuple(a.key, a.values, a.dimension));
  return out;
}

const char* solver_name(SolverKind k) { return solver_kind_name(k); }

std::vector<std::string> band_names(const BandSet& bands) {
  std::vector<std::string> v;
  for (const Band& b : bands) v.push_back(b.name);
  return v;
}

std::vector<double> band_wavelengths(const BandSet& bands) {
  std::vector<double> v;
  for (const Band& b : bands) v.push_back(b.centre_nm);
  return v;
}

py::array_t<double> views_vza(const std::vector<ViewDirection>& views) {
  std::vector<double> v;
  for (const auto& d : views) v.push_back(d.vza_deg);
  return to_array<double>(v);
}

py::array_t<double> views_vaa(const std::vector<ViewDirection>& views) {
  std::vector<double> v;
  for (const auto& d : views) v.push_back(d.vaa_deg);
  return to_array<double>(v);
}

// BRF per band and view, (bands, views) arrays, with its coordinates and the view fractions.
py::dict brf_dict(const BandSet& bands, const std::vector<BrfView>& brf) {
  const auto nb = py::ssize_t(bands.size()), nv = py::ssize_t(brf.size());
  py::dict d;
  d["band"] = band_names(bands);
  d["wavelength_nm"] = to_array<double>(band_wavelengths(bands));
  std::vector<ViewDirection> views;
  for (const BrfView& v : brf) views.push_back(v.view);
  d["vza_deg"] = views_vza(views);
  d["vaa_deg"] = views_vaa(views);
  const auto field = [&](double BrfBand::*member) {
    auto a = new_array<double>({nb, nv});
    for (py::ssize_t b = 0; b < nb; ++b)
      for (py::ssize_t v = 0; v < nv; ++v)
        a.mutable_data()[b * nv + v] = brf[std::size_t(v)].bands[std::size_t(b)].*member;
    return a;
  };
  d["brf"] = field(&BrfBand::brf);
  d["standard_error"] = field(&BrfBand::standard_error);
  // The names of brf.csv's columns (radiative/brf_view.hpp).
  d["single_leaf"] = field(&BrfBand::single_canopy);
  d["single_soil"] = field(&BrfBand::single_ground);
  d["multiple"] = field(&BrfBand::multiple_and_sky);
  const auto fraction = [&](double ViewFractions::*member) {
    std::vector<double> f;
    for (const BrfView& v : brf) f.push_back(v.fractions.*member);
    return to_array<double>(f);
  };
  py::dict fr;
  fr["sunlit_leaf"] = fraction(&ViewFractions::sunlit_leaf);
  fr["shaded_leaf"] = fraction(&ViewFractions::shaded_leaf);
  fr["sunlit_soil"] = fraction(&ViewFractions::sunlit_soil);
  fr["shaded_soil"] = fraction(&ViewFractions::shaded_soil);
  fr["other"] = fraction(&ViewFractions::other);
  d["fractions"] = fr;
  return d;
}

py::dict energy_dict(const BandSet& bands, const EnergyBudget& e) {
  py::dict d;
  d["band"] = band_names(bands);
  d["components"] = e.components;
  d["nominal_incident"] = to_array<double>(e.nominal_incident);
  d["incident"] = to_array<double>(e.incident);
  d["reflected"] = to_array<double>(e.reflected);
  d["lost"] = to_array<double>(e.lost);
  d["unconverged"] = to_array<double>(e.unconverged);
  const auto nb = py::ssize_t(bands.size()), nc = py::ssize_t(e.components.size());
  auto absorbed = new_array<double>({nc, nb});
  auto fraction = new_array<double>({nc, nb});
  for (py::ssize_t c = 0; c < nc; ++c)
    for (py::ssize_t b = 0; b < nb; ++b) {
      absorbed.mutable_data()[c * nb + b] = e.absorbed[std::size_t(c)][std::size_t(b)];
      fraction.mutable_data()[c * nb + b] = e.absorbed_fraction(std::size_t(c), std::size_t(b));
    }
  d["absorbed"] = absorbed;
  d["absorbed_fraction"] = fraction;
  std::vector<double> albedo, closure;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    albedo.push_back(e.albedo(b));
    closure.push_back(e.closure(b));
  }
  d["albedo"] = to_array<double>(albedo);
  d["closure"] = to_array<double>(closure);
  if (e.has_stderr()) {  // a Monte Carlo budget (photon tracing)
    d["albedo_stderr"] = to_array<double>(e.albedo_stderr);
    auto se = new_array<double>({py::ssize_t(e.absorbed_stderr.size()), nb});
    for (py::ssize_t c = 0; c < py::ssize_t(e.absorbed_stderr.size()); ++c)
      for (py::ssize_t b = 0; b < nb; ++b)
        se.mutable_data()[c * nb + b] = e.absorbed_stderr[std::size_t(c)][std::size_t(b)];
    d["absorbed_stderr"] = se;
  }
  return d;
}

// Same layout as irradiance, (patches, 2, bands), from a (2 patch + side) * bands + band vector.
py::array_t<double> per_side(const std::vector<double>& v, std::size_t patches, std::size_t bands) {
  auto a = new_array<double>({py::ssize_t(patches), 2, py::ssize_t(bands)});
  std::copy(v.begin(), v.begin() + std::ptrdiff_t(2 * patches * bands), a.mutable_data());
  return a;
}

// Per-patch results of a solution, whichever solver made it; a radiosity solution's exitance and direct
// irradiance too (PatchResults documents them for the radiosity solver).
py::dict patch_dict(const Experiment& x, const RadiativeSolution& sol) {
  const RadiativeScene& world = x.world;
  const auto n = py::ssize_t(world.geometry().patch_count()), nb = py::ssize_t(sol.bands.size());
  auto h = new_array<double>({n, 2, nb});
  auto absorbed = new_array<double>({n, nb});
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t b = 0; b < nb; ++b) {
      const auto p = PatchId(i);
      h.mutable_data()[(i * 2 + 0) * nb + b] = sol.H(p, Side::front, std::size_t(b));
      h.mutable_data()[(i * 2 + 1) * nb + b] = sol.H(p, Side::back, std::size_t(b));
      absorbed.mutable_data()[i * nb + b] = sol.absorbed(world, p, std::size_t(b));
    }
  py::dict d;
  d["band"] = band_names(sol.bands);
  d["irradiance"] = h;
  d["absorbed"] = absorbed;
  d["sunlit_fraction"] = to_array<double>(sol.sunlit);
  std::vector<std::int64_t> patch(static_cast<std::size_t>(n));
  for (std::size_t e = 0; e < patch.size(); ++e) patch[e] = world.elements().patch_of(PatchId(e));
  d["patch"] = to_array<std::int64_t>(patch);
  if (sol.radiosity) {
    d["exitance"] = per_side(sol.exitance, sol.patch_count, sol.bands.size());
    d["direct_irradiance"] = per_side(sol.direct_irradiance, sol.patch_count, sol.bands.size());
  }
  return d;
}

// The photon tracer's run of a result; ValueError when none ran.
const SolverRun& photon_run(const RunResult& r) {
  const SolverRun* p = r.photon();
  if (!p) throw py::value_error("the run traced no photons (solver 'radiosity')");
  return *p;
}

std::string text_of(py::handle source) {
  return py::isinstance<py::str>(source) ? source.cast<std::string>() : to_yaml(source);
}

}  // namespace

void bind_experiment(py::module_& m) {
  m.attr("__version__") = SYLVA_VERSION_STRING;
  m.attr("git_revision") = SYLVA_GIT_REVISION;

  m.def("set_thread_count", &set_thread_count, py::arg("n"), "Worker threads of the library (0 = all cores).");
  m.def("thread_count", &thread_count, "Worker threads the library uses.");
  py::enum_<ProgressMode>(m, "ProgressMode", "How long work reports progress on stderr.")
      .value("Auto", ProgressMode::Auto, "a live bar on a terminal, else a plain line every few seconds")
      .value("Bar", ProgressMode::Bar)
      .value("Lines", ProgressMode::Lines)
      .value("Quiet", ProgressMode::Quiet, "nothing (the command line's --quiet)");
  m.def("set_progress_mode", &Progress::set_default_mode, py::arg("mode"),
        "Progress reporting of the library's long work (ProgressMode).");

  py::class_<Experiment, ExperimentPtr>(
      m, "Experiment",
      "An experiment read and validated: scene, bands, optics, sun and sky, solver, sensor and views\n"
      "(docs/experiment.md). Angles in degrees; azimuths clockwise from north (+y) toward east (+x);\n"
      "signed view zenith: vza > 0 at the plane's azimuth (in the principal plane, the sun's side).")
      .def_readonly("name", &Experiment::name, "The file's stem (or the name given to parse_experiment).")
      .def_readonly("path", &Experiment::path)
      .def_readonly("source", &Experiment::source, "The experiment's YAML text, as run.json keeps it.")
      .def_readonly("seed", &Experiment::seed)
      .def_property_readonly("band_names", [](const Experiment& x) { return band_names(x.bands); })
      .def_property_readonly(
          "wavelength_nm", [](const Experiment& x) { return to_array<double>(band_wavelengths(x.bands)); },
          "Centre wavelength of each band, nm.")
      .def_property_readonly(
          "sun_zenith_deg", [](const Experiment& x) { return x.world.light().sun_zenith_deg; }, "degrees")
      .def_property_readonly(
          "sun_azimuth_deg", [](const Experiment& x) { return x.world.light().sun_azimuth_deg; },
          "degrees, clockwise from north")
      .def_property_readonly(
          "diffuse_fraction", [](const Experiment& x) { return x.world.light().diffuse_fraction; },
          "E_sky / E_h; with a sky the BRF arrays are HDRF")
      .def_property_readonly(
          "horizontal_irradiance",
          [](const Experiment& x) {
            std::vector<double> v;
            for (std::size_t b = 0; b < x.bands.size(); ++b) v.push_back(x.world.light().horizontal(b));
            return to_array<double>(v);
          },
          "E_h per band, W/m^2 on a horizontal plane at the top of the canopy.")
      .def_property_readonly(
          "solver", [](const Experiment& x) { return solver_name(x.solver); }, "'radiosity', 'photon' or 'both'")
      .def_property_readonly(
          "vza_deg", [](const Experiment& x) { return views_vza(x.views); },
          "Signed view zenith of each view, degrees.")
      .def_property_readonly(
          "vaa_deg", [](const Experiment& x) { return views_vaa(x.views); },
          "The sensor's azimuth of each view, degrees in [0, 360), clockwise from north.")
      .def_property_readonly(
          "view_layout", [](const Experiment& x) { return view_layout_name(x.view_layout); },
          "'plane' or 'hemisphere'")
      .def_property_readonly(
          "scene", [](const Experiment& x) { return std::make_shared<Scene>(x.world.geometry()); },
          "A copy of the experiment's scene (changing it does not change the experiment, whose solvers and\n"
          "ray caster share its geometry).")
      .def_property_readonly(
          "scene_notes", [](const Experiment& x) { return x.scene_report.lines; },
          "What the scene section built, as `sylva run` prints it.")
      .def("__repr__", [](const Experiment& x) {
        return "<sylva.Experiment '" + x.name + "': " + std::to_string(x.world.geometry().patch_count()) +
               " patches, " + std::to_string(x.bands.size()) + " bands, " + std::to_string(x.views.size()) +
               " views, solver " + solver_name(x.solver) + ">";
      });

  m.def(
      "load_experiment",
      [](const std::filesystem::path& file) {
        py::gil_scoped_release release;
        return std::make_shared<Experiment>(load_experiment(file));
      },
      py::arg("file"),
      "Reads and validates an experiment file (YAML, docs/experiment.md), building its scene.\n"
      "Raises InputError naming file:line:column, the key and the value; IoError if unreadable.");
  m.def(
      "parse_experiment",
      [](py::handle source, const std::string& name) {
        const std::string text = text_of(source);
        py::gil_scoped_release release;
        auto x = std::make_shared<Experiment>(parse_experiment(text, name));
        x->path = name;
        x->name = std::filesystem::path(name).stem().string();
        return x;
      },
      py::arg("source"), py::arg("name") = "<dict>",
      "An experiment from a dict with the keys of an experiment file (or from YAML text), through the\n"
      "same parser and checks as load_experiment. A dict becomes YAML text first (sylva.to_yaml shows\n"
      "it); the lines and columns of messages refer to that text. `name` stands for the file in messages,\n"
      "and relative paths inside (meshes) resolve against its folder.");

  py::class_<Run>(m, "_Run", "A finished run (use sylva.run_experiment, which wraps it in RunResult).")
      .def_readonly("experiment", &Run::experiment)
      .def_property_readonly("solver", [](const Run& r) { return solver_name(r.experiment->solver); })
      .def(
          "write_netcdf",
          [](const Run& r, const std::filesystem::path& path, bool photon) {
            const SolverRun& s = photon ? *r.result.photon() : r.result.primary();
            py::gil_scoped_release release;
            write_brf_netcdf(*r.experiment, s, path);
          },
          py::arg("path"), py::arg("photon") = false,
          "Writes brf.nc of the primary solver's results (photon=True: of the photons of solver 'both') to `path`.")
      .def("brf", [](const Run& r) { return brf_dict(r.experiment->bands, r.result.primary().brf); })
      .def("energy", [](const Run& r) { return energy_dict(r.experiment->bands, r.result.primary().solution.energy); })
      .def("radiosity",
           [](const Run& r) -> py::object {
             const auto& report = r.result.primary().solution.radiosity;
             if (!report) return py::none();  // solver 'photon'
             const RadiosityReport& s = *report;
             py::dict d;
             d["iterations"] = s.iterations;
             d["converged"] = s.converged;
             d["residual"] = to_array<double>(s.residual);
             d["form_factor_rays"] = s.form_factor_rays;
             d["sun_rays"] = s.sun_rays;
             d["seconds_form_factors"] = s.seconds_form_factors;
             d["seconds_sun"] = s.seconds_sun;
             d["seconds_iteration"] = s.seconds_iteration;
             return d;
           })
      .def("patches", [](const Run& r) { return patch_dict(*r.experiment, r.result.primary().solution); })
      .def_property_readonly("has_photon", [](const Run& r) { return r.result.photon() != nullptr; })
      .def("photon_brf", [](const Run& r) { return brf_dict(r.experiment->bands, photon_run(r.result).brf); })
      .def("photon_energy",
           [](const Run& r) {
             const RadiativeSolution& p = photon_run(r.result).solution;
             py::dict d = energy_dict(r.experiment->bands, p.energy);
             d["photons"] = p.photon->photons;
             d["batches"] = p.photon->batches;
             d["seconds"] = p.photon->seconds;
             return d;
           })
      .def("photon_patches", [](const Run& r) { return patch_dict(*r.experiment, photon_run(r.result).solution); })
      .def_property_readonly("seconds_total", [](const Run& r) { return r.result.seconds_total; })
      .def_property_readonly("seconds_scene", [](const Run& r) { return r.result.seconds_scene; })
      .def_property_readonly("seconds_brf", [](const Run& r) { return r.result.primary().seconds_brf; })
      .def_property_readonly("files", [](const Run& r) { return r.result.files; })
      .def_property_readonly("skipped", [](const Run& r) { return r.result.skipped; });

  m.def(
      "_run_experiment",
      [](ExperimentPtr x, const std::filesystem::path& out, bool force, std::optional<std::vector<std::string>> outputs) {
        RunOptions o{out, force};
        if (outputs) o.outputs = parse_output_selection(*outputs, SourceLocation{"outputs="});
        py::gil_scoped_release release;
        Run r{x, run_experiment(*x, o)};
        return r;
      },
      py::arg("experiment"), py::arg("out"), py::arg("force") = false, py::arg("outputs") = py::none());
  m.attr("per_patch_output_limit") = per_patch_output_limit;
  m.def(
      "output_formats",
      [] {
        py::list out;
        for (const OutputFormat& f : sylva::output_formats()) {
          py::list columns;
          for (const ColumnFormat& c : f.columns)
            columns.append(py::dict(py::arg("name") = std::string(c.name), py::arg("unit") = std::string(c.unit),
                                    py::arg("doc") = std::string(c.doc)));
          out.append(py::dict(py::arg("name") = std::string(f.name), py::arg("selection") = std::string(f.selection),
                              py::arg("doc") = std::string(f.doc), py::arg("columns") = columns,
                              py::arg("per_patch") = f.per_patch, py::arg("photon_twin") = f.photon_twin));
        }
        return out;
      },
      "The files a run folder can hold, in the order a run writes them: name (a pattern with <band> or <n>\n"
      "for one file per band or picture), selection (the name `outputs:` selects it by; empty: always\n"
      "written, or by another command), doc, columns of the tables (name, unit, doc), per_patch, photon_twin.\n"
      "docs/formats.md shows the same catalogue.");
  m.def("output_names", [] { return sylva::output_names(); },
        "The names `outputs:` (and run_experiment's outputs=) accepts besides 'default' and 'all'.");

  py::class_<ExperimentSpec>(m, "_Spec", "An experiment's specification, before it is built (sylva.load reads one).")
      .def_readonly("file", &ExperimentSpec::file)
      .def_readonly("text", &ExperimentSpec::text)
      .def_property_readonly("is_sweep", &ExperimentSpec::is_sweep);
  m.def("_load_spec", [](const std::filesystem::path& file) { return ExperimentSpec::load(file); }, py::arg("file"));
  m.def(
      "_parse_spec", [](py::handle source, const std::string& name) { return ExperimentSpec::parse(text_of(source), name); },
      py::arg("source"), py::arg("name") = "<dict>");
  m.def(
      "_solve_experiment",
      [](ExperimentPtr x) {
        py::gil_scoped_release release;
        return Run{x, solve_experiment(*x)};
      },
      py::arg("experiment"), "Solves and senses an experiment in memory, writing nothing (sylva.Experiment.solve).");
  m.def(
      "_write_run",
      [](Run& run, const std::filesystem::path& out, bool force, std::optional<std::vector<std::string>> outputs) {
        RunOptions o{out, force};
        if (outputs) o.outputs = parse_output_selection(*outputs, SourceLocation{"outputs="});
        {
          py::gil_scoped_release release;
          write_run(*run.experiment, run.result, o);
        }
        return run.result.files;
      },
      py::arg("run"), py::arg("out"), py::arg("force") = false, py::arg("outputs") = py::none(),
      "Writes a solved run's folder (sylva.RunResult.write); returns the files written.");
  m.def(
      "_solve_sweep",
      [](const ExperimentSpec& spec) {
        SweepResult counts;
        std::vector<SweepRun> runs;
        {
          py::gil_scoped_release release;
          runs = solve_sweep(spec, &counts);
        }
        py::list out;
        auto cube = std::make_shared<SweepCube>(SweepCube{spec, SweepPlan::read(spec), {}});
        for (SweepRun& r : runs) {
          cube->cells.push_back(lut_cell(*r.experiment, r.result.primary(), r.seconds));
          out.append(py::make_tuple(r.values, Run{r.experiment, std::move(r.result)}, r.seconds));
        }
        py::dict d;
        d["axes"] = sweep_axes(cube->plan.axes());
        d["cube"] = cube;
        d["runs"] = out;
        d["scenes_built"] = counts.scenes_built;
        d["solvers_made"] = counts.solvers_made;
        d["seconds_total"] = counts.seconds_total;
        return d;
      },
      py::arg("spec"), "Runs every combination of a sweep in memory (sylva.run_sweep without a folder).");
  m.def(
      "_build",
      [](const ExperimentSpec& spec) {
        py::gil_scoped_release release;
        auto x = std::make_shared<Experiment>(build(spec));
        if (x->path.empty()) {
          x->path = spec.file;
          x->name = std::filesystem::path(spec.file).stem().string();
        }
        return x;
      },
      py::arg("spec"), "Builds an experiment from its specification (sylva.load).");

  py::class_<SweepCube, std::shared_ptr<SweepCube>>(m, "_SweepCube", "A sweep's cube (sylva.SweepResult.to_xarray).")
      .def(
          "write",
          [](const SweepCube& c, const std::filesystem::path& path) {
            const std::string mismatch = lut_mismatch(c.plan, c.cells);
            if (!mismatch.empty()) throw InputError("the sweep makes no cube: " + mismatch);
            write_lut_netcdf(c.plan, c.spec, c.cells, path);
          },
          py::arg("path"), "Writes lut.nc's cube to `path`; InputError if the combinations make none.");
  m.def(
      "run_sweep",
      [](const ExperimentSpec& spec, const std::filesystem::path& out, bool force, bool resume) {
        SweepResult r;
        {
          py::gil_scoped_release release;
          r = run_sweep(spec, {out, force, std::nullopt, resume});
        }
        py::dict d;
        d["runs"] = r.runs;
        d["resumed"] = r.resumed;
        d["scenes_built"] = r.scenes_built;
        d["solvers_made"] = r.solvers_made;
        d["seconds_total"] = r.seconds_total;
        d["files"] = r.files;
        return d;
      },
      py::arg("spec"), py::arg("out"), py::arg("force") = false, py::arg("resume") = false,
      "Runs every combination of an experiment file's `sweep:` section into the folder `out`, as\n"
      "`sylva run` does for such a file (brf.csv and energy.csv with a leading column per swept key,\n"
      "lut.nc, run.json; with resume, continuing the sweep recorded there). Returns a dict: runs,\n"
      "resumed, scenes_built, solvers_made, seconds_total, files.");
  m.def(
      "read_sweep",
      [](const std::filesystem::path& file) {
        py::list axes;
        for (const SweepAxis& a : read_sweep(file)) axes.append(py::make_tuple(a.key, a.values));
        return axes;
      },
      py::arg("file"), "The axes of a file's sweep section as (key, values) pairs; empty if it has none.");
}

}  // namespace sylva::python
