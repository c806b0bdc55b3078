#include "sweep/sweep_runner.hpp"

#include "sweep/child_process.hpp"

#include <sloshwing/errors.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <list>
#include <sstream>
#include <thread>

namespace sloshwing::sweep {
namespace fs = std::filesystem;
namespace {

std::string definition_text(const SweepOptions& o) {
  std::ostringstream s;
  s << "case " << fs::absolute(o.case_path).string() << "\n";
  for (const auto& set : o.overrides) s << "set " << set << "\n";
  for (const auto& a : o.axes) {
    s << "vary " << a.key << " =";
    for (const auto& v : a.values) s << " " << v;
    s << "\n";
  }
  return s.str();
}

}  // namespace

std::vector<std::string> run_arguments(const SweepOptions& o, const SweepPoint& p, const fs::path& dir) {
  std::vector<std::string> args{"run", fs::absolute(o.case_path).string(), "--out", dir.string(), "--no-progress"};
  for (const auto& d : o.plugin_path) args.insert(args.end(), {"--plugin-path", d});
  for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
  for (std::size_t i = 0; i < p.assignments.size(); ++i) args.insert(args.end(), {"--set", p.set_argument(i)});
  return args;
}

namespace {

// Only runs that ended by themselves count as finished; see the header.
bool is_final(int exit_code) { return exit_code == 0 || exit_code == 2 || exit_code == 3; }

void mark_finished(const fs::path& dir, int exit_code, double seconds) {
  const fs::path tmp = dir / "finished.tmp";
  std::ofstream(tmp) << exit_code << " " << seconds << "\n";
  fs::rename(tmp, dir / "finished");
}

struct Running {
  SweepPoint point;
  ChildProcess process;
  std::chrono::steady_clock::time_point start;
};

}  // namespace

int run_point_in(const SweepOptions& o, const SweepPoint& p, const fs::path& dir) {
  if (const int code = finished_exit_code(dir); code >= 0) return code;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto start = std::chrono::steady_clock::now();
  const int code = ChildProcess(this_executable(), run_arguments(o, p, dir), dir / "console.log").wait();
  if (is_final(code))
    mark_finished(dir, code, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return code;
}

fs::path point_directory(const fs::path& out_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "point_%05d", index);
  return out_dir / name;
}

int finished_exit_code(const fs::path& dir) {
  std::ifstream in(dir / "finished");
  int code = -1;
  if (!(in >> code)) return -1;
  return code;
}

void record_or_check_definition(const SweepOptions& o) {
  fs::create_directories(o.out_dir);
  const fs::path file = o.out_dir / "sweep.txt";
  const std::string text = definition_text(o);
  if (fs::exists(file)) {
    std::ifstream in(file);
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() != text)
      throw InputError(SourceLocation{file.string(), 0}, "",
                       "this directory holds a different sweep; use another --out or remove it. It has:\n" + old.str() +
                           "this sweep is:\n" + text);
    return;
  }
  const fs::path tmp = o.out_dir / "sweep.txt.tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, file);
}

std::vector<PointResult> run_points(const SweepOptions& o, const std::vector<SweepPoint>& points,
                                    const PointCallback& on_done) {
  std::vector<PointResult> results;
  std::list<Running> running;
  const fs::path exe = this_executable();
  auto finish = [&](Running& r, int code) {
    PointResult res;
    res.index = r.point.index;
    res.exit_code = code;
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
    if (is_final(code)) mark_finished(point_directory(o.out_dir, r.point.index), code, res.seconds);
    results.push_back(res);
    on_done(res);
  };
  for (const auto& p : points) {
    const fs::path dir = point_directory(o.out_dir, p.index);
    if (const int code = finished_exit_code(dir); code >= 0) {
      PointResult res{p.index, code, true, 0};
      results.push_back(res);
      on_done(res);
      continue;
    }
    // A point that did not finish starts again from nothing.
    fs::remove_all(dir);
    fs::create_directories(dir);
    while (int(running.size()) >= std::max(1, o.jobs)) {
      for (auto it = running.begin(); it != running.end();) {
        int code = 0;
        if (it->process.poll(code)) {
          finish(*it, code);
          it = running.erase(it);
        } else {
          ++it;
        }
      }
      if (int(running.size()) >= std::max(1, o.jobs)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    running.push_back(
        Running{p, ChildProcess(exe, run_arguments(o, p, dir), dir / "console.log"), std::chrono::steady_clock::now()});
  }
  for (auto& r : running) finish(r, r.process.wait());
  return results;
}

}  // namespace sloshwing::sweep
