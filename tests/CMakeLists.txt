# Golden vectors: the data file is compiled in, so the same check runs on the SH2A
# simulator, which has no file system of ours.
set(_vectors "${CMAKE_CURRENT_SOURCE_DIR}/data/codec_vectors.txt")
set(_vectors_cpp "${CMAKE_CURRENT_BINARY_DIR}/codec_vectors_data.cpp")
add_custom_command(OUTPUT "${_vectors_cpp}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${_vectors} -DOUTPUT=${_vectors_cpp} -DSYMBOL=kCodecVectors
            -P ${PROJECT_SOURCE_DIR}/toolchain/cmake/embed_file.cmake
    DEPENDS "${_vectors}" ${PROJECT_SOURCE_DIR}/toolchain/cmake/embed_file.cmake
    COMMENT "Embedding codec_vectors.txt")

add_library(rd_codec_vectors STATIC shared/vectors/golden_vectors.cpp shared/vectors/flash_vectors.cpp
    shared/vectors/text.cpp "${_vectors_cpp}")
target_include_directories(rd_codec_vectors PUBLIC shared/vectors)
target_link_libraries(rd_codec_vectors PUBLIC rd_codec)
rd_freestanding(rd_codec_vectors)

add_executable(codec_vectors shared/vectors/vector_runner_main.cpp)
target_link_libraries(codec_vectors PRIVATE rd_codec_vectors)
rd_freestanding(codec_vectors)
# On the sh2a build CMAKE_CROSSCOMPILING_EMULATOR makes this run on sh-elf-run.
rd_add_test(codec-vectors COMMAND codec_vectors)

# The golden vectors come from an independent generator: re-run it, so neither it nor the
# committed file can drift from the other.
if(NOT CMAKE_CROSSCOMPILING AND NOT RD_SANITIZE AND NOT RD_SANITIZE_THREAD)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    rd_add_test(codec-vectors-regenerated
        COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DGENERATOR=${CMAKE_CURRENT_SOURCE_DIR}/data/make_codec_vectors.py
                -DCOMMITTED=${_vectors} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/codec_vectors.regenerated.txt
                -P ${CMAKE_CURRENT_SOURCE_DIR}/data/check_generated.cmake)
endif()

if(CMAKE_CROSSCOMPILING)
    add_subdirectory(target)
    return()
endif()

# Debian's CppUTestConfig.cmake points at a wrong include folder; its pkg-config file is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)
add_library(rd_cpputest INTERFACE)
target_link_libraries(rd_cpputest INTERFACE PkgConfig::CPPUTEST)
if(RD_SANITIZE OR RD_SANITIZE_THREAD)
    # LeakSanitizer finds leaks; CppUTest's own operator new would clash with the sanitizers'.
    target_compile_definitions(rd_cpputest INTERFACE CPPUTEST_MEM_LEAK_DETECTION_DISABLED)
endif()
if(RD_SANITIZE_THREAD)
    # Debian's static CppUTest defines the nothrow operator new / delete that clang's static
    # TSan runtime defines too (ASan's runtime does not clash); either pair is a plain
    # malloc / free, which TSan intercepts underneath.
    target_link_options(rd_cpputest INTERFACE -Wl,--allow-multiple-definition)
endif()

add_executable(shared_tests
    shared/main.cpp
    shared/byte_io_test.cpp
    shared/crc16_test.cpp
    shared/fixed_point_test.cpp
    shared/command_frame_test.cpp
    shared/telemetry_frame_test.cpp
    shared/bench_frames_test.cpp
    shared/futaba_modem_test.cpp
    shared/futaba_modem_side_test.cpp
    shared/golden_vectors_test.cpp
    shared/flash_frames_test.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(shared_tests PRIVATE rd_codec rd_codec_vectors rd_cpputest ZLIB::ZLIB)
rd_target_defaults(shared_tests)
rd_add_cpputest(shared_tests GROUPS
    ByteIo Crc16 FixedPoint CommandFrame TelemetryFrame BenchFrames FutabaModemTx FutabaModemRx FutabaModemSide GoldenVectors
    Crc32 ImageHeader FlashFrames)

add_subdirectory(host)
# The firmware's modules run in one thread: ThreadSanitizer has nothing to look at there.
if(NOT RD_SANITIZE_THREAD)
    add_subdirectory(firmware)
endif()
add_subdirectory(boards)

if(RD_FUZZ)
    add_subdirectory(fuzz)
endif()
if(RD_BENCH)
    add_subdirectory(bench)
endif()
