// A build without librsvg: no PNG (the CLI refuses .png before it gets here).
#include <stdexcept>

#include "tillsim/report/png.hpp"

namespace tillsim::report {

bool png_supported() { return false; }

std::string svg_to_png(std::string_view, int) { throw std::logic_error("this tillsim was built without librsvg"); }

}  // namespace tillsim::report
