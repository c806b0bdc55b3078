// The attractor study's report (tests/bench/attractor_study.py --report-only) on records of the
// linear Isogai section from both starts, either side of its p-k flutter speed: its table says what
// each start did and what both decide together, and it draws the envelopes.
#include "linear_section_records.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

TEST(AttractorStudy, ReportsBothStartsOfTheLinearSectionEitherSideOfItsFlutterSpeed) {
  // The linear section 1.5 % either side of its flutter speed (linear_section_records.hpp), from
  // 0.1 deg and from 1.8 deg: below, both starts decay; above, both grow until the section leaves
  // the linear model's range (stopped runs). The records take the study's names; their spacing
  // only groups them, the section has no fuel.
  const FlutterSides sides = linear_section_flutter_sides();
  const std::string &below = sides.below, &above = sides.above;
  const auto dir = scratch_dir() / "records";
  struct Start {
    const char* label;
    const char* rate;
  };
  for (const std::string& vf : {below, above})
    for (const Start start : {Start{"small0.00333", "0.00333"}, Start{"high", "0.06"}}) {
      const auto r = run_linear_section(dir / ("dx0.04_vf" + vf + "_" + start.label), vf,
                                        std::string(" --set structure.initial_alpha_rate=") + start.rate);
      ASSERT_EQ(r.exit_code, vf == below ? 0 : 3) << r.output;  // 3: stopped as unstable
    }
  const auto r =
      run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " " +
                quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/bench/attractor_study.py") + " --sloshwing " +
                quote(SLOSHWING_EXE) + " --out " + quote(dir.string()) + " --report-only --spacings 0.04 --speeds " +
                below + "," + above + " --small-rate 0.00333 --periods 20 --steps-per-period 100");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream table(dir / "attractor.md");
  std::stringstream text;
  text << table.rdbuf();
  const std::string md = text.str();
  // Below: each start decays, and so do both together; above: the small start stopped, which is
  // the verdict of both (attractor.hpp, rule 1).
  const std::string decay = std::string("| 4 | ") + below + " | decaying, ";
  const auto at = md.find(decay);
  ASSERT_NE(at, std::string::npos) << "missing " << decay << "\n" << md;
  const std::string row = md.substr(at, md.find('\n', at) - at);
  EXPECT_NE(row.find("| decaying, ", decay.size()), std::string::npos) << row;  // the high start
  EXPECT_NE(row.find("| decaying |"), std::string::npos) << row;                // both together
  const std::string stop = std::string("| 4 | ") + above + " | stopped";
  const auto at_above = md.find(stop);
  ASSERT_NE(at_above, std::string::npos) << "missing " << stop << "\n" << md;
  EXPECT_NE(md.substr(at_above, md.find('\n', at_above) - at_above).find("| stopped |"), std::string::npos) << md;
  EXPECT_GT(fs::file_size(dir / "attractor_envelopes.png"), 10000u);
}

}  // namespace
