#pragma once
// How OpenMP's idle threads wait, chosen for the machine a run starts on. libgomp spins by
// default, which keeps a lone run at its full two-thread speed but starves any other process on
// the same cores; passive waiting shares them fairly but slows a lone run. Measured on the 2-core
// development machine (isogai_flutter, 2 periods): alone 7.6 s spinning, 13.8 s passive (16.5 s
// on one thread); beside a 2-thread SPH run 38 s when both spin, 16.4 s when both wait passively,
// 20.1 s when only the newcomer does. So a run that starts on a busy machine waits passively, and
// one that starts on an idle machine spins, unless the user has chosen (OMP_WAIT_POLICY or
// GOMP_SPINCOUNT). libgomp reads the policy when it loads, before main, so choosing means starting
// the process again with the policy in its environment.
#include <string>

namespace sloshwing {

// CPU time counters of /proc/stat's first line: all jiffies and the idle ones (idle + iowait).
struct CpuTimes {
  double total = 0, idle = 0;
};
// Parses the text of /proc/stat; zeros when it has no "cpu" line.
CpuTimes parse_cpu_times(const std::string& proc_stat);

// The number of CPUs that were idle between two readings, of `cpus` in all.
double idle_cpus(const CpuTimes& before, const CpuTimes& after, int cpus);

// Whether `threads` OpenMP threads would find too few idle CPUs to spin on.
bool busy_for(double idle, int threads);

// For `sloshwing run` without a policy in the environment: samples the machine for 0.15 s and,
// when it is busy, starts this process again (execv of /proc/self/exe with the same arguments)
// with OMP_WAIT_POLICY=passive. Returns when nothing is to be done or the restart failed.
void choose_wait_policy(char** argv);

// The note for the log after such a restart ("" when none happened).
std::string wait_policy_note();

}  // namespace sloshwing
