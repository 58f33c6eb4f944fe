# The view's C++ suites, and the page in a real headless browser (Debian's chromium and
# chromium-driver through python3-selenium; PIL reads the screenshot's pixels).
find_package(nlohmann_json 3 REQUIRED)
add_executable(view_tests main.cpp view_request_test.cpp view_message_test.cpp view_server_test.cpp view_link_test.cpp)
target_link_libraries(view_tests PRIVATE rd_view rd_cpputest PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
rd_target_defaults(view_tests)
rd_add_cpputest(view_tests GROUPS ViewRequest Playback ViewMessage ViewServer ViewLink)

# Debian's own python (the selenium and PIL packages are its), not one earlier on PATH.
find_program(RD_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
foreach(case page settings playback fps field sim sim-controls)
    rd_add_test(view-browser-${case}
        COMMAND ${RD_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.py ${case} --rd $<TARGET_FILE:rd>
                --make-log $<TARGET_FILE:make_match_log> --playbook ${PROJECT_SOURCE_DIR}/host/playbook
                --work ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${RD_TEST_PREFIX}view-browser-${case} PROPERTIES TIMEOUT 120 RESOURCE_LOCK chromium)
endforeach()
