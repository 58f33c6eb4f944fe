// Plays an SSL log's vision and referee records over UDP to 127.0.0.1, paced by their
// receive times, as SSL-Vision and the game controller would send them: for end-to-end
// tests of `rd perceive`.
//   play_log_udp LOG VISION_PORT REFEREE_PORT
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <thread>

#include "rd/log/log_reader.hpp"

int main(int argc, char** argv) {
    using namespace rd;
    if (argc != 4) {
        std::fprintf(stderr, "usage: play_log_udp LOG VISION_PORT REFEREE_PORT\n");
        return 2;
    }
    auto file = log::open_file_source(argv[1]);
    if (!file) {
        std::fprintf(stderr, "play_log_udp: %s\n", file.message().c_str());
        return 1;
    }
    auto reader = log::LogReader::open(std::move(file.value()));
    if (!reader) {
        std::fprintf(stderr, "play_log_udp: %s\n", reader.message().c_str());
        return 1;
    }
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) {
        std::perror("play_log_udp: socket");
        return 1;
    }
    const auto to = [](const char* port) {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(std::atoi(port)));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return a;
    };
    const sockaddr_in vision = to(argv[2]);
    const sockaddr_in referee = to(argv[3]);
    const auto start = std::chrono::steady_clock::now();
    std::optional<std::int64_t> first_ns;
    std::uint64_t sent = 0;
    for (;;) {
        auto next = reader.value().next();
        if (!next) {
            std::fprintf(stderr, "play_log_udp: %s\n", next.message().c_str());
            ::close(fd);
            return 1;
        }
        if (!next.value()) break;
        const log::Record& r = *next.value();
        const auto type = static_cast<log::MessageType>(r.type);
        const bool is_vision = type == log::MessageType::Vision2014 || type == log::MessageType::Vision2010;
        if (!is_vision && type != log::MessageType::Referee2013) continue;
        if (!first_ns) first_ns = r.receive_ns;
        std::this_thread::sleep_until(start + std::chrono::nanoseconds(r.receive_ns - *first_ns));
        const sockaddr_in& dst = is_vision ? vision : referee;
        if (::sendto(fd, r.payload.data(), r.payload.size(), 0, reinterpret_cast<const sockaddr*>(&dst), sizeof dst) <
            0) {
            std::perror("play_log_udp: sendto");
            ::close(fd);
            return 1;
        }
        ++sent;
    }
    ::close(fd);
    std::printf("play_log_udp: %llu datagrams sent\n", static_cast<unsigned long long>(sent));
    return 0;
}
