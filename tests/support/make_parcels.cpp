// make_parcels: one seeded parcel (tests/support/parcels.hpp) written as a GeoJSON file in
// longitude/latitude, for the shipped examples and for trying the planner on a new shape:
//   make_parcels --kind u_shape --seed 3 --out parcel_u.geojson
// Exit 0 written, 1 no such parcel (the options admit none), 2 a usage error.
#include <cstdio>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "support/parcels.hpp"
#include "tillsim/core/io.hpp"

namespace {

/// An argument as a POSIX shell reads it back: quoted unless it is plain.
std::string shell_word(const std::string& a) {
  const bool plain = !a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.,/=:+-") ==
                                       std::string::npos;
  if (plain) return a;
  std::string q = "'";
  for (const char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The command as typed, for the file's `generator` property: its options, the output path
/// without its folder (the file says what made it, not where it was written).
std::string command_of(int argc, char** argv) {
  std::string s = "make_parcels";
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (k > 1 && std::string(argv[k - 1]) == "--out") a = a.substr(a.find_last_of('/') + 1);
    s += " " + shell_word(a);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"make_parcels: a seeded field parcel as GeoJSON (WGS 84 longitude/latitude)"};
  std::uint64_t seed = 0;
  std::string kind_name = "any", obstacles, out, name;
  double area_ha = 0, min_spacing_m = 0.3, max_spacing_m = 3.0, lon = 127.03, lat = 37.50, implement_width_m = 3.0;
  int corners = 0;
  bool no_obstacles = false;
  app.add_option("--seed", seed, "the seed")->required();
  app.add_option("--kind", kind_name, "rectangle, l_shape, u_shape, trapezoid, curved_side, rounded_corner, reflex_corner, irregular or any");
  app.add_option("--area-ha", area_ha, "the area (default: drawn, 0.3–3 ha)");
  app.add_option("--corners", corners, "corners of an irregular (5–8) or a curved_side (4–8) parcel");
  app.add_option("--min-spacing-m", min_spacing_m, "the smallest spacing of the vertices");
  app.add_option("--max-spacing-m", max_spacing_m, "the largest spacing of the vertices");
  app.add_option("--implement-width-m", implement_width_m, "the implement: a U's gap is at least 3 of its widths");
  app.add_option("--obstacles", obstacles, "exactly these obstacles, comma-separated: pond, pylon, well (default: 0–3 drawn)");
  app.add_flag("--no-obstacles", no_obstacles, "no obstacles");
  app.add_option("--lon", lon, "the longitude of local (0, 0), degrees");
  app.add_option("--lat", lat, "the latitude of local (0, 0), degrees");
  app.add_option("--name", name, "the feature's name (default: KIND parcel SEED)");
  app.add_option("--out", out, "the GeoJSON file to write")->required();
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("make_parcels: ") + e.what() + "\n"; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  const auto kind = parcels::kind_named(kind_name);
  if (!kind) {
    fmt::print(stderr, "make_parcels: --kind: '{}' is no kind of parcel\n", kind_name);
    return 2;
  }
  parcels::Options o;
  o.obstacles = !no_obstacles;
  o.corners = corners;
  o.min_spacing_m = min_spacing_m, o.max_spacing_m = max_spacing_m;
  o.implement_width_m = implement_width_m;
  o.name = name;
  if (app.count("--area-ha") > 0) o.min_area_m2 = o.max_area_m2 = area_ha * 1e4;
  if (!obstacles.empty()) {
    if (no_obstacles) {
      fmt::print(stderr, "make_parcels: --obstacles and --no-obstacles contradict each other\n");
      return 2;
    }
    std::stringstream list(obstacles);
    for (std::string item; std::getline(list, item, ',');) {
      const auto k = parcels::obstacle_kind_named(item);
      if (!k) {
        fmt::print(stderr, "make_parcels: --obstacles: '{}' is no obstacle (pond, pylon, well)\n", item);
        return 2;
      }
      o.obstacle_kinds.push_back(*k);
    }
  }
  try {
    const parcels::Parcel p = parcels::generate(seed, *kind, o);
    const parcels::GeoJson g = parcels::geojson(p, {lon, lat}, command_of(argc, argv));
    tillsim::core::write_file_atomically(out, g.text);
    std::string obs;
    for (const auto& ob : p.obstacles) obs += (obs.empty() ? "" : ", ") + std::string(parcels::name(ob.kind));
    fmt::print("wrote {}: {} '{}', {} corners, {} vertices {:.2f}–{:.2f} m apart, {:.4f} ha inside, {} obstacle{}{}, {} from "
               "({:.0f}, {:.0f})\n",
               out, parcels::name(p.kind), p.name, p.corners, p.outer.size(), p.spacing_min_m, p.spacing_max_m,
               parcels::area_m2(p) / 1e4, p.obstacles.size(), p.obstacles.size() == 1 ? "" : "s",
               obs.empty() ? "" : " (" + obs + ")", g.crs, g.origin_m.x(), g.origin_m.y());
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "make_parcels: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "make_parcels: {}\n", e.what());
    return 1;
  }
  return 0;
}
