# The radio to the robots: transports (tty, USB by libusb, rd robot's UDP port), the
# Futaba modem protocol over them, and (rd_radio_open) the --radio factory, which also
# reaches simulated robots in this process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(rd_radio STATIC
    src/cable_radio.cpp
    src/libusb_backend.cpp
    src/modem_radio.cpp
    src/radio_thread.cpp
    src/station.cpp
    src/tty_port.cpp
    src/udp_port.cpp
    src/uri.cpp
    src/usb_port.cpp
)
target_include_directories(rd_radio PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(rd_radio PUBLIC rd_codec rd_result Threads::Threads PRIVATE PkgConfig::LIBUSB fmt::fmt)
rd_target_defaults(rd_radio)

# Another simulator's robots (grSim, the SSL simulation protocol) as the radio.
add_library(rd_radio_simulators STATIC src/simulator_commands.cpp src/simulator_radio.cpp)
target_link_libraries(rd_radio_simulators PUBLIC rd_radio PRIVATE rd_proto)
rd_target_defaults(rd_radio_simulators)

add_library(rd_radio_open STATIC src/open.cpp)
target_link_libraries(rd_radio_open PUBLIC rd_radio rd_radio_simulators rd_robot_desk)
rd_target_defaults(rd_radio_open)

# The radio in the live host loop (a CommandSink, the robots' telemetry as packets).
add_library(rd_radio_loop STATIC src/loop_radio.cpp)
target_link_libraries(rd_radio_loop PUBLIC rd_radio rd_loop)
rd_target_defaults(rd_radio_loop)
