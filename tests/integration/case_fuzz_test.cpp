// Hostile input, generated: every case in cases/ mutated (seeded, so every run tries the same
// mutants) and each mutant checked with `sloshwing check` under a memory cap and a time limit.
// A mutant must end with exit 0 (still a valid case) or exit 2 with a message that names the
// mutant's file: never a crash (a signal), a hang (the time limit), an unexpected failure (exit 1)
// or "unstable" (exit 3) for a case that cannot even be initialised.
//
// Mutations, one per mutant: a key's line deleted; a number made extreme (0, -1, +-1e308,
// 1e-308, +-1e6, 1e-12, nan, +-inf); a value's type changed (string, boolean, array, inline
// table); a key misspelt; a line repeated; an unknown key added; the file cut short; a line's
// '=' removed. And for each case, the extremes that once got through: a fine fuel spacing
// (dx = 1e-7), a huge tank (width 1e6), and absurd reference scales and properties.
//
// The Euler cases solve the steady flow when initialised, which takes seconds; their base text
// starts from the free stream in unsteady mode instead (the mutants still mutate those keys), so
// that the whole test costs well under a minute.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <random>
#include <regex>
#include <sstream>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

constexpr int random_mutants_per_case = 16;
constexpr int seconds_per_check = 30;
// 4 GiB of address space. Not under AddressSanitizer, whose shadow memory reserves terabytes of
// address space by design (the sanitizer build catches bad allocations itself).
#if defined(__SANITIZE_ADDRESS__)
const std::string memory_cap;
#else
const std::string memory_cap = "ulimit -v " + std::to_string(4L * 1024 * 1024) + "; ";
#endif

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

const std::regex key_line(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([^#]*?)\s*(#.*)?$)");
const std::regex number(R"(^[-+]?(\d[\d_]*)?(\.\d+)?([eE][-+]?\d+)?$)");

// The base text of a case for the fuzz: Euler cases start from the free stream (see the top).
std::string base_text(const fs::path& case_path) {
  std::string text = read_text(case_path);
  text = std::regex_replace(text, std::regex(R"(initial\s*=\s*"steady")"), "initial = \"free_stream\"");
  text = std::regex_replace(text, std::regex(R"(mode\s*=\s*"steady")"), "mode = \"unsteady\"");
  return text;
}

struct Mutant {
  std::string what, text;
};

Mutant random_mutant(const std::vector<std::string>& lines, std::mt19937& random) {
  std::vector<std::size_t> keyed;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (std::regex_match(lines[i], key_line)) keyed.push_back(i);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); };
  std::vector<std::string> out = lines;
  const std::size_t at = keyed[pick(keyed.size())];
  std::smatch m;
  std::regex_match(lines[at], m, key_line);
  const std::string key = m[1], value = m[2];
  static const char* extremes[] = {"0",    "-1",    "1e308", "-1e308", "1e-308", "1e6",
                                   "-1e6", "1e-12", "nan",   "inf",    "-inf"};
  static const char* other_types[] = {"\"text\"", "true", "[1, 2]", "{ a = 1 }", "0.5"};
  switch (pick(8)) {
    case 0: out.erase(out.begin() + long(at)); return {"deleted " + key, join(out)};
    case 1: {
      const std::string v = std::regex_match(value, number) ? extremes[pick(std::size(extremes))] : "1e308";
      out[at] = key + " = " + v;
      return {key + " = " + v, join(out)};
    }
    case 2: {
      const std::string v = other_types[pick(std::size(other_types))];
      out[at] = key + " = " + v;
      return {key + " = " + v, join(out)};
    }
    case 3: {
      std::string misspelt = key;
      if (misspelt.size() >= 2) {
        const std::size_t i = pick(misspelt.size() - 1);
        std::swap(misspelt[i], misspelt[i + 1]);
      } else {
        misspelt += "x";
      }
      out[at] = misspelt + " = " + value;
      return {"misspelt " + key + " as " + misspelt, join(out)};
    }
    case 4: out.insert(out.begin() + long(at), lines[at]); return {"repeated " + key, join(out)};
    case 5: out.insert(out.begin() + long(at), "unknown_key = 1"); return {"unknown key before " + key, join(out)};
    case 6: out.resize(at); return {"cut before " + key, join(out)};
    default: out[at] = key + " " + value; return {"no '=' after " + key, join(out)};
  }
}

// The extremes named in the reports this test guards: set wherever the case has the key.
std::vector<Mutant> known_extremes(const std::vector<std::string>& lines) {
  static const std::vector<std::pair<std::string, std::string>> extremes = {
      {"dx", "1e-7"},
      {"width", "1e6"},
      {"gravity", "1e308"},
      {"fuel_density", "1e308"},
      {"semichord", "1e-308"},
      {"speed", "1e-308"},
      {"mach", "1e6"},
      {"radius_of_gyration_sq", "1e308"},
      // Once answered with "non-finite initial loads" (exit 3) rather than the key.
      {"fuel_density", "1e-308"},
      {"density_ratio", "1e-308"},
      {"mach", "1e-308"},
      {"sway_amplitude", "1e308"},
      {"width", "1e308"},
      {"width", "9.9e99"}};
  std::vector<Mutant> out;
  for (const auto& [key, value] : extremes)
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::smatch m;
      if (std::regex_match(lines[i], m, key_line) && m[1] == key) {
        std::vector<std::string> changed = lines;
        changed[i] = key + " = " + value;
        out.push_back({key + " = " + value, join(changed)});
        break;
      }
    }
  return out;
}

class CaseFuzz : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseFuzz, EveryMutantIsValidOrRefusedNamingTheFile) {
  const fs::path case_path = fs::path(SLOSHWING_SOURCE_DIR) / "cases" / (GetParam() + ".toml");
  const std::vector<std::string> lines = lines_of(base_text(case_path));
  std::mt19937 random(std::uint32_t(std::hash<std::string>{}(GetParam()) & 0xffffffffu));
  std::vector<Mutant> mutants = known_extremes(lines);
  for (int i = 0; i < random_mutants_per_case; ++i) mutants.push_back(random_mutant(lines, random));
  const fs::path dir = scratch_dir();
  int refused = 0;
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    const fs::path file = write_file(dir / ("mutant_" + std::to_string(i) + ".toml"), mutants[i].text);
    const auto r = run_shell(memory_cap + "timeout " + std::to_string(seconds_per_check) + " " + quote(SLOSHWING_EXE) +
                             " check " + quote(file.string()) + " -q </dev/null");
    const std::string context = mutants[i].what + " (" + file.string() + "):\n" + r.output;
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "exit " << r.exit_code << " for " << context;
    if (r.exit_code == 2) {
      ++refused;
      EXPECT_NE(r.output.find(file.filename().string()), std::string::npos)
          << "the message does not name the file: " << context;
    }
  }
  std::cout << GetParam() << ": " << mutants.size() << " mutants, " << refused << " refused, "
            << mutants.size() - std::size_t(refused) << " still valid\n";
  // Most mutants break the case; if none did, the mutations are not reaching it.
  EXPECT_GT(refused, int(mutants.size()) / 4) << "of " << mutants.size();
}

std::vector<std::string> shipped_cases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(SLOSHWING_SOURCE_DIR) / "cases"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(ShippedCases, CaseFuzz, ::testing::ValuesIn(shipped_cases()),
                         [](const auto& test) { return test.param; });

}  // namespace
