#include "sweep/sweep_runner.hpp"

#include "run/output_lock.hpp"
#include "run/wall_clock.hpp"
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

std::vector<std::string> run_arguments(const SweepOptions& o, const SweepPoint& p, const fs::path& dir,
                                       const fs::path& restart) {
  std::vector<std::string> args{"run", fs::absolute(o.case_path).string(), "--out", dir.string(), "--no-progress"};
  for (const auto& d : o.plugin_path) args.insert(args.end(), {"--plugin-path", d});
  for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
  for (std::size_t i = 0; i < p.assignments.size(); ++i) args.insert(args.end(), {"--set", p.set_argument(i)});
  if (!restart.empty()) args.insert(args.end(), {"--restart", restart.string()});
  return args;
}

fs::path last_restart_file(const fs::path& dir) {
  // restart_<step>.h5, the largest step by number (its zero padding is a minimum width). Each is
  // written whole or not at all (restart_<step>.h5.tmp, synced, then renamed), so the newest one
  // is complete.
  const fs::path folder = dir / "restart";
  std::error_code ec;
  if (!fs::exists(folder, ec)) return {};
  fs::path newest;
  long newest_step = -1;
  for (const auto& entry : fs::directory_iterator(folder)) {  // throws on an unreadable folder
    const std::string name = entry.path().filename().string();
    if (name.rfind("restart_", 0) != 0 || entry.path().extension() != ".h5") continue;
    const std::string digits = name.substr(8, name.size() - 8 - 3);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (const long step = std::stol(digits); step > newest_step) {
      newest_step = step;
      newest = entry.path();
    }
  }
  return newest;
}

namespace {

constexpr int kRefusedInput = 2;  // `sloshwing run`'s exit code for input it refuses

// Only runs that ended by themselves count as finished; see the header.
bool is_final(int exit_code) { return exit_code == 0 || exit_code == kRefusedInput || exit_code == 3; }

void start_afresh(const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
}

// How a point's run begins: from a restart file (empty: from its start), after earlier pieces
// of this many seconds.
struct Resume {
  fs::path restart;
  double earlier_seconds = 0;
};

// The pieces of a run that was killed and continued: each piece marks its start with the file
// piece_started; a kill leaves the run's files last written about when the piece ended (its
// history is flushed every step), so the files' times give the piece's length, kept in the file
// `earlier` across further kills. The `finished` file then holds the whole run's time, not only
// its last piece's. A directory without piece_started (left by an older sweep) counts its
// earlier pieces as none.
void mark_piece_started(const fs::path& dir) { std::ofstream(dir / "piece_started").flush(); }

double earlier_pieces_seconds(const fs::path& dir) {
  double earlier = 0;
  std::ifstream(dir / "earlier") >> earlier;
  std::error_code ec;
  const auto started = fs::last_write_time(dir / "piece_started", ec);
  if (!ec) {
    auto ended = started;
    for (const char* written : {"run.log", "console.log", "history.h5"}) {
      std::error_code missing;
      const auto t = fs::last_write_time(dir / written, missing);
      if (!missing && t > ended) ended = t;
    }
    earlier += std::chrono::duration<double>(ended - started).count();
  }
  std::ofstream(dir / "earlier") << earlier << "\n";
  return earlier;
}

// A resumed run refused its restart (what the killed run left did not fit it, a history cut
// short mid-write, or the case or plugins changed since): the point starts again from nothing.
// Nothing is deleted: the killed run's files move to dir/refused/, and console.log says why.
void restart_refused(const fs::path& dir, const fs::path& restart) {
  const fs::path aside = dir.string() + ".refused";
  fs::remove_all(aside);
  fs::rename(dir, aside);
  fs::create_directories(dir);
  fs::remove_all(aside / "refused");  // an earlier refusal's files: the run they held was given up
  fs::rename(aside, dir / "refused");
  std::ofstream(dir / "console.log") << "sweep: the run refused to continue from " << restart.string()
                                     << " (refused/console.log says why; the killed run's files are in refused/); "
                                        "the point runs again from its start\n";
  mark_piece_started(dir);
}

// A point that did not finish continues from the last restart file its run left, or, without
// one (or without the history the restart continues), starts again from nothing. Throws
// InputError, touching nothing, when a run still holds the point's directory (a sweep killed
// while its runs went on).
Resume start_or_resume(const fs::path& dir) {
  { const OutputLock free_of_other_runs(dir); }
  Resume r;
  r.restart = fs::exists(dir / "history.h5") ? last_restart_file(dir) : fs::path();
  if (r.restart.empty())
    start_afresh(dir);
  else
    r.earlier_seconds = earlier_pieces_seconds(dir);
  mark_piece_started(dir);
  return r;
}

void mark_finished(const fs::path& dir, int exit_code, double seconds) {
  const fs::path tmp = dir / "finished.tmp";
  std::ofstream(tmp) << exit_code << " " << seconds << "\n";
  fs::rename(tmp, dir / "finished");
}

struct Running {
  SweepPoint point;
  ChildProcess process;
  std::chrono::steady_clock::time_point start;
  Resume resume;  // how it began: from a killed run's restart file, or from its start
};

}  // namespace

