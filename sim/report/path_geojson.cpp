#include "tillsim/report/path_geojson.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tillsim/field/boundary_file.hpp"
#include "tillsim/route/operation.hpp"

namespace tillsim::report {

namespace {

/// A JSON string's text, escaped as JSON needs.
std::string quoted(std::string_view s) { return nlohmann::json(std::string(s)).dump(); }

/// The points of a path as driven, in the field frame.
std::vector<Eigen::Vector2d> points_of(const route::Operation& op) {
  std::vector<Eigen::Vector2d> pts;
  const auto& segs = op.path.segments();
  if (segs.empty()) return {op.start, op.end};
  pts.push_back(segs.front().start.p);
  for (const auto& seg : segs) {
    const int steps = seg.is_arc() ? std::max(1, static_cast<int>(std::ceil(seg.length_m / kGeoJsonArcStepM))) : 1;
    for (int k = 1; k <= steps; ++k) pts.push_back(seg.at(seg.length_m * k / steps).p);
  }
  return pts;
}

const char* direction_of(const route::Operation& op) {
  bool forward = false, reverse = false;
  for (const auto& seg : op.path.segments()) (seg.drive == path::Drive::forward ? forward : reverse) = true;
  return forward && reverse ? "both" : reverse ? "reverse" : "forward";
}

}  // namespace

std::string path_geojson(const field::FieldDef& f, const run::MethodResult& r) {
  // Field frame → the boundary's local metres → (with a CRS) longitude/latitude.
  std::unique_ptr<field::LonLat> lonlat;
  if (!f.boundary_crs.empty()) lonlat = std::make_unique<field::LonLat>(f.boundary_crs);
  const auto coordinate = [&](const Eigen::Vector2d& frame_xy) {
    const Eigen::Vector2d local = f.frame.from_frame(frame_xy);
    if (!lonlat) return fmt::format("[{:.4f}, {:.4f}]", local.x() + 0.0, local.y() + 0.0);  // (+0.0: no -0)
    const Eigen::Vector2d ll = (*lonlat)(local + f.boundary_origin_m);
    return fmt::format("[{:.9f}, {:.9f}]", ll.x(), ll.y());
  };
  const auto line = [&](const std::vector<Eigen::Vector2d>& pts) {
    std::string s = "[";
    for (std::size_t k = 0; k < pts.size(); ++k) s += (k ? ", " : "") + coordinate(pts[k]);
    return s + "]";
  };

  std::string out = "{\"type\": \"FeatureCollection\",\n";
  out += fmt::format("\"coordinates_are\": {},\n\"features\": [\n",
                     quoted(lonlat ? "WGS 84 longitude/latitude (RFC 7946), degrees"
                                   : f.boundary_m.empty() ? "field-frame metres (x across the passes, y along them), no CRS"
                                                          : "the boundary's local metres, no CRS"));
  // The boundary: as given, else the rectangle; closed, counter-clockwise (RFC 7946).
  const field::Boundary bunds = field::boundary(f);
  std::vector<Eigen::Vector2d> ring(bunds.vertices());
  ring.push_back(ring.front());
  out += fmt::format("{{\"type\": \"Feature\", \"properties\": {{\"kind\": \"boundary\"}}, \"geometry\": {{\"type\": \"Polygon\", "
                     "\"coordinates\": [{}]}}}}",
                     line(ring));
  const auto& ops = r.plan.ops;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const auto& op = ops[i];
    const auto& rec = r.records[i];
    out += fmt::format(
        ",\n{{\"type\": \"Feature\", \"properties\": {{\"seq\": {}, \"kind\": {}, \"part\": {}, \"turn_type\": {}, \"agent\": {}, "
        "\"start_s\": {:.6f}, \"end_s\": {:.6f}, \"duration_s\": {:.6f}, \"direction\": \"{}\"}}, \"geometry\": {{\"type\": "
        "\"LineString\", \"coordinates\": {}}}}}",
        i, quoted(route::name(op.kind)), quoted(route::name(op.part)),
        op.turn_type ? quoted(turn::name(*op.turn_type)) : std::string("null"), rec.agent, rec.start_s, rec.end_s, rec.duration_s,
        direction_of(op), line(points_of(op)));
  }
  return out + "\n]}\n";
}

}  // namespace tillsim::report
