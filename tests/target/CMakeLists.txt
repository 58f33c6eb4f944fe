# Target tests: built with the SH2A cross compiler, run on the GNU SH simulator
# (CMAKE_CROSSCOMPILING_EMULATOR), whose exit status is the program's.

# The executable really is SH2A code: ELF32, big-endian, SuperH, flags naming sh2a.
rd_add_test(codec-vectors-is-sh2a-elf
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DELF=$<TARGET_FILE:codec_vectors>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sh2a_elf.cmake)

# The simulator's report must equal the host's, line for line (bytes and a digest of
# every decoded value).
set(RD_HOST_BUILD_DIR "" CACHE PATH "Native build folder whose codec_vectors the target's output is compared with")
if(RD_HOST_BUILD_DIR)
    rd_add_test(codec-vectors-match-host
        COMMAND ${CMAKE_COMMAND} -DHOST=${RD_HOST_BUILD_DIR}/tests/codec_vectors
                -DTARGET=$<TARGET_FILE:codec_vectors> -DRUN=${RD_SH2A_RUN}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_reports.cmake)
endif()

# The simulator traps misaligned accesses like the SH2A: so the target programs that
# pass made none.
add_executable(alignment_probe alignment_probe.cpp)
rd_freestanding(alignment_probe)
rd_add_test(simulator-traps-misaligned-access
    COMMAND ${CMAKE_COMMAND} -DRUN=${RD_SH2A_RUN} -DPROBE=$<TARGET_FILE:alignment_probe>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_alignment_trap.cmake)

# The whole firmware on the simulator against the scripted sh2a-sim board: driving,
# charging, kick on ball contact, failsafe timing; exits non-zero on any failed check.
add_executable(firmware_on_sim firmware_on_sim.cpp)
target_link_libraries(firmware_on_sim PRIVATE rd_board_sh2a_sim)
rd_freestanding(firmware_on_sim)
rd_add_test(firmware-on-sim COMMAND firmware_on_sim)

# The bootloader and the updater on the simulator: one complete update (received over the
# link, verified, committed, installed at the restart, the new version reported) and one
# cut by a power loss (the previous image keeps running; the next try completes).
add_executable(bootloader_on_sim bootloader_on_sim.cpp)
target_link_libraries(bootloader_on_sim PRIVATE rd_board_sh2a_sim)
rd_freestanding(bootloader_on_sim)
rd_add_test(bootloader-on-sim COMMAND bootloader_on_sim)

# Cycles of one full 1 kHz tick (all modules) on the simulator; limit 10,000. Also the
# stack high-water mark: at most 2 KiB of gen5's 3 KiB stack (the rest for its reset
# and main frames, and margin).
rd_add_test(firmware-tick-cycles
    COMMAND ${CMAKE_COMMAND} -DRUN=${RD_SH2A_RUN} -DIDLE=$<TARGET_FILE:tick_cost_idle>
            -DTYPICAL=$<TARGET_FILE:tick_cost_typical> -DFRAMES=$<TARGET_FILE:tick_cost_frames>
            -DTELEMETRY=$<TARGET_FILE:tick_cost_telemetry> -DPARAMS=$<TARGET_FILE:tick_cost_params> -DENCODE=$<TARGET_FILE:tick_cost_encode>
            -DSTORE=$<TARGET_FILE:tick_cost_store>
            -DPLANT=$<TARGET_FILE:tick_cost_plant> -DTICKS=${RD_TICK_COST_TICKS} -DLIMIT=10000
            -DSTACK_LIMIT=2048
            -P ${CMAKE_CURRENT_SOURCE_DIR}/measure_tick_cycles.cmake)

# The gen5 images: the application's flash <= 64 KiB and the bootloader's <= its 16 KiB
# protected area, RAM (data + bss + stack) <= 16 KiB each, no heap, no exception tables;
# each linked where memory_map.h says (the bootloader's vectors at 0, the application's
# after its image header in the running area), the two apart.
rd_add_test(gen5-image-budget
    COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DOBJDUMP=${CMAKE_OBJDUMP} -DELF=$<TARGET_FILE:gen5_firmware> -DMAP=${RD_GEN5_FIRMWARE_MAP}
            -DBIN=${RD_GEN5_FIRMWARE_BIN} -DFLASH_LIMIT=65536 -DRAM_LIMIT=16384 -DVECTORS_AT=0x00004020
            -DBOOT_ELF=$<TARGET_FILE:gen5_bootloader> -DBOOT_MAP=${RD_GEN5_BOOTLOADER_MAP}
            -DBOOT_BIN=${RD_GEN5_BOOTLOADER_BIN} -DBOOT_FLASH_LIMIT=16384 -DBOOT_VECTORS_AT=0x00000000
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gen5_image.cmake)
rd_add_test(gen5-firmware-is-sh2a-elf
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DELF=$<TARGET_FILE:gen5_firmware>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sh2a_elf.cmake)
rd_add_test(gen5-bootloader-is-sh2a-elf
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DELF=$<TARGET_FILE:gen5_bootloader>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sh2a_elf.cmake)