int run_point_in(const SweepOptions& o, const SweepPoint& p, const fs::path& dir) {
  if (const int code = finished_exit_code(dir); code >= 0) return code;
  auto start = std::chrono::steady_clock::now();
  Resume resume = start_or_resume(dir);
  int code = ChildProcess(this_executable(), run_arguments(o, p, dir, resume.restart), dir / "console.log").wait();
  if (!resume.restart.empty() && code == kRefusedInput) {
    restart_refused(dir, resume.restart);
    resume = Resume{};  // the history now comes from this run alone
    start = std::chrono::steady_clock::now();
    code = ChildProcess(this_executable(), run_arguments(o, p, dir, {}), dir / "console.log").wait();
  }
  if (is_final(code)) mark_finished(dir, code, resume.earlier_seconds + seconds_since(start));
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
  auto launch = [&](const SweepPoint& p, const Resume& resume, std::chrono::steady_clock::time_point start) {
    const fs::path dir = point_directory(o.out_dir, p.index);
    running.push_back(
        Running{p, ChildProcess(exe, run_arguments(o, p, dir, resume.restart), dir / "console.log"), start, resume});
  };
  auto finish = [&](const Running& r, int code) {
    PointResult res;
    res.index = r.point.index;
    res.exit_code = code;
    res.seconds = r.resume.earlier_seconds + seconds_since(r.start);
    if (is_final(code)) mark_finished(point_directory(o.out_dir, r.point.index), code, res.seconds);
    results.push_back(res);
    on_done(res);
  };
  // The point of `r` has ended with `code`: it is finished, or, resumed from a restart that did
  // not fit what the killed run left, started again from nothing (as run_point_in does).
  auto ended = [&](const Running& r, int code) {
    if (!r.resume.restart.empty() && code == kRefusedInput) {
      restart_refused(point_directory(o.out_dir, r.point.index), r.resume.restart);
      launch(r.point, Resume{}, std::chrono::steady_clock::now());
    } else {
      finish(r, code);
    }
  };
  auto reap = [&] {
    for (auto it = running.begin(); it != running.end();) {
      int code = 0;
      if (it->process.poll(code)) {
        ended(*it, code);
        it = running.erase(it);
      } else {
        ++it;
      }
    }
  };
  for (const auto& p : points) {
    const fs::path dir = point_directory(o.out_dir, p.index);
    if (const int code = finished_exit_code(dir); code >= 0) {
      PointResult res{p.index, code, true, 0};
      results.push_back(res);
      on_done(res);
      continue;
    }
    while (int(running.size()) >= std::max(1, o.jobs)) {
      reap();
      if (int(running.size()) >= std::max(1, o.jobs)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto start = std::chrono::steady_clock::now();
    launch(p, start_or_resume(dir), start);
  }
  while (!running.empty()) {
    reap();
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return results;
}

}  // namespace sloshwing::sweep
