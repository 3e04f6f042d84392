#include "dodge/physics/libraries.h"

#include <gtest/gtest.h>

namespace dodge {
namespace {

TEST(Libraries, EachLinkedLibraryAnswersAKnownQuestion) {
  const auto checks = CheckPhysicsLibraries();
  ASSERT_EQ(checks.size(), 5u);
  for (const auto& c : checks) EXPECT_TRUE(c.ok) << c.library << ": " << c.detail;
}

}  // namespace
}  // namespace dodge
