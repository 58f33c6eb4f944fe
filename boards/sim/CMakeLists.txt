# The native board: the firmware against a physical model of one robot (and the radio
# between robots and hosts), for rd robot, the built-in simulator and the tests.
add_library(rd_board_sim STATIC
    drive_model.cpp
    faults.cpp
    file_param_flash.cpp
    kicker_model.cpp
    modem_model.cpp
    radio_air.cpp
    serial_line.cpp
    sim_image_flash.cpp
    sim_robot.cpp
)
target_include_directories(rd_board_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rd_board_sim PUBLIC rd_firmware rd_codec rd_board_common)
rd_target_defaults(rd_board_sim)
if(RD_SANITIZE)
    # The firmware is built without RTTI, which UBSan's vptr check needs in every file
    # that sees its polymorphic classes.
    target_compile_options(rd_board_sim PUBLIC -fno-sanitize=vptr)
endif()
