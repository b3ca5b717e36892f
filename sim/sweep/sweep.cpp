#include "tillsim/sweep/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <iterator>
#include <map>
#include <optional>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/core/version.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::sweep {

namespace {

using route::OpKind;

bool has(const scenario::SweepDef& d, std::string_view group) {
  return std::find(d.outputs.begin(), d.outputs.end(), group) != d.outputs.end();
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view t) {
  if (t.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(t);
  std::string out = "\"";
  for (char c : t) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// The columns of the output groups, after `reason` (one list, so the header and the empty
/// cells of a skipped row cannot disagree).
std::vector<std::string> result_columns(const scenario::SweepDef& d) {
  std::vector<std::string> c;
  if (has(d, "totals")) c.insert(c.end(), {"method", "total_s"});
  if (has(d, "breakdown")) {
    for (int k = 0; k < route::kOpKinds; ++k) c.push_back(fmt::format("{}_s", route::name(static_cast<OpKind>(k))));
    c.emplace_back("turns");
  }
  if (has(d, "closed_form")) c.insert(c.end(), {"published_s", "exact_s", "repaired_s"});
  if (has(d, "efficiency")) c.insert(c.end(), {"field_efficiency", "capacity_ha_h"});
  if (has(d, "methods"))
    for (const auto* m : plan::methods()) c.push_back(fmt::format("{}_s", m->name()));
  if (has(d, "clearance")) c.insert(c.end(), {"leaving_field", "worst_clearance_m"});
  return c;
}

std::string columns(const scenario::SweepDef& d) {
  std::string h = "point";
  for (const auto& a : d.axes) h += fmt::format(",{}", csv_field(a.key));
  h += ",width_m,length_m,status,reason";
  for (const auto& c : result_columns(d)) h += fmt::format(",{}", c);
  return h + "\n";
}

/// Why a point cannot run, or empty: the geometry first (cheap), then what building and timing
/// the plans finds (the engine throws), then times the model makes negative.
/// "key: message; key: message".
std::string problem_text(const std::vector<core::KeyProblem>& problems) {
  std::string why;
  for (const auto& p : problems) why += fmt::format("{}{}: {}", why.empty() ? "" : "; ", p.key_path, p.message);
  return why;
}

std::string simulate_point(const scenario::Scenario& s, run::RunResult& out) {
  const plan::PlanInput in{s.field, s.tractor, s.implement, s.plan, s.accounting};
  if (const auto problems = plan::check_geometry(in); !problems.empty()) return problem_text(scenario::key_problems(problems));
  try {
    out = run::simulate(s, {.summary_only = true});
  } catch (const run::Unworkable& e) {
    return e.what();
  }
  for (const auto& m : out.methods)
    for (std::size_t i = 0; i < m.records.size(); ++i)
      if (!std::isfinite(m.records[i].duration_s) || m.records[i].duration_s < 0)
        return fmt::format("{}: the time model gives {:g} s for a {} (every time must be finite and ≥ 0)",
                           m.plan.method_name(), m.records[i].duration_s, route::name(m.plan.ops[i].kind));
  return {};
}

}  // namespace

std::vector<std::string_view> values_at(const scenario::SweepDef& d, std::uint64_t point) {
  std::vector<std::string_view> out(d.axes.size());
  for (std::size_t i = d.axes.size(); i-- > 0;) {
    const auto n = d.axes[i].values.size();
    out[i] = d.axes[i].values[point % n];
    point /= n;
  }
  return out;
}

scenario::Scenario scenario_at(const scenario::SweepDef& d, std::uint64_t point, std::vector<core::KeyProblem>* problems) {
  scenario::Scenario s = d.base;
  const auto values = values_at(d, point);
  double ratio = s.field.length_m / s.field.width_m, area = s.field.length_m * s.field.width_m;
  bool shaped = false;
  for (std::size_t i = 0; i < d.axes.size(); ++i) {
    const std::string& key = d.axes[i].key;
    if (key == scenario::kRatioAxis || key == scenario::kAreaAxis) {
      (key == scenario::kRatioAxis ? ratio : area) = *core::parse_number<double>(values[i]);
      shaped = true;
    } else if (const std::string why = scenario::set_key(s, key, values[i]); !why.empty()) {
      throw std::logic_error("sweep value not checked on loading: " + key + ": " + why);
    }
  }
  if (shaped) {
    s.field.width_m = std::sqrt(area / ratio);
    s.field.length_m = ratio * s.field.width_m;
  }
  auto derived = scenario::derive(s);
  if (problems) *problems = std::move(derived);
  return s;
}

std::string sweep_id(const scenario::SweepDef& d) {
  std::string text =
      fmt::format("tillsim {} {}\nbase {}\n", core::version(), core::source_revision(), report::scenario_hash(d.base));
  // Which keys were given decides what is derived (scenario::derive), beyond the values.
  text += "given";
  for (const auto& k : d.base.given) text += " " + k;
  text += "\n";
  for (const auto& a : d.axes) {
    text += fmt::format("axis {}", a.key);
    for (const auto& v : a.values) text += fmt::format(" {}", v);
    text += "\n";
  }
  for (const auto& o : d.outputs) text += fmt::format("output {}\n", o);
  return fmt::format("{:016x}", report::fnv1a64(text));
}

namespace {
/// The first line of every sweep file and part; read_part parses it. The name (free text) comes
/// last, on one line.
std::string id_line(std::string_view id, std::uint64_t points, const Shard& shard, std::string_view name) {
  std::string one_line;
  for (char c : name) one_line += c == '\n' || c == '\r' ? ' ' : c;
  return fmt::format("# tillsim sweep id={} points={}{} name={}\n", id, points,
                     shard.whole() ? std::string() : fmt::format(" shard={}/{}", shard.k, shard.n), one_line);
}
}  // namespace

std::string file_header(const scenario::SweepDef& d, const Shard& shard) {
  return id_line(sweep_id(d), d.points(), shard, d.name) + columns(d);
}

std::string row(const scenario::SweepDef& d, std::uint64_t point) {
  std::vector<core::KeyProblem> problems;
  const scenario::Scenario s = scenario_at(d, point, &problems);
  std::string out;
  auto to = std::back_inserter(out);
  // ",x" with 12 significant digits, or "," alone for no value; formatted in place (no temporaries).
  auto put = [&](std::optional<double> x) { x ? (void)fmt::format_to(to, ",{:.12g}", *x) : out.push_back(','); };
  fmt::format_to(to, "{}", point);
  for (const auto& v : values_at(d, point)) fmt::format_to(to, ",{}", csv_field(v));
  put(s.field.width_m), put(s.field.length_m);
  run::RunResult r;
  if (const std::string why = problems.empty() ? simulate_point(s, r) : problem_text(problems); !why.empty()) {
    fmt::format_to(to, ",skipped,{}{}\n", csv_field(why), std::string(result_columns(d).size(), ','));
    return out;
  }
  const auto& m = r.result();
  out += ",ok,";
  if (has(d, "totals")) fmt::format_to(to, ",{}", m.plan.method_name()), put(m.total_s);
  if (has(d, "breakdown")) {
    for (int k = 0; k < route::kOpKinds; ++k) put(m.time_by_kind_s[k]);
    put(m.count_by_kind[static_cast<int>(OpKind::turn)]);
  }
  if (has(d, "closed_form")) {
    if (const auto& cf = m.closed_form)
      put(cf->published_s), put(cf->exact_s), put(cf->repaired_s);
    else
      out += ",,,";
  }
  if (has(d, "efficiency")) put(m.field_efficiency()), put(m.capacity_ha_h());
  if (has(d, "methods"))
    for (const auto* method : plan::methods()) {
      std::optional<double> t;
      for (const auto& x : r.methods)
        if (x.plan.method == method) t = x.total_s;
      put(t);
    }
  if (has(d, "clearance")) {
    const auto& c = m.clearance;
    if (c.checked) {
      fmt::format_to(to, ",{}", c.leaving);
      put(c.worst_op ? std::optional(c.worst().min_clearance_m) : std::nullopt);
    } else {
      out += ",,";
    }
  }
  out += '\n';
  return out;
}

std::uint64_t run(const scenario::SweepDef& d, const RunOptions& o, const std::function<void(std::string_view)>& sink) {
  const std::uint64_t rows = o.shard.size(d.points());
  if (o.first >= rows) return 0;
  // Rows are computed in blocks by the workers and handed on in block order by this thread; a
  // worker does not run more than `ahead` blocks past the one being written.
  constexpr std::uint64_t kBlock = 16;
  const std::uint64_t blocks = (rows - o.first + kBlock - 1) / kBlock;
  const unsigned jobs = std::max(1u, o.jobs);
  const std::uint64_t ahead = 8ull * jobs;
  std::mutex mu;
  std::condition_variable ready, room;
  std::map<std::uint64_t, std::string> done;
  std::uint64_t next_block = 0, written = 0;
  bool failed = false;
  std::string failure;
  auto stopped = [&] { return o.stop && o.stop->load(); };
  auto work = [&] {
    while (true) {
      std::uint64_t b;
      {
        std::unique_lock lock(mu);
        room.wait(lock, [&] { return next_block >= blocks || failed || stopped() || next_block < written + ahead; });
        if (next_block >= blocks || failed || stopped()) return;
        b = next_block++;
      }
      std::string text;
      try {
        const std::uint64_t from = o.first + b * kBlock, to = std::min(rows, from + kBlock);
        for (std::uint64_t i = from; i < to; ++i) text += row(d, o.shard.point(i));
      } catch (const std::exception& e) {
        const std::lock_guard lock(mu);
        failed = true;
        failure = e.what();
        ready.notify_all();
        room.notify_all();
        return;
      }
      const std::lock_guard lock(mu);
      done.emplace(b, std::move(text));
      ready.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(work);
  std::uint64_t handed = 0;
  while (written < blocks) {
    std::string text;
    {
      std::unique_lock lock(mu);
      // Wake at least every 50 ms to notice a stop request from a signal handler.
      ready.wait_for(lock, std::chrono::milliseconds(50), [&] { return failed || done.count(written) != 0; });
      if (failed) break;
      const auto it = done.find(written);
      if (it == done.end()) {
        if (stopped()) break;
        continue;
      }
      text = std::move(it->second);
      done.erase(it);
      ++written;
      room.notify_all();
    }
    sink(text);
    handed = std::min(rows - o.first, written * kBlock);
    if (o.progress) o.progress(o.first + handed);
    if (stopped()) break;
  }
  {
    const std::lock_guard lock(mu);
    failed = failed || written < blocks;  // tells idle workers to leave
    room.notify_all();
  }
  for (auto& t : pool) t.join();
  if (!failure.empty()) throw std::runtime_error("sweep: " + failure);
  return handed;
}

// ---------------------------------------------------------------------------------------------
// Reading parts back.

namespace {

[[noreturn]] void bad_part(const std::string& path, int line, std::string message) {
  throw core::InputError({{path, line, line > 0 ? 1 : 0, std::move(message)}});
}

/// The value of "key=" in the id line, or empty.
std::string field_of(std::string_view line, std::string_view key) {
  // The name is free text and comes last: other fields are looked for before it.
  if (key != "name") line = line.substr(0, line.find(" name="));
  const std::string k = fmt::format(" {}=", key);
  const auto at = line.find(k);
  if (at == std::string_view::npos) return {};
  const auto from = at + k.size();
  const auto end = key == "name" ? line.size() : line.find(' ', from);
  return std::string(line.substr(from, end == std::string_view::npos ? std::string_view::npos : end - from));
}

}  // namespace

Part read_part(const std::string& path) { return parse_part(path, core::read_input_file(path)); }

Part parse_part(const std::string& path, std::string text) {
  Part p;
  p.path = path;
  p.text = std::move(text);
  const std::string_view t = p.text;
  const auto first_end = t.find('\n');
  const auto second_end = first_end == std::string_view::npos ? first_end : t.find('\n', first_end + 1);
  if (second_end == std::string_view::npos || t.rfind("# tillsim sweep id=", 0) != 0)
    bad_part(path, 1, "not a tillsim sweep file (expected '# tillsim sweep id=…' and a header line)");
  const std::string_view id_line = t.substr(0, first_end);
  p.id = field_of(id_line, "id");
  p.name = field_of(id_line, "name");
  const auto points = core::parse_number<double>(field_of(id_line, "points"));
  if (p.id.size() != 16 || !points || *points < 0 || *points != std::floor(*points))
    bad_part(path, 1, "the id line has no valid id= and points=");
  p.points = static_cast<std::uint64_t>(*points);
  if (const std::string shard = field_of(id_line, "shard"); !shard.empty()) {
    const auto slash = shard.find('/');
    const auto k = core::parse_number<double>(shard.substr(0, slash)), n = core::parse_number<double>(shard.substr(slash + 1));
    if (slash == std::string::npos || !k || !n || *n < 1 || *k < 0 || *k >= *n)
      bad_part(path, 1, fmt::format("the id line has a bad shard= '{}'", shard));
    p.shard = {static_cast<std::uint64_t>(*k), static_cast<std::uint64_t>(*n)};
  }
  p.header_end = second_end + 1;
  // Rows: complete lines only, each the next point of the shard.
  const std::uint64_t expected = p.shard.size(p.points);
  std::size_t at = p.header_end;
  int line = 3;
  while (at < t.size()) {
    const auto end = t.find('\n', at);
    if (end == std::string_view::npos) break;  // a torn last line: dropped, recomputed on resume
    const std::uint64_t i = p.row_ends.size();
    const std::string want = fmt::format("{},", p.shard.point(i));
    if (i >= expected || t.compare(at, want.size(), want) != 0)
      bad_part(path, line,
               i >= expected ? fmt::format("more rows than the {} of this shard", expected)
                             : fmt::format("expected the row of point {} here", p.shard.point(i)));
    p.row_ends.push_back(end + 1);
    at = end + 1;
    ++line;
  }
  return p;
}

std::string merge(const std::vector<Part>& parts) {
  if (parts.empty()) throw core::InputError({{"merge", 0, 0, "no parts given"}});
  const Part& a = parts.front();
  std::vector<const Part*> by_k(a.shard.n, nullptr);
  std::vector<core::Diagnostic> problems;
  auto problem = [&](const Part& p, std::string m) { problems.push_back({p.path, 0, 0, std::move(m)}); };
  for (const Part& p : parts) {
    if (p.id != a.id || p.points != a.points || p.header().substr(p.header().find('\n')) != a.header().substr(a.header().find('\n'))) {
      problem(p, fmt::format("a part of another sweep (id {}, {} points) than {} (id {}, {} points)", p.id, p.points, a.path,
                             a.id, a.points));
      continue;
    }
    if (p.shard.n != a.shard.n) {
      problem(p, fmt::format("shard {}/{}, but {} is shard {}/{}", p.shard.k, p.shard.n, a.path, a.shard.k, a.shard.n));
      continue;
    }
    if (by_k[p.shard.k]) {
      problem(p, fmt::format("shard {}/{} again (also {})", p.shard.k, p.shard.n, by_k[p.shard.k]->path));
      continue;
    }
    by_k[p.shard.k] = &p;
    if (p.row_ends.size() != p.shard.size(p.points))
      problem(p, fmt::format("incomplete: {} of the {} rows of shard {}/{}", p.row_ends.size(), p.shard.size(p.points),
                             p.shard.k, p.shard.n));
  }
  std::string missing;
  for (std::uint64_t k = 0; k < a.shard.n; ++k)
    if (!by_k[k]) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, a.shard.n);
  if (!missing.empty()) problems.push_back({"merge", 0, 0, fmt::format("missing shard {}", missing)});
  if (!problems.empty()) throw core::InputError(std::move(problems));
  // The whole file's id line is the part's without its shard.
  std::string out = id_line(a.id, a.points, Shard{}, a.name) + std::string(a.header().substr(a.header().find('\n') + 1));
  for (std::uint64_t p = 0; p < a.points; ++p) out += by_k[p % a.shard.n]->row(p / a.shard.n);
  return out;
}

}  // namespace tillsim::sweep
