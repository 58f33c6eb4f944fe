add_library(rd_vision STATIC src/decode.cpp src/geometry_decode.cpp src/encode.cpp src/udp_receiver.cpp)
target_include_directories(rd_vision PUBLIC include PRIVATE src)
target_link_libraries(rd_vision PUBLIC rd_result rd_proto Eigen3::Eigen)
rd_target_defaults(rd_vision)
