# The host configuration file: schema tables, TOML loader (toml++), formatter.
add_library(rd_config STATIC src/apply.cpp src/host_schema.cpp src/load.cpp src/soccer_schema.cpp src/toml_items.cpp)
target_include_directories(rd_config PUBLIC include)
target_link_libraries(rd_config PUBLIC rd_tracker rd_vision rd_soccer PRIVATE fmt::fmt)
rd_target_defaults(rd_config)
if(RD_FUZZ)
    # For the fuzzer: toml++'s parser compiled in (its header-only mode) and, like ours,
    # instrumented, so coverage guides the fuzzer through it and ASan checks it too.
    target_compile_definitions(rd_config PRIVATE TOML_HEADER_ONLY=1 RD_TOML_COMPILED_IN=1)
    target_compile_options(rd_config PRIVATE -fsanitize=fuzzer-no-link)
    # toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable() in its Unicode whitespace
    # table for some malformed non-ASCII input (upstream issues #190, #295; fixed by PR #305),
    # where the release library reports a parse error. Known and not ours: not reported.
    set_source_files_properties(src/toml_items.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=unreachable)
else()
    find_package(tomlplusplus REQUIRED)
    target_link_libraries(rd_config PRIVATE tomlplusplus::tomlplusplus)
endif()
