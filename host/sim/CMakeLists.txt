# The built-in simulator: the field on Bullet, firmware-in-the-loop robots (boards/sim),
# SSL-Vision and the game controller on UDP, both teams' host pipelines, rd sim's match.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)  # libbullet-dev

add_library(rd_sim_physics STATIC src/field_config.cpp src/physics.cpp src/robot_contact.cpp src/robot_hull.cpp src/sim_world.cpp)
target_include_directories(rd_sim_physics PUBLIC include)
# As Bullet's own support search on x86-64: no fused multiply-add (robot_hull.hpp).
set_source_files_properties(src/robot_hull.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(rd_sim_physics PUBLIC rd_board_sim rd_vision Eigen3::Eigen PRIVATE PkgConfig::BULLET)
rd_target_defaults(rd_sim_physics)

# Other teams' software on the simulator: the grSim and SSL simulation protocols' decoders,
# their effect on the robots, and the UDP ports they come in on.
add_library(rd_sim_remote STATIC
    src/control_ports.cpp
    src/grsim_decoder.cpp
    src/grsim_status.cpp
    src/remote_driver.cpp
    src/sim_protocol.cpp
    src/udp_endpoint.cpp
    src/udp_sender.cpp)
target_include_directories(rd_sim_remote PUBLIC include)
target_link_libraries(rd_sim_remote PUBLIC rd_sim_physics rd_codec rd_result PRIVATE rd_proto)
rd_target_defaults(rd_sim_remote)
if(RD_FUZZ)
    target_compile_options(rd_sim_remote PRIVATE -fsanitize=fuzzer-no-link)  # coverage guides its decoders' fuzzers
endif()

find_package(Threads REQUIRED)
add_library(rd_sim STATIC
    src/game_controller.cpp
    src/match.cpp
    src/match_control.cpp
    src/match_stats.cpp
    src/scripted_opponent.cpp
    src/side_worker.cpp
    src/team_host.cpp
    src/vision_emitter.cpp)
target_include_directories(rd_sim PUBLIC include)
target_link_libraries(rd_sim PUBLIC rd_sim_physics rd_sim_remote rd_loop rd_radio rd_referee rd_vision rd_soccer_decision rd_config
                      Threads::Threads PRIVATE fmt::fmt)
rd_target_defaults(rd_sim)
