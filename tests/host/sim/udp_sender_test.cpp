// Datagrams out: one at a time and several in one call (more than one sendmmsg batch),
// each arriving whole and in order; a bad address refused.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "rd/sim/udp_sender.hpp"
#include "rd/vision/udp_receiver.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::sim::UdpSender;

namespace {

std::vector<std::uint8_t> datagram(std::size_t i) {
    std::vector<std::uint8_t> d(1 + 37 * i);
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = static_cast<std::uint8_t>(i * 31 + k);
    return d;
}

}  // namespace

TEST_GROUP(UdpSender){};

TEST(UdpSender, SeveralDatagramsInOneCallArriveWholeAndInOrder) {
    auto rx = rd::vision::UdpReceiver::open({"", 0, "127.0.0.1"});
    CHECK(rx.ok());
    auto tx = UdpSender::open("127.0.0.1", rx.value().local_port());
    CHECK(tx.ok());
    constexpr std::size_t kCount = 21;  // a batch of 16 and one of 5
    std::vector<std::vector<std::uint8_t>> sent;
    std::vector<std::span<const std::uint8_t>> spans;
    for (std::size_t i = 0; i < kCount; ++i) sent.push_back(datagram(i));
    for (const auto& d : sent) spans.emplace_back(d);
    CHECK(tx.value().send(spans).ok());
    CHECK(tx.value().send(std::span<const std::uint8_t>(sent[3])).ok());  // and one alone after them
    std::array<std::uint8_t, 2048> buffer{};
    for (std::size_t i = 0; i <= kCount; ++i) {
        const std::vector<std::uint8_t>& want = i < kCount ? sent[i] : sent[3];
        auto got = rx.value().receive(buffer, 1000);
        CHECK(got.ok());
        CHECK(got.value().has_value());
        LONGS_EQUAL(want.size(), *got.value());
        CHECK(std::equal(want.begin(), want.end(), buffer.begin()));
    }
    auto none = rx.value().receive(buffer, 0);
    CHECK(none.ok());
    CHECK_FALSE(none.value().has_value());
}

TEST(UdpSender, NoDatagramsIsNoError) {
    auto tx = UdpSender::open("127.0.0.1:9");
    CHECK(tx.ok());
    CHECK(tx.value().send(std::span<const std::span<const std::uint8_t>>{}).ok());
}

TEST(UdpSender, RefusesWhatIsNoAddress) {
    CHECK_FALSE(UdpSender::open("localhost:10020").ok());  // IPv4 numbers only
    CHECK_FALSE(UdpSender::open("127.0.0.1").ok());
    CHECK_FALSE(UdpSender::open("127.0.0.1:0").ok());
    CHECK_FALSE(UdpSender::open("127.0.0.1:65536").ok());
}
