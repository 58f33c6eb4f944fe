find_package(benchmark REQUIRED)
add_executable(codec_bench codec_bench.cpp)
target_link_libraries(codec_bench PRIVATE rd_codec benchmark::benchmark)
rd_target_defaults(codec_bench)

add_executable(perception_bench perception_bench.cpp)
target_link_libraries(perception_bench PRIVATE rd_perception rd_perception_testkit benchmark::benchmark)
rd_target_defaults(perception_bench)

add_executable(tracker_accuracy tracker_accuracy.cpp)
target_link_libraries(tracker_accuracy PRIVATE rd_perception_testkit)
rd_target_defaults(tracker_accuracy)

add_executable(tracker_sim_accuracy tracker_sim_accuracy.cpp)
target_link_libraries(tracker_sim_accuracy PRIVATE rd_sim_testkit)
rd_target_defaults(tracker_sim_accuracy)

add_executable(loop_bench loop_bench.cpp)
target_link_libraries(loop_bench PRIVATE rd_loop rd_perception_testkit benchmark::benchmark)
rd_target_defaults(loop_bench)

add_executable(soccer_bench soccer_bench.cpp)
target_link_libraries(soccer_bench PRIVATE rd_soccer benchmark::benchmark)
target_include_directories(soccer_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/soccer)
target_compile_definitions(soccer_bench PRIVATE RD_PLAYBOOK_DIR="${PROJECT_SOURCE_DIR}/host/playbook")
rd_target_defaults(soccer_bench)

add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE rd_motion_testkit benchmark::benchmark)
rd_target_defaults(motion_bench)

add_executable(robot_sim_bench robot_sim_bench.cpp)
target_link_libraries(robot_sim_bench PRIVATE rd_board_sim benchmark::benchmark)
rd_target_defaults(robot_sim_bench)

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
add_executable(sim_bench sim_bench.cpp)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR}/host/sim/src)  # robot_hull.hpp
target_link_libraries(sim_bench PRIVATE rd_sim benchmark::benchmark PkgConfig::BULLET)
rd_target_defaults(sim_bench)

add_executable(view_bench view_bench.cpp)
target_link_libraries(view_bench PRIVATE rd_view rd_perception_testkit benchmark::benchmark PkgConfig::HTTPLIB)
target_compile_definitions(view_bench PRIVATE RD_PLAYBOOK_DIR="${PROJECT_SOURCE_DIR}/host/playbook")
rd_target_defaults(view_bench)

# Every benchmark runs once per CTest run, briefly, so none can rot unseen. No timing is
# asserted here (shared machines): the numbers are for reading, not for passing. The codec's
# and perception's medians go into the figures report (tests/figures).
file(MAKE_DIRECTORY ${RD_FIGURES_DIR}/bench)
foreach(bench codec_bench perception_bench loop_bench soccer_bench motion_bench robot_sim_bench view_bench sim_bench)
    set(repeat OFF)
    if(bench MATCHES "^(codec|perception)_bench$")
        set(repeat ON)
    endif()
    rd_add_test(bench-smoke.${bench}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${bench}> -DOUT=${RD_FIGURES_DIR}/bench/${bench}.json
                -DREPEAT=${repeat} -P ${PROJECT_SOURCE_DIR}/tests/figures/run_benchmark.cmake)
    set_tests_properties(${RD_TEST_PREFIX}bench-smoke.${bench} PROPERTIES FIXTURES_SETUP rd_figures)
endforeach()
rd_add_test(bench-smoke.tracker_accuracy
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tracker_accuracy> -DOUT=${RD_FIGURES_DIR}/tracker_accuracy.txt
            -P ${PROJECT_SOURCE_DIR}/tests/figures/run_to_file.cmake)
set_tests_properties(${RD_TEST_PREFIX}bench-smoke.tracker_accuracy PROPERTIES FIXTURES_SETUP rd_figures)
rd_add_test(bench-smoke.tracker_sim_accuracy
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tracker_sim_accuracy> -DOUT=${RD_FIGURES_DIR}/tracker_sim_accuracy.txt
            -P ${PROJECT_SOURCE_DIR}/tests/figures/run_to_file.cmake)
set_tests_properties(${RD_TEST_PREFIX}bench-smoke.tracker_sim_accuracy PROPERTIES FIXTURES_SETUP rd_figures)
