// The case-file reader and typed parameter access: values, their source lines, and the errors a
// user sees for bad input (file, line and key named in each).
#include "case/case_file.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using sloshwing::Bounds;
using sloshwing::CaseFile;
using sloshwing::InputError;
using sloshwing::parse_case_text;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}

const char* sample =
    "[simulation]\n"                                               // 1
    "dt = 0.01\n"                                                  // 2
    "steps = 10\n"                                                 // 3
    "[structure]\n"                                                // 4
    "plugin = \"pitch_plunge\"\n"                                  // 5
    "mass_ratio = 60\n"                                            // 6
    "tank = { fill = 0.5, corners = [[0, 0], [1, 0], [1, 1]] }\n"  // 7
    "flags = [1.0, 2.5]\n";                                        // 8

TEST(CaseFile, ValuesAndLines) {
  const CaseFile c = parse_case_text(sample, "sample.toml");
  const auto* s = c.table("structure");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->get_string("plugin"), "pitch_plunge");
  EXPECT_DOUBLE_EQ(s->get_number("mass_ratio"), 60.0);  // an integer is a number too
  EXPECT_EQ(s->where("mass_ratio").line, 6);
  const auto& tank = s->get_table("tank");
  EXPECT_DOUBLE_EQ(tank.get_number("fill", Bounds::closed(0, 1)), 0.5);
  EXPECT_EQ(tank.get_rows("corners", 2).size(), 3u);
  EXPECT_EQ(s->get_vector("flags"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(c.table("fuel"), nullptr);
}

TEST(CaseFile, SyntaxErrorNamesFileAndLine) {
  const std::string m = message_of([] { parse_case_text("[simulation]\ndt = = 3\n", "broken.toml"); });
  EXPECT_NE(m.find("broken.toml"), std::string::npos) << m;
  EXPECT_NE(m.find(":2"), std::string::npos) << m;
}

TEST(CaseFile, UnknownTopLevelTableSuggestsTheNearest) {
  const std::string m = message_of([] { parse_case_text("[strucure]\nplugin = \"x\"\n", "t.toml"); });
  EXPECT_NE(m.find("strucure"), std::string::npos) << m;
  EXPECT_NE(m.find("structure"), std::string::npos) << m;
  EXPECT_NE(m.find("t.toml:1"), std::string::npos) << m;
}

TEST(Params, WrongTypeNamesKeyAndLine) {
  const CaseFile c = parse_case_text("[structure]\nplugin = \"p\"\nmass_ratio = \"sixty\"\n", "w.toml");
  const std::string m = message_of([&] { c.table("structure")->get_number("mass_ratio"); });
  EXPECT_NE(m.find("w.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("[structure] mass_ratio"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number"), std::string::npos) << m;
}

TEST(Params, NonFiniteAndOutOfRangeRefused) {
  const CaseFile c = parse_case_text("[simulation]\na = nan\nb = inf\nc = -1.0\n", "n.toml");
  const auto& s = *c.table("simulation");
  EXPECT_THROW(s.get_number("a"), InputError);
  EXPECT_THROW(s.get_number("b"), InputError);
  EXPECT_THROW(s.get_number("c", Bounds::positive()), InputError);
  EXPECT_DOUBLE_EQ(s.get_number("c"), -1.0);
  const std::string m = message_of([&] { s.get_number("c", Bounds::positive()); });
  EXPECT_NE(m.find("n.toml:4"), std::string::npos) << m;
}

TEST(Params, MissingRequiredKey) {
  const CaseFile c = parse_case_text("[structure]\nplugin = \"p\"\n", "m.toml");
  const std::string m = message_of([&] { c.table("structure")->get_number("mass_ratio"); });
  EXPECT_NE(m.find("mass_ratio"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(Params, ChoiceListsValidValues) {
  const CaseFile c = parse_case_text("[coupling]\nrelaxation = \"aitkin\"\n", "c.toml");
  const std::string m = message_of([&] {
    c.table("coupling")->get_choice("relaxation", {"aitken", "constant", "none"});
  });
  EXPECT_NE(m.find("did you mean 'aitken'"), std::string::npos) << m;
  EXPECT_NE(m.find("constant"), std::string::npos) << m;
}

TEST(Params, UnusedKeyRejectedWithSuggestion) {
  const CaseFile c = parse_case_text("[structure]\nplugin = \"p\"\nmas_ratio = 3\n", "u.toml");
  const auto& s = *c.table("structure");
  s.get_string("plugin");
  s.get_number("mass_ratio", 1.0, Bounds::positive());
  const std::string m = message_of([&] { s.reject_unused("plugin 'p'"); });
  EXPECT_NE(m.find("u.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'mass_ratio'"), std::string::npos) << m;
}

TEST(Params, UnusedKeyInNestedTable) {
  const CaseFile c = parse_case_text("[fuel]\ntank = { fil = 0.5 }\n", "n.toml");
  const auto& f = *c.table("fuel");
  f.get_table("tank").get_number("fill", 0.3, Bounds::closed(0, 1));
  const std::string m = message_of([&] { f.reject_unused("plugin 'x'"); });
  EXPECT_NE(m.find("fil"), std::string::npos) << m;
  EXPECT_NE(m.find("fill"), std::string::npos) << m;
}

TEST(Overrides, ReplaceAndAddValues) {
  CaseFile c = parse_case_text(sample, "sample.toml");
  sloshwing::apply_override(c, "structure.mass_ratio=75.5");
  sloshwing::apply_override(c, "structure.tank.fill=0.25");
  sloshwing::apply_override(c, "coupling.relaxation=\"constant\"");
  EXPECT_DOUBLE_EQ(c.table("structure")->get_number("mass_ratio"), 75.5);
  EXPECT_DOUBLE_EQ(c.table("structure")->get_table("tank").get_number("fill"), 0.25);
  EXPECT_EQ(c.table("coupling")->get_string("relaxation"), "constant");
  // The override's location says where it came from.
  EXPECT_NE(c.table("structure")->where("mass_ratio").str().find("--set"), std::string::npos);
}

TEST(Overrides, MalformedAssignmentsRefused) {
  CaseFile c = parse_case_text(sample, "sample.toml");
  EXPECT_THROW(sloshwing::apply_override(c, "structure.mass_ratio"), InputError);      // no '='
  EXPECT_THROW(sloshwing::apply_override(c, "mass_ratio=3"), InputError);              // no table
  EXPECT_THROW(sloshwing::apply_override(c, "structure.mass_ratio=[1,"), InputError);  // bad value
  EXPECT_THROW(sloshwing::apply_override(c, "strcture.mass_ratio=3"), InputError);     // unknown table
}

}  // namespace

namespace {

TEST(CaseFile, MissingRequiredKeyNamesTheMisspeltOneBesideIt) {
  const sloshwing::CaseFile c =
      sloshwing::parse_case_text("[structure]\nplugin = \"x\"\nmass_ratoi = 60\n", "typo.toml");
  std::string m;
  try {
    c.table("structure")->get_number("mass_ratio", sloshwing::Bounds::positive());
  } catch (const sloshwing::InputError& e) { m = e.what(); }
  EXPECT_NE(m.find("typo.toml:3"), std::string::npos) << m;  // the misspelt key's line
  EXPECT_NE(m.find("mass_ratio"), std::string::npos) << m;
  EXPECT_NE(m.find("'mass_ratoi'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'mass_ratio'"), std::string::npos) << m;
}

}  // namespace
