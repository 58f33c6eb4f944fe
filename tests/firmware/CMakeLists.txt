# Desktop tests of the firmware modules against the HAL doubles.
add_executable(firmware_tests
    main.cpp
    control/pi_controller_test.cpp
    control/timing_test.cpp
    motion/kinematics_test.cpp
    motion/motion_controller_test.cpp
    dribbler/dribbler_test.cpp
    ballsense/ball_sense_test.cpp
    kicker/kicker_table_test.cpp
    kicker/kicker_test.cpp
    kicker/kicker_property_test.cpp
    link/link_test.cpp
    link/link_host_frames_test.cpp
    link/link_modem_handshake_test.cpp
    params/param_table_test.cpp
    params/param_block_test.cpp
    params/param_journal_test.cpp
    app/robot_test.cpp
    app/robot_params_test.cpp
    app/robot_bench_test.cpp
    app/robot_param_store_test.cpp
    app/robot_flash_test.cpp
    app/wire_types_test.cpp
    boot/boot_loader_test.cpp
    boot/image_updater_test.cpp
)
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_tests PRIVATE rd_firmware rd_hal_doubles rd_cpputest)
rd_target_defaults(firmware_tests)
rd_add_cpputest(firmware_tests GROUPS
    PidController Encoder Timing Kinematics MotionController Dribbler BallSense
    KickerTable Kicker KickerProperty Link LinkHostFrames LinkModemHandshake ParamTable ParamBlock ParamJournal Robot RobotParams
    RobotBench RobotParamStore BootLoader ImageUpdater RobotFlash RobotStart WireTypes)
if(RD_SANITIZE)
    # The firmware is built without RTTI by design; UBSan's vptr check needs the
    # typeinfo of every polymorphic class it sees, so it cannot apply to these tests.
    target_compile_options(firmware_tests PRIVATE -fno-sanitize=vptr)
endif()
