add_library(rd_tracker STATIC
    src/ball_motion.cpp
    src/ball_filter.cpp
    src/ball_flight.cpp
    src/ball_tracker.cpp
    src/kick_fit.cpp
    src/robot_model_filter.cpp
    src/robot_filter.cpp
    src/robot_tracker.cpp
    src/command_history.cpp
    src/prediction.cpp
    src/tracker.cpp)
target_include_directories(rd_tracker PUBLIC include)
target_link_libraries(rd_tracker PUBLIC rd_vision Eigen3::Eigen)
rd_target_defaults(rd_tracker)
