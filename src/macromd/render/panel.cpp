#include "macromd/render/panel.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

}  // namespace

std::string compose_panels_png(const std::vector<std::string>& png_paths) {
  std::vector<Surface> images;
  int width = 0, height = 0;
  for (const std::string& path : png_paths) {
    Surface s(cairo_image_surface_create_from_png(path.c_str()));
    if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
      throw RunError(fmt::format("cannot read {}: {}", path,
                                 cairo_status_to_string(cairo_surface_status(s.get()))));
    width += cairo_image_surface_get_width(s.get());
    height = std::max(height, cairo_image_surface_get_height(s.get()));
    images.push_back(std::move(s));
  }
  if (images.empty()) throw RunError("no panel images to compose");
  Surface strip(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  cairo_t* cr = cairo_create(strip.get());
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  double x = 0.0;
  for (const Surface& s : images) {
    cairo_set_source_surface(cr, s.get(), x, 0.0);
    cairo_paint(cr);
    x += cairo_image_surface_get_width(s.get());
  }
  cairo_destroy(cr);
  std::string out;
  const auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t status = cairo_surface_write_to_png_stream(strip.get(), append, &out);
  if (status != CAIRO_STATUS_SUCCESS)
    throw RunError(fmt::format("cannot encode PNG: {}", cairo_status_to_string(status)));
  return out;
}

}  // namespace macromd
