# Multi-process tests of the distributed swarm: shell scripts that start real
# world_server, robot_node and monitor processes, each test in a network
# namespace of its own (tests/in_netns.sh; so that two suites, or a user's
# swarm, cannot hear it) and on a DDS domain of its own (where no namespace
# can be made), and clean up every process they start.
set(MP_BIN ${PROJECT_BINARY_DIR})
set(MP_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(swarm_mp_test name script domain)
  add_test(NAME Multiprocess.${name}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/in_netns.sh bash ${MP_DIR}/${script} ${MP_BIN} ${domain} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Multiprocess.${name} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
endfunction()
swarm_mp_test(FiveRobotsRunAndGossipOverDds five_robots_test.sh 180)
swarm_mp_test(GossipOffMatchesOneProcessBitForBit same_as_one_process_test.sh 184)
swarm_mp_test(KilledRobotRejoinsAndNoEvaluationIsLost kill_restart_test.sh 188)
swarm_mp_test(ARobotRestartedAtOnceIsLetBackIn restart_at_once_test.sh 150)
swarm_mp_test(GossipOnEvolvesLikeOneProcess gossip_statistics_test.sh 192)
swarm_mp_test(LaunchScriptLeavesNoProcessBehind launch_script_test.sh 196)
swarm_mp_test(FrozenRobotIsMarkedAbsentAndComesBack frozen_robot_test.sh 200)
swarm_mp_test(RobotsWithoutIdGetFreeOnes free_ids_test.sh 206)
swarm_mp_test(ADuplicateIdIsRefused duplicate_id_test.sh 208)
swarm_mp_test(AKilledWorldEndsEveryProcessWithAReason world_killed_test.sh 210)
# SIGTERM stops of 10 robots: robots first, at once, in discovery, in a checkpoint.
swarm_mp_test(StopsOfEveryKindEndEveryProcessCleanly stop_storm_test.sh 212)
# Two swarms on one domain, each with a --run of its own.
swarm_mp_test(TwoRunsOnOneDomainNeverMix two_runs_test.sh 216)
swarm_mp_test(HalfTheRadioLostTheOverlayHolds gossip_loss_test.sh 214)
swarm_mp_test(APartitionOverDdsSplitsTheOverlayAndItHeals partition_test.sh 186)
swarm_mp_test(TwoOfEightCrashedTheirItemsAgeOutTheyRejoin crash_restart_test.sh 198)
swarm_mp_test(AKilledMonitorRestartedLosesNothing monitor_restart_test.sh 202)
swarm_mp_test(AnEarlyRobotWaitsForTheWorldsStart early_robot_test.sh 218)
swarm_mp_test(InspectorSeesTheLiveSwarm inspect_test.sh 224)
if(SWARM_BUILD_BENCH)
  swarm_mp_test(TheBenchLockstepCarriesTheSwarmsGossip lockstep_gossip_test.sh 96)
endif()
swarm_mp_test(ARecordingReplaysTheSameReports record_replay_test.sh 226)
swarm_mp_test(TsharkDecodesEveryTopicOfACapture capture_test.sh 222)
set_tests_properties(Multiprocess.TsharkDecodesEveryTopicOfACapture PROPERTIES SKIP_RETURN_CODE 77)
# Its swarm is in a namespace of its own; the domain id is for form's sake.
swarm_mp_test(LaunchInANetworkNamespaceWithMulticast launch_netns_test.sh 204)
set_tests_properties(Multiprocess.LaunchInANetworkNamespaceWithMulticast PROPERTIES SKIP_RETURN_CODE 77)

# A hostile participant for the hardening tests (issue 17): forged samples of
# one class onto a live swarm, through the swarm's own topics and QoS.
add_executable(rogue_publisher rogue_publisher.cc)
target_link_libraries(rogue_publisher PRIVATE swarm::dds)
set_target_properties(rogue_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
swarm_mp_test(ForgedSamplesNeitherStopNorPoisonTheSwarm rogue_test.sh 228)
swarm_mp_test(ASecureSwarmRunsAndLetsNoStrangerIn secure_test.sh 182)
# The experiment's crash entries over DDS (docs/robustness.md, "Crashes").
swarm_mp_test(PlannedCrashesKillAndRestartRobotsOverDds planned_crash_test.sh 190)
