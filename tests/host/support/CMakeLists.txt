add_library(rd_perception_testkit STATIC synthetic.cpp accuracy.cpp ball_world.cpp world_scoring.cpp world_scenarios.cpp
    kick_reference.cpp)
target_include_directories(rd_perception_testkit PUBLIC .)
target_link_libraries(rd_perception_testkit PUBLIC rd_tracker rd_vision)
rd_target_defaults(rd_perception_testkit)

# main() of every host perception suite.
add_library(rd_perception_test_main OBJECT test_main.cpp)
target_link_libraries(rd_perception_test_main PUBLIC rd_proto rd_cpputest)
rd_target_defaults(rd_perception_test_main)

add_executable(make_match_log make_match_log.cpp)
target_link_libraries(make_match_log PRIVATE rd_perception_testkit rd_log rd_referee rd_codec)
rd_target_defaults(make_match_log)

add_executable(play_log_udp play_log_udp.cpp)
target_link_libraries(play_log_udp PRIVATE rd_log)
rd_target_defaults(play_log_udp)

# The tracker against the built-in simulator's truth (Bullet, the simulator's SSL-Vision).
add_library(rd_sim_testkit STATIC sim_ball_scenes.cpp)
target_include_directories(rd_sim_testkit PUBLIC .)
target_link_libraries(rd_sim_testkit PUBLIC rd_perception_testkit rd_sim)
rd_target_defaults(rd_sim_testkit)
