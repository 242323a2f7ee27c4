# Compose tests: docker/compose*.yaml validate, and the swarm runs for real in
# containers (podman through docker-compose, or a Docker engine). They skip
# (77) when docker-compose or an engine is missing; scripts/install-deps.sh
# installs them. Each run uses a compose project and a DDS domain of its own
# and brings everything down in a trap. The run tests build the image first
# (docker/build-image.sh reuses an up-to-date one): minutes on a fresh machine.
set(CT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Compose.FilesValidate COMMAND bash ${CT_DIR}/validate_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Compose.FilesValidate PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
function(swarm_compose_test name script domain)
  add_test(NAME Compose.${name} COMMAND bash ${CT_DIR}/${script} ${PROJECT_SOURCE_DIR} ${domain} ${ARGN})
  set_tests_properties(Compose.${name} PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endfunction()
swarm_compose_test(FiveScaledRobotsRunAndGossipInContainers run_test.sh 212)
swarm_compose_test(MalformedExperimentEndsEveryContainer bad_input_test.sh 216)
swarm_compose_test(FiveRobotsRunUnderDdsSecurityInContainers run_test.sh 194 secure)
# Its "hosts" are compose projects on this machine, its peers localhost.
swarm_compose_test(MultihostFileRunsWithPeersOnOneMachine multihost_test.sh 220)
