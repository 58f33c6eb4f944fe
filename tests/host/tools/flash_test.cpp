// rd flash against simulated robots (the firmware's updater and bootloader on the sim
// board's file-less image areas, behind simulated modems): one robot, six at once,
// images refused before anything is erased, and a transfer cut by a power loss at every
// single flash operation (header, every unit, the commit mark, the install) or by a
// lost link, each followed by a second flash.
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rd/codec/crc32.hpp"
#include "sim_rig.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::flash::FlashConfig;
using rd::flash::ImageFile;
namespace t = rd::test;

namespace {

constexpr std::uint32_t kNewVersion = rd::codec::make_version(1, 2, 0);

ImageFile image_of(std::uint32_t bytes, std::uint32_t version, rd::codec::BoardId board = rd::codec::BoardId::Sim) {
    ImageFile f;
    f.payload.resize(bytes);
    std::uint32_t x = 12345;
    for (auto& b : f.payload) {
        x = x * 1103515245u + 12345u;
        b = static_cast<std::uint8_t>(x >> 16);
    }
    f.header = {static_cast<std::uint8_t>(board), version, bytes, rd::codec::crc32(f.payload), 0};
    return f;
}

rd::Result<rd::flash::FlashReport, rd::flash::FlashError> flash(t::SimRig& rig, const ImageFile& image,
                                                                FlashConfig config = {}) {
    return rd::flash::flash_robots(*rig.station, image, config, rig.out, rig.stop);
}

std::uint32_t running_version(const t::SimRig& rig, int id) {
    auto& r = rig.robot(id);
    return r.powered() ? r.firmware().running_image().version : 0;
}

}  // namespace

TEST_GROUP(FlashOnSim){};

TEST(FlashOnSim, OneRobotGetsTheNewImage) {
    t::SimRig rig(t::desk({3}));
    const auto image = image_of(20000, kNewVersion);
    FlashConfig c;
    c.robots = {3};
    const auto r = flash(rig, image, c);
    CHECK_TEXT(r.ok(), rig.out.all().c_str());
    CHECK(r.value().all_done());
    LONGS_EQUAL(rd::simboard::kFactoryImageVersion, r.value().robots[0].version_before);
    LONGS_EQUAL(kNewVersion, *r.value().robots[0].version_after);
    LONGS_EQUAL(kNewVersion, running_version(rig, 3));
    CHECK(rig.robot(3).boot().boot == rd::fw::BootAction::Installed);
    LONGS_EQUAL(1, rig.robot(3).restarts());
    CHECK(rig.out.said("robot 3: 1.0.0 -> 1.2.0"));
    std::printf(
        "\n[flash] 1 robot, %u bytes at 115200 baud: payload %.2f s (%.2f KB/s), %.2f s in all, %llu chunks, "
        "%llu queries\n",
        r.value().payload_bytes, r.value().data_s, r.value().payload_bytes / 1000.0 / r.value().data_s,
        r.value().total_s, static_cast<unsigned long long>(r.value().chunks_sent),
        static_cast<unsigned long long>(r.value().queries));
}

TEST(FlashOnSim, AllSixRobotsAtOnceWithTheGen5ImageSize) {
    t::SimRig rig(t::desk({0, 1, 2, 3, 4, 5}));
    const auto image = image_of(44436, kNewVersion);
    const auto r = flash(rig, image);  // --all: whoever answers
    CHECK_TEXT(r.ok(), rig.out.all().c_str());
    LONGS_EQUAL(6, r.value().robots.size());
    CHECK_TEXT(r.value().all_done(), rig.out.all().c_str());
    for (int id = 0; id < 6; ++id) LONGS_EQUAL(kNewVersion, running_version(rig, id));
    std::printf(
        "\n[flash] --all, 6 robots, %u bytes at 115200 baud: payload %.2f s (%.2f KB/s), %.2f s in all, %llu "
        "chunks, %llu queries\n",
        r.value().payload_bytes, r.value().data_s, r.value().payload_bytes / 1000.0 / r.value().data_s,
        r.value().total_s, static_cast<unsigned long long>(r.value().chunks_sent),
        static_cast<unsigned long long>(r.value().queries));
    // The same image on one robot, for the comparison.
    t::SimRig one(t::desk({3}));
    FlashConfig c;
    c.robots = {3};
    const auto single = flash(one, image, c);
    CHECK(single.ok() && single.value().all_done());
    std::printf("[flash] 1 robot, %u bytes at 115200 baud: payload %.2f s (%.2f KB/s), %.2f s in all\n",
                single.value().payload_bytes, single.value().data_s,
                single.value().payload_bytes / 1000.0 / single.value().data_s, single.value().total_s);
}

