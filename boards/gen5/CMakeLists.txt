# The real board: own start-up and linker script (no newlib crt0), an ELF, a raw
# binary and an S-record image, a link map, and their sizes printed after each link.
enable_language(ASM)

set(_ld_in "${CMAKE_CURRENT_SOURCE_DIR}/gen5.ld.in")
set(_ld "${CMAKE_CURRENT_BINARY_DIR}/gen5.ld")
add_custom_command(OUTPUT "${_ld}"
    COMMAND ${CMAKE_C_COMPILER} -E -P -x c -I${CMAKE_CURRENT_SOURCE_DIR} "${_ld_in}" -o "${_ld}"
    DEPENDS "${_ld_in}" "${CMAKE_CURRENT_SOURCE_DIR}/memory_map.h"
    COMMENT "Preprocessing the gen5 linker script")
add_custom_target(gen5_linker_script DEPENDS "${_ld}")

add_executable(gen5_firmware startup.S reset.cpp syscalls.cpp gen5_hal.cpp data_flash.cpp main.cpp)
set_target_properties(gen5_firmware PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${_ld}")
add_dependencies(gen5_firmware gen5_linker_script)
target_include_directories(gen5_firmware PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gen5_firmware PRIVATE rd_firmware)
rd_freestanding(gen5_firmware)
set(_map "${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.map")
target_link_options(gen5_firmware PRIVATE -nostartfiles "-T${_ld}" "-Wl,-Map=${_map}" -Wl,--gc-sections)
add_custom_command(TARGET gen5_firmware POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:gen5_firmware> ${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.bin
    COMMAND ${CMAKE_OBJCOPY} -O srec $<TARGET_FILE:gen5_firmware> ${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.srec
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:gen5_firmware>
    COMMAND ${CMAKE_SIZE} -A $<TARGET_FILE:gen5_firmware>
    COMMENT "gen5 image: .elf, .bin, .srec")
# For the image-budget test in tests/target.
set(RD_GEN5_MAP "${_map}" CACHE INTERNAL "gen5 link map")
set(RD_GEN5_BIN "${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.bin" CACHE INTERNAL "gen5 raw binary")
