#include "cli/analysis_commands.hpp"

#include "analysis/attractor.hpp"
#include "analysis/lyapunov.hpp"
#include "analysis/response_analysis.hpp"
#include "analysis/tank_acceleration.hpp"
#include "io/hdf5_handle.hpp"
#include "sweep/boundary_search.hpp"
#include "sweep/sweep_command.hpp"
#include "sweep/sweep_grid.hpp"
#include "viz/viz_scripts.hpp"

#include <sloshwing/detail/suggest.hpp>
#include <sloshwing/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <thread>

namespace sloshwing::cli {
namespace fs = std::filesystem;

struct AnalysisCommands::Options {
  CLI::App *analyze = nullptr, *sweep = nullptr, *boundary = nullptr;
  // analyze
  std::string history, high_start;
  std::vector<std::string> quantities;
  double skip = 0.25;
  double until = INFINITY;  // analyze --until: reference periods
  bool lyapunov = false, plot = false;
  int embedding = 3;
  // sweep and boundary
  std::string case_path, out_dir;
  std::vector<std::string> vary, overrides, plugin_path;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::string machs, speeds, speed_key = "structure.speed_index", mach_key = "reference.mach",
                             high_start_assignment;  // boundary --high-start
  double tolerance = 1e-3;
  int scan = 5, max_runs = 30;
};

namespace {

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(SourceLocation{option + " " + text, 0}, "", "'" + item + "' is not a number");
    }
  }
  return values;
}

fs::path default_out(const std::string& case_path, const char* suffix) {
  return fs::path("output") / (fs::path(case_path).stem().string() + suffix);
}

sweep::SweepOptions sweep_options(const AnalysisCommands::Options& o, const char* suffix) {
  sweep::SweepOptions s;
  s.case_path = o.case_path;
  s.out_dir = o.out_dir.empty() ? default_out(o.case_path, suffix) : fs::path(o.out_dir);
  s.overrides = o.overrides;
  s.plugin_path = o.plugin_path;
  s.jobs = o.jobs;
  for (const auto& v : o.vary) s.axes.push_back(sweep::parse_vary(v));
  return s;
}

// The rows of an earlier table in `file` whose first column (the Mach number) is none of `machs`,
// when the file has `header`: searches at other Mach numbers into the same folder add to the
// tables instead of replacing them.
std::string rows_of_other_machs(const fs::path& file, const std::string& header,
                                const std::vector<std::string>& machs) {
  std::ifstream in(file);
  std::string line, kept;
  if (!std::getline(in, line) || line != header) return kept;
  while (std::getline(in, line)) {
    const std::string mach = line.substr(0, line.find(','));
    if (std::find(machs.begin(), machs.end(), mach) == machs.end()) kept += line + "\n";
  }
  return kept;
}

