# rd bench and rd flash against simulated robots in this process (model time); the radio
# in the host loop (real time).
add_executable(radio_tool_tests main.cpp bench_test.cpp flash_test.cpp radio_thread_test.cpp loop_radio_test.cpp)
target_include_directories(radio_tool_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radio_tool_tests PRIVATE rd_bench rd_flash rd_robot_desk rd_radio_loop rd_perception_testkit
                                               rd_cpputest)
rd_target_defaults(radio_tool_tests)
if(RD_SANITIZE)
    target_compile_options(radio_tool_tests PRIVATE -fno-sanitize=vptr)
endif()
rd_add_cpputest(radio_tool_tests GROUPS BenchOnSim FlashOnSim RadioThread LoopRadio)
