add_library(rd_motion_testkit STATIC support/reach_reference.cpp support/scenarios.cpp support/recorded_solutions.cpp)
target_include_directories(rd_motion_testkit PUBLIC .)
target_link_libraries(rd_motion_testkit PUBLIC rd_motion)
rd_target_defaults(rd_motion_testkit)
# The reference's dense Newton steps (Eigen) are slow unoptimised; optimise them in Debug too.
target_compile_options(rd_motion_testkit PRIVATE -O2)

# Intercept quality against the time-optimal reference; a short run in CTest, the full
# 10,000 scenarios for the numbers in the README (see there).
add_executable(intercept_quality intercept_quality.cpp)
target_link_libraries(intercept_quality PRIVATE rd_motion_testkit)
rd_target_defaults(intercept_quality)
# Under the sanitizers (Debug) the reference is slow: fewer scenarios there.
if(RD_SANITIZE OR RD_SANITIZE_THREAD)
    rd_add_test(intercept-quality COMMAND intercept_quality --scenarios 40 --closed-loop 40 --check)
else()
    rd_add_test(intercept-quality COMMAND intercept_quality --scenarios 200 --closed-loop 200 --check)
endif()

# The solutions recorded before speed work (see support/recorded_solutions.hpp): rewrite
# tests/data/intercept_solutions.txt with record_intercepts only when they are meant to change.
add_executable(record_intercepts record_intercepts.cpp)
target_link_libraries(record_intercepts PRIVATE rd_motion_testkit)
rd_target_defaults(record_intercepts)

add_executable(motion_tests main.cpp profile_1d_test.cpp trajectory_2d_test.cpp mark_test.cpp intercept_test.cpp
               intercept_recorded_test.cpp route_test.cpp robot_command_test.cpp)
target_link_libraries(motion_tests PRIVATE rd_motion_testkit rd_cpputest)
target_compile_definitions(motion_tests
    PRIVATE RD_INTERCEPT_SOLUTIONS="${PROJECT_SOURCE_DIR}/tests/data/intercept_solutions.txt")
rd_target_defaults(motion_tests)
rd_add_cpputest(motion_tests GROUPS Profile1D Trajectory2D Mark InterceptPaper InterceptBest InterceptRecorded
                ReachReference Route RouteClosedLoop RobotCommand)
