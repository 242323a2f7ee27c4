// Ids claimed by locks: distinct while their holders live, free again when
// one dies, and a clear refusal when every id is held.
#include "util/id_claim.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace swarm::util {
namespace {

namespace fs = std::filesystem;

TEST(IdClaimTest, IdsAreDistinctWhileHeldAndFreedWhenTheHolderDies) {
  const fs::path dir = fs::temp_directory_path() / ("id-claim-" + std::to_string(::getpid())) / "robots";
  fs::remove_all(dir.parent_path());
  // A process that claims an id and dies (without a word to anyone).
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    uint32_t id = 99;
    _exit(claim_id(dir.string(), 3, &id).empty() ? static_cast<int>(id) : 100);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  // Its id is free again; each further claim (an open file of its own, as
  // another process's would be) takes the next.
  uint32_t a = 99, b = 99, c = 99, d = 99;  // 99: none asked for
  EXPECT_EQ(claim_id(dir.string(), 3, &a), "");
  EXPECT_EQ(claim_id(dir.string(), 3, &b), "");
  EXPECT_EQ(claim_id(dir.string(), 3, &c), "");
  EXPECT_EQ(a, 0u);
  EXPECT_EQ(b, 1u);
  EXPECT_EQ(c, 2u);
  EXPECT_EQ(claim_id(dir.string(), 3, &d), "every id of 0..2 is held by a running robot in " + dir.string());
  EXPECT_EQ(d, 99u);
  // An id asked for is claimed if free, refused if held.
  uint32_t held = 1, free_one = 3;
  EXPECT_EQ(claim_id(dir.string(), 3, &held), "id 1 is held by a running robot in " + dir.string());
  EXPECT_EQ(claim_id(dir.string(), 4, &free_one), "");
  EXPECT_EQ(free_one, 3u);
  fs::remove_all(dir.parent_path());
}

TEST(IdClaimTest, AFolderThatCannotBeMadeIsNamed) {
  uint32_t id = 0;
  EXPECT_NE(claim_id("/proc/self/no/such", 3, &id).find("/proc/self/no/such: cannot create folder"), std::string::npos);
}

}  // namespace
}  // namespace swarm::util
