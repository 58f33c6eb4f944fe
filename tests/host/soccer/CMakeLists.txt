add_executable(soccer_tests test_main.cpp expression_test.cpp playbook_test.cpp roles_test.cpp selection_test.cpp geometry_test.cpp rules_test.cpp skills_test.cpp engine_test.cpp
    motion_stage_test.cpp)
target_link_libraries(soccer_tests PRIVATE rd_soccer rd_proto rd_cpputest)
rd_target_defaults(soccer_tests)
target_compile_definitions(soccer_tests PRIVATE RD_PLAYBOOK_DIR="${PROJECT_SOURCE_DIR}/host/playbook")
rd_add_cpputest(soccer_tests GROUPS Expression Playbook Hungarian Roles Selection Geometry Rules Skills Engine MotionStage)

rd_add_test(rd-playbook-check
    COMMAND ${CMAKE_COMMAND} -DRD=$<TARGET_FILE:rd> -DGOOD=${PROJECT_SOURCE_DIR}/host/playbook
            -DBAD=${PROJECT_SOURCE_DIR}/tests/data/bad_playbook -P ${CMAKE_CURRENT_SOURCE_DIR}/playbook_cli.cmake)
