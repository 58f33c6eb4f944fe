#include "params/param_block.hpp"

#include <CppUTest/TestHarness.h>

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "rd/codec/crc16.hpp"

using rd::fw::decode_param_block;
using rd::fw::encode_param_block;
using rd::fw::kMaxParamBlockBytes;
using rd::fw::ParamDef;
using rd::fw::ParamFlag;
using rd::fw::ParamLoad;
using rd::fw::RobotConfig;

namespace {

using Block = std::vector<std::uint8_t>;

Block encode(const RobotConfig& c) {
    Block b(kMaxParamBlockBytes);
    const std::size_t n = encode_param_block(c, b);
    b.resize(n);
    return b;
}

void put_u16(Block& b, std::uint16_t v) {
    b.push_back(static_cast<std::uint8_t>(v >> 8));
    b.push_back(static_cast<std::uint8_t>(v));
}

void put_f32(Block& b, float v) {
    const auto bits = std::bit_cast<std::uint32_t>(v);
    put_u16(b, static_cast<std::uint16_t>(bits >> 16));
    put_u16(b, static_cast<std::uint16_t>(bits));
}

void append_crc(Block& b) { put_u16(b, rd::codec::crc16_ccitt_false(b)); }

// A hand-made block: header, the given pairs, CRC.
Block make_block(const std::vector<std::pair<std::uint16_t, float>>& pairs, std::uint8_t version = 2) {
    Block b{'R', 'D', version, static_cast<std::uint8_t>(pairs.size())};
    for (const auto& [id, value] : pairs) {
        put_u16(b, id);
        put_f32(b, value);
    }
    append_crc(b);
    return b;
}

// The persisted state of a config, as bytes: equal bytes, equal persisted parameters.
Block persisted(const RobotConfig& c) { return encode(c); }

// Every persisted parameter set to a value other than its default.
RobotConfig non_default_config() {
    RobotConfig c{};
    for (const ParamDef& p : rd::fw::param_table()) {
        if (!p.has(ParamFlag::Persisted)) continue;
        const float def = p.get(c, {});
        float v = p.min + 0.29f * (p.max - p.min);
        if (p.has(ParamFlag::Integer)) v = std::floor(v);
        if (v == def) v = p.has(ParamFlag::Integer) ? v + 1.0f : p.min + 0.71f * (p.max - p.min);
        p.set(c, v);
    }
    return c;
}

}  // namespace

TEST_GROUP(ParamBlock){};

TEST(ParamBlock, RoundTripOfEveryPersistedParameter) {
    const RobotConfig written = non_default_config();
    const Block b = encode(written);
    LONGS_EQUAL(kMaxParamBlockBytes, b.size());
    RobotConfig loaded{};
    CHECK(decode_param_block(b, loaded) == ParamLoad::Ok);
    std::size_t checked = 0;
    for (const ParamDef& p : rd::fw::param_table()) {
        if (!p.has(ParamFlag::Persisted)) continue;
        CHECK_TEXT(p.get(written, {}) != p.get(RobotConfig{}, {}), p.name);  // the test really changes it
        CHECK_EQUAL_TEXT(p.get(written, {}), p.get(loaded, {}), p.name);
        ++checked;
    }
    LONGS_EQUAL(rd::fw::kPersistedParamCount, checked);
}

TEST(ParamBlock, LayoutIsHeaderIdValuePairsAndCrcBigEndian) {
    RobotConfig c{};
    c.link.team_id = 9;
    c.kicker.target_V = 180.0f;  // 0x43340000
    const Block b = encode(c);
    LONGS_EQUAL(4 + 6 * rd::fw::kPersistedParamCount + 2, b.size());
    LONGS_EQUAL('R', b[0]);
    LONGS_EQUAL('D', b[1]);
    LONGS_EQUAL(2, b[2]);
    LONGS_EQUAL(rd::fw::kPersistedParamCount, b[3]);
    // The first persisted entry is team_id (0x0100) = 9.0f = 0x41100000.
    const Block first{0x01, 0x00, 0x41, 0x10, 0x00, 0x00};
    CHECK(std::equal(first.begin(), first.end(), b.begin() + 4));
    bool found = false;
    for (std::size_t i = 4; i + 6 <= b.size() - 2; i += 6) {
        if (b[i] == 0x02 && b[i + 1] == 0x00) {
            found = true;
            const Block target{0x43, 0x34, 0x00, 0x00};
            CHECK(std::equal(target.begin(), target.end(), b.begin() + static_cast<std::ptrdiff_t>(i + 2)));
        }
    }
    CHECK(found);
    const auto crc = rd::codec::crc16_ccitt_false(std::span<const std::uint8_t>(b).first(b.size() - 2));
    LONGS_EQUAL(crc >> 8, b[b.size() - 2]);
    LONGS_EQUAL(crc & 0xFF, b[b.size() - 1]);
}

TEST(ParamBlock, EncodeNeedsTheWholeBuffer) {
    std::array<std::uint8_t, kMaxParamBlockBytes - 1> small{};
    LONGS_EQUAL(0, encode_param_block(RobotConfig{}, small));
}

TEST(ParamBlock, UnknownIdsAreSkipped) {
    RobotConfig c{};
    const Block b = make_block({{0x7FFF, 1e30f}, {0x0200, 170.0f}, {0x0001, 99.0f}});  // 0x0001 is read-only
    CHECK(decode_param_block(b, c) == ParamLoad::Ok);
    DOUBLES_EQUAL(170.0, c.kicker.target_V, 0.0);
}

