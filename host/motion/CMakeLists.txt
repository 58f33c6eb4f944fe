# Planners the soccer module calls: 1-D / 2-D motion profiles, routes, the paper's
# intercept (§5) and ShootCut / PassCut marking (§4). They know nothing of plays.
add_library(rd_motion STATIC
    src/profile_1d.cpp
    src/trajectory_2d.cpp
    src/heading.cpp
    src/field_shape.cpp
    src/mark.cpp
    src/intercept.cpp
    src/intercept_paper.cpp
    src/intercept_best.cpp
    src/route_world.cpp
    src/route.cpp
    src/robot_command.cpp)
target_include_directories(rd_motion PUBLIC include)
target_link_libraries(rd_motion PUBLIC rd_codec Eigen3::Eigen)
rd_target_defaults(rd_motion)
