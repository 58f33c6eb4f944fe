# The built-in simulator: its physics, vision, game controller, a match held, stepped and
# placed by hand (CppUTest), and rd sim end to end (short seeded matches: legal play, an
# interception and a shot, a cut radio link, the same JSON twice, the recording replayed).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)  # the robot hull's test compares with Bullet's own hull
add_executable(sim_tests physics_test.cpp robot_contact_test.cpp robot_hull_test.cpp vision_emitter_test.cpp game_controller_test.cpp
                         match_stats_test.cpp remote_decoders_test.cpp control_ports_test.cpp match_control_test.cpp side_worker_test.cpp
                         udp_sender_test.cpp)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/support ${PROJECT_SOURCE_DIR}/host/sim/src)
target_link_libraries(sim_tests PRIVATE rd_sim rd_radio_open rd_perception_test_main rd_cpputest PkgConfig::BULLET)
rd_target_defaults(sim_tests)
rd_add_cpputest(sim_tests GROUPS Physics RobotContact RobotHull VisionEmitter GameController MatchStats RemoteDecoders ControlPorts MatchControl
                MatchSteering UdpSender SideWorker)

rd_add_test(rd-sim-e2e
    COMMAND ${CMAKE_COMMAND} -DRD=$<TARGET_FILE:rd> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
            -DPLAYBOOK=${PROJECT_SOURCE_DIR}/host/playbook -P ${CMAKE_CURRENT_SOURCE_DIR}/sim_e2e.cmake)
set_tests_properties(${RD_TEST_PREFIX}rd-sim-e2e PROPERTIES TIMEOUT 300)
# rd playing on another simulator by grSim's protocol, against rd sim's grSim port: the
# robot status comes back into rd perceive's snapshots and recording (about 13 s of real
# time: alone, so a loaded machine does not starve it).
rd_add_test(rd-grsim-e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/grsim_e2e.sh $<TARGET_FILE:rd> ${PROJECT_SOURCE_DIR}/host/playbook)
set_tests_properties(${RD_TEST_PREFIX}rd-grsim-e2e PROPERTIES TIMEOUT 120 PROCESSORS 2)