TEST(ParamBlock, MissingIdsKeepTheValueTheyHad) {
    RobotConfig c{};
    c.kicker.target_V = 190.0f;
    c.motion.max_linear_accel_mps2 = 5.0f;
    const Block b = make_block({{0x0101, 6.0f}});
    CHECK(decode_param_block(b, c) == ParamLoad::Ok);
    LONGS_EQUAL(6, c.link.robot_id);
    DOUBLES_EQUAL(190.0, c.kicker.target_V, 0.0);
    DOUBLES_EQUAL(5.0, c.motion.max_linear_accel_mps2, 0.0);
}

TEST(ParamBlock, EmptyBlockIsAnOlderFirmwaresToo) {
    RobotConfig c{};
    c.kicker.target_V = 190.0f;
    CHECK(decode_param_block(make_block({}), c) == ParamLoad::Ok);
    DOUBLES_EQUAL(190.0, c.kicker.target_V, 0.0);
}

TEST(ParamBlock, BytesAfterTheBlockAreIgnored) {
    RobotConfig c{};
    Block b = make_block({{0x0200, 160.0f}});
    b.insert(b.end(), 16, 0xFF);
    CHECK(decode_param_block(b, c) == ParamLoad::Ok);
    DOUBLES_EQUAL(160.0, c.kicker.target_V, 0.0);
}

TEST(ParamBlock, EachCorruptionHasItsCodeAndLeavesTheConfigUntouched) {
    RobotConfig c = non_default_config();
    const Block before = persisted(c);
    const Block good = encode(RobotConfig{});
    const auto expect = [&](const Block& b, ParamLoad code) {
        CHECK_EQUAL(static_cast<int>(code), static_cast<int>(decode_param_block(b, c)));
        CHECK(persisted(c) == before);
    };
    expect({}, ParamLoad::Empty);
    expect({'R', 'D', 2, 0, 0x12}, ParamLoad::TooShort);
    expect(Block(good.begin(), good.end() - 1), ParamLoad::TooShort);  // the count promises more pairs
    Block magic = good;
    magic[1] = 'X';
    expect(magic, ParamLoad::BadMagic);
    Block erased(kMaxParamBlockBytes, 0xFF);  // never written
    expect(erased, ParamLoad::BadMagic);
    expect(make_block({{0x0200, 170.0f}}, 1), ParamLoad::BadVersion);
    Block crc = good;
    crc[10] ^= 0x01;
    expect(crc, ParamLoad::BadCrc);
    Block trailer = good;
    trailer.back() ^= 0x80;
    expect(trailer, ParamLoad::BadCrc);
}

TEST(ParamBlock, ABadValueAppliesNothing) {
    RobotConfig c{};
    const Block before = persisted(c);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    // Each time a valid pair comes first: it must not be applied either.
    for (const auto& bad : std::vector<std::pair<std::uint16_t, float>>{{0x0200, 250.0f},
                                                                        {0x0200, 149.0f},
                                                                        {0x0200, nan},
                                                                        {0x0211, inf},
                                                                        {0x0212, -inf},
                                                                        {0x0101, 16.0f},
                                                                        {0x0101, 2.5f},
                                                                        {0x0100, -1.0f}}) {
        const Block b = make_block({{0x0101, 7.0f}, {0x0300, 6.0f}, bad});
        LONGS_EQUAL(static_cast<int>(ParamLoad::BadValue), static_cast<int>(decode_param_block(b, c)));
        CHECK(persisted(c) == before);
        LONGS_EQUAL(0, c.link.robot_id);
    }
}

TEST(ParamBlock, ResultNames) {
    STRCMP_EQUAL("ok", rd::fw::to_string(ParamLoad::Ok));
    STRCMP_EQUAL("bad-value", rd::fw::to_string(ParamLoad::BadValue));
    STRCMP_EQUAL("bad-crc", rd::fw::to_string(ParamLoad::BadCrc));
}

// Random bytes, and valid blocks with random damage (CRC fixed up half the time so the
// value checks are reached): never a crash, and either Ok with every persisted value
// valid, or an error with the config exactly as before.
TEST(ParamBlock, FuzzNeverCrashesAndNeverHalfApplies) {
    std::mt19937 rng(20261212u);
    std::uniform_int_distribution<int> byte(0, 255);
    const Block valid = encode(non_default_config());
    std::array<int, 7> results{};
    for (int iteration = 0; iteration < 20000; ++iteration) {
        Block b;
        if (iteration % 2 == 0) {
            const auto n = static_cast<std::size_t>(rng() % (kMaxParamBlockBytes + 16));
            for (std::size_t i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(byte(rng)));
            if (n >= 3 && rng() % 4 != 0) {  // a plausible header, so the later checks run too
                b[0] = 'R';
                b[1] = 'D';
                b[2] = 2;
            }
        } else {
            b = valid;
            const int flips = 1 + static_cast<int>(rng() % 4);
            for (int f = 0; f < flips; ++f) b[rng() % (b.size() - 2)] = static_cast<std::uint8_t>(byte(rng));
            if (rng() % 2 == 0) {
                b.resize(b.size() - 2);
                append_crc(b);
            }
            if (rng() % 8 == 0) b.resize(rng() % b.size());
        }
        RobotConfig c{};
        const Block before = persisted(c);
        const ParamLoad r = decode_param_block(b, c);
        ++results[static_cast<std::size_t>(r)];
        if (r == ParamLoad::Ok) {
            for (const ParamDef& p : rd::fw::param_table())
                if (p.has(ParamFlag::Persisted)) CHECK(rd::fw::param_value_valid(p, p.get(c, {})));
        } else {
            CHECK(persisted(c) == before);
        }
    }
    // Every outcome was reached, so the loop exercised each path.
    for (int n : results) CHECK(n > 0);
}
