# The radio codec: one source for the robot (SH2A) and the host.
add_library(rd_codec STATIC
    src/bench_frames.cpp
    src/codec_error.cpp
    src/command_frame.cpp
    src/crc16.cpp
    src/crc32.cpp
    src/firmware_image.cpp
    src/flash_frames.cpp
    src/frame_header.cpp
    src/futaba_modem.cpp
    src/futaba_modem_side.cpp
    src/param_specs.cpp
    src/robot_faults.cpp
    src/telemetry_frame.cpp
)
target_include_directories(rd_codec PUBLIC include)
target_compile_features(rd_codec PUBLIC cxx_std_20)
rd_freestanding(rd_codec)
