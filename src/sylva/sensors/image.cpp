#include <sylva/sensors/image.hpp>

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/parallel.hpp>

namespace sylva {

RadianceImage render_radiance(const RadianceField& field, const ViewDirection& view, int width, int height) {
  const Tile& tile = field.scene().geometry().tile();
  const double z_top = field.z_top();
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InputError(fmt::format("image size {} x {} pixels is outside [1, 16384]", width, height));
  RadianceImage img;
  img.width = width;
  img.height = height;
  img.bands = field.bands();
  img.value.assign(std::size_t(width) * height * img.bands, 0.0f);
  const Vec3 v = view.direction();
  parallel_for_chunks(std::size_t(height), 1, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<double> single(img.bands), multiple(img.bands);
    for (std::size_t row = begin; row < end; ++row)
      for (int col = 0; col < width; ++col) {
        const Vec3 ground{tile.x0 + (col + 0.5) / width * tile.size_x(), tile.y1 - (row + 0.5) / height * tile.size_y(), 0.0};
        Ray r;
        r.direction = -v;
        r.origin = ground + v * ((z_top - ground.z) / v.z);
        field.evaluate(r, single, multiple);
        for (std::size_t b = 0; b < img.bands; ++b)
          img.value[(row * width + col) * img.bands + b] = float(single[b] + multiple[b]);
      }
  });
  return img;
}

namespace {

cairo_status_t write_to(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void write_rgb_png(int width, int height, const std::vector<std::array<std::uint8_t, 3>>& rgb, const std::filesystem::path& path) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) throw IoError(fmt::format("cannot create a {} x {} image", width, height));
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(y) * stride);
    for (int x = 0; x < width; ++x) {
      const auto& p = rgb[std::size_t(y) * width + x];
      row[x] = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
    }
  }
  cairo_surface_mark_dirty(s);
  AtomicFile file(path, std::ios::binary);
  const cairo_status_t st = cairo_surface_write_to_png_stream(s, write_to, &file.stream());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw IoError(fmt::format("writing '{}' failed: {}", path.string(), cairo_status_to_string(st)));
  file.commit();
}

namespace {

float percentile(std::vector<float> v, double q) {
  if (v.empty()) return 1.0f;
  const auto k = std::size_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k] > 0 ? v[k] : 1.0f;
}

// A blue-green-yellow ramp (anchor colours of a perceptually ordered map).
std::array<std::uint8_t, 3> ramp(double t) {
  static const double c[6][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {200, 224, 50}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 5;
  const int i = std::min(4, int(t));
  const double f = t - i;
  std::array<std::uint8_t, 3> out{};
  for (int k = 0; k < 3; ++k) out[k] = std::uint8_t(std::lround(c[i][k] + f * (c[i + 1][k] - c[i][k])));
  return out;
}

std::uint8_t srgb(double x) {
  x = std::clamp(x, 0.0, 1.0);
  const double y = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return std::uint8_t(std::lround(255 * y));
}

}  // namespace

void write_false_colour_png(const RadianceImage& img, std::size_t band, const std::filesystem::path& path) {
  std::vector<float> v;
  for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) v.push_back(img.value[i * img.bands + band]);
  const float top = percentile(v, 0.99);
  std::vector<std::array<std::uint8_t, 3>> rgb(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) rgb[i] = ramp(v[i] / top);
  write_rgb_png(img.width, img.height, rgb, path);
}

void write_true_colour_png(const RadianceImage& img, std::size_t r, std::size_t g, std::size_t b,
                           const std::filesystem::path& path) {
  const std::size_t n = std::size_t(img.width) * img.height;
  std::vector<float> peak(n);
  for (std::size_t i = 0; i < n; ++i)
    peak[i] = std::max({img.value[i * img.bands + r], img.value[i * img.bands + g], img.value[i * img.bands + b]});
  const float top = percentile(peak, 0.99);
  std::vector<std::array<std::uint8_t, 3>> rgb(n);
  for (std::size_t i = 0; i < n; ++i)
    rgb[i] = {srgb(img.value[i * img.bands + r] / top), srgb(img.value[i * img.bands + g] / top),
              srgb(img.value[i * img.bands + b] / top)};
  write_rgb_png(img.width, img.height, rgb, path);
}

}  // namespace sylva
