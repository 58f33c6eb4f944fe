# libFuzzer targets (clang only; the asan preset builds them). CTest runs a short,
# fixed number of executions; release checks run them longer (see README).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RD_FUZZ needs clang (libFuzzer); use the asan preset")
endif()

set(RD_FUZZ_RUNS 300000 CACHE STRING "libFuzzer executions per target in CTest")

# rd_add_fuzzer(name source [LIBS lib...] [MAX_LEN n] [RUNS n])
function(rd_add_fuzzer name source)
    cmake_parse_arguments(ARG "" "MAX_LEN;RUNS" "LIBS" ${ARGN})
    if(NOT ARG_MAX_LEN)
        set(ARG_MAX_LEN 512)
    endif()
    if(NOT ARG_RUNS)
        set(ARG_RUNS ${RD_FUZZ_RUNS})
    endif()
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE rd_codec ${ARG_LIBS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    rd_target_defaults(${name})
    set(corpus "${CMAKE_CURRENT_BINARY_DIR}/${name}.corpus")
    file(MAKE_DIRECTORY "${corpus}")
    rd_add_test(${name} COMMAND ${name} -runs=${ARG_RUNS} -seed=1 -max_len=${ARG_MAX_LEN} ${corpus})
endfunction()

rd_add_fuzzer(fuzz_frame_decoders frame_decoders_fuzz.cpp)
rd_add_fuzzer(fuzz_modem_receiver modem_receiver_fuzz.cpp)
rd_add_fuzzer(fuzz_tbn_parser tbn_parser_fuzz.cpp)
rd_add_fuzzer(fuzz_radio_uri radio_uri_fuzz.cpp LIBS rd_radio MAX_LEN 128)
rd_add_fuzzer(fuzz_vision_packet vision_packet_fuzz.cpp LIBS rd_perception MAX_LEN 2048)
# Through the whole loop with a controller, coverage-guided in rd_loop: slower per run.
rd_add_fuzzer(fuzz_log_reader log_reader_fuzz.cpp LIBS rd_loop MAX_LEN 2048 RUNS 100000)
# A TOML parse (and, when it loads, a write and a second parse) is slow: fewer runs.
rd_add_fuzzer(fuzz_config config_fuzz.cpp LIBS rd_config MAX_LEN 8192 RUNS 25000)
# The documented default file and a file with one of each error as starting points.
file(COPY ${PROJECT_SOURCE_DIR}/host/config/rd.toml DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/fuzz_config.corpus)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_config.corpus/seed_errors.toml
     "[team]\ncolour = \"blue\"\n[network]\nvision_port = 70000\n[tracker.ball]\nbirth_min_samples = 2.5\n"
     "[trackr]\nx = 1\n[robot]\nv_max_mps = 0\n")
# Reflection per game event makes an execution slow: fewer in CTest, longer in release checks.
rd_add_fuzzer(fuzz_referee referee_fuzz.cpp LIBS rd_referee MAX_LEN 2048 RUNS 100000)
rd_add_fuzzer(fuzz_log_seek log_seek_fuzz.cpp LIBS rd_log MAX_LEN 4096)
rd_add_fuzzer(fuzz_param_block param_block_fuzz.cpp LIBS rd_firmware MAX_LEN 256)
rd_add_fuzzer(fuzz_param_journal param_journal_fuzz.cpp LIBS rd_firmware MAX_LEN 520)
rd_add_fuzzer(fuzz_image_updater image_updater_fuzz.cpp LIBS rd_firmware rd_hal_doubles MAX_LEN 1024 RUNS 100000)
# A play file run parses TOML: fewer runs keep CTest short (long runs: see README).
rd_add_fuzzer(fuzz_play_file play_file_fuzz.cpp LIBS rd_soccer MAX_LEN 4096 RUNS 60000)
rd_add_fuzzer(fuzz_expression expression_fuzz.cpp LIBS rd_soccer MAX_LEN 256 RUNS 100000)
# The shipped play book seeds the play file fuzzer.
file(GLOB _plays "${PROJECT_SOURCE_DIR}/host/playbook/*.toml")
file(COPY ${_plays} DESTINATION "${CMAKE_CURRENT_BINARY_DIR}/fuzz_play_file.corpus")
# `rd plan` lines run the planners too, so fewer executions; the example scenarios are the seeds.
rd_add_fuzzer(fuzz_plan_line plan_line_fuzz.cpp LIBS rd_plan MAX_LEN 2048 RUNS 2000)
configure_file(${PROJECT_SOURCE_DIR}/tests/data/plan_example.jsonl
               ${CMAKE_CURRENT_BINARY_DIR}/fuzz_plan_line.corpus/plan_example.jsonl COPYONLY)
