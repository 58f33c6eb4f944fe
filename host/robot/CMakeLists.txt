# rd robot: simulated robots (boards/sim) behind a simulated modem on a pseudo-terminal
# or a UDP port, in real time.
add_library(rd_robot_desk STATIC src/desk.cpp src/pty_port.cpp src/sim_port.cpp src/udp_port.cpp)
target_include_directories(rd_robot_desk PUBLIC include)
target_link_libraries(rd_robot_desk PUBLIC rd_board_sim rd_radio)
rd_target_defaults(rd_robot_desk)
