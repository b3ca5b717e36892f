// The Python module `tillsim`: the library's scenarios, runs, worlds, sweeps, closed forms, turns
// and headland searches, for notebooks and scripts. It binds the library, not the command line;
// what it returns equals what the command line writes (summary.json, events.csv, the sweep CSV).

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tillsim/analytic/formulas.hpp"
#include "tillsim/core/csv.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/core/version.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/headland.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/sweep/sweep.hpp"
#include "tillsim/tillsim.hpp"
#include "tillsim/turn/turn_path.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "to_document.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tillsim::python {
namespace {

/// A scenario as loaded, and what stands for its file in outputs and messages.
struct PyScenario {
  scenario::Scenario s;
  std::string source;
};

// tillsim.InputError, made in the module's init. A raw reference, never released: a py::object at
// namespace scope would be released by C++'s exit after the interpreter is gone.
PyObject* input_error_type = nullptr;

/// Raises tillsim.InputError for a file's problems: the first's place and key as attributes, every
/// problem (file, line, column, key, message) in .problems, the CLI's lines as its text.
[[noreturn]] void raise_input_error(const core::InputError& e) {
  py::list problems;
  std::string text;
  for (const auto& d : e.diagnostics()) {
    py::object line = d.line > 0 ? py::object(py::int_(d.line)) : py::object(py::none());
    py::object col = d.col > 0 && d.line > 0 ? py::object(py::int_(d.col)) : py::object(py::none());
    problems.append(py::dict("file"_a = d.file, "line"_a = line, "column"_a = col, "key"_a = d.key, "message"_a = d.message));
    text += (text.empty() ? "" : "\n") + d.str();
  }
  py::object err = py::reinterpret_borrow<py::object>(input_error_type)(text);
  const py::dict first = problems.empty() ? py::dict("file"_a = "", "line"_a = py::none(), "column"_a = py::none(), "key"_a = "",
                                                     "message"_a = text)
                                          : py::dict(problems[0]);
  for (const char* a : {"file", "line", "column", "key", "message"}) err.attr(a) = first[a];
  err.attr("problems") = problems;
  PyErr_SetObject(input_error_type, err.ptr());
  throw py::error_already_set();
}

/// Runs `f`, turning the library's errors into Python's: InputError for a file's problems,
/// ValueError for a bad value given in Python (an override), RuntimeError for a run that cannot be
/// done (no method works the field).
template <class F>
auto guarded(F&& f) {
  try {
    return f();
  } catch (const core::InputError& e) {
    raise_input_error(e);
  } catch (const core::UsageError& e) {
    throw py::value_error(e.what());
  }
}

std::vector<scenario::Override> overrides_of(const py::object& set) {
  std::vector<scenario::Override> out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set)) throw py::type_error("set: must be a dict of key paths to values");
  for (const auto item : py::reinterpret_borrow<py::dict>(set)) {
    if (!py::isinstance<py::str>(item.first)) throw py::type_error("set: its keys must be key paths (str)");
    const auto key = item.first.cast<std::string>();
    out.push_back(guarded([&] { return scenario::make_override(key, to_document(item.second, key)); }));
  }
  return out;
}

void warn_unread(const scenario::Scenario& s) {
  for (const auto& w : scenario::unread_keys_warnings(s))
    PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) == 0 ? void() : throw py::error_already_set();
}

PyScenario load_scenario(const py::object& path, const py::object& set) {
  const auto file = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
  const auto overrides = overrides_of(set);
  PyScenario out{guarded([&] {
                   py::gil_scoped_release free;
                   return scenario::load_file(file, overrides);
                 }),
                 file};
  warn_unread(out.s);
  return out;
}

PyScenario scenario_from_dict(const py::dict& d, const py::object& set, const std::string& name) {
  const scenario::Node root = to_document(d);
  const auto overrides = overrides_of(set);
  PyScenario out{guarded([&] { return scenario::load_document(root, name, overrides); }), name};
  warn_unread(out.s);
  return out;
}

py::module_ numpy() { return py::module_::import("numpy"); }

