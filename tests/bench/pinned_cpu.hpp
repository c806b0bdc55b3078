#pragma once
// One thread pinned to one CPU, for the benchmarks' single-core figures. A virtual machine's CPUs
// need not be equally fast (the host's interrupts or a neighbour can take part of one), and an
// unpinned single thread lands on either, so "one core" is measured on each.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <thread>

namespace sloshwing::bench {

// Runs body() on one OpenMP thread pinned to `cpu`, then restores the affinity; reports an
// error to Google Benchmark when the system refuses that CPU.
template <class Body>
void on_cpu(benchmark::State& state, int cpu, Body&& body) {
  cpu_set_t before, one;
  sched_getaffinity(0, sizeof before, &before);
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  if (sched_setaffinity(0, sizeof one, &one) != 0) {
    state.SkipWithError("cannot run on this CPU");
    return;
  }
  omp_set_num_threads(1);
  body();
  sched_setaffinity(0, sizeof before, &before);
}

// One argument per CPU of the machine.
inline void each_cpu(benchmark::internal::Benchmark* b) {
  for (unsigned c = 0; c < std::max(1u, std::thread::hardware_concurrency()); ++c) b->Arg(static_cast<int>(c));
}

}  // namespace sloshwing::bench
