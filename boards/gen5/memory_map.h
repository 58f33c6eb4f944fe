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

#define RD_GEN5_FLASH_ORIGIN 0x00000000
#define RD_GEN5_FLASH_LENGTH 0x00010000 /* 64 KiB budget (the chip has more) */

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