/// Fixed-width unicode of the longest string in characters (NumPy's "U" wants a width ≥ 1); the
/// texts are UTF-8, so a character is every byte but a continuation byte.
std::string unicode_dtype(const std::vector<std::string>& v) {
  std::size_t n = 1;
  for (const auto& s : v)
    n = std::max(n, static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; })));
  return fmt::format("U{}", n);
}

/// A structured array from named columns, each a NumPy array of its length.
py::object structured(const std::vector<std::pair<std::string, py::object>>& columns, std::size_t rows) {
  py::list dtype;
  for (const auto& c : columns) dtype.append(py::make_tuple(c.first, c.second.attr("dtype")));
  py::object out = numpy().attr("zeros")(rows, "dtype"_a = dtype);
  for (const auto& c : columns) out.attr("__setitem__")(c.first, c.second);
  return out;
}

py::object strings(const std::vector<std::string>& v) { return numpy().attr("array")(v, "dtype"_a = unicode_dtype(v)); }

/// events.csv's columns as a structured array: numbers in full precision (events.csv prints them
/// rounded), clearance_m NaN where the file leaves it empty.
py::object events_array(const run::MethodResult& m) {
  const auto rows = report::event_rows(m);
  const std::size_t n = rows.size();
  std::vector<std::pair<std::string, py::object>> cols;
  const auto ints = [&](const char* name, auto get) {
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(n));
    auto w = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = static_cast<std::int64_t>(get(rows[i]));
    cols.emplace_back(name, a);
  };
  const auto reals = [&](const char* name, auto get) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    auto w = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = get(rows[i]);
    cols.emplace_back(name, a);
  };
  const auto texts = [&](const char* name, auto get) {
    std::vector<std::string> v;
    v.reserve(n);
    for (const auto& r : rows) v.emplace_back(get(r));
    cols.emplace_back(name, strings(v));
  };
  using Row = report::EventRow;
  ints("seq", [](const Row& r) { return r.seq; });
  ints("agent", [](const Row& r) { return r.agent; });
  texts("kind", [](const Row& r) { return r.kind; });
  texts("part", [](const Row& r) { return r.part; });
  reals("start_s", [](const Row& r) { return r.start_s; });
  reals("end_s", [](const Row& r) { return r.end_s; });
  reals("duration_s", [](const Row& r) { return r.duration_s; });
  reals("weight", [](const Row& r) { return r.weight; });
  reals("length_m", [](const Row& r) { return r.length_m; });
  reals("interval_m", [](const Row& r) { return r.interval_m; });
  texts("turn_type", [](const Row& r) { return r.turn_type; });
  ints("section", [](const Row& r) { return r.section; });
  ints("lap", [](const Row& r) { return r.lap; });
  reals("x0_m", [](const Row& r) { return r.x0_m; });
  reals("y0_m", [](const Row& r) { return r.y0_m; });
  reals("x1_m", [](const Row& r) { return r.x1_m; });
  reals("y1_m", [](const Row& r) { return r.y1_m; });
  reals("heading_rad", [](const Row& r) { return r.heading_rad; });
  reals("worked_area_m2", [](const Row& r) { return r.worked_area_m2; });
  reals("clearance_m", [](const Row& r) { return r.clearance_m.value_or(std::nan("")); });
  texts("clearance_bund", [](const Row& r) { return r.clearance_bund; });
  return structured(cols, n);
}

py::object frame_of(const py::object& array) {
  py::module_ pandas;
  try {
    pandas = py::module_::import("pandas");
  } catch (const py::error_already_set&) {
    throw py::import_error("a DataFrame needs pandas (Debian: python3-pandas); the structured array needs only NumPy");
  }
  return pandas.attr("DataFrame")(array);
}

/// One method of a run.
struct PyMethod {
  std::shared_ptr<const run::RunResult> run;
  std::size_t index = 0;
  [[nodiscard]] const run::MethodResult& m() const { return run->methods[index]; }
};

