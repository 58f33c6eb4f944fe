# The robot application: board-agnostic modules over hal/ and the shared codec.
add_library(rd_firmware STATIC
    app/robot.cpp
    app/start.cpp
    ballsense/ball_sense.cpp
    boot/boot_loader.cpp
    boot/image_slot.cpp
    boot/image_updater.cpp
    dribbler/dribbler.cpp
    kicker/kicker.cpp
    link/byte_intake.cpp
    link/host_requests.cpp
    link/link.cpp
    link/reply_channel.cpp
    motion/kinematics.cpp
    motion/motion_controller.cpp
    params/param_block.cpp
    params/param_journal.cpp
    params/param_table.cpp
    params/param_keeper.cpp
)
target_include_directories(rd_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rd_firmware PUBLIC rd_hal rd_codec)
rd_freestanding(rd_firmware)