# The firmware is built without RTTI, which UBSan's vptr check needs.
target_compile_options(fuzz_param_block PRIVATE -fno-sanitize=vptr)
target_compile_options(fuzz_param_journal PRIVATE -fno-sanitize=vptr)
target_compile_options(fuzz_image_updater PRIVATE -fno-sanitize=vptr)

# Valid packets and logs as starting points for the perception fuzzers.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE rd_vision rd_referee rd_log rd_loop rd_perception_testkit)
rd_target_defaults(fuzz_make_seeds)
rd_add_test(fuzz-perception-seeds COMMAND fuzz_make_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_vision_packet.corpus
                                          ${CMAKE_CURRENT_BINARY_DIR}/fuzz_log_reader.corpus
                                          ${CMAKE_CURRENT_BINARY_DIR}/fuzz_referee.corpus
                                          ${CMAKE_CURRENT_BINARY_DIR}/fuzz_log_seek.corpus)
set_tests_properties(${RD_TEST_PREFIX}fuzz-perception-seeds PROPERTIES FIXTURES_SETUP perception_seeds)
set_tests_properties(${RD_TEST_PREFIX}fuzz_vision_packet ${RD_TEST_PREFIX}fuzz_log_reader ${RD_TEST_PREFIX}fuzz_referee
                     ${RD_TEST_PREFIX}fuzz_log_seek PROPERTIES FIXTURES_REQUIRED perception_seeds)
# Inputs that once crashed a fuzzer stay in its corpus, so every run tries them again.
file(COPY ${PROJECT_SOURCE_DIR}/tests/data/fuzz/log_seek_wrapping_index_offset.bin
     DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/fuzz_log_seek.corpus)

# The view's settings from a page, and the message they go back out in.
rd_add_fuzzer(fuzz_view_request view_request_fuzz.cpp LIBS rd_view MAX_LEN 1024 RUNS 100000)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_view_request.corpus/seed_settings.json
     "{\"team_color\": \"blue\", \"max_robots\": 3, \"play_lock\": \"defend\", \"playback\": \"step\", \"seek_s\": 2.5}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_view_request.corpus/seed_sim.json
     "{\"speed\": 0.25, \"place_ball\": [1.5, -2], \"place_robot\": {\"team\": \"blue\", \"id\": 3, \"pos_m\": [0, 1], \"theta_rad\": 1.5}}")

# What other teams' software sends the simulator's control ports (grSim, the SSL simulation
# protocol), from valid messages built by field number.
rd_add_fuzzer(fuzz_grsim_packet grsim_packet_fuzz.cpp LIBS rd_sim_remote MAX_LEN 1024 RUNS 200000)
rd_add_fuzzer(fuzz_sim_protocol sim_protocol_fuzz.cpp LIBS rd_sim_remote rd_proto MAX_LEN 1024 RUNS 200000)
# What grSim and the simulation protocol send back about our robots (the grsim: and
# simctl: radios), through the decoders into the pipeline.
rd_add_fuzzer(fuzz_simulator_feedback simulator_feedback_fuzz.cpp LIBS rd_perception MAX_LEN 1024 RUNS 200000)
add_executable(fuzz_make_sim_seeds make_sim_seeds.cpp)
target_include_directories(fuzz_make_sim_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/support)
rd_target_defaults(fuzz_make_sim_seeds)
rd_add_test(fuzz-sim-seeds COMMAND fuzz_make_sim_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_grsim_packet.corpus
                                                       ${CMAKE_CURRENT_BINARY_DIR}/fuzz_sim_protocol.corpus
                                                       ${CMAKE_CURRENT_BINARY_DIR}/fuzz_simulator_feedback.corpus)
set_tests_properties(${RD_TEST_PREFIX}fuzz-sim-seeds PROPERTIES FIXTURES_SETUP sim_seeds)
set_tests_properties(${RD_TEST_PREFIX}fuzz_grsim_packet ${RD_TEST_PREFIX}fuzz_sim_protocol
                     ${RD_TEST_PREFIX}fuzz_simulator_feedback PROPERTIES FIXTURES_REQUIRED sim_seeds)
