#include <sylva/experiment/output/plot.hpp>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>

namespace sylva {
namespace {

cairo_status_t write_to(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

// Tick spacing of about `target` ticks over [lo, hi]: 1, 2 or 5 times a power of ten.
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// Colours for up to eight series (a colour-blind-safe qualitative palette).
void set_colour(cairo_t* cr, std::size_t i) {
  static const double c[8][3] = {{0.00, 0.45, 0.70}, {0.00, 0.62, 0.45}, {0.84, 0.37, 0.00}, {0.80, 0.47, 0.65},
                                 {0.90, 0.62, 0.00}, {0.34, 0.71, 0.91}, {0.94, 0.89, 0.26}, {0.0, 0.0, 0.0}};
  cairo_set_source_rgb(cr, c[i % 8][0], c[i % 8][1], c[i % 8][2]);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double ax, double ay, double angle = 0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -ax * e.width - e.x_bearing, ay * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void draw(cairo_t* cr, const PlotSpec& p) {
  const double w = p.width, h = p.height;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const PlotSeries& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double e = s.error.empty() ? 0 : s.error[i];
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, s.y[i] - e);
      yhi = std::max(yhi, s.y[i] + e);
    }
  if (xlo > xhi) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (xhi == xlo) xlo -= 1, xhi += 1;
  if (yhi == ylo) ylo -= 0.5 * std::abs(ylo) + 1e-3, yhi += 0.5 * std::abs(yhi) + 1e-3;
  const double ystep = nice_step(ylo, yhi, 6), xstep = nice_step(xlo, xhi, 10);
  ylo = std::floor(ylo / ystep) * ystep;
  yhi = std::ceil(yhi / ystep) * ystep;
  const double L = 90, R = w - 170, T = 50, B = h - 70;
  auto X = [&](double x) { return L + (x - xlo) / (xhi - xlo) * (R - L); };
  auto Y = [&](double y) { return B - (y - ylo) / (yhi - ylo) * (B - T); };

  // Grid, ticks and labels.
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 13);
  for (double y = ylo; y <= yhi + 1e-9 * ystep; y += ystep) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, L, Y(y));
    cairo_line_to(cr, R, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, L - 8, Y(y), fmt::format("{:g}", std::abs(y) < 1e-12 * ystep ? 0.0 : y), 1.0, 0.5);
  }
  for (double x = std::ceil(xlo / xstep) * xstep; x <= xhi + 1e-9 * xstep; x += xstep) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, X(x), T);
    cairo_line_to(cr, X(x), B);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, X(x), B + 18, fmt::format("{:g}", std::abs(x) < 1e-12 * xstep ? 0.0 : x), 0.5, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, L, T, R - L, B - T);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 15);
  text(cr, 0.5 * (L + R), B + 48, p.x_label, 0.5, 0.5);
  text(cr, 24, 0.5 * (T + B), p.y_label, 0.5, 0.5, -M_PI / 2);
  cairo_set_font_size(cr, 17);
  text(cr, 0.5 * (L + R), 25, p.title, 0.5, 0.5);

  if (p.marker_x && *p.marker_x >= xlo && *p.marker_x <= xhi) {
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
    cairo_move_to(cr, X(*p.marker_x), T);
    cairo_line_to(cr, X(*p.marker_x), B);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_font_size(cr, 12);
    text(cr, X(*p.marker_x) + 4, T + 12, p.marker_label, 0.0, 0.5);
  }

  cairo_set_font_size(cr, 14);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& s = p.series[k];
    set_colour(cr, k);
    cairo_set_line_width(cr, 2);
    for (std::size_t i = 0; i < s.x.size(); ++i) (i ? cairo_line_to : cairo_move_to)(cr, X(s.x[i]), Y(s.y[i]));
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      cairo_arc(cr, X(s.x[i]), Y(s.y[i]), 3, 0, 2 * M_PI);
      cairo_fill(cr);
      if (!s.error.empty() && s.error[i] > 0) {
        cairo_move_to(cr, X(s.x[i]), Y(s.y[i] - s.error[i]));
        cairo_line_to(cr, X(s.x[i]), Y(s.y[i] + s.error[i]));
        cairo_stroke(cr);
      }
    }
    const double ly = T + 20 + 24 * k;
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, R + 15, ly);
    cairo_line_to(cr, R + 45, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, R + 52, ly, s.label, 0.0, 0.5);
  }
}

}  // namespace

