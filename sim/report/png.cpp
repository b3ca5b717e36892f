// SVG to PNG with librsvg and cairo: the only file that includes them.
#include "tillsim/report/png.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <cairo.h>
#include <fmt/format.h>
#include <librsvg/rsvg.h>

namespace tillsim::report {

namespace {
constexpr int kMaxSidePx = 20000;  // a 20000² image is 1.6 GB in memory: enough for a chart

struct HandleFree {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

[[noreturn]] void fail(GError* error) {
  const std::string why = error ? error->message : "unknown error";
  if (error) g_error_free(error);
  throw std::runtime_error("SVG to PNG: " + why);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

bool png_supported() { return true; }

std::string svg_to_png(std::string_view svg, int width_px) {
  if (width_px < 1 || width_px > kMaxSidePx)
    throw std::runtime_error(fmt::format("PNG width {} px: must be 1…{}", width_px, kMaxSidePx));
  GError* error = nullptr;
  const std::unique_ptr<RsvgHandle, HandleFree> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) fail(error);
  double w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w > 0) || !(h > 0))
    throw std::runtime_error("SVG to PNG: the SVG states no size in pixels");
  const int height_px = static_cast<int>(std::lround(h * width_px / w));
  if (height_px < 1 || height_px > kMaxSidePx)
    throw std::runtime_error(fmt::format("PNG height {} px: must be 1…{}", height_px, kMaxSidePx));
  const std::unique_ptr<cairo_surface_t, SurfaceFree> surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px));
  const std::unique_ptr<cairo_t, ContextFree> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);  // opaque white under the chart, as the SVG's page is
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(width_px), static_cast<double>(height_px)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) fail(error);
  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), append, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("SVG to PNG: cairo could not encode the image");
  return png;
}

}  // namespace tillsim::report
