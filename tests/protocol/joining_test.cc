// Joining, both sides in one process: robot processes' Joiners talk to the
// world's JoinDesk through a carrier that loses every third message, as
// samples are lost before discovery settles. Ids come out unique, a
// duplicate --id is refused, and a restarted robot gets its id back.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "core/bus.h"
#include "robot_node/joiner.h"
#include "world_server/join_desk.h"
#include "world_server/world.h"
#include "world_server/world_node.h"

namespace swarm {
namespace {

using robot::Joiner;
using world::JoinDesk;

class JoiningTest : public ::testing::Test {
 protected:
  JoiningTest() : world_(def()), node_(&world_, &bus_, false), desk_(&node_, 4) {}
  static world::WorldDef def() {
    world::WorldDef d;
    d.robot_count = 4;
    return d;
  }
  // Runs every joiner's stage `ready` until each is answered; every third
  // message, ask or answer, is lost.
  void settle(std::vector<Joiner*> joiners, bool ready) {
    for (double now = 0; now < 30; now += 0.1) {
      bool all = true;
      for (Joiner* j : joiners) {
        const auto ask = j->due(ready, now);
        if (ask && arrives()) {
          const auto a = desk_.on_join(ask->nonce, ask->id, ask->ready);
          if (arrives()) j->on_reply(ask->nonce, a.id, ask->ready);
        }
        all = all && (j->answered(ready) || j->refused());
      }
      if (all) return;
    }
    FAIL() << "joining did not settle";
  }
  // One lockstep tick in which `answering` send their motor.
  void tick(std::set<uint32_t> answering) {
    node_.publish_frame();
    for (uint32_t id : answering) node_.on_motor(MotorCommand{id, world_.tick(), Motor{}, false});
    node_.finish_tick();
  }
  world::World world_;
  InMemoryBus bus_;
  world::WorldNode node_;
  JoinDesk desk_;
  int sent_ = 0;
  bool arrives() { return ++sent_ % 3 != 0; }
};

TEST_F(JoiningTest, RobotsWithoutIdsGetDistinctOnesAndAreCountedIn) {
  std::vector<std::unique_ptr<Joiner>> js;
  std::vector<Joiner*> ptrs;
  for (uint64_t n = 1; n <= 4; ++n) {
    js.push_back(std::make_unique<Joiner>(100 + n, Joiner::kAnyId));
    ptrs.push_back(js.back().get());
  }
  settle(ptrs, false);
  std::set<uint32_t> ids;
  for (auto* j : ptrs) {
    ASSERT_FALSE(j->refused());
    ids.insert(j->id());
  }
  EXPECT_EQ(ids, (std::set<uint32_t>{0, 1, 2, 3}));
  settle(ptrs, true);
  EXPECT_EQ(node_.present_count(), 4u);
}

TEST_F(JoiningTest, ADuplicateIdIsRefusedAndARestartIsNot) {
  Joiner first(1, 2), dup(2, 2);
  settle({&first}, false);
  settle({&first}, true);
  tick({2});
  settle({&dup}, false);
  EXPECT_TRUE(dup.refused());
  EXPECT_NE(dup.why_refused().find("refused id 2"), std::string::npos);
  EXPECT_TRUE(node_.present(2));

  tick({});  // robot 2's process dies: it misses the deadline
  Joiner restarted(3, 2);
  settle({&restarted}, false);
  ASSERT_FALSE(restarted.refused());
  settle({&restarted}, true);
  EXPECT_TRUE(node_.present(2));
  EXPECT_EQ(desk_.holder(2), 3u);
}

}  // namespace
}  // namespace swarm
