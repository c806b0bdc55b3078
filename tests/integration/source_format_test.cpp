// The C++ tree follows .clang-format (core/scripts/format.sh --check; `make format` rewrites it),
// so that a change shows only what it changes.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

TEST(Format, TreeFollowsClangFormat) {
  const auto r = run_shell("bash " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/core/scripts/format.sh") + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("files follow .clang-format"), std::string::npos) << r.output;
}

}  // namespace
