add_library(rd_perception STATIC src/pipeline.cpp src/simulator_feedback.cpp)
target_include_directories(rd_perception PUBLIC include)
target_link_libraries(rd_perception PUBLIC rd_world rd_tracker rd_referee rd_vision rd_codec rd_result PRIVATE rd_proto)
rd_target_defaults(rd_perception)
