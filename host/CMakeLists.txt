find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Perception: SSL-Vision and referee in, tracker, world snapshots, SSL logs.
add_subdirectory(result)
add_subdirectory(proto)
add_subdirectory(vision)
add_subdirectory(tracker)
add_subdirectory(referee)
add_subdirectory(world)
add_subdirectory(log)
add_subdirectory(perception)
add_subdirectory(loop)
add_subdirectory(config)

# Planners: motion profiles, routes, intercept, marking; the soccer module that calls them.
add_subdirectory(motion)
add_subdirectory(soccer)

add_subdirectory(radio)

# `rd plan`: the planners on JSON Lines (a library, so its tests and fuzzer link it).
find_package(nlohmann_json 3 REQUIRED)
add_library(rd_plan STATIC app/plan_cmd.cpp app/plan_json.cpp)
target_include_directories(rd_plan PUBLIC app)
target_link_libraries(rd_plan PUBLIC rd_motion nlohmann_json::nlohmann_json CLI11::CLI11)
rd_target_defaults(rd_plan)

add_subdirectory(robot)
add_subdirectory(bench)
add_subdirectory(flash)
add_subdirectory(sim)

# The web view (`--view`).
add_subdirectory(view)

add_executable(rd app/main.cpp app/perception_cmds.cpp app/playbook_cmds.cpp app/radio_cmds.cpp app/robot_cmd.cpp
                  app/controllers.cpp app/terminal.cpp app/view_setup.cpp app/sim_cmd.cpp
                  app/tournament_cmd.cpp)
target_link_libraries(rd PRIVATE rd_radio_open rd_radio_loop rd_bench rd_flash rd_robot_desk rd_loop rd_sim rd_config rd_plan rd_soccer
                                 rd_view CLI11::CLI11 fmt::fmt)
rd_target_defaults(rd)
