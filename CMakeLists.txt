cmake_minimum_required(VERSION 3.25)
project(robodragons VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/toolchain/cmake")
include(RdTargets)

set(RD_TEST_PREFIX "" CACHE STRING "Prefix of this build's CTest names")
option(RD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RD_SANITIZE_THREAD "Build with ThreadSanitizer (host suites only)" OFF)
option(RD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RD_BENCH "Build the Google Benchmark programs" ON)

if(RD_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(RD_SANITIZE_THREAD)
    if(RD_SANITIZE)
        message(FATAL_ERROR "RD_SANITIZE_THREAD and RD_SANITIZE exclude each other")
    endif()
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()

enable_testing()

add_subdirectory(shared)
add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(boards)
if(NOT CMAKE_CROSSCOMPILING)
    add_subdirectory(host)
endif()
add_subdirectory(tests)

# Formatting is checked, not hoped for (STYLE.md): one test in the native build.
if(NOT CMAKE_CROSSCOMPILING AND NOT RD_SANITIZE AND NOT RD_SANITIZE_THREAD)
    find_program(RD_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
    rd_add_test(clang-format COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                -DCLANG_FORMAT=${RD_CLANG_FORMAT} -P ${PROJECT_SOURCE_DIR}/toolchain/cmake/check_format.cmake)
endif()

# One CTest run can also run other builds' tests (the test script passes the asan and
# sh2a build folders), so a single summary line covers every suite.
set(RD_ALSO_TEST_BUILDS "" CACHE STRING "Other build folders whose tests this build's CTest runs too")
if(RD_ALSO_TEST_BUILDS)
    set(_aggregate "${CMAKE_BINARY_DIR}/rd_also_test_builds.cmake")
    file(WRITE "${_aggregate}" "# generated: tests of other builds\n")
    foreach(dir IN LISTS RD_ALSO_TEST_BUILDS)
        file(APPEND "${_aggregate}"
            "if(EXISTS \"${dir}/CTestTestfile.cmake\")\n  subdirs(\"${dir}\")\nelse()\n"
            "  add_test(\"missing-build:${dir}\" \"${CMAKE_COMMAND}\" -E false)\nendif()\n")
    endforeach()
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_aggregate}")
endif()
