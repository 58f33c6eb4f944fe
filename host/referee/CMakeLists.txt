add_library(rd_referee STATIC src/referee_message.cpp src/game_event.cpp src/game_state.cpp)
target_include_directories(rd_referee PUBLIC include)
target_link_libraries(rd_referee PUBLIC rd_result rd_vision rd_proto Eigen3::Eigen)
rd_target_defaults(rd_referee)