// A free-text field of a CSV row: quoted when it holds a comma or a quote (RFC 4180), as the
// diagnostics of stopped runs do.
std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// boundary.csv: one row per Mach number; runs.csv: every run the searches made, classified.
void write_boundary_tables(const fs::path& dir, const std::vector<sweep::BoundaryPoint>& points,
                           const std::string& speed_key) {
  auto value = [](double v) { return std::isfinite(v) ? sweep::format_value(v) : std::string(); };
  auto mach_name = [](double m) { return std::isnan(m) ? std::string("case") : sweep::format_value(m); };
  const fs::path csv = dir / "boundary.csv", runs_csv = dir / "runs.csv";
  const std::string header =
      "mach,found,speed_index,band_end,crossing,frequency,lco_amplitudes,evaluations,problem,rests_on_stopped";
  const std::string runs_header =
      "mach,speed_index,response,shape,growth_rate,frequency,amplitude,peak,envelope_period,problem,both_starts,band_"
      "low,"
      "band_high";
  std::vector<std::string> machs;
  for (const auto& p : points) machs.push_back(value(p.mach));
  const std::string earlier = rows_of_other_machs(csv, header, machs);
  const std::string earlier_runs = rows_of_other_machs(runs_csv, runs_header, machs);
  std::ofstream out(csv), runs(runs_csv);
  out << header << "\n" << earlier;
  runs << runs_header << "\n" << earlier_runs;
  for (const auto& p : points) {
    // The limit cycles' amplitudes by speed, "speed:amplitude" separated by spaces.
    std::vector<const sweep::RunVerdict*> sorted;
    for (const auto& r : p.runs) sorted.push_back(&r);
    std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->speed < b->speed; });
    std::string cycles;
    for (const auto* r : sorted)
      if (r->kind == analysis::ResponseKind::limit_cycle)
        cycles += (cycles.empty() ? "" : " ") + sweep::format_value(r->speed) + ":" + sweep::format_value(r->amplitude);
    const char* crossing = !p.found ? "" : p.soft ? "soft" : "hard";
    out << value(p.mach) << "," << int(p.found) << "," << (p.found ? value(p.speed) : "") << ","
        << (p.found ? value(p.band_end) : "") << "," << crossing << "," << (p.found ? value(p.frequency) : "") << ","
        << cycles << "," << p.evaluations << "," << csv_text(p.problem) << "," << int(p.rests_on_stopped) << "\n";
    for (const auto* r : sorted)
      runs << value(p.mach) << "," << value(r->speed) << "," << analysis::response_kind_name(r->kind) << ","
           << analysis::cycle_shape_name(r->shape) << "," << value(r->growth) << "," << value(r->frequency) << ","
           << value(r->amplitude) << "," << value(r->peak) << ","
           << (r->envelope_period > 0 ? value(r->envelope_period) : "") << "," << csv_text(r->problem) << ","
           << r->both_starts << "," << value(r->band_low) << "," << value(r->band_high) << "\n";
    const std::string m = mach_name(p.mach);
    if (!p.found) {
      std::printf("Mach %-6s no boundary: %s\n", m.c_str(), p.problem.c_str());
      continue;
    }
    std::printf("Mach %-6s onset at %s = %.6g (response frequency %.4g rad/s), %d runs\n", m.c_str(), speed_key.c_str(),
                p.speed, p.frequency, p.evaluations);
    if (!p.problem.empty() && std::isfinite(p.band_end))
      std::printf("Mach %-6s note: %s\n", m.c_str(), p.problem.c_str());
    if (p.rests_on_stopped)
      std::printf(
          "Mach %-6s note: the boundary rests on a run that stopped before its end (see runs.csv): it left "
          "the small amplitudes, but how it grew is not known\n",
          m.c_str());
    if (!p.soft)
      std::printf("Mach %-6s hard crossing: no limit cycles between decay and growth\n", m.c_str());
    else if (std::isfinite(p.band_end))
      std::printf("Mach %-6s limit cycles up to %s = %.6g, growth beyond; amplitudes %s\n", m.c_str(),
                  speed_key.c_str(), p.band_end, cycles.c_str());
    else
      std::printf("Mach %-6s %s; amplitudes %s\n", m.c_str(), p.problem.c_str(), cycles.c_str());
  }
  std::printf("written: %s and %s\n", csv.string().c_str(), runs_csv.string().c_str());
}

int boundary(const AnalysisCommands::Options& o) {
  const sweep::SweepOptions run = sweep_options(o, "_boundary");
  sweep::BoundaryOptions b;
  b.speed_key = o.speed_key;
  b.mach_key = o.mach_key;
  if (!o.machs.empty()) b.machs = parse_list(o.machs, "--mach");
  const auto range = parse_list(o.speeds, "--vf");
  if (range.size() != 2 || !(range[0] < range[1]))
    throw InputError(SourceLocation{"--vf " + o.speeds, 0}, "", "expected low,high with low < high");
  b.speed_low = range[0];
  b.speed_high = range[1];
  b.tolerance = o.tolerance;
  b.scan_points = o.scan;
  b.max_evaluations = o.max_runs;
  if (!o.high_start_assignment.empty() && o.high_start_assignment.find('=') == std::string::npos)
    throw InputError(SourceLocation{"--high-start " + o.high_start_assignment, 0}, "", "expected table.key=value");
  b.high_start = o.high_start_assignment;
  fs::create_directories(run.out_dir);
  const auto points = sweep::find_boundary(run, b);
  write_boundary_tables(run.out_dir, points, b.speed_key);
  if (o.plot) run_viz_script("plot_boundary.py", {(run.out_dir / "boundary.csv").string()}, "boundary --plot");
  return 0;
}

void print_spectrum(const analysis::QuantityResponse& q) {
  if (q.peaks.empty()) return;
  std::printf("  %s: dominant frequencies [rad/s] (amplitude):", q.name.c_str());
  for (const auto& p : q.peaks) std::printf(" %.4g (%.3g)", p.frequency, p.amplitude);
  std::printf("\n");
  if (q.beating.beating)
    std::printf("  %s: beating: %.4g and %.4g rad/s, envelope period %.4g s\n", q.name.c_str(),
                q.beating.first.frequency, q.beating.second.frequency, q.beating.envelope_period);
}

