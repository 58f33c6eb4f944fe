add_library(rd_world STATIC src/team_frame.cpp src/build_snapshot.cpp src/game_events.cpp src/digest.cpp
                     src/snapshot_json.cpp)
target_include_directories(rd_world PUBLIC include)
target_link_libraries(rd_world PUBLIC rd_tracker rd_referee rd_vision rd_codec PRIVATE fmt::fmt)
rd_target_defaults(rd_world)
