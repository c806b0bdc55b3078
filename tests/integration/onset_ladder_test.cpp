// The onset ladder (tests/bench/onset_ladder.py): its bracket and convergence rule on constructed
// verdicts with known answers, and its classification of real records, two runs of the linear
// Isogai section either side of its p-k flutter speed, whole, cut to their first periods (--until)
// and chosen by speed (--speeds).
#include "linear_section_records.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

// The cells of a markdown table row's remainder "a | b | c |", trimmed.
std::vector<std::string> split_cells(const std::string& text) {
  std::vector<std::string> cells;
  std::size_t from = 0;
  for (std::size_t bar; (bar = text.find('|', from)) != std::string::npos; from = bar + 1) {
    std::string cell = text.substr(from, bar - from);
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    cells.push_back(cell);
  }
  return cells;
}

CommandResult run_ladder(const std::string& arguments) {
  return run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " " +
                   quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/bench/onset_ladder.py") + " --sloshwing " +
                   quote(SLOSHWING_EXE) + " " + arguments);
}

// Each start's ladder below has one answer the rule must give:
// - "small": 8 cm brackets the onset in 0.81-0.82, 4 cm in 0.812-0.815 (0.815 neutral with a
//   positive growth rate, placed by its sign): the two fit in 1.2 % of V_f, settled within 2 %.
//   2 cm brackets it in 0.84-0.86: at least 2.9 % away from 4 cm's, not settled.
// - "high": 0.7-0.9 at 8 cm, 0.79-0.80 at 4 cm: they overlap, but the onset may have moved by up
//   to 25 %, so the brackets are too wide to say.
// - "small0.1": rest above a limit cycle, which the rule reports rather than bracketing; and a
//   10-period record, which it leaves out.
// - "low": the 4 cm end at 0.80 ran 30 periods, short of 50, so that bracket is provisional.
// - "edge": an undetermined record inside the bracket (its growth rate is not used), and a run
//   stopped after 5 periods, used and not provisional: the stop is its verdict.
// - "twice": one V_f at rest and leaving it, which is not monotone.
// - "cross": both spacings bracket the onset in 0.55-0.6, too wide to say by the brackets, but
//   every end lies on the growth curve, so the rate's zero crossing is estimated: 0.55 + 0.05 *
//   0.028 / 0.0336 = 0.5917 at 5.7 cm and 0.55 + 0.05 * 0.03 / 0.035 = 0.5929 at 4 cm, 0.2 % apart,
//   within 2 %. In "small" the 4 cm estimate is 0.812 + 0.003 * 0.004 / 0.005 = 0.8144 and the
//   2 cm one 0.85, 4.2 % apart; at 8 cm the upper end is a limit cycle, which gives no estimate.
constexpr const char* constructed_verdicts =
    "dx,vf,start,response,periods,growth\n"
    "0.08,0.80,small,decaying,50,-0.02\n"
    "0.08,0.81,small,decaying,50,-0.01\n"
    "0.08,0.82,small,limit-cycle from below,50,0.001\n"
    "0.08,0.85,small,growing,50,0.03\n"
    "0.04,0.812,small,decaying,50,-0.004\n"
    "0.04,0.815,small,neutral,50,0.001\n"
    "0.02,0.84,small,decaying,50,-0.01\n"
    "0.02,0.86,small,growing,50,0.01\n"
    "0.08,0.7,high,decaying,50,-0.02\n"
    "0.08,0.9,high,limit-cycle from above,50,-0.001\n"
    "0.04,0.79,high,decaying,50,-0.02\n"
    "0.04,0.80,high,limit-cycle from above,50,-0.001\n"
    "0.04,0.80,small0.1,limit-cycle from below,50,0.002\n"
    "0.04,0.85,small0.1,decaying,50,-0.01\n"
    "0.04,0.90,small0.1,growing,10,0.05\n"
    "0.08,0.78,low,decaying,50,-0.01\n"
    "0.08,0.82,low,growing,50,0.01\n"
    "0.04,0.79,low,decaying,50,-0.01\n"
    "0.04,0.80,low,growing,30,0.01\n"
    "0.04,0.70,edge,decaying,50,-0.01\n"
    "0.04,0.75,edge,undetermined,50,0.02\n"
    "0.04,0.80,edge,stopped,5,\n"
    "0.04,0.80,twice,growing,50,0.01\n"
    "0.04,0.80,twice,decaying,50,-0.01\n"
    "0.057,0.55,cross,decaying,50,-0.028\n"
    "0.057,0.6,cross,growing,80,0.0056\n"
    "0.04,0.55,cross,decaying,50,-0.03\n"
    "0.04,0.6,cross,growing,80,0.005\n";