void print_tank_acceleration(const std::string& history, double skip, double until) {
  const auto a = analysis::tank_acceleration_of_run(history, skip, until);
  if (!a.known) return;
  std::printf(
      "tank (the fuel's centre at rest), in the window: peak acceleration %.3g g; peak downward acceleration "
      "along the floor's normal %.3g of gravity's component",
      a.value.peak_g, a.value.peak_floor_ratio);
  if (a.value.lift_offs > 0)
    std::printf(", above it %d times, first at t = %.4g s (the fuel can leave the floor)\n", a.value.lift_offs,
                a.value.first_lift_off);
  else
    std::printf(" (the fuel stays pressed to the floor)\n");
}

// How a history was made, from its attributes (io/history_file.hpp): the step of its first row (0,
// or later for a partial history: a run restarted into a directory without the history of the
// steps before), the --set assignments, and a line per restart that continued it. A history
// written before these attributes existed has none of them.
struct HistoryMaking {
  long first_step = 0;
  std::string overrides;  // one per line
  std::string restarts;   // one per line
};

HistoryMaking making_of(const std::string& history) {
  return io::read_history_file(history, [&] {
    HistoryMaking m;
    const io::Handle f = io::open_file(history, false);
    const io::Handle root = io::open_group(f.get(), "/");
    if (io::attribute_exists(root.get(), "case_overrides"))
      m.overrides = io::read_string_attribute(root.get(), "case_overrides");
    if (io::attribute_exists(root.get(), "restarts")) m.restarts = io::read_string_attribute(root.get(), "restarts");
    if (!io::link_exists(f.get(), "history")) return m;
    const io::Handle h = io::open_group(f.get(), "history");
    if (io::attribute_exists(h.get(), "first_step"))
      m.first_step = static_cast<long>(io::read_double_attribute(h.get(), "first_step"));
    return m;
  });
}

void print_making(const HistoryMaking& m) {
  if (!m.overrides.empty()) {
    std::vector<std::string> sets;
    std::istringstream lines(m.overrides);
    for (std::string line; std::getline(lines, line);) sets.push_back(line);
    std::printf("made with --set %s\n", detail::join(sets, " --set ").c_str());
  }
  std::istringstream restarts(m.restarts);
  for (std::string line; std::getline(restarts, line);) std::printf("continued from %s\n", line.c_str());
  if (m.first_step > 0)
    std::printf(
        "note: the history is partial: it starts at step %ld, after the restart step of a run restarted into a "
        "directory without the earlier history, so it holds neither the initial state nor the steps before\n",
        m.first_step);
}

// `period`: the history's reference period (NaN when it has none); `rows`: those analysed (fewer
// than the history's when --until cut it).
void print_lyapunov(const AnalysisCommands::Options& o, const analysis::QuantityResponse& q, double period,
                    std::size_t rows) {
  // On the response after the transient, with the history's own (uniform) step.
  analysis::LyapunovOptions l;
  l.embedding_dimension = o.embedding;
  auto series = analysis::read_history_series(o.history, q.name);
  series.t.resize(std::min(rows, series.t.size()));
  series.y.resize(series.t.size());
  const std::size_t from = std::size_t(o.skip * double(series.t.size()));
  std::vector<double> x(series.y.begin() + long(from), series.y.end());
  const double dt = (series.t.back() - series.t[from]) / double(x.size() - 1);
  const auto e = analysis::largest_lyapunov_exponent(x, dt, l);
  std::printf("largest Lyapunov exponent of %s (embedding %d, delay %d samples, Theiler window %d): ", q.name.c_str(),
              o.embedding, e.delay, e.min_separation);
  if (!e.log_linear) {
    std::printf("NC (non-chaotic): %s\n", e.verdict.c_str());
    return;
  }
  // The paper's unit of time is tau = omega_alpha t (its figures' time axis), so per unit tau the
  // exponent is the one per second over omega_alpha = 2 pi / reference period.
  std::printf("%.6g 1/s", e.exponent);
  if (std::isfinite(period))
    std::printf(" = %.4g per unit tau = omega_alpha t", e.exponent * period / (2 * std::numbers::pi));
  std::printf("; %s\n", e.verdict.c_str());
  if (q.kind == analysis::ResponseKind::growing)
    std::printf(
        "  (the response grows: nearby states part at its growth rate, %.4g 1/s, whether or not it is "
        "chaotic)\n",
        q.rms_growth);
}

