// The documentation's links: every relative link, image and #anchor of README.md, docs/ and plugins/*/README.md
// resolves (core/scripts/check_links.py), the README stays a guide of at most 300 lines, and the layout
// page's claims that can be checked hold (core/scripts/check_layout.py).
#include "test_support.hpp"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

TEST(DocsLinks, EveryLinkInTheReadmeAndDocsResolves) {
  const auto r = run_shell(std::string(SLOSHWING_PYTHON) + " " +
                           quote(std::string(SLOSHWING_SOURCE_DIR) + "/core/scripts/check_links.py"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resolve"), std::string::npos) << r.output;
}

TEST(DocsLinks, TheLayoutPageNamesFoldersThatExistEveryPluginAndWhereItsKeysAre) {
  const auto r = run_shell(std::string(SLOSHWING_PYTHON) + " " +
                           quote(std::string(SLOSHWING_SOURCE_DIR) + "/core/scripts/check_layout.py"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("as docs/layout.md says"), std::string::npos) << r.output;
}

TEST(DocsLinks, TheReadmeIsAGuideOfAtMost300Lines) {
  std::ifstream readme(std::string(SLOSHWING_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(readme) << "README.md not found";
  int lines = 0;
  for (std::string line; std::getline(readme, line);) ++lines;
  EXPECT_GT(lines, 0);
  EXPECT_LE(lines, 300) << "README.md has " << lines << " lines; the reference belongs in docs/";
}

}  // namespace