/// A run's result, with the scenario as run (the summary is of it).
struct PyResult {
  std::shared_ptr<const scenario::Scenario> s;
  std::shared_ptr<const run::RunResult> run;
  std::string source;
  std::string hash;
};

py::dict breakdown_dict(const run::MethodResult& m) {
  py::dict d;
  for (const auto& [kind, t] : breakdown_s(m)) d[py::str(kind)] = t;
  return d;
}

PyResult run_scenario(const PyScenario& ps, unsigned jobs) {
  auto s = std::make_shared<scenario::Scenario>(ps.s);
  PyResult out{s, nullptr, ps.source, scenario::scenario_hash(*s)};  // the hash of the scenario as given, as the CLI's
  out.run = guarded([&] {
    py::gil_scoped_release free;
    run::settle_driving_angle(*s, jobs);
    return std::make_shared<const run::RunResult>(run::simulate(*s, {.jobs = jobs}));
  });
  return out;
}

/// A world stepped from Python: it owns its scenario (settled as `run` settles it).
class PyWorld {
 public:
  PyWorld(const PyScenario& ps, unsigned jobs) : s_(std::make_shared<scenario::Scenario>(ps.s)), source_(ps.source) {
    hash_ = scenario::scenario_hash(*s_);
    guarded([&] {
      py::gil_scoped_release free;
      run::settle_driving_angle(*s_, jobs);
      world_ = std::make_unique<World>(*s_, run::Options{.jobs = jobs});
      return 0;
    });
  }
  bool step() {
    py::gil_scoped_release free;
    return world_->step();
  }
  void run() {
    py::gil_scoped_release free;
    world_->run();
  }
  [[nodiscard]] double now_s() const { return world_->now_s(); }
  [[nodiscard]] bool done() const { return world_->done(); }
  PyResult result() {
    if (!world_->done()) throw py::value_error("World.result(): the run is not over; call run() or step() until done");
    return {s_, std::make_shared<const run::RunResult>(world_->result().detail), source_, hash_};
  }

 private:
  std::shared_ptr<scenario::Scenario> s_;
  std::string source_, hash_;
  std::unique_ptr<World> world_;
};

/// A sweep's CSV as a structured array: each column int64 when every value is a whole number,
/// float64 when every value is a number (NaN where empty), else text; so every value is the CSV's.
py::object sweep_rows(const py::object& sweep, unsigned jobs, bool frame) {
  const scenario::SweepDef d = guarded([&] {
    if (py::isinstance<py::dict>(sweep)) return scenario::load_sweep_document(to_document(sweep), "<dict>");
    const auto file = py::str(py::module_::import("os").attr("fspath")(sweep)).cast<std::string>();
    py::gil_scoped_release free;
    return scenario::load_sweep_file(file);
  });
  // The rows are held in memory (as text, then as arrays): a bound checked before any is made.
  constexpr std::uint64_t kMaxRows = 10'000'000;
  if (d.points() > kMaxRows)
    throw py::value_error(fmt::format("the sweep has {} points; sweep() holds its rows in memory, at most {}: run `tillsim sweep "
                                      "FILE --out result.csv` and read the CSV in parts (pandas.read_csv(..., chunksize=...))",
                                      d.points(), kMaxRows));
  const auto names = sweep::column_names(d);
  std::string header;
  for (const auto& n : names) header += (header.empty() ? "" : ",") + n;
  std::string text = header + "\n";
  {
    py::gil_scoped_release free;
    sweep::RunOptions ro;
    ro.jobs = std::max(1U, jobs);
    (void)sweep::run(d, ro, [&](std::string_view rows) { text.append(rows); });
  }
  std::vector<core::Diagnostic> errors;
  const auto table = core::read_csv(text, header, names.size(), "<sweep>", errors);
  if (!errors.empty()) throw std::runtime_error("the sweep's rows could not be read back: " + errors.front().str());
  std::vector<std::pair<std::string, py::object>> cols;
  const std::size_t n = table.rows.size();
  for (std::size_t c = 0; c < names.size(); ++c) {
    bool whole = n > 0, number = n > 0;
    for (const auto& r : table.rows) {
      const auto& t = r.fields[c].text;
      whole = whole && core::parse_number<long long>(t).has_value();
      number = number && (t.empty() || core::parse_number<double>(t).has_value());
    }
    if (whole) {
      py::array_t<std::int64_t> a(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) a.mutable_at(i) = *core::parse_number<long long>(table.rows[i].fields[c].text);
      cols.emplace_back(names[c], a);
    } else if (number) {
      py::array_t<double> a(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const auto& t = table.rows[i].fields[c].text;
        a.mutable_at(i) = t.empty() ? std::nan("") : *core::parse_number<double>(t);
      }
      cols.emplace_back(names[c], a);
    } else {
      std::vector<std::string> v;
      for (const auto& r : table.rows) v.push_back(r.fields[c].text);
      cols.emplace_back(names[c], strings(v));
    }
  }
  py::object out = structured(cols, n);
  return frame ? frame_of(out) : out;
}

