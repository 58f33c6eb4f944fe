# The real board: the bootloader and the application, each with the own start-up and
# linker script (no newlib crt0), an ELF, a raw binary, a link map, and their sizes
# printed after each link; the application also as a firmware image for rd flash.
enable_language(ASM)

set(_ld_in "${CMAKE_CURRENT_SOURCE_DIR}/gen5.ld.in")
foreach(kind IN ITEMS app boot)
    set(_ld_${kind} "${CMAKE_CURRENT_BINARY_DIR}/gen5_${kind}.ld")
    set(_define "")
    if(kind STREQUAL "boot")
        set(_define "-DRD_GEN5_BOOTLOADER")
    endif()
    add_custom_command(OUTPUT "${_ld_${kind}}"
        COMMAND ${CMAKE_C_COMPILER} -E -P -x c ${_define} -I${CMAKE_CURRENT_SOURCE_DIR} "${_ld_in}" -o "${_ld_${kind}}"
        DEPENDS "${_ld_in}" "${CMAKE_CURRENT_SOURCE_DIR}/memory_map.h"
        COMMENT "Preprocessing the gen5 linker script (${kind})")
endforeach()
add_custom_target(gen5_linker_scripts DEPENDS "${_ld_app}" "${_ld_boot}")

# gen5_program(target linker-script main-source)
function(gen5_program target ld main)
    add_executable(${target} startup.S reset.cpp syscalls.cpp gen5_hal.cpp data_flash.cpp ${main})
    set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${ld}")
    add_dependencies(${target} gen5_linker_scripts)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE rd_firmware)
    rd_freestanding(${target})
    set(map "${CMAKE_CURRENT_BINARY_DIR}/${target}.map")
    target_link_options(${target} PRIVATE -nostartfiles "-T${ld}" "-Wl,-Map=${map}" -Wl,--gc-sections)
    add_custom_command(TARGET ${target} POST_BUILD
        COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> ${CMAKE_CURRENT_BINARY_DIR}/${target}.bin
        COMMAND ${CMAKE_OBJCOPY} -O srec $<TARGET_FILE:${target}> ${CMAKE_CURRENT_BINARY_DIR}/${target}.srec
        COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${target}>
        COMMAND ${CMAKE_SIZE} -A $<TARGET_FILE:${target}>
        COMMENT "${target}: .elf, .bin, .srec")
endfunction()

gen5_program(gen5_firmware "${_ld_app}" main.cpp)
gen5_program(gen5_bootloader "${_ld_boot}" boot_main.cpp)

# The application as an image rd flash puts on a robot, made by the native build's rd.
set(RD_GEN5_VERSION "1.0.0" CACHE STRING "Version written into the gen5 firmware image")
if(RD_HOST_BUILD_DIR AND EXISTS "${RD_HOST_BUILD_DIR}/host/rd")
    set(_image "${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.rdimg")
    add_custom_command(OUTPUT "${_image}"
        COMMAND "${RD_HOST_BUILD_DIR}/host/rd" image pack --board gen5 --version ${RD_GEN5_VERSION}
                ${CMAKE_CURRENT_BINARY_DIR}/gen5_firmware.bin -o "${_image}"
        DEPENDS gen5_firmware
        COMMENT "gen5 firmware image ${RD_GEN5_VERSION}")
    add_custom_target(gen5_image ALL DEPENDS "${_image}")
endif()

# For the image-budget test in tests/target.
foreach(target IN ITEMS gen5_firmware gen5_bootloader)
    string(TOUPPER ${target} up)
    set(RD_${up}_MAP "${CMAKE_CURRENT_BINARY_DIR}/${target}.map" CACHE INTERNAL "${target} link map")
    set(RD_${up}_BIN "${CMAKE_CURRENT_BINARY_DIR}/${target}.bin" CACHE INTERNAL "${target} raw binary")
endforeach()
