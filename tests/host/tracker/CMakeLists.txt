add_executable(tracker_tests ball_tracker_test.cpp robot_tracker_test.cpp prediction_test.cpp world_tracking_test.cpp
    ball_flight_test.cpp kick_fit_test.cpp)
target_link_libraries(tracker_tests PRIVATE rd_tracker rd_perception_testkit rd_perception_test_main rd_cpputest)
rd_target_defaults(tracker_tests)
rd_add_cpputest(tracker_tests GROUPS BallMotion BallTracker BallFlight RobotFilter RobotTracker CommandHistory Prediction KickFit
    WorldTracking)

# Against the built-in simulator's ground truth (Bullet): the issue's targets as tests.
add_executable(tracker_sim_tests sim_tracking_test.cpp sim_snapshot_test.cpp)
target_link_libraries(tracker_sim_tests PRIVATE rd_sim_testkit rd_perception rd_perception_test_main rd_cpputest)
rd_target_defaults(tracker_sim_tests)
rd_add_cpputest(tracker_sim_tests GROUPS SimTracking SimSnapshot)
