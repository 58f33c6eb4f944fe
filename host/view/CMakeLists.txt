# The web view: a page of the field, the plays and the robots, served by `rd --view`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

set(web_files index.html view.js draw.js plots.js view.css)
set(embed_args "")
set(web_paths "")
foreach(f ${web_files})
    list(APPEND embed_args "${f}=${CMAKE_CURRENT_SOURCE_DIR}/web/${f}")
    list(APPEND web_paths "${CMAKE_CURRENT_SOURCE_DIR}/web/${f}")
endforeach()
string(REPLACE ";" "\\;" embed_list "${embed_args}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp
    COMMAND ${CMAKE_COMMAND} "-DFILES=${embed_list}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/assets.cpp
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
    DEPENDS ${web_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
    COMMENT "Embedding the view's page")

add_library(rd_view STATIC src/view_message.cpp src/view_request.cpp src/view_server.cpp src/view_link.cpp
                    ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
target_include_directories(rd_view PUBLIC include)
target_link_libraries(rd_view PUBLIC rd_loop rd_soccer rd_perception rd_config rd_sim
                      PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads fmt::fmt)
rd_target_defaults(rd_view)
