// A build without GDAL (-DTILLSIM_WITH_GDAL=OFF): boundaries come from field.boundary_m only.
#include "tillsim/field/boundary_file.hpp"

namespace tillsim::field {

bool reads_boundary_files() { return false; }

FileBoundary read_boundary_file(const std::string& path, const std::string&, const std::string&) {
  throw BoundaryFileError(path + ": this tillsim was built without GDAL (-DTILLSIM_WITH_GDAL=OFF), so it reads no boundary "
                                 "files: give the polygon as field.boundary_m");
}

struct LonLat::Impl {};

LonLat::LonLat(const std::string& crs) {
  throw BoundaryFileError("this tillsim was built without GDAL (-DTILLSIM_WITH_GDAL=OFF): it cannot bring " + crs +
                          " to longitude/latitude");
}

LonLat::~LonLat() = default;

Eigen::Vector2d LonLat::operator()(const Eigen::Vector2d& projected) const { return projected; }

}  // namespace tillsim::field
