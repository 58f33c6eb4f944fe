#pragma once
// The Flash Control Unit (FCU) of the gen5 board's on-chip E2 data flash, in one place.
//
// ASSUMPTION, NOT YET CHECKED AGAINST THE CHIP. The SH7216 hardware manual was not at
// hand; every address, key and bit below is the Renesas RX62N's (the same FCU family),
// as used by Renesas's RX600 Simple Flash API (r_flash_api_rx) and the RX62N register
// definitions of hirakuni45/RX (RX62x/flash.hpp). Confirm each line against the SH7216
// manual's flash memory section before erasing a robot's parameters. The areas (data
// flash, FCU RAM, FCU firmware) are in memory_map.h.
//
// All values are absolute 32-bit bus addresses; the width of each register's access is
// in its name's comment (8 or 16 bits, never wider).
#include <cstdint>

#include "memory_map.h"

namespace rd::gen5::fcu {

// --- Areas (memory_map.h) -------------------------------------------------------------
inline constexpr std::uint32_t kDataFlashBase = RD_GEN5_DATA_FLASH_ORIGIN;
inline constexpr std::uint32_t kDataFlashBytes = RD_GEN5_DATA_FLASH_LENGTH;
inline constexpr std::uint32_t kBlockBytes = RD_GEN5_DATA_FLASH_BLOCK;
inline constexpr std::uint8_t kBlockCount = static_cast<std::uint8_t>(kDataFlashBytes / kBlockBytes);  // 16
inline constexpr std::uint32_t kProgramUnitBytes = 8;  // the data flash's programming unit
inline constexpr std::uint32_t kFirmwareBase = RD_GEN5_FCU_FIRMWARE_ORIGIN;
inline constexpr std::uint32_t kFcuRamBase = RD_GEN5_FCU_RAM_ORIGIN;
inline constexpr std::uint32_t kFcuRamBytes = RD_GEN5_FCU_RAM_LENGTH;
static_assert(kDataFlashBytes % kBlockBytes == 0 && kBlockCount <= 16);  // DFLRE0/1 hold 16 bits
static_assert(kBlockBytes % kProgramUnitBytes == 0);

// --- Registers ------------------------------------------------------------------------
inline constexpr std::uint32_t kFmodr = 0x007FC402u;      // 8: flash mode
inline constexpr std::uint32_t kFastat = 0x007FC410u;     // 8: flash access status
inline constexpr std::uint32_t kFaeint = 0x007FC411u;     // 8: access error interrupt enable
inline constexpr std::uint32_t kFrdyie = 0x007FC412u;     // 8: flash ready interrupt enable
inline constexpr std::uint32_t kDflre0 = 0x007FC440u;     // 16: data flash read enable, blocks 0-7
inline constexpr std::uint32_t kDflre1 = 0x007FC442u;     // 16: data flash read enable, blocks 8-15
inline constexpr std::uint32_t kDflwe0 = 0x007FC450u;     // 16: data flash P/E enable, blocks 0-7
inline constexpr std::uint32_t kDflwe1 = 0x007FC452u;     // 16: data flash P/E enable, blocks 8-15
inline constexpr std::uint32_t kFcurame = 0x007FC454u;    // 16: FCU RAM enable
inline constexpr std::uint32_t kFstatr0 = 0x007FFFB0u;    // 8: flash status 0
inline constexpr std::uint32_t kFstatr1 = 0x007FFFB1u;    // 8: flash status 1
inline constexpr std::uint32_t kFentryr = 0x007FFFB2u;    // 16: P/E mode entry
inline constexpr std::uint32_t kFresetr = 0x007FFFB6u;    // 16: FCU reset
inline constexpr std::uint32_t kDflbccnt = 0x007FFFCAu;   // 16: data flash blank check control
inline constexpr std::uint32_t kDflbcstat = 0x007FFFCEu;  // 16: data flash blank check status
inline constexpr std::uint32_t kPckar = 0x007FFFE8u;      // 16: peripheral clock notification (MHz)
inline constexpr std::uint32_t kFwepror = 0x0008C289u;    // 8: flash write/erase protection

// --- Keys: the high byte of a 16-bit write; a write without its key is ignored ---------
inline constexpr std::uint16_t kFentryrKey = 0xAA00u;
inline constexpr std::uint16_t kFresetrKey = 0xCC00u;
inline constexpr std::uint16_t kFcurameKey = 0xC400u;
inline constexpr std::uint16_t kDflre0Key = 0x2D00u;
inline constexpr std::uint16_t kDflre1Key = 0xD200u;
inline constexpr std::uint16_t kDflwe0Key = 0x1E00u;
inline constexpr std::uint16_t kDflwe1Key = 0xE100u;
inline constexpr std::uint16_t kKeyMask = 0xFF00u;

// --- Bits -----------------------------------------------------------------------------
inline constexpr std::uint8_t kFmodrFrdmd = 1u << 4;  // register read mode (blank check)

inline constexpr std::uint8_t kFastatDflwpe = 1u << 0;  // P/E of a block not enabled in DFLWE
inline constexpr std::uint8_t kFastatDflrpe = 1u << 1;  // read of a block not enabled in DFLRE
inline constexpr std::uint8_t kFastatDflae = 1u << 3;   // data flash access error
inline constexpr std::uint8_t kFastatCmdlk = 1u << 4;   // command locked (read only)
inline constexpr std::uint8_t kFastatRomae = 1u << 7;   // ROM access error
inline constexpr std::uint8_t kFastatErrors = kFastatDflwpe | kFastatDflrpe | kFastatDflae | kFastatRomae;
// FASTAT as it must read before a status clear can leave the command-locked state.
inline constexpr std::uint8_t kFastatLockedOnly = kFastatCmdlk;

inline constexpr std::uint8_t kFstatr0Prgerr = 1u << 4;
inline constexpr std::uint8_t kFstatr0Erserr = 1u << 5;
inline constexpr std::uint8_t kFstatr0Ilglerr = 1u << 6;  // illegal command or access; command lock
inline constexpr std::uint8_t kFstatr0Frdy = 1u << 7;     // 1: ready, 0: processing
inline constexpr std::uint8_t kFstatr0Errors = kFstatr0Prgerr | kFstatr0Erserr | kFstatr0Ilglerr;

inline constexpr std::uint8_t kFstatr1Fcuerr = 1u << 7;  // FCU internal error: reset the FCU

inline constexpr std::uint16_t kFentryrFentryd = 1u << 7;   // data flash P/E mode
inline constexpr std::uint16_t kFentryrFentry0 = 1u << 0;   // ROM P/E mode (fcu_rom_flash.hpp)
inline constexpr std::uint16_t kFentryrReadMode = 0x0000u;  // as it reads back in read mode

inline constexpr std::uint16_t kFresetrFreset = 1u << 0;
inline constexpr std::uint16_t kFcurameFcrme = 1u << 0;  // CPU access to the FCU RAM

inline constexpr std::uint16_t kDflbccntBcsize = 1u << 0;  // 1: whole block, 0: 8 bytes at BCADR
inline constexpr std::uint16_t kDflbccntBcadr = 0x07F8u;   // bits 3..10: offset in the block
inline constexpr std::uint16_t kDflbcstatBcst = 1u << 0;   // 1: not blank

inline constexpr std::uint8_t kFweprorEnable = 0x01u;   // FLWE = 01: P/E allowed
inline constexpr std::uint8_t kFweprorDisable = 0x02u;  // FLWE = 10: P/E refused

// --- FCU commands: byte writes (data words: 16-bit writes) to a data flash address -----
inline constexpr std::uint8_t kCmdErase = 0x20u;                      // 0x20, 0xD0 at the block
inline constexpr std::uint8_t kCmdProgram = 0xE8u;                    // 0xE8, N, N data words, 0xD0
inline constexpr std::uint8_t kCmdBlankCheck = 0x71u;                 // 0x71, 0xD0 (FMODR.FRDMD = 1)
inline constexpr std::uint8_t kCmdStatusClear = 0x50u;                // alone
inline constexpr std::uint8_t kCmdClockNotify = 0xE9u;                // 0xE9, 0x03, 3 x 0x0F0F, 0xD0
inline constexpr std::uint8_t kCmdFinal = 0xD0u;                      // ends a multi-cycle command
inline constexpr std::uint8_t kProgramWords = kProgramUnitBytes / 2;  // N = 4 for 8 bytes
inline constexpr std::uint8_t kClockNotifyCount = 0x03u;
inline constexpr std::uint16_t kClockNotifyWord = 0x0F0Fu;

// --- The ROM (code flash): fcu_rom_flash.hpp ----------------------------------------------
// ASSUMPTION: ROM P/E commands go to the ROM's own (read) addresses, as on an SH7216 with
// its ROM from address 0; the RX62N maps them elsewhere. The ROM cannot be read while in
// ROM P/E mode: the code that runs then must be in RAM.
inline constexpr std::uint32_t kRomProgramUnitBytes = RD_GEN5_ROM_PROGRAM_UNIT;
inline constexpr std::uint8_t kRomProgramWords = 0x80;  // N = 128 words for 256 bytes
static_assert(kRomProgramWords * 2u == kRomProgramUnitBytes);

// --- Times ----------------------------------------------------------------------------
inline constexpr std::uint32_t kResetHold_us = 35;    // FRESET held this long (tRESW)
inline constexpr std::uint8_t kFentryrReadbacks = 4;  // FENTRYR settles in a few clocks

}  // namespace rd::gen5::fcu
