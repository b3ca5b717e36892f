#pragma once
/// SVG to PNG, by librsvg and cairo (Debian's librsvg2-dev) where the build found them. No
/// third-party header here: sim/report/png.cpp alone includes them.

#include <string>
#include <string_view>

namespace tillsim::report {

/// Whether this build renders PNG (false when librsvg was not found: then svg_to_png throws).
[[nodiscard]] bool png_supported();

/// The SVG document as a PNG image `width_px` wide, its height in proportion, on white (the
/// caller writes it, atomically). Throws std::runtime_error when the SVG cannot be read or the
/// size is outside 1…20000 px.
[[nodiscard]] std::string svg_to_png(std::string_view svg, int width_px);

}  // namespace tillsim::report
