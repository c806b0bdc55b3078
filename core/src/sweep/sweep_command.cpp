#include "sweep/sweep_command.hpp"

#include "run/scene.hpp"
#include "sweep/sweep_summary.hpp"

#include <sloshwing/errors.hpp>

#include <spdlog/spdlog.h>

#include <atomic>

namespace sloshwing::sweep {
namespace {

// Loads the scene of one point in this process, so that a mistake in the case or in a --vary key
// is reported once, at once, instead of by every point's run.
void validate_point(const SweepOptions& o, const SweepPoint& p) {
  SceneOptions s;
  s.case_path = o.case_path;
  s.overrides = o.overrides;
  for (std::size_t i = 0; i < p.assignments.size(); ++i) s.overrides.push_back(p.set_argument(i));
  for (const auto& d : o.plugin_path) s.plugin_path.push_back(std::filesystem::absolute(d));
  auto scene = load_scene(s);
}

std::string describe(const SweepPoint& p) {
  std::string s;
  for (std::size_t i = 0; i < p.assignments.size(); ++i) s.append(i ? " " : "").append(p.set_argument(i));
  return s;
}

}  // namespace

int run_sweep_command(const SweepOptions& o, const MpiWorld& world) {
  const std::vector<SweepPoint> points = cartesian_grid(o.axes);
  if (points.empty()) throw InputError("sweep: give at least one --vary table.key=start:stop:count");
  validate_point(o, points.front());
  if (points.size() > 1) validate_point(o, points.back());
  if (world.rank() == 0) record_or_check_definition(o);
  world.barrier();

  std::vector<SweepPoint> mine;
  for (const auto& p : points)
    if (p.index % world.size() == world.rank()) mine.push_back(p);
  if (world.rank() == 0)
    spdlog::info("sweep of {} points in {}, {} at a time{}", points.size(), o.out_dir.string(), o.jobs,
                 world.active() ? fmt::format(" on each of {} MPI ranks", world.size()) : std::string());
  std::atomic<int> done{0};
  const auto results = run_points(o, mine, [&](const PointResult& r) {
    ++done;
    const std::string what = r.skipped ? std::string("finished earlier") : fmt::format("exit {}", r.exit_code);
    spdlog::info("point {} ({}): {}{}", r.index, describe(points[std::size_t(r.index)]), what,
                 r.skipped ? "" : fmt::format(" in {:.1f} s", r.seconds));
  });
  world.barrier();
  int failed = 0;
  for (const auto& r : results)
    if (!(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3)) ++failed;
  if (world.rank() == 0) {
    const auto file = write_summary(o, points, analysis::ResponseOptions{});
    spdlog::info("summary: {}", file.string());
  }
  if (failed) spdlog::error("{} points failed (crashed or killed); run the sweep again to retry them", failed);
  return failed ? 1 : 0;
}

}  // namespace sloshwing::sweep
