#include "grid_cache.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace sloshwing::aero_euler {
namespace {

constexpr char magic[8] = {'S', 'W', 'O', 'G', 'R', 'I', 'D', '1'};
// Bump when generate_o_grid changes what it makes from the same parameters.
constexpr const char* generator_version = "aero_euler o-grid generator 1";

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool take(std::istream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

}  // namespace

std::string grid_description(const GridParameters& p, const SymmetricAerofoil& aerofoil) {
  char numbers[512];
  std::snprintf(numbers, sizeof numbers,
                "cells_around=%d; cells_normal=%d; far_field_radius=%.17g; wall_spacing=%.17g; "
                "max_stretching=%.17g; normal_smoothing_passes=%d; tangential_smoothing=%d",
                p.cells_around, p.cells_normal, p.far_field_radius, p.wall_spacing, p.max_stretching,
                p.normal_smoothing_passes, p.tangential_smoothing);
  return std::string(generator_version) + "; aerofoil=" + aerofoil.name() + "; " + numbers;
}

std::uint64_t fnv1a_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::filesystem::path grid_cache_file(const std::filesystem::path& cache_dir, const std::string& description) {
  char name[64];
  std::snprintf(name, sizeof name, "ogrid_%016llx.bin", static_cast<unsigned long long>(fnv1a_hash(description)));
  return cache_dir / "aero_euler" / name;
}

std::optional<StructuredGrid> read_cached_grid(const std::filesystem::path& file, const std::string& description) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  char m[8];
  std::uint64_t text_size = 0;
  if (!in.read(m, 8) || !std::equal(m, m + 8, magic) || !take(in, text_size) || text_size != description.size())
    return std::nullopt;
  std::string text(text_size, '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text_size)) || text != description) return std::nullopt;
  std::int32_t ni = 0, nj = 0;
  if (!take(in, ni) || !take(in, nj) || ni <= 0 || nj <= 0) return std::nullopt;
  StructuredGrid g;
  g.ni = ni;
  g.nj = nj;
  const std::size_t n = static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj + 1);
  g.x.resize(n);
  g.y.resize(n);
  const auto bytes = static_cast<std::streamsize>(n * sizeof(double));
  if (!in.read(reinterpret_cast<char*>(g.x.data()), bytes) || !in.read(reinterpret_cast<char*>(g.y.data()), bytes))
    return std::nullopt;
  if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;  // trailing bytes: not our file
  return g;
}

void write_cached_grid(const std::filesystem::path& file, const std::string& description, const StructuredGrid& g) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::create_directories(file.parent_path());
  std::ostringstream tmp_name;
  tmp_name << file.string() << ".tmp." << ::getpid() << "." << counter++;
  const std::filesystem::path tmp = tmp_name.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp.string());
    out.write(magic, 8);
    put(out, static_cast<std::uint64_t>(description.size()));
    out.write(description.data(), static_cast<std::streamsize>(description.size()));
    put(out, static_cast<std::int32_t>(g.ni));
    put(out, static_cast<std::int32_t>(g.nj));
    const auto bytes = static_cast<std::streamsize>(g.x.size() * sizeof(double));
    out.write(reinterpret_cast<const char*>(g.x.data()), bytes);
    out.write(reinterpret_cast<const char*>(g.y.data()), bytes);
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);  // atomic on one file system
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
  }
}

GridSource load_or_generate_grid(const GridParameters& p, const SymmetricAerofoil& aerofoil,
                                 const std::filesystem::path& cache_dir) {
  GridSource s;
  const std::string description = grid_description(p, aerofoil);
  if (!cache_dir.empty()) {
    s.file = grid_cache_file(cache_dir, description);
    if (auto g = read_cached_grid(s.file, description)) {
      s.grid = std::move(*g);
      s.from_cache = true;
      return s;
    }
  }
  s.grid = generate_o_grid(p, aerofoil);
  if (!cache_dir.empty()) {
    try {
      write_cached_grid(s.file, description, s.grid);
    } catch (const std::exception& e) { s.problem = e.what(); }
  }
  return s;
}

}  // namespace sloshwing::aero_euler
