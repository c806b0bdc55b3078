#include "run/wait_policy.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace sloshwing {
namespace {

// Set in the restarted process: it says why, and it stops a second restart.
constexpr const char* marker = "SLOSHWING_WAIT_POLICY_CHOSEN";

std::string read_proc_stat() {
  std::ifstream in("/proc/stat");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

CpuTimes parse_cpu_times(const std::string& proc_stat) {
  std::istringstream in(proc_stat);
  std::string label;
  CpuTimes t;
  if (!(in >> label) || label != "cpu") return t;
  // user nice system idle iowait irq softirq steal (guest time is already counted in user).
  double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (double& x : v)
    if (!(in >> x)) break;
  for (double x : v) t.total += x;
  t.idle = v[3] + v[4];
  return t;
}

double idle_cpus(const CpuTimes& before, const CpuTimes& after, int cpus) {
  const double total = after.total - before.total;
  return total > 0 ? cpus * (after.idle - before.idle) / total : cpus;
}

// Half a CPU of slack: the sampling itself and the shell around it take a little.
bool busy_for(double idle, int threads) { return threads > 1 && idle < threads - 0.5; }

void choose_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") || std::getenv(marker)) return;
  const int cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  const CpuTimes before = parse_cpu_times(read_proc_stat());
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const double idle = idle_cpus(before, parse_cpu_times(read_proc_stat()), cpus);
  if (!busy_for(idle, omp_get_max_threads())) return;
  char note[96];
  std::snprintf(note, sizeof note, "%.1f of %d", idle, cpus);
  setenv("OMP_WAIT_POLICY", "passive", 1);
  setenv(marker, note, 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then run as it is
  unsetenv("OMP_WAIT_POLICY");
  unsetenv(marker);
}

std::string wait_policy_note() {
  const char* note = std::getenv(marker);
  if (!note) return "";
  return std::string("the machine was busy at the start (") + note +
         " CPUs idle): OpenMP threads wait passively to share it (OMP_WAIT_POLICY=active keeps them spinning)";
}

}  // namespace sloshwing
