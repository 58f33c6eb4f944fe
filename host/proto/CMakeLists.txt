# The SSL wire formats as a library of generated code. It is compiled without our
# warning flags (generated code is not ours to fix) and its include folder is SYSTEM,
# so including the generated headers does not trip -Werror in our targets.
find_package(Protobuf REQUIRED)

set(_protos
    ssl_vision_detection.proto
    ssl_vision_geometry.proto
    ssl_vision_geometry_legacy.proto
    ssl_vision_wrapper.proto
    ssl_vision_wrapper_legacy.proto
    ssl_gc_common.proto
    ssl_gc_game_event.proto
    ssl_gc_referee.proto
    grsim_commands.proto
    grsim_replacement.proto
    grsim_packet.proto
    grsim_robotstatus.proto
    ssl_simulation_error.proto
    ssl_simulation_config.proto
    ssl_simulation_control.proto
    ssl_simulation_robot_control.proto
    ssl_simulation_robot_feedback.proto)

set(_gen "${CMAKE_CURRENT_BINARY_DIR}/gen")
file(MAKE_DIRECTORY "${_gen}/rd/proto")
set(_srcs)
foreach(proto IN LISTS _protos)
    get_filename_component(stem ${proto} NAME_WE)
    set(cc "${_gen}/rd/proto/${stem}.pb.cc")
    set(h "${_gen}/rd/proto/${stem}.pb.h")
    add_custom_command(OUTPUT "${cc}" "${h}"
        COMMAND protobuf::protoc --cpp_out=${_gen}/rd/proto -I ${CMAKE_CURRENT_SOURCE_DIR}
                ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
        DEPENDS ${_protos} protobuf::protoc
        COMMENT "protoc ${proto}")
    list(APPEND _srcs "${cc}")
endforeach()

add_library(rd_proto STATIC ${_srcs})
target_include_directories(rd_proto SYSTEM PUBLIC "${_gen}" "${_gen}/rd/proto")
target_include_directories(rd_proto PUBLIC include)  # our hand-written helpers (wire_bytes.hpp)
target_link_libraries(rd_proto PUBLIC protobuf::libprotobuf)
