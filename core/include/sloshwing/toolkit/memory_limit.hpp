#pragma once
// How much memory a plugin may plan to take: a plugin that allocates in proportion to an input
// (particles, cells) estimates the bytes first and refuses, naming its key, beyond this limit, so
// that a mistyped resolution is an error rather than a machine out of memory.
//
// The limit comes with the plugin's Context (Context::memory_limit_bytes, which the core sets from
// `sloshwing run|check --memory-limit GB`, else `[simulation] memory_limit_gb`, else the machine's
// physical memory).
#include <sloshwing/context.hpp>

#include <cstdio>
#include <string>

#include <unistd.h>

namespace sloshwing::toolkit {

// The machine's physical memory [bytes] (16 GiB when the system cannot say).
inline double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 16.0 * 1024 * 1024 * 1024;
}

// The run's limit, or the machine's memory for a Context that gives none.
inline double memory_limit_bytes(const Context& context) {
  return context.memory_limit_bytes > 0 ? context.memory_limit_bytes : machine_memory_bytes();
}

// "12.3 GB" for messages.
inline std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

}  // namespace sloshwing::toolkit
