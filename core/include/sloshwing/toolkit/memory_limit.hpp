#pragma once
// How much memory a plugin may plan to take: a plugin that allocates in proportion to an input
// (particles, cells) estimates the bytes first and refuses, naming its key, beyond this limit, so
// that a mistyped resolution is an error rather than a machine out of memory.
//
// The limit is the machine's physical memory, or SLOSHWING_MEMORY_LIMIT_GB when that is set:
// `sloshwing run|check --memory-limit GB` and `[simulation] memory_limit_gb` set it for the plugins
// of that run.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace sloshwing::toolkit {

inline double memory_limit_bytes() {
  if (const char* v = std::getenv("SLOSHWING_MEMORY_LIMIT_GB"); v && *v) {
    char* end = nullptr;
    const double gb = std::strtod(v, &end);
    if (end != v && gb > 0) return gb * 1024.0 * 1024.0 * 1024.0;
  }
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 16.0 * 1024 * 1024 * 1024;
}

// "12.3 GB" for messages.
inline std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

}  // namespace sloshwing::toolkit
