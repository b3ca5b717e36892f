#include "tillsim/timing/calibrate.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::timing {

namespace {
const std::set<std::string> kSeries{"omega", "v", "figure8", "u", "reverse_run", "corner", "arc_speed"};

Fit least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, std::vector<std::string> names) {
  const int n = static_cast<int>(X.rows()), p = static_cast<int>(X.cols());
  if (n <= p) throw std::invalid_argument(fmt::format("a fit of {} parameters needs more than {} points", p, n));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < p) throw std::invalid_argument("the parameters cannot all be told apart from these points");
  const Eigen::VectorXd beta = qr.solve(y);
  const Eigen::VectorXd res = y - X * beta;
  const double rss = res.squaredNorm();
  const double tss = (y.array() - y.mean()).matrix().squaredNorm();
  const Eigen::MatrixXd cov = rss / (n - p) * (X.transpose() * X).inverse();
  Fit f;
  f.names = std::move(names);
  f.n = n;
  for (int j = 0; j < p; ++j) {
    f.value.push_back(beta(j));
    f.se.push_back(std::sqrt(cov(j, j)));
  }
  f.residuals.assign(res.data(), res.data() + n);
  f.r2 = tss > 0 ? 1.0 - rss / tss : 1.0;
  f.rms = std::sqrt(rss / n);
  return f;
}

path::Path turn_path_at(turn::TurnType type, double r, double x) {
  std::string why;
  const auto p = turn::local_turn_path(type, r, x, &why);
  if (!p) throw std::invalid_argument(fmt::format("measured {} turn at x = {:g} m: {}", turn::name(type), x, why));
  return *p;
}
}  // namespace

std::vector<Measurement> parse_measurements(std::string_view text, const std::string& file_name, int* header_line) {
  std::vector<core::Diagnostic> errors;
  std::vector<Measurement> out;
  const core::CsvTable table =
      core::read_csv(text, "series,x_m,y", 3, file_name, errors, {kMaxMeasurements, "calibrate fits at most this many measurements"});
  if (header_line) *header_line = table.header_line;
  for (const core::CsvRow& row : table.rows) {
    const auto& f = row.fields;
    Measurement m{f[0].text, 0, 0, row.line};
    if (!kSeries.count(m.series))
      errors.push_back(core::at(file_name, f[0],
                        fmt::format("series: must be one of omega, v, figure8, u, reverse_run, corner, arc_speed (got '{}')",
                                    m.series)));
    const auto x = core::parse_number<double>(f[1].text);
    const auto y = core::parse_number<double>(f[2].text);
    if (!x || !std::isfinite(*x) || *x < 0 || *x > 1e3)
      errors.push_back(core::at(file_name, f[1], "x_m: must be a number from 0 to 1000"));
    if (!y || !std::isfinite(*y) || *y <= 0 || *y > 1e4)
      errors.push_back(core::at(file_name, f[2], "y: must be a number > 0 and ≤ 10000"));
    if (x && y) m.x_m = *x, m.y = *y;
    out.push_back(m);
  }
  core::sort_by_position(errors);
  if (!errors.empty()) throw core::InputError(std::move(errors));
  return out;
}

Fit fit_line(const std::vector<Measurement>& pts) {
  Eigen::MatrixXd X(pts.size(), 2);
  Eigen::VectorXd y(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    X(i, 0) = pts[i].x_m;
    X(i, 1) = 1.0;
    y(i) = pts[i].y;
  }
  return least_squares(X, y, {"slope", "intercept"});
}

std::vector<std::string> turn_series() { return {"u", "omega", "figure8", "v"}; }

turn::TurnType turn_of_series(std::string_view s) {
  if (const auto t = turn::turn_type_from_name(s)) return *t;
  throw std::invalid_argument(fmt::format("'{}' is not a turn series", s));
}

Fit fit_turn_kinematic(turn::TurnType type, const std::vector<Measurement>& pts, double r) {
  Eigen::MatrixXd X(pts.size(), 2);
  Eigen::VectorXd y(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = turn_path_at(type, r, pts[i].x_m).length_m();
    y(i) = pts[i].y;
  }
  return least_squares(X, y, {"fixed_s", "s_per_m"});
}

Fit fit_joint_kinematic(const std::vector<Measurement>& turns, double r) {
  Eigen::MatrixXd X(turns.size(), 5);
  Eigen::VectorXd y(turns.size());
  for (std::size_t i = 0; i < turns.size(); ++i) {
    const auto b = path::breakdown(turn_path_at(turn_of_series(turns[i].series), r, turns[i].x_m));
    X.row(i) << 1.0, b.forward_straight_m, b.forward_arc_m, b.reverse_m(), static_cast<double>(b.cusps);
    y(i) = turns[i].y;
  }
  return least_squares(X, y, {"lift_lower_s", "s_per_m_travel", "s_per_m_turn", "s_per_m_reverse", "cusp_s"});
}

vehicle::TractorDef tractor_from(const Fit& j, vehicle::TractorDef t) {
  t.lift_lower_s = j.value[0];
  t.travel_speed_m_s = 1.0 / j.value[1];
  t.turn_speed_m_s = 1.0 / j.value[2];
  t.reverse_speed_m_s = 1.0 / j.value[3];
  t.reverse_turn_speed_m_s = t.reverse_speed_m_s;  // the measured turns reverse on straights only
  t.cusp_s = j.value[4];
  return t;
}

}  // namespace tillsim::timing