void print_responses(const analysis::ResponseSummary& summary) {
  std::printf("%-22s %-13s %-10s %-9s %14s %14s %16s %12s %12s\n", "quantity", "response", "reached", "shape",
              "growth [1/s]", "damping ratio", "frequency [r/s]", "amplitude", "peak");
  for (const auto& q : summary.quantities) {
    std::printf("%-22s %-13s %-10s %-9s %14.6g %14.6g %16.6g %12.6g %12.6g\n", q.name.c_str(),
                analysis::response_kind_name(q.kind), analysis::approach_name(q.approach),
                analysis::cycle_shape_name(q.shape), q.rms_growth, q.fit.damping_ratio, q.fit.frequency, q.amplitude,
                q.peak);
    if (q.kind == analysis::ResponseKind::stopped)
      std::printf("  %s; up to the stop the record was %s\n", analysis::describe_stop(q, summary).c_str(),
                  analysis::response_kind_name(q.before_stop));
    if (std::isfinite(q.settled_from)) {
      std::printf("  %s: holds still from t = %.4g s", q.name.c_str(), q.settled_from);
      if (std::isfinite(summary.reference_period) && summary.reference_period > 0)
        std::printf(" (period %.3g)", q.settled_from / summary.reference_period);
      std::printf(" to the end\n");
    }
    if (!q.problem.empty()) std::printf("  (%s)\n", q.problem.c_str());
    if (!q.fit.valid) std::printf("  (extrema fit: %s)\n", q.fit.problem.c_str());
  }
}

// The verdict of the two starts together (analysis/attractor.hpp), quantity by quantity.
void print_attractors(const analysis::ResponseSummary& small, const analysis::ResponseSummary& high) {
  std::printf("with the high start %s:\n", high.file.string().c_str());
  print_responses(high);
  for (std::size_t i = 0; i < small.quantities.size() && i < high.quantities.size(); ++i) {
    const auto v = analysis::classify_attractor(small.quantities[i], high.quantities[i], small.reference_period);
    std::printf("%s from both starts: %s", small.quantities[i].name.c_str(), analysis::attractor_kind_name(v.kind));
    if (v.kind == analysis::AttractorKind::limit_cycle || v.kind == analysis::AttractorKind::bistable)
      std::printf(", amplitude band %.4g to %.4g", v.band_low, v.band_high);
    if (v.second_cycle > 0) std::printf(", a second cycle at %.4g", v.second_cycle);
    std::printf("\n  (%s)\n", v.evidence.c_str());
    if (!v.note.empty()) std::printf("  %s\n", v.note.c_str());
    if (!v.to_decide.empty()) std::printf("  to decide: %s\n", v.to_decide.c_str());
  }
}

int analyze(const AnalysisCommands::Options& o) {
  analysis::ResponseOptions r;
  r.quantities = o.quantities;
  r.window.skip_fraction = o.skip;
  r.until_periods = o.until;
  const auto summary = analysis::analyze_history(o.history, r);
  if (summary.cut)
    std::printf(
        "%s: its first %g periods, %ld steps to t = %.6g s (as if the run had ended there), window from %.0f%%\n",
        o.history.c_str(), o.until, summary.steps, summary.t_end, 100 * o.skip);
  else
    std::printf("%s: %ld steps to t = %.6g s, window from %.0f%% of the record\n", o.history.c_str(), summary.steps,
                summary.t_end, 100 * o.skip);
  if (std::isfinite(o.until) && !summary.cut)
    std::printf("note: the record is no longer than --until %g periods, so it is judged whole\n", o.until);
  print_making(making_of(o.history));
  print_responses(summary);
  if (!o.high_start.empty()) print_attractors(summary, analysis::analyze_history(o.high_start, r));
  for (const auto& q : summary.quantities) print_spectrum(q);
  print_tank_acceleration(o.history, o.skip, summary.t_end);
  if (o.lyapunov)
    print_lyapunov(o, summary.quantities.front(), summary.reference_period, std::size_t(summary.steps + 1));
  if (o.plot) {
    run_viz_script("plot_history.py", {o.history}, "analyze --plot");
    std::vector<std::string> phase{o.history, "--skip", sweep::format_value(o.skip)};
    if (summary.cut) phase.insert(phase.end(), {"--until", sweep::format_value(summary.t_end)});
    run_viz_script("plot_phase.py", phase, "analyze --plot");
  }
  return 0;
}

}  // namespace

