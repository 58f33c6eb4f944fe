#pragma once
// The per-robot parameters as one stored block, generated from the parameter table
// (param_table.hpp): every Persisted entry, by id. All fields big-endian:
//
//   magic "RD" | version u8 (2) | count u8 | count × (id u16 | value f32 IEEE 754) | CRC-16
//
// The CRC is CRC-16/CCITT-FALSE (the radio codec's) over every byte before it. The
// block is bytes in, bytes out: where it is stored (the flash journal) is not this
// file's business.
//
// Decoding applies the ids it knows, each checked against its table range (a value
// out of range, not finite, or not whole for an integer field is BadValue, and then
// nothing is applied); ids it does not know are skipped (a block written by a newer
// firmware), and parameters the block lacks keep the value they had (an older
// firmware's block). If an id appears twice the later pair wins. Bytes after the CRC
// are ignored (the store may pad the block to its program unit).
#include <cstddef>
#include <cstdint>
#include <span>

#include "config/robot_config.hpp"
#include "params/param_table.hpp"

namespace rd::fw {

inline constexpr std::uint8_t kParamBlockVersion = 2;
inline constexpr std::size_t kParamBlockHeaderBytes = 4;  // magic, version, count
inline constexpr std::size_t kParamBlockPairBytes = 6;    // id u16, value f32
inline constexpr std::size_t kMaxParamBlockBytes =
    kParamBlockHeaderBytes + kPersistedParamCount * kParamBlockPairBytes + 2;
static_assert(kPersistedParamCount <= 255, "the block's count is one byte");

enum class ParamLoad : std::uint8_t { Ok = 0, Empty, TooShort, BadMagic, BadVersion, BadCrc, BadValue };

[[nodiscard]] const char* to_string(ParamLoad result);

// Writes the block for `config` into `out`; returns its size (kMaxParamBlockBytes),
// or 0 if `out` is too small.
[[nodiscard]] std::size_t encode_param_block(const RobotConfig& config, std::span<std::uint8_t> out);
// Reads a block into `config`. On anything but Ok, `config` is left unchanged. Empty
// means no bytes at all; the other failures are a corrupt or foreign block. The
// values are each within their range; whether the modules accept them together is
// for Robot::configure() to say.
[[nodiscard]] ParamLoad decode_param_block(std::span<const std::uint8_t> block, RobotConfig& config);

}  // namespace rd::fw
