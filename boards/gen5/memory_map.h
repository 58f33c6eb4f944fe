/* RoboDragons gen5 board (SH2A CPU + FPGA): the memory map, in one place.
 *
 * ASSUMPTION, NOT YET CHECKED AGAINST THE BOARD. The 2012 team description says only
 * "SH2A processor with FPGA". The addresses below are those of an SH7216-class SH2A
 * (on-chip flash from 0x00000000, on-chip RAM at 0xFFF80000) with the FPGA on an
 * external chip-select area; confirm every line against the schematic and the chip
 * manual before flashing a robot.
 *
 * The lengths are the firmware's budgets (flash 64 KiB, RAM 16 KiB including the
 * stack), not the chip's sizes, so the linker itself refuses an image over budget.
 * Plain C preprocessor: included by the linker script (gen5.ld.in) and by C++.
 */
#ifndef RD_GEN5_MEMORY_MAP_H
#define RD_GEN5_MEMORY_MAP_H

/* The on-chip ROM (code flash): the bootloader, then two image areas (firmware/boot).
 * ASSUMPTION, NOT YET CHECKED AGAINST THE CHIP: an SH7216-class user area erased in
 * 8 KiB blocks over its first 64 KiB, then one 64 KiB block, then 128 KiB blocks;
 * program unit 256 bytes (the RX62N FCU's, as flash_registers.hpp). */
#define RD_GEN5_ROM_ORIGIN 0x00000000
#define RD_GEN5_ROM_SMALL_BLOCK 0x00002000 /* 8 KiB, below 64 KiB */
#define RD_GEN5_ROM_PROGRAM_UNIT 0x00000100
#define RD_GEN5_BOOT_ORIGIN 0x00000000 /* the bootloader: two 8 KiB blocks, never erased by the firmware */
#define RD_GEN5_BOOT_LENGTH 0x00004000
#define RD_GEN5_RUN_AREA_ORIGIN 0x00004000 /* the image the robot runs: 6 x 8 KiB + 64 KiB */
#define RD_GEN5_RUN_AREA_LENGTH 0x0001C000
#define RD_GEN5_UPDATE_AREA_ORIGIN 0x00020000 /* where updates are written: one 128 KiB block */
#define RD_GEN5_UPDATE_AREA_LENGTH 0x00020000
#define RD_GEN5_IMAGE_HEADER_BYTES 32 /* rd/codec/firmware_image.hpp: the application follows it */

/* The application, linked after its image header in the running area. */
#define RD_GEN5_FLASH_ORIGIN (RD_GEN5_RUN_AREA_ORIGIN + RD_GEN5_IMAGE_HEADER_BYTES)
#define RD_GEN5_FLASH_LENGTH 0x00010000 /* 64 KiB budget (the area has more) */

#define RD_GEN5_RAM_ORIGIN 0xFFF80000
#define RD_GEN5_RAM_LENGTH 0x00004000  /* 16 KiB budget: .data + .bss + stack */
#define RD_GEN5_STACK_BYTES 0x00000C00 /* 3 KiB: the deepest path is a telemetry encode */

#define RD_GEN5_FPGA_BASE 0x08000000 /* external area of the FPGA register file */

/* On-chip E2 data flash (FLD) and its Flash Control Unit (FCU): flash_registers.hpp.
 * ASSUMPTION, NOT YET CHECKED AGAINST THE CHIP: the SH7216 manual's values were not at
 * hand; these are the Renesas RX62N's (the same FCU family: 32 KiB of data flash in
 * 2 KiB blocks, an 8 KiB FCU firmware copied into the FCU RAM before any command). */
#define RD_GEN5_DATA_FLASH_ORIGIN 0x00100000
#define RD_GEN5_DATA_FLASH_LENGTH 0x00008000   /* 32 KiB */
#define RD_GEN5_DATA_FLASH_BLOCK 0x00000800    /* 2 KiB erase block */
#define RD_GEN5_FCU_FIRMWARE_ORIGIN 0xFEFFE000 /* FCU firmware (read-only) */
#define RD_GEN5_FCU_RAM_ORIGIN 0x007F8000      /* where the FCU runs it from */
#define RD_GEN5_FCU_RAM_LENGTH 0x00002000      /* 8 KiB */

#endif
