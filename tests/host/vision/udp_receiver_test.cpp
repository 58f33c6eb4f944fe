// The UDP receiver on loopback only: unicast to 127.0.0.1 (multicast on lo is not
// available on every machine), bounded waits, address errors.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <span>

#include "rd/vision/udp_receiver.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::vision;

namespace {

void send_to_loopback(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    CHECK(fd >= 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const auto sent = ::sendto(fd, data, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    ::close(fd);
    LONGS_EQUAL(static_cast<long>(size), static_cast<long>(sent));
}

UdpConfig unicast_any_port() {
    UdpConfig c;
    c.group.clear();
    c.port = 0;
    return c;
}

}  // namespace

TEST_GROUP(UdpReceiver){};

TEST(UdpReceiver, ReceivesADatagramOnLoopback) {
    auto rx = UdpReceiver::open(unicast_any_port());
    CHECK(rx.ok());
    CHECK(rx.value().local_port() != 0);
    const std::array<std::uint8_t, 5> msg{1, 2, 3, 4, 5};
    send_to_loopback(rx.value().local_port(), msg.data(), msg.size());
    std::array<std::uint8_t, 64> buf{};
    const auto got = rx.value().receive(buf, 1000);
    CHECK(got.ok());
    CHECK(got.value().has_value());
    LONGS_EQUAL(5, *got.value());
    MEMCMP_EQUAL(msg.data(), buf.data(), msg.size());
}

TEST(UdpReceiver, TimesOutWithNothing) {
    auto rx = UdpReceiver::open(unicast_any_port());
    std::array<std::uint8_t, 64> buf{};
    const auto got = rx.value().receive(buf, 1);
    CHECK(got.ok());
    CHECK_FALSE(got.value().has_value());
}

TEST(UdpReceiver, TruncatedDatagramIsAnError) {
    auto rx = UdpReceiver::open(unicast_any_port());
    const std::array<std::uint8_t, 32> msg{};
    send_to_loopback(rx.value().local_port(), msg.data(), msg.size());
    std::array<std::uint8_t, 8> small{};
    const auto got = rx.value().receive(small, 1000);
    CHECK_FALSE(got.ok());
    CHECK(got.error() == SocketError::Receive);
}

TEST(UdpReceiver, ReceivesWhatWaitsInOneCallUpToItsBuffers) {
    auto rx = UdpReceiver::open(unicast_any_port());
    for (std::uint8_t i = 1; i <= 3; ++i) {
        const std::array<std::uint8_t, 3> msg{i, i, i};
        send_to_loopback(rx.value().local_port(), msg.data(), i);  // 1, 2 and 3 bytes
    }
    std::array<std::array<std::uint8_t, 16>, 2> slots{};
    const std::array<std::span<std::uint8_t>, 2> buffers{slots[0], slots[1]};
    std::array<std::size_t, 2> sizes{};
    auto got = rx.value().receive_waiting(buffers, sizes);  // two buffers: the first two
    CHECK(got.ok());
    LONGS_EQUAL(2, got.value());
    LONGS_EQUAL(1, sizes[0]);
    LONGS_EQUAL(2, sizes[1]);
    BYTES_EQUAL(2, slots[1][1]);
    got = rx.value().receive_waiting(buffers, sizes);  // the third, then nothing (no wait)
    LONGS_EQUAL(1, got.value());
    LONGS_EQUAL(3, sizes[0]);
    BYTES_EQUAL(3, slots[0][2]);
    LONGS_EQUAL(0, rx.value().receive_waiting(buffers, sizes).value());
    // Too large for its buffer: an error, as receive() says.
    const std::array<std::uint8_t, 32> big{};
    send_to_loopback(rx.value().local_port(), big.data(), big.size());
    got = rx.value().receive_waiting(buffers, sizes);
    CHECK_FALSE(got.ok());
    CHECK(got.error() == SocketError::Receive);
}

TEST(UdpReceiver, BadAddressesAreRefused) {
    UdpConfig c;
    c.group = "10.0.0.1";  // not multicast
    CHECK(UdpReceiver::open(c).error() == SocketError::BadAddress);
    c.group = "224.5.23.2";
    c.interface_ip = "not-an-ip";
    CHECK(UdpReceiver::open(c).error() == SocketError::BadAddress);
}

TEST(UdpReceiver, WaitAnyWakesForEitherSocket) {
    auto a = UdpReceiver::open(unicast_any_port());
    auto b = UdpReceiver::open(unicast_any_port());
    const std::array<const UdpReceiver*, 2> both{&a.value(), &b.value()};
    CHECK_FALSE(UdpReceiver::wait_any(both, 1));
    const std::array<std::uint8_t, 3> msg{7, 8, 9};
    send_to_loopback(b.value().local_port(), msg.data(), msg.size());
    CHECK(UdpReceiver::wait_any(both, 1000));
    std::array<std::uint8_t, 16> buf{};
    CHECK_FALSE(a.value().receive(buf, 0).value().has_value());
    LONGS_EQUAL(3, *b.value().receive(buf, 0).value());
}
