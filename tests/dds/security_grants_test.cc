// DDS Security grants topics by name (launch/make_security.sh), and Cyclone
// refuses to create a writer of a topic nobody's grant lists: a topic added
// to the table and not to the script ends the secure swarm at start-up, which
// only the multi-process and compose tests saw. This reads the script.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "dds/dds_topics.h"
#include "util/file_io.h"

namespace swarm::dds {
namespace {

// The topics of every `$(rule DOMAIN "PUBLISHED" PARTITIONS)` of a grant.
std::set<std::string> published_in(const std::string& script) {
  std::set<std::string> out;
  const std::string call = "$(rule ";
  for (auto at = script.find(call); at != std::string::npos; at = script.find(call, at + 1)) {
    // Past the domain ("$domain"), the topics are the next quoted words.
    const auto domain_end = script.find('"', script.find('"', at) + 1);
    const auto open = domain_end == std::string::npos ? domain_end : script.find('"', domain_end + 1);
    const auto close = open == std::string::npos ? open : script.find('"', open + 1);
    if (close == std::string::npos) break;
    std::istringstream topics(script.substr(open + 1, close - open - 1));
    for (std::string t; topics >> t;) out.insert(t);
  }
  return out;
}

TEST(SecurityGrantsTest, EveryTopicOfTheSwarmHasAPublisherGranted) {
  std::string script;
  ASSERT_TRUE(util::read_file(SWARM_LAUNCH_DIR "/make_security.sh", &script));
  const auto granted = published_in(script);
  ASSERT_FALSE(granted.empty()) << "no grant line read: has the script's shape changed?";
  for (const auto& topic : swarm_topics()) EXPECT_TRUE(granted.count(topic)) << topic << " is granted to no publisher";
  for (const auto& topic : granted) EXPECT_NO_THROW(find_topic(topic)) << topic << " is granted but not a swarm topic";
}

}  // namespace
}  // namespace swarm::dds
