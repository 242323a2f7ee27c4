#include "core/liveness.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

TEST(LivenessTest, SilentOnlyAfterTheBoundThatApplies) {
  Liveness l(/*start=*/10, /*idle=*/3, /*now=*/100);
  EXPECT_FALSE(l.silent(109));  // waiting for the first message
  EXPECT_TRUE(l.silent(110.5));
  l.observe(1, 105);            // the first one came at 105
  EXPECT_TRUE(l.heard());
  EXPECT_FALSE(l.silent(107.9));
  EXPECT_TRUE(l.silent(108.1));
  l.observe(1, 108.5);          // nothing new: still the one from 105
  EXPECT_TRUE(l.silent(108.5));
  l.observe(2, 108.6);
  EXPECT_FALSE(l.silent(111));
}

}  // namespace
}  // namespace swarm
