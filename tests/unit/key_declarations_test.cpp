// Declaring a key is what lists it (sloshwing/keys.hpp, KeyDeclarations): the list holds every key
// added, in the order declared, named in its sub-table, with the type, default and range the key
// itself reads with.
#include "case/case_file.hpp"

#include <sloshwing/keys.hpp>

#include <gtest/gtest.h>

namespace {

using namespace sloshwing;

// As a plugin's keys header declares them: at namespace scope, one after another.
KeyDeclarations declared{"model"};
const NumberKey width =
    declared.add(NumberKey{.name = "width", .unit = "m", .doc = "inside width", .bounds = Bounds::closed(1e-4, 1e3)});
const IntegerKey stations =
    declared.add(IntegerKey{.name = "stations", .doc = "points", .lo = 2, .hi = 400, .fallback = 24}, "tank");
const ChoiceKey kind = declared.add(ChoiceKey{.name = "kind", .choices = {"a", "b"}, .fallback = "a"});

TEST(KeyDeclarations, ListsEveryDeclaredKeyInOrderNamedInItsTable) {
  const KeyList& list = declared.list();
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "model.width");
  EXPECT_EQ(list[0].type, "number");
  EXPECT_EQ(list[0].default_value, "");  // required
  EXPECT_EQ(list[0].range, "[0.0001, 1000]");
  EXPECT_EQ(list[0].unit, "m");
  EXPECT_EQ(list[1].name, "model.tank.stations");
  EXPECT_EQ(list[1].default_value, "24");
  EXPECT_EQ(list[1].range, "[2, 400]");
  EXPECT_EQ(list[2].name, "model.kind");
  EXPECT_EQ(list[2].range, "one of: \"a\", \"b\"");
}

TEST(KeyDeclarations, TheDeclaredKeyIsTheOneThatReads) {
  // The constant keeps the key's own name (not the listed one) and its bounds.
  EXPECT_STREQ(width.name, "width");
  EXPECT_EQ(stations.hi, 400);
  EXPECT_EQ(kind.fallback.value(), "a");
}

enum class Walls { dynamic, extrapolated };
const EnumKey<Walls> walls{.name = "walls",
                           .choices = {{"dynamic", Walls::dynamic}, {"extrapolated", Walls::extrapolated}},
                           .fallback = Walls::dynamic};

TEST(EnumKey, ReadsTheValueTheTextNamesAndRefusesOtherTextListingTheNames) {
  const CaseFile c = parse_case_text("[fuel]\nwalls = \"extrapolated\"\n[structure]\nwalls = \"dynamc\"\n", "w.toml");
  EXPECT_EQ(walls.read(*c.table("fuel")), Walls::extrapolated);
  const CaseFile empty = parse_case_text("[fuel]\n", "e.toml");
  EXPECT_EQ(walls.read(*empty.table("fuel")), Walls::dynamic);  // the fallback
  try {
    walls.read(*c.table("structure"));
    FAIL() << "a misspelt choice was read";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("w.toml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("walls"), std::string::npos) << m;
    EXPECT_NE(m.find("dynamic"), std::string::npos) << m;
  }
  const KeyInfo info = walls.info();
  EXPECT_EQ(info.type, "choice");
  EXPECT_EQ(info.default_value, "\"dynamic\"");
  EXPECT_EQ(info.range, "one of: \"dynamic\", \"extrapolated\"");
}

}  // namespace
