# The platform's floor for the distributed swarm: lockstep over plain UDP.
add_executable(udp_lockstep udp_lockstep.cc)
target_link_libraries(udp_lockstep PRIVATE swarm::util)
# The same lockstep over bare Cyclone DDS, as the swarm's body domain.
add_executable(dds_lockstep dds_lockstep.cc)
target_link_libraries(dds_lockstep PRIVATE swarm::dds swarm::robot)
# Smoke tests: both run a short lockstep to the end and clean up their robots
# (exit 0 only if every robot process exited 0).
add_test(NAME Bench.UdpLockstepRunsToTheEnd COMMAND udp_lockstep --robots 3 --ticks 300)
add_test(NAME Bench.DdsLockstepRunsToTheEnd COMMAND dds_lockstep --robots 3 --ticks 300 --domain 208)
# The bisecting variant: exec'd robot processes running the swarm's DdsBus,
# RobotNode and mind.
add_test(NAME Bench.DdsLockstepWithTheSwarmsRobotsRunsToTheEnd
         COMMAND dds_lockstep --robots 3 --ticks 300 --domain 210 --robot mind --exec)
set_tests_properties(Bench.UdpLockstepRunsToTheEnd Bench.DdsLockstepRunsToTheEnd
                     Bench.DdsLockstepWithTheSwarmsRobotsRunsToTheEnd PROPERTIES TIMEOUT 60)
