#include "tillsim/sweep/sweep.hpp"
#include "tillsim/core/hash.hpp"
#include "tillsim/scenario/echo.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <iterator>
#include <map>
#include <optional>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/core/version.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/part_files.hpp"

namespace tillsim::sweep {

namespace {

using route::OpKind;

bool has(const scenario::SweepDef& d, std::string_view group) {
  return std::find(d.outputs.begin(), d.outputs.end(), group) != d.outputs.end();
}

/// The columns of the output groups, after `reason` (one list, so the header and the empty
/// cells of a skipped row cannot disagree).
std::vector<std::string> result_columns(const scenario::SweepDef& d) {
  std::vector<std::string> c;
  if (has(d, "totals")) c.insert(c.end(), {"method", "total_s", "total_h", "h_per_ha"});
  if (has(d, "breakdown")) {
    for (int k = 0; k < route::kOpKinds; ++k) c.push_back(fmt::format("{}_s", route::name(static_cast<OpKind>(k))));
    c.emplace_back("turns");
  }
  if (has(d, "closed_form")) c.insert(c.end(), {"published_s", "exact_s", "repaired_s"});
  if (has(d, "efficiency")) c.insert(c.end(), {"field_efficiency", "capacity_ha_h"});
  if (has(d, "methods"))
    for (const auto* m : plan::methods()) c.push_back(fmt::format("{}_s", m->name()));
  if (has(d, "clearance")) {
    c.insert(c.end(), {"leaving_field", "worst_clearance_m"});
    if (has(d, "methods"))
      for (const auto* m : plan::methods())
        c.push_back(fmt::format("{}_leaving_field", m->name())), c.push_back(fmt::format("{}_worst_clearance_m", m->name()));
  }
  if (has(d, "replications")) {
    c.insert(c.end(), {"mean_s", "sd_s", "p05_s", "p50_s", "p95_s"});
    for (const auto* m : plan::methods()) c.push_back(fmt::format("{}_p_fastest", m->name()));
  }
  return c;
}

/// The reason of a skipped row as one CSV line's field: line breaks become spaces, and a reason
/// longer than kMaxReasonBytes is cut at a character boundary with "…" (rows stay short enough
/// to be read back).
std::string reason_field(std::string why) {
  for (char& c : why)
    if (c == '\n' || c == '\r') c = ' ';
  if (why.size() > kMaxReasonBytes) {
    std::size_t cut = kMaxReasonBytes - 3;
    while (cut > 0 && (static_cast<unsigned char>(why[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 sequence
    why = why.substr(0, cut) + "…";
  }
  return csv_field(why);
}

/// Why a point cannot run, or empty: the geometry first (cheap), then what building and timing
/// the plans finds (the engine throws), then times the model makes negative.
/// "key: message; key: message".
std::string problem_text(const std::vector<core::KeyProblem>& problems) {
  std::string why;
  for (const auto& p : problems) why += fmt::format("{}{}: {}", why.empty() ? "" : "; ", p.key_path, p.message);
  return why;
}

std::string simulate_point(const scenario::Scenario& s, bool replicate, run::RunResult& out) {
  const plan::PlanInput in{s.field, s.tractor, s.implement, s.plan, s.accounting, s.clearance.margin_m};
  if (const auto problems = plan::check_geometry(in); !problems.empty()) return problem_text(scenario::key_problems(s, problems));
  try {
    // The points run in parallel already: a point's replications run on its own thread.
    out = run::simulate(s, {.summary_only = true, .replicate = replicate, .jobs = 1});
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

std::optional<Shard> parse_shard(std::string_view t) {
  const auto slash = t.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  std::uint64_t k = 0, n = 0;
  const auto a = std::from_chars(t.data(), t.data() + slash, k);
  const auto b = std::from_chars(t.data() + slash + 1, t.data() + t.size(), n);
  if (a.ec != std::errc() || a.ptr != t.data() + slash || b.ec != std::errc() || b.ptr != t.data() + t.size() || n < 1 || k >= n ||
      n > kMaxShards)
    return std::nullopt;
  return Shard{k, n};
}

std::filesystem::path part_path(const std::filesystem::path& out, const Shard& s) {
  if (s.whole()) return out;
  return out.parent_path() / fmt::format("{}.part-{}-of-{}{}", out.stem().string(), s.k, s.n, out.extension().string());
}

std::string csv_field(std::string_view t) {
  if (t.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(t);
  std::string out = "\"";
  for (char c : t) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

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
    if (key == scenario::kRatioAxis || key == scenario::kAreaAxis || key == scenario::kAreaHaAxis) {
      const double x = *core::parse_number<double>(values[i]);
      (key == scenario::kRatioAxis ? ratio : area) = key == scenario::kAreaHaAxis ? x * 1e4 : x;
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
      fmt::format("tillsim {} {}\nbase {}\n", core::version(), core::source_revision(), scenario::scenario_hash(d.base));
  // Which keys were given decides what is derived (scenario::derive), beyond the values.
  text += "given";
  for (const auto& k : scenario::given_paths(d.base)) text += " " + k;
  text += "\n";
  for (const auto& a : d.axes) {
    text += fmt::format("axis {}", a.key);
    for (const auto& v : a.values) text += fmt::format(" {}", v);
    text += "\n";
  }
  for (const auto& o : d.outputs) text += fmt::format("output {}\n", o);
  return fmt::format("{:016x}", core::fnv1a64(text));
}

std::vector<std::string> column_names(const scenario::SweepDef& d) {
  std::vector<std::string> c{"point"};
  for (const auto& a : d.axes) c.push_back(a.key);
  c.insert(c.end(), {"width_m", "length_m", "status", "reason"});
  const auto results = result_columns(d);
  c.insert(c.end(), results.begin(), results.end());
  return c;
}

std::string row(const scenario::SweepDef& d, std::uint64_t point) {
  std::vector<core::KeyProblem> problems;
  const scenario::Scenario s = scenario_at(d, point, &problems);
  std::string out;
  auto to = std::back_inserter(out);
  // ",x" with 12 significant digits, or "," alone for no value; formatted in place (no temporaries),
  // by formats compiled with the program rather than parsed at every value.
  auto put = [&](std::optional<double> x) { x ? (void)fmt::format_to(to, FMT_COMPILE(",{:.12g}"), *x) : out.push_back(','); };
  fmt::format_to(to, FMT_COMPILE("{}"), point);
  for (const auto& v : values_at(d, point)) fmt::format_to(to, FMT_COMPILE(",{}"), csv_field(v));
  put(s.field.width_m), put(s.field.length_m);
  run::RunResult r;
  if (std::string why = problems.empty() ? simulate_point(s, has(d, "replications"), r) : problem_text(problems); !why.empty()) {
    fmt::format_to(to, ",skipped,{}{}\n", reason_field(std::move(why)), std::string(result_columns(d).size(), ','));
    return out;
  }
  const auto& m = r.result();
  out += ",ok,";
  if (has(d, "totals")) {
    // Hours, and hours per hectare of the whole field (W · L), beside the seconds.
    const double area_ha = s.field.width_m * s.field.length_m / 1e4;
    fmt::format_to(to, FMT_COMPILE(",{}"), m.plan.method_name()), put(m.total_s), put(m.total_s / 3600), put(m.total_s / 3600 / area_ha);
  }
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
  // Each method's result, when it ran.
  auto result_of = [&r](const plan::PeripheralMethod* method) -> const run::MethodResult* {
    for (const auto& x : r.methods)
      if (x.plan.method == method) return &x;
    return nullptr;
  };
  if (has(d, "methods"))
    for (const auto* method : plan::methods()) {
      const auto* x = result_of(method);
      put(x ? std::optional(x->total_s) : std::nullopt);
    }
  if (has(d, "clearance")) {
    auto clearance = [&](const run::MethodResult* x) {
      if (x && x->clearance.checked) {
        fmt::format_to(to, FMT_COMPILE(",{}"), x->clearance.leaving);
        put(x->clearance.worst_op ? std::optional(x->clearance.worst().min_clearance_m) : std::nullopt);
      } else {
        out += ",,";
      }
    };
    clearance(&m);
    if (has(d, "methods"))
      for (const auto* method : plan::methods()) clearance(result_of(method));
  }
  if (has(d, "replications")) {
    const auto& t = m.replications->total;
    put(t.mean_s), put(t.sd_s), put(t.p05_s), put(t.p50_s), put(t.p95_s);
    for (const auto* method : plan::methods()) {
      const auto* x = result_of(method);
      put(x ? std::optional(x->replications->p_fastest) : std::nullopt);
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
  // No more workers than blocks: a worker more would have nothing to do.
  const auto jobs = static_cast<unsigned>(std::min<std::uint64_t>(std::max(1u, o.jobs), blocks));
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
  // Every way out stops the workers and joins them, an exception from the sink or from making a
  // thread included: a std::thread destroyed while it runs ends the process.
  const auto stop_workers = [&] {
    {
      const std::lock_guard lock(mu);
      failed = failed || written < blocks;  // tells idle workers to leave
      room.notify_all();
    }
    for (auto& t : pool) t.join();
  };
  std::uint64_t handed = 0;
  try {
    for (unsigned j = 0; j < jobs; ++j) {
      try {
        pool.emplace_back(work);
      } catch (const std::system_error&) {
        if (pool.empty()) throw;
        break;  // the system's limit on threads or memory: the workers made do the rest
      }
    }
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
  } catch (...) {
    stop_workers();
    throw;
  }
  stop_workers();
  if (!failure.empty()) throw std::runtime_error("sweep: " + failure);
  return handed;
}

}  // namespace tillsim::sweep