py::dict closed_form(double width_m, double length_m, double headland_m, double section_m) {
  const analytic::Coefficients c{};
  const analytic::Layout f{.width_m = width_m, .length_m = length_m, .headland_m = headland_m, .section_m = section_m};
  if (const auto problems = analytic::layout_problems(c, f); !problems.empty()) {
    std::string why;
    for (const auto& p : problems) why += fmt::format("{}{}: {}", why.empty() ? "" : "; ", p.member, p.message);
    throw py::value_error(why);
  }
  const auto totals = [&](analytic::Variant v) {
    const auto t = analytic::method_totals(c, f, v);
    py::dict d;
    for (const auto m : analytic::kAllMethods) d[py::str(std::string(analytic::name(m)) + "_s")] = t[m];
    d["best"] = std::string(analytic::name(t.best));
    return d;
  };
  std::string why;
  const auto published = analytic::published_totals(c, f, &why);
  py::dict out("width_m"_a = width_m, "length_m"_a = length_m, "headland_m"_a = headland_m, "section_m"_a = section_m);
  out["published"] = published ? py::object(py::dict("mixed_s"_a = published->mixed_s, "semi_continuous_s"_a = published->semi_continuous_s,
                                                     "best"_a = std::string(analytic::name(published->best))))
                               : py::object(py::none());
  out["published_note"] = why;
  out["exact"] = totals(analytic::Variant::exact);
  out["repaired"] = totals(analytic::Variant::repaired);
  return out;
}

py::dict turn_path(const std::string& type, double radius_m, double interval_m, double step_m) {
  if (!(radius_m > 0) || !std::isfinite(radius_m)) throw py::value_error("radius_m: must be a finite number > 0");
  if (!(interval_m >= 0) || !std::isfinite(interval_m)) throw py::value_error("interval_m: must be a finite number ≥ 0");
  if (!(step_m >= 1e-4) || !std::isfinite(step_m)) throw py::value_error("step_m: must be a finite number ≥ 0.0001");
  std::optional<path::Path> p;
  double x = interval_m;
  if (const auto c = turn::corner_turn_from_name(type)) {
    p = turn::corner_turn_path(*c, radius_m);
    x = 0.0;  // a corner has no interval
  } else if (const auto t = turn::turn_type_from_name(type)) {
    std::string why;
    p = turn::local_turn_path(*t, radius_m, interval_m, &why);
    if (!p) throw py::value_error("interval_m: " + why);
  } else {
    std::string names;
    for (auto t : turn::kTurnTypes) names += (names.empty() ? "" : ", ") + std::string(turn::name(t));
    for (auto c : turn::kCornerTurns) names += ", " + std::string(turn::name(c));
    throw py::value_error(fmt::format("type: must be one of {} (got '{}')", names, type));
  }
  const double length_m = p->length_m();
  const auto samples = static_cast<std::size_t>(std::ceil(length_m / step_m)) + 1;
  if (samples > 10'000'000) throw py::value_error("step_m: more than 10⁷ samples; give a larger step");
  py::array_t<double> xs(static_cast<py::ssize_t>(samples)), ys(static_cast<py::ssize_t>(samples)), hs(static_cast<py::ssize_t>(samples)),
      ss(static_cast<py::ssize_t>(samples));
  for (std::size_t i = 0; i < samples; ++i) {
    const double s = std::min(length_m, static_cast<double>(i) * step_m);
    const auto pose = p->at(s);
    ss.mutable_at(i) = s;
    xs.mutable_at(i) = pose.p.x();
    ys.mutable_at(i) = pose.p.y();
    hs.mutable_at(i) = pose.heading_rad;
  }
  const auto m = turn::measure(*p, x);
  return py::dict("type"_a = type, "radius_m"_a = radius_m, "interval_m"_a = x, "length_m"_a = m.length_m, "forward_m"_a = m.forward_m,
                  "reverse_m"_a = m.reverse_m, "cusps"_a = m.cusps, "depth_m"_a = m.depth_m, "bulge_m"_a = m.bulge_m, "s_m"_a = ss,
                  "x_m"_a = xs, "y_m"_a = ys, "heading_rad"_a = hs);
}