TEST(FlashOnSim, OverACableToOneRobot) {
    auto options = t::desk({3});
    options.cable = true;  // the robot's UART on the host's port: the host plays its modem
    t::SimRig rig(options);
    const auto image = image_of(20000, kNewVersion);
    FlashConfig c;
    c.robots = {3};
    const auto r = flash(rig, image, c);
    CHECK_TEXT(r.ok() && r.value().all_done(), rig.out.all().c_str());
    LONGS_EQUAL(kNewVersion, running_version(rig, 3));
    LONGS_EQUAL(0, rig.port->world().host_modem().stats().commands);  // no modem was used
    std::printf("\n[flash] 1 robot over a cable, %u bytes at 115200 baud: payload %.2f s (%.2f KB/s)\n",
                r.value().payload_bytes, r.value().data_s, r.value().payload_bytes / 1000.0 / r.value().data_s);
}

TEST(FlashOnSim, AnImageForAnotherBoardIsRefusedBeforeAnythingIsErased) {
    t::SimRig rig(t::desk({3}));
    FlashConfig c;
    c.robots = {3};
    const auto r = flash(rig, image_of(4000, kNewVersion, rd::codec::BoardId::Gen5), c);
    CHECK_FALSE(r.ok());
    CHECK(r.error() == rd::flash::FlashError::Refused);
    CHECK(rig.out.said("refused: the image is for board gen5, this robot is board sim (nothing was erased)"));
    LONGS_EQUAL(0, rig.robot(3).update_area().erases());
    // And the robot itself refuses one that reaches it anyway, before erasing.
    rd::codec::FlashBegin begin{0, 1, 1u << 3, 9, 200, image_of(4000, kNewVersion, rd::codec::BoardId::Gen5).header};
    std::array<std::uint8_t, rd::codec::kFlashBeginFrameBytes> frame{};
    (void)rd::codec::encode_flash_begin(begin, frame);
    (void)rig.station->send(3, frame);
    (void)rig.station->pump(300);
    CHECK(rig.robot(3).firmware().updater().status().fault == rd::codec::FlashFault::WrongBoard);
    LONGS_EQUAL(0, rig.robot(3).update_area().erases());
}

