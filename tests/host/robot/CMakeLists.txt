# rd robot end to end: a host tool talking to it over its pseudo-terminal and its UDP
# port (each a few seconds of real time), and its option errors.
foreach(mode IN ITEMS pty udp)
    rd_add_test(rd-robot-${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robot_port_e2e.sh $<TARGET_FILE:rd> ${mode})
endforeach()
rd_add_test(rd-robot-cli-errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robot_cli_errors.sh $<TARGET_FILE:rd>)
# Every rd bench command over the pty (about 25 s).
rd_add_test(rd-bench-e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_e2e.sh $<TARGET_FILE:rd>)
# rd flash over the pty, the power cut at 59 points of an update and its install, each
# followed by a second flash; refused images; --all on 6 robots (about a minute).
rd_add_test(rd-flash-e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flash_e2e.sh $<TARGET_FILE:rd>)
set_tests_properties(${RD_TEST_PREFIX}rd-flash-e2e PROPERTIES TIMEOUT 300)
# rd bench and rd flash without a modem, with a silent tty, with a robot restarting mid-flash.
rd_add_test(rd-radio-errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/radio_errors_e2e.sh $<TARGET_FILE:rd>)
# The live host loop over the radio: rd perceive --soccer --radio on rd robot's pty, six
# robots, a recorded match over UDP; the recording replays (about 10 s).
rd_add_test(rd-perceive-radio
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/perceive_radio_e2e.sh $<TARGET_FILE:rd> $<TARGET_FILE:make_match_log>
            $<TARGET_FILE:play_log_udp> ${PROJECT_SOURCE_DIR}/host/playbook)
# These run on the wall clock (rd robot in real time, the tools' own timeouts): alone, so
# a parallel suite cannot starve them into a timeout (with ctest -j2, two processors).
set_tests_properties(${RD_TEST_PREFIX}rd-robot-pty ${RD_TEST_PREFIX}rd-robot-udp ${RD_TEST_PREFIX}rd-bench-e2e
                     ${RD_TEST_PREFIX}rd-flash-e2e ${RD_TEST_PREFIX}rd-radio-errors ${RD_TEST_PREFIX}rd-perceive-radio
                     PROPERTIES PROCESSORS 2)