AnalysisCommands::AnalysisCommands(CLI::App& app, bool& quiet, bool& verbose) : o_(std::make_unique<Options>()) {
  Options& o = *o_;
  auto add_verbosity = [&](CLI::App* c) {
    c->add_flag("-q,--quiet", quiet, "log warnings and errors only");
    c->add_flag("-v,--verbose", verbose, "log more");
  };
  o.analyze = app.add_subcommand("analyze", "growth rate, damping, frequency and kind of a run's response");
  o.analyze->add_option("HISTORY", o.history, "history.h5 written by sloshwing run")->required();
  o.analyze->add_option("-Q,--quantity", o.quantities, "quantity, e.g. structure/alpha or theta (repeatable)")
      ->expected(1)
      ->take_all();
  o.analyze->add_option("--skip", o.skip, "fraction of the record skipped as transient (default 0.25)")
      ->check(CLI::Range(0.0, 0.9));
  o.analyze
      ->add_option("--until", o.until,
                   "judge only the record's first PERIODS reference periods, as if the run had ended there (both "
                   "starts' records with --high-start): how a record grew before it settled")
      ->check(CLI::PositiveNumber);
  o.analyze
      ->add_option("--high-start", o.high_start,
                   "history.h5 of the same scene from a start above the limit cycle: classify both together")
      ->check(CLI::ExistingFile);
  o.analyze->add_flag("--lyapunov", o.lyapunov, "also the largest Lyapunov exponent (Rosenstein et al. 1993)");
  o.analyze->add_option("--embedding", o.embedding, "embedding dimension for --lyapunov (default 3)")
      ->check(CLI::Range(1, 20));
  o.analyze->add_flag("--plot", o.plot, "time histories and phase plot as PNG next to the history");
  add_verbosity(o.analyze);

  auto add_run_options = [&](CLI::App* c) {
    c->add_option("CASE", o.case_path, "case file (TOML)")->required();
    c->add_option("--set", o.overrides, "override for every run: table.key=value (repeatable)")
        ->expected(1)
        ->take_all();
    c->add_option("--plugin-path", o.plugin_path, "plugin directory for every run (repeatable)")
        ->expected(1)
        ->take_all();
    c->add_option("--out", o.out_dir, "output directory (default output/<case>_sweep or _boundary)");
    c->add_option("--jobs", o.jobs, "runs at a time on this machine (per MPI rank under mpirun)")
        ->check(CLI::Range(1, 1024));
    add_verbosity(c);
  };
  o.sweep = app.add_subcommand("sweep", "run a grid of cases (resumable; local processes or MPI ranks)");
  add_run_options(o.sweep);
  o.sweep->add_option("--vary", o.vary, "table.key=start:stop:count or table.key=v1,v2,... (repeatable)")
      ->expected(1)
      ->take_all()
      ->required();

  o.boundary = app.add_subcommand(
      "boundary", "flutter boundaries by time marching per Mach: the onset and the end of the limit-cycle band");
  add_run_options(o.boundary);
  o.boundary->add_option("--vf", o.speeds, "search interval low,high of the speed index")->required();
  o.boundary->add_option("--mach", o.machs, "Mach numbers, comma-separated (default: the case's)");
  o.boundary->add_option("--key", o.speed_key, "the speed key (default structure.speed_index)");
  o.boundary->add_option("--mach-key", o.mach_key, "the Mach key (default reference.mach)");
  o.boundary->add_option("--tolerance", o.tolerance, "relative width of the final brackets (default 1e-3)");
  o.boundary->add_option("--max-runs", o.max_runs, "runs per Mach number, both boundaries together (default 30)")
      ->check(CLI::Range(2, 1000));
  o.boundary->add_option("--scan", o.scan, "runs of the coarse scan that brackets the boundary (default 5)")
      ->check(CLI::Range(2, 100));
  o.boundary->add_option("--high-start", o.high_start_assignment,
                         "table.key=value: run bounded or slowly growing points from this start too and classify both "
                         "together (e.g. structure.initial_alpha_rate=0.06)");
  o.boundary->add_flag("--plot", o.plot, "plot the boundary with viz/plot_boundary.py");
}

AnalysisCommands::~AnalysisCommands() = default;

std::optional<int> AnalysisCommands::run_if_parsed(int* argc, char*** argv) {
  if (o_->analyze->parsed()) return analyze(*o_);
  if (o_->sweep->parsed()) {
    const sweep::MpiWorld world(argc, argv);
    return sweep::run_sweep_command(sweep_options(*o_, "_sweep"), world);
  }
  if (o_->boundary->parsed()) return boundary(*o_);
  return std::nullopt;
}

}  // namespace sloshwing::cli