py::dict headland(const PyScenario& ps, const std::optional<std::string>& method) {
  const run::HeadlandSearch h = guarded([&] {
    py::gil_scoped_release free;
    return run::find_min_headland(ps.s, method);
  });
  py::list methods;
  for (const auto& a : h.methods)
    methods.append(py::dict("method"_a = a.method, "min_headland_m"_a = a.min_headland_m, "total_s_at_min"_a = a.total_s_at_min,
                            "limiting_operation"_a = a.limiting_operation, "fails_again_at_m"_a = a.fails_again_at_m,
                            "reason"_a = a.reason));
  return py::dict("from_m"_a = h.from_m, "bound_why"_a = h.bound_why, "to_m"_a = h.to_m, "widths"_a = h.widths, "methods"_a = methods);
}

py::object summary_of(const PyResult& r) {
  const std::string text = report::summary_json(*r.s, *r.run, {r.source, r.hash});
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace
}  // namespace tillsim::python

PYBIND11_MODULE(tillsim, m) {
  using namespace tillsim;
  using namespace tillsim::python;
  m.doc() = "tillsim: a discrete-event simulator of tractor tillage (the plowing-time model of Ong & Lee, and more)";
  m.attr("__version__") = std::string(core::version());

  input_error_type = PyErr_NewExceptionWithDoc(
      "tillsim.InputError",
      "Every problem of a scenario or sweep at once. Attributes of the first problem: file, line, column (None when "
      "unknown, as for a dict), key (the dotted key, '' when it is not one key's), message; every problem as a dict in "
      "problems.",
      PyExc_ValueError, nullptr);
  if (!input_error_type) throw py::error_already_set();
  m.attr("InputError") = py::reinterpret_borrow<py::object>(input_error_type);

  py::class_<PyScenario>(m, "Scenario", "A scenario as loaded and checked: the field, the machine, the plan and the time model.")
      .def_property_readonly("source", [](const PyScenario& s) { return s.source; }, "The file it was read from, or the dict's name")
      .def_property_readonly("name", [](const PyScenario& s) { return s.s.name; })
      .def_property_readonly("hash", [](const PyScenario& s) { return scenario::scenario_hash(s.s); },
                             "FNV-1a 64 of the scenario as resolved, as summary.json's scenario_hash")
      .def("to_dict", [](const PyScenario& s) { return py::module_::import("json").attr("loads")(scenario::echo_json(s.s)); },
           "Every key with its value (defaults applied), nested as the YAML file is")
      .def("__repr__", [](const PyScenario& s) { return fmt::format("<tillsim.Scenario '{}' from {}>", s.s.name, s.source); });

  py::class_<PyMethod>(m, "Method", "One peripheral method as simulated.")
      .def_property_readonly("method", [](const PyMethod& p) { return std::string(p.m().plan.method->name()); })
      .def_property_readonly("total_s", [](const PyMethod& p) { return p.m().total_s; })
      .def_property_readonly("breakdown_s", [](const PyMethod& p) { return breakdown_dict(p.m()); })
      .def_property_readonly("field_efficiency", [](const PyMethod& p) { return p.m().field_efficiency(); })
      .def_property_readonly("events", [](const PyMethod& p) { return events_array(p.m()); }, "events.csv's rows, a NumPy structured array")
      .def("events_frame", [](const PyMethod& p) { return frame_of(events_array(p.m())); }, "events as a pandas DataFrame")
      .def("__repr__", [](const PyMethod& p) { return fmt::format("<tillsim.Method {} total {:.2f} s>", p.m().plan.method->name(), p.m().total_s); });

  py::class_<PyResult>(m, "Result", "What a run came to: the chosen method and every method simulated.")
      .def_property_readonly("method", [](const PyResult& r) { return std::string(r.run->result().plan.method->name()); })
      .def_property_readonly("total_s", [](const PyResult& r) { return r.run->result().total_s; })
      .def_property_readonly("breakdown_s", [](const PyResult& r) { return breakdown_dict(r.run->result()); })
      .def_property_readonly("methods",
                             [](const PyResult& r) {
                               py::dict d;
                               for (std::size_t i = 0; i < r.run->methods.size(); ++i)
                                 d[py::str(std::string(r.run->methods[i].plan.method->name()))] = PyMethod{r.run, i};
                               return d;
                             },
                             "Every method simulated, by name (all four for plan.peripheral: best)")
      .def_property_readonly("summary", &summary_of, "summary.json as a dict")
      .def_property_readonly("events", [](const PyResult& r) { return events_array(r.run->result()); },
                             "The chosen method's events.csv rows, a NumPy structured array")
      .def("events_frame", [](const PyResult& r) { return frame_of(events_array(r.run->result())); }, "events as a pandas DataFrame")
      .def("__repr__", [](const PyResult& r) {
        return fmt::format("<tillsim.Result {} total {:.2f} s>", r.run->result().plan.method->name(), r.run->result().total_s);
      });

  py::class_<PyWorld>(m, "World", "A scenario's world, stepped by hand or run to its end.")
      .def(py::init<const PyScenario&, unsigned>(), "scenario"_a, "jobs"_a = 1)
      .def("step", &PyWorld::step, "Fires the next event; False when the run is over")
      .def("run", &PyWorld::run, "Runs to the end")
      .def_property_readonly("now_s", &PyWorld::now_s, "The clock, s")
      .def_property_readonly("done", &PyWorld::done)
      .def("result", &PyWorld::result, "The result, once done");

  m.def("load_scenario", &python::load_scenario, "path"_a, "set"_a = py::none(),
        "Reads and checks a scenario file; `set` maps key paths to values, as --set does");
  m.def("scenario_from_dict", &python::scenario_from_dict, "d"_a, "set"_a = py::none(), "name"_a = "<dict>",
        "A scenario from a dict of the YAML file's keys, checked as the file is");
  m.def("run", &python::run_scenario, "scenario"_a, "jobs"_a = 1, "Simulates a scenario (the GIL released); replications on `jobs` threads");
  m.def("sweep", &python::sweep_rows, "sweep"_a, "jobs"_a = 1, "frame"_a = false,
        "Runs a sweep (a file or a dict) on `jobs` threads: its rows as a NumPy structured array, or a DataFrame with frame=True");
  m.def("closed_form", &python::closed_form, "width_m"_a = 50.0, "length_m"_a = 200.0, "headland_m"_a = 7.0, "section_m"_a = 7.0,
        "The paper's closed forms (published, exact, repaired) of every method for a rectangular field");
  m.def("turn", &python::turn_path, "type"_a, "radius_m"_a = 2.65, "interval_m"_a = 0.7, "step_m"_a = 0.05,
        "One turn's path (x_m, y_m, heading_rad sampled every step_m) and its measures");
  m.def("headland", &python::headland, "scenario"_a, "method"_a = py::none(), "The narrowest headland each method's plan fits");
}
