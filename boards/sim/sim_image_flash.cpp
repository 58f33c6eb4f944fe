#include "sim_image_flash.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <vector>

namespace rd::simboard {
namespace {

constexpr std::array<char, 8> kMagic{'R', 'D', 'S', 'I', 'M', 'I', 'M', '1'};
constexpr long kHeaderBytes = static_cast<long>(kMagic.size()) + 8;

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint32_t get_u32(const std::uint8_t* in) {
    return std::uint32_t{in[0]} | std::uint32_t{in[1]} << 8 | std::uint32_t{in[2]} << 16 | std::uint32_t{in[3]} << 24;
}

}  // namespace

SimImageFlash::SimImageFlash(std::span<const std::uint32_t> blocks, std::string path, std::uint32_t noise_seed)
    : RamImageFlash(blocks, kErasePollsPerKib, kProgramPolls, noise_seed), path_(std::move(path)) {}

SimImageFlash::~SimImageFlash() {
    if (file_ != nullptr) std::fclose(file_);
}

FlashFile SimImageFlash::open() {
    if (path_.empty()) return FlashFile::InRam;
    const std::uint32_t units = size_bytes() / kImageUnitBytes;
    file_ = std::fopen(path_.c_str(), "r+b");
    if (file_ == nullptr) {
        if (errno != ENOENT) {
            problem_ = path_ + ": " + std::strerror(errno);
            return FlashFile::Unreadable;
        }
        return write_whole() ? FlashFile::Created : FlashFile::Unreadable;
    }
    std::vector<std::uint8_t> image(static_cast<std::size_t>(kHeaderBytes) + units + size_bytes());
    const std::size_t got = std::fread(image.data(), 1, image.size(), file_);
    const bool extra = std::fgetc(file_) != EOF;
    if (got < static_cast<std::size_t>(kHeaderBytes) || !std::equal(kMagic.begin(), kMagic.end(), image.begin())) {
        problem_ = path_ + ": not an image area file (no RDSIMIM1 header)";
    } else if (get_u32(&image[8]) != size_bytes() || get_u32(&image[12]) != kImageUnitBytes) {
        problem_ = path_ + ": an image area of another geometry";
    } else if (got != image.size() || extra) {
        problem_ = path_ + ": " + std::to_string(got) + (extra ? "+" : "") + " bytes, expected " +
                   std::to_string(image.size());
    }
    for (std::uint32_t u = 0; problem_.empty() && u < units; ++u) {
        const std::uint8_t mapped = image[static_cast<std::size_t>(kHeaderBytes) + u];
        if (mapped > 1) {
            problem_ = path_ + ": a bad unit map";
            break;
        }
        const auto* cells = &image[static_cast<std::size_t>(kHeaderBytes) + units + u * kImageUnitBytes];
        restore_unit(u, std::span<const std::uint8_t>(cells, kImageUnitBytes), mapped == 1);
    }
    if (!problem_.empty()) {
        for (std::uint32_t u = 0; u < units; ++u) {
            static constexpr std::array<std::uint8_t, kImageUnitBytes> kErased = [] {
                std::array<std::uint8_t, kImageUnitBytes> a{};
                a.fill(0xFF);
                return a;
            }();
            restore_unit(u, kErased, false);
        }
        const std::string why = problem_;
        (void)write_whole();
        problem_ = why;
        return FlashFile::Unreadable;
    }
    return FlashFile::Loaded;
}

bool SimImageFlash::write_whole() {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::fopen(path_.c_str(), "w+b");
    if (file_ == nullptr) {
        problem_ = path_ + ": cannot create: " + std::strerror(errno);
        return false;
    }
    std::vector<std::uint8_t> image(kMagic.begin(), kMagic.end());
    put_u32(image, size_bytes());
    put_u32(image, kImageUnitBytes);
    for (std::uint32_t u = 0; u < size_bytes() / kImageUnitBytes; ++u) image.push_back(unit_programmed(u) ? 1 : 0);
    image.insert(image.end(), cells().begin(), cells().end());
    if (std::fwrite(image.data(), 1, image.size(), file_) != image.size() || std::fflush(file_) != 0) {
        problem_ = path_ + ": cannot write: " + std::strerror(errno);
        return false;
    }
    return true;
}

void SimImageFlash::changed(std::uint32_t offset, std::uint32_t length) {
    if (file_ == nullptr) return;
    const std::uint32_t units = size_bytes() / kImageUnitBytes;
    const std::uint32_t first = offset / kImageUnitBytes;
    const std::uint32_t last = (offset + length - 1) / kImageUnitBytes;
    std::vector<std::uint8_t> map;
    for (std::uint32_t u = first; u <= last; ++u) map.push_back(unit_programmed(u) ? 1 : 0);
    const auto cells_at = kHeaderBytes + static_cast<long>(units) + static_cast<long>(first * kImageUnitBytes);
    const std::size_t cells_bytes = std::size_t{last - first + 1} * kImageUnitBytes;
    const bool ok =
        std::fseek(file_, kHeaderBytes + static_cast<long>(first), SEEK_SET) == 0 &&
        std::fwrite(map.data(), 1, map.size(), file_) == map.size() && std::fseek(file_, cells_at, SEEK_SET) == 0 &&
        std::fwrite(cells().data() + std::size_t{first} * kImageUnitBytes, 1, cells_bytes, file_) == cells_bytes &&
        std::fflush(file_) == 0;
    if (!ok) problem_ = path_ + ": cannot write: " + std::strerror(errno);
}

}  // namespace rd::simboard