TEST(FlashOnSim, BadFilesAreRefusedBeforeAnythingIsSent) {
    const auto dir = std::filesystem::temp_directory_path() / ("rd-flash-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto image = image_of(3000, kNewVersion);
    const std::string good = (dir / "good.rdimg").string();
    CHECK(rd::flash::write_image_file(good, image.header.board, kNewVersion, 0, image.payload).ok());
    CHECK(rd::flash::read_image_file(good).ok());
    std::ifstream in(good, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const auto write = [&](const char* name, const std::vector<char>& b) {
        const std::string p = (dir / name).string();
        std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
        return rd::flash::read_image_file(p);
    };
    auto truncated = bytes;
    truncated.resize(bytes.size() - 100);
    auto r = write("truncated.rdimg", truncated);
    CHECK(r.error() == rd::flash::ImageFileError::Truncated);
    STRCMP_CONTAINS("truncated: the header announces 3000 bytes of payload, the file holds 2900", r.message().c_str());
    auto corrupted = bytes;
    corrupted[1000] = static_cast<char>(corrupted[1000] ^ 0x04);
    r = write("corrupted.rdimg", corrupted);
    CHECK(r.error() == rd::flash::ImageFileError::Corrupted);
    STRCMP_CONTAINS("corrupted: the payload's CRC-32 is", r.message().c_str());
    auto header = bytes;
    header[9] = static_cast<char>(header[9] ^ 0x01);
    CHECK(write("header.rdimg", header).error() == rd::flash::ImageFileError::NotAnImage);
    auto longer = bytes;
    longer.push_back('x');
    CHECK(write("long.rdimg", longer).error() == rd::flash::ImageFileError::TooLong);
    std::filesystem::remove_all(dir);
}

TEST(FlashOnSim, APowerCutAtEveryFlashOperationLeavesABootableRobotThatASecondFlashCompletes) {
    const auto image = image_of(20000, kNewVersion);
    FlashConfig once;
    once.robots = {3};
    once.max_restarts = 0;  // the first flash gives up when the robot restarts under it
    // Every erase and program of one clean flash and its install, counted.
    std::uint32_t ops = 0;
    {
        t::SimRig rig(t::desk({3}));
        CHECK(flash(rig, image, once).value().all_done());
        ops = rig.robot(3).flash_operations();
    }
    CHECK(ops > 150);  // update area: 1 erase, 79 units, the commit mark; running area: 3 erases, 79 units; installed
    int installed_by_the_first = 0;
    for (std::uint32_t cut = 1; cut <= ops; ++cut) {
        t::SimRig rig(t::desk({3}));
        rig.robot(3).cut_power_at_flash_operation(cut);
        const auto first = flash(rig, image, once);
        CHECK_TEXT(rig.robot(3).power_cuts() == 1, ("cut " + std::to_string(cut)).c_str());
        (void)rig.station->pump(1000);  // power back
        CHECK_TEXT(rig.robot(3).powered(), ("bootable after the cut at operation " + std::to_string(cut)).c_str());
        const std::uint32_t after_cut = running_version(rig, 3);
        CHECK(after_cut == rd::simboard::kFactoryImageVersion || after_cut == kNewVersion);
        if (after_cut == kNewVersion) ++installed_by_the_first;
        const auto second = flash(rig, image, once);
        CHECK_TEXT(second.ok() && second.value().all_done(), (std::to_string(cut) + ": " + rig.out.all()).c_str());
        LONGS_EQUAL(kNewVersion, running_version(rig, 3));
        (void)first;
    }
    std::printf(
        "\n[flash] power cut at each of %u flash operations: always bootable, the second flash completed "
        "every time; after %d of the cuts the new image ran already (cut after the commit: installed at "
        "the restart; or during the first erase, when the flash just began again)\n",
        ops, installed_by_the_first);
}

TEST(FlashOnSim, ALostLinkAtAnyPointKeepsTheOldImage) {
    const auto image = image_of(20000, kNewVersion);
    int points = 0;
    for (std::uint32_t at = 240; at < image.payload.size(); at += 400) {  // every 1/50 of the image
        t::SimRig rig(t::desk({3}));
        FlashConfig lost;
        lost.robots = {3};
        lost.abandon_after_bytes = at;
        const auto first = flash(rig, image, lost);
        CHECK(first.ok() && !first.value().all_done());
        (void)rig.station->pump(2000);
        LONGS_EQUAL(rd::simboard::kFactoryImageVersion, running_version(rig, 3));
        FlashConfig c;
        c.robots = {3};
        const auto second = flash(rig, image, c);
        CHECK(second.ok() && second.value().all_done());
        LONGS_EQUAL(kNewVersion, running_version(rig, 3));
        ++points;
    }
    CHECK(points >= 50);
}
