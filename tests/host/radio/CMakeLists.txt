add_executable(radio_tests main.cpp modem_radio_test.cpp radio_uri_test.cpp usb_test.cpp simulator_radio_test.cpp
                           simulator_feedback_test.cpp)
target_include_directories(radio_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/host/support)
target_link_libraries(radio_tests PRIVATE rd_radio rd_radio_simulators rd_loop rd_perception rd_proto rd_cpputest)
rd_target_defaults(radio_tests)
rd_add_cpputest(radio_tests GROUPS ModemRadio RadioUri UsbTransport SimulatorRadio SimulatorFeedback)