TEST(OnsetLadder, BracketsAndJudgesTheOnsetsChangeOnConstructedVerdicts) {
  const auto csv = write_file(scratch_dir() / "verdicts.csv", constructed_verdicts);
  const auto r = run_ladder("--verdicts " + quote(csv.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected : {
           "| small | 8 | 0.8, 0.81 | 0.82, 0.85 | 0.81-0.82 (±0.6 %) | - |",
           "| small | 4 | 0.812 | 0.815* | 0.812-0.815 (±0.2 %) | 0.8144 |",
           "| small | 2 | 0.84 | 0.86 | 0.84-0.86 (±1.2 %) | 0.85 |",
           "| small | 8 to 4 | 0.0-1.2 | settled: within 2 % | - |",
           "| small | 4 to 2 | 2.9-5.6 | not settled: changed by more than 2 % | 4.2: more than 2 % |",
           "| high | 8 to 4 | 0.0-25.2 | brackets too wide to say",
           "at or below 0.8, not monotone: rest again at 0.85",
           "Left out, shorter than 20 periods: 4 cm V_f 0.9 small0.1 (10.0)",
           "| low | 4 | 0.79 | 0.8 | 0.79-0.8 (±0.6 %), provisional |",
           "| low | 8 to 4 | 0.0-5.0 | brackets too wide to say",
           "| edge | 4 | 0.7 | 0.8 | 0.7-0.8 (±6.7 %), not decided at 0.75 | - | 0.7: 50, 0.75: 50, 0.8: 5 |",
           "| twice | 4 | 0.8 | 0.8 | at or below 0.8, not monotone: rest again at 0.8 | - |",
           "| cross | 5.7 | 0.55 | 0.6 | 0.55-0.6 (±4.3 %) | 0.5917 |",
           "| cross | 4 | 0.55 | 0.6 | 0.55-0.6 (±4.3 %) | 0.5929 |",
           "| cross | 5.7 to 4 | 0.0-8.7 | brackets too wide to say",
           "| 0.2: within 2 % |",
       }) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << "missing: " << expected << "\n" << r.output;
  }
  EXPECT_EQ(r.output.find("| small0.1 | 4 to"), std::string::npos) << r.output;  // one spacing: no change
  EXPECT_NE(r.output.find("*: neutral, placed by the sign of its growth rate"), std::string::npos) << r.output;
}

TEST(OnsetLadder, AVerdictOfAnUnknownKindNamesItsFileAndLine) {
  const auto csv = write_file(scratch_dir() / "verdicts.csv",
                              "dx,vf,start,response,periods,growth\n0.04,0.8,small,decaying,50,-0.01\n"
                              "0.04,0.9,small,flutter,50,0.01\n");
  const auto r = run_ladder("--verdicts " + quote(csv.string()));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(csv.string() + ":3: unknown response kind 'flutter'"), std::string::npos) << r.output;
}

TEST(OnsetLadder, ClassifiesRecordsOfTheLinearSectionEitherSideOfItsFlutterSpeed) {
  // The linear section 1.5 % either side of its flutter speed (linear_section_records.hpp): the
  // run below decays, the one above is stopped, which the ladder uses although it is shorter
  // than 20 periods. The folders take the attractor study's names; the spacing in them only groups
  // the records, the linear section has no fuel.
  const FlutterSides sides = linear_section_flutter_sides();
  const double jones = sides.flutter_speed;
  const std::string &below = sides.below, &above = sides.above;
  const auto dir = scratch_dir() / "records";
  for (const std::string& vf : {below, above}) {
    const auto r = run_linear_section(dir / ("dx0.04_vf" + vf + "_small"), vf);
    ASSERT_EQ(r.exit_code, vf == below ? 0 : 3) << r.output;  // 3: stopped as unstable
  }
  const auto r = run_ladder("--runs " + quote(dir.string()) + " --steps-per-period 100 --periods 20");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::string("| 4 | ") + below + " | small | decaying |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" | small | stopped |"), std::string::npos) << r.output;
  // The bracket is the two runs' speeds: rest below, leaving rest above.
  const std::string bracket = std::string("| small | 4 | ") + below + " | " + above + " | " + below + "-" + above;
  EXPECT_NE(r.output.find(bracket), std::string::npos) << "missing " << bracket << "\n" << r.output;
  EXPECT_EQ(r.output.find("Left out"), std::string::npos) << r.output;

  // Judged over their first 5 periods alone (--until), before the run above stopped (at 6.2), the two
  // records both lie on the growth curve: decaying below, growing above, neither stopped. The
  // rate's zero crossing between them is then the onset's estimate, and for a linear section it
  // must fall on the p-k speed within the time-marched boundary's own 0.3 % (TimeMarchingBoundary).
  const auto cut =
      run_ladder("--runs " + quote(dir.string()) + " --steps-per-period 100 --periods 5 --min-periods 5 --until 5");
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  EXPECT_NE(cut.output.find(std::string("| 4 | ") + above + " | small | growing |"), std::string::npos) << cut.output;
  EXPECT_EQ(cut.output.find("stopped"), std::string::npos) << cut.output;
  const std::string row = std::string("| small | 4 | ") + below + " | " + above + " | ";
  const auto at = cut.output.find(row);
  ASSERT_NE(at, std::string::npos) << "missing " << row << "\n" << cut.output;
  // The row's cells after the bracket: | onset | zero crossing | records |
  const auto line = cut.output.substr(at + row.size(), cut.output.find('\n', at) - at - row.size());
  const auto cells = split_cells(line);
  ASSERT_GE(cells.size(), 2u) << line;
  ASSERT_NE(cells[1], "-") << "no zero crossing: " << line;
  EXPECT_NEAR(std::stod(cells[1]), jones, 0.003 * jones) << line;

  // --speeds keeps only the records at the speeds it names.
  const auto one =
      run_ladder("--runs " + quote(dir.string()) + " --steps-per-period 100 --periods 20 --speeds " + below);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find(std::string("| 4 | ") + below + " | small | decaying |"), std::string::npos) << one.output;
  EXPECT_EQ(one.output.find(std::string("| 4 | ") + above + " |"), std::string::npos) << one.output;
}

}  // namespace
