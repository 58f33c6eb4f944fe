# Desktop tests of the board drivers written as templates over their bus (STYLE.md): the
# boards themselves are built only by the cross preset, so the driver headers are
# compiled here against models of the hardware.
add_executable(gen5_flash_tests
    main.cpp
    gen5/fcu_model.cpp
    gen5/fcu_model_test.cpp
    gen5/fcu_data_flash_test.cpp
    gen5/fcu_journal_test.cpp
    gen5/fcu_rom_model.cpp
    gen5/fcu_rom_flash_test.cpp
)
target_include_directories(gen5_flash_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gen5 ${PROJECT_SOURCE_DIR}/boards/gen5)
target_link_libraries(gen5_flash_tests PRIVATE rd_hal rd_firmware rd_cpputest)
rd_target_defaults(gen5_flash_tests)
rd_add_cpputest(gen5_flash_tests GROUPS
    FcuInit FcuErase FcuProgram FcuRead FcuBlankCheck FcuBusy FcuArguments FcuErrors FcuAbort FcuModel FcuJournal FcuRom)

# The native sim board: the robot model against hand calculations, the simulated modem
# and air, and the firmware's loops closing on the model.
add_executable(sim_board_tests
    main.cpp
    sim/drive_model_test.cpp
    sim/kicker_model_test.cpp
    sim/dribbler_ir_test.cpp
    sim/modem_model_test.cpp
    sim/file_param_flash_test.cpp
    sim/faults_test.cpp
    sim/robot_loops_test.cpp
    sim/sim_boot_test.cpp
)
target_include_directories(sim_board_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_link_libraries(sim_board_tests PRIVATE rd_board_sim rd_cpputest)
rd_target_defaults(sim_board_tests)
rd_add_cpputest(sim_board_tests GROUPS
    SimDrive SimKicker SimDribbler SimIr SimSerialLine SimModem SimFlash SimFaultNames SimFaults SimRobotLoops
    SimRobotFlash SimBoot)