void write_polar_plot(const PolarSpec& p, const std::filesystem::path& png) {
  const int w = p.size + 160, h = p.size + 60;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  double lo = 1e300, hi = -1e300, zmax = 0;
  for (std::size_t i = 0; i < p.value.size(); ++i) {
    lo = std::min(lo, p.value[i]);
    hi = std::max(hi, p.value[i]);
    zmax = std::max(zmax, p.zenith[i]);
  }
  if (!(hi > lo)) hi = lo + 1e-9;
  zmax += 0.5 * p.zenith_step;
  const double cx = 30 + 0.5 * p.size, cy = 40 + 0.5 * p.size, rmax = 0.5 * p.size - 20;
  // A blue-green-yellow ramp, as the radiance pictures use.
  auto colour = [&](double v) {
    static const double c[6][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {200, 224, 50}, {253, 231, 37}};
    const double t = std::clamp((v - lo) / (hi - lo), 0.0, 1.0) * 5;
    const int i = std::min(4, int(t));
    const double f = t - i;
    cairo_set_source_rgb(cr, (c[i][0] + f * (c[i + 1][0] - c[i][0])) / 255, (c[i][1] + f * (c[i + 1][1] - c[i][1])) / 255,
                         (c[i][2] + f * (c[i + 1][2] - c[i][2])) / 255);
  };
  // Screen angle of a compass azimuth: north up, east right.
  auto screen = [&](double az_deg) { return (az_deg - 90) * M_PI / 180; };
  for (std::size_t i = 0; i < p.value.size(); ++i) {
    colour(p.value[i]);
    const double z0 = std::max(0.0, p.zenith[i] - 0.5 * p.zenith_step), z1 = p.zenith[i] + 0.5 * p.zenith_step;
    const double r0 = rmax * z0 / zmax, r1 = rmax * z1 / zmax;
    cairo_new_path(cr);
    if (p.zenith[i] == 0) {
      cairo_arc(cr, cx, cy, r1, 0, 2 * M_PI);
    } else {
      const double a0 = screen(p.azimuth[i] - 0.5 * p.azimuth_step), a1 = screen(p.azimuth[i] + 0.5 * p.azimuth_step);
      cairo_arc(cr, cx, cy, r1, a0, a1);
      cairo_arc_negative(cr, cx, cy, r0, a1, a0);
      cairo_close_path(cr);
    }
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 12);
  for (double z = 30; z < zmax; z += 30) {
    cairo_new_path(cr);
    cairo_arc(cr, cx, cy, rmax * z / zmax, 0, 2 * M_PI);
    cairo_stroke(cr);
    text(cr, cx + 3, cy - rmax * z / zmax - 8, fmt::format("{:g}", z), 0.0, 0.5);
  }
  cairo_set_font_size(cr, 15);
  text(cr, cx, cy - rmax - 10, "N", 0.5, 0.5);
  text(cr, cx + rmax + 12, cy, "E", 0.5, 0.5);
  text(cr, cx, cy + rmax + 12, "S", 0.5, 0.5);
  text(cr, cx - rmax - 12, cy, "W", 0.5, 0.5);
  if (p.marker) {
    const double r = rmax * p.marker->first / zmax, a = screen(p.marker->second);
    cairo_set_source_rgb(cr, 1, 0.2, 0.1);
    cairo_set_line_width(cr, 2);
    cairo_new_path(cr);
    cairo_arc(cr, cx + r * std::cos(a), cy + r * std::sin(a), 7, 0, 2 * M_PI);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 16);
  text(cr, cx, 16, p.title, 0.5, 0.5);
  // Colour bar.
  const double bx = w - 110, by0 = 60, by1 = h - 60;
  for (int k = 0; k < 200; ++k) {
    colour(lo + (hi - lo) * k / 199.0);
    const double y = by1 - (by1 - by0) * (k + 1) / 200.0;
    cairo_rectangle(cr, bx, y, 20, (by1 - by0) / 200.0 + 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  text(cr, bx + 26, by0, fmt::format("{:.4g}", hi), 0.0, 0.5);
  text(cr, bx + 26, by1, fmt::format("{:.4g}", lo), 0.0, 0.5);
  text(cr, bx + 10, by0 - 25, p.value_label, 0.5, 0.5);
  cairo_destroy(cr);
  AtomicFile file(png, std::ios::binary);
  const cairo_status_t st = cairo_surface_write_to_png_stream(s, write_to, &file.stream());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw IoError(fmt::format("writing '{}' failed: {}", png.string(), cairo_status_to_string(st)));
  file.commit();
}

void write_plot(const PlotSpec& spec, const std::filesystem::path& png, const std::filesystem::path& svg) {
  if (!png.empty()) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, spec.width, spec.height);
    cairo_t* cr = cairo_create(s);
    draw(cr, spec);
    cairo_destroy(cr);
    AtomicFile file(png, std::ios::binary);
    const cairo_status_t st = cairo_surface_write_to_png_stream(s, write_to, &file.stream());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw IoError(fmt::format("writing '{}' failed: {}", png.string(), cairo_status_to_string(st)));
    file.commit();
  }
  if (!svg.empty()) {
    AtomicFile file(svg, std::ios::binary);
    cairo_surface_t* s = cairo_svg_surface_create_for_stream(write_to, &file.stream(), spec.width, spec.height);
    cairo_t* cr = cairo_create(s);
    draw(cr, spec);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    const cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw IoError(fmt::format("writing '{}' failed: {}", svg.string(), cairo_status_to_string(st)));
    file.commit();
  }
}

}  // namespace sylva
