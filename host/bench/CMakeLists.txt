# rd bench: one robot on the bench over any radio transport.
add_library(rd_bench STATIC src/bench_commands.cpp src/bench_params.cpp src/bench_session.cpp)
target_include_directories(rd_bench PUBLIC include)
target_link_libraries(rd_bench PUBLIC rd_radio PRIVATE fmt::fmt)
rd_target_defaults(rd_bench)
