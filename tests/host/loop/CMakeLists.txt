add_executable(loop_tests loop_fixtures.cpp loop_test.cpp recorded_run_test.cpp parts_test.cpp replay_wire_test.cpp)
target_link_libraries(loop_tests PRIVATE rd_loop rd_perception_testkit rd_perception_test_main rd_cpputest)
rd_target_defaults(loop_tests)
rd_add_cpputest(loop_tests GROUPS HostLoop RecordedRun Replay ReplayWire Pipeline BatchRecord Sources Recorder ChaseController)

rd_add_test(rd-replay-twice
    COMMAND ${CMAKE_COMMAND} -DMAKE_LOG=$<TARGET_FILE:make_match_log> -DRD=$<TARGET_FILE:rd>
            -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_twice.cmake)
rd_add_test(rd-replay-soccer-twice
    COMMAND ${CMAKE_COMMAND} -DMAKE_LOG=$<TARGET_FILE:make_match_log> -DRD=$<TARGET_FILE:rd>
            -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DPLAYBOOK=${PROJECT_SOURCE_DIR}/host/playbook
            -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_soccer_twice.cmake)
rd_add_test(rd-perceive-record-replay
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_record_replay.sh $<TARGET_FILE:rd> $<TARGET_FILE:make_match_log>
            $<TARGET_FILE:play_log_udp> ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/host/playbook)
