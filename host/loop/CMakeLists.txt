# The host loop: packet sources -> perception -> snapshot -> controller -> command sink.
add_library(rd_loop STATIC
    src/batch_record.cpp
    src/chase_controller.cpp
    src/clock.cpp
    src/command_sink.cpp
    src/host_loop.cpp
    src/log_source.cpp
    src/packet.cpp
    src/queue_source.cpp
    src/recorder.cpp
    src/run.cpp
    src/settings.cpp
    src/udp_source.cpp)
target_include_directories(rd_loop PUBLIC include)
target_link_libraries(rd_loop PUBLIC rd_config rd_perception rd_soccer_decision rd_log rd_vision rd_codec rd_result)
rd_target_defaults(rd_loop)
if(RD_FUZZ)
    target_compile_options(rd_loop PRIVATE -fsanitize=fuzzer-no-link)  # coverage guides fuzz_log_reader here
endif()
