// The loop's parts: the batch record's bytes, the packet sources, the scripted controller.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "loop_fixtures.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/loop/batch_record.hpp"
#include "rd/loop/chase_controller.hpp"
#include "rd/loop/queue_source.hpp"
#include "rd/loop/recorder.hpp"
#include "rd/loop/udp_source.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace rd;

namespace {

std::vector<std::uint8_t> frame_bytes(std::uint16_t sequence) {
    codec::CommandFrame f;
    f.team_id = 1;
    f.sequence = sequence;
    f.robot_count = 1;
    f.robots[0].robot_id = 4;
    f.robots[0].vx_mps = 1.0f;
    std::vector<std::uint8_t> out(codec::kMaxCommandFrameBytes);
    out.resize(codec::encode_command(f, out).size);
    return out;
}

loop::Packet packet(std::int64_t ns, std::uint8_t tag) { return {ns, loop::PacketKind::Referee, {tag}}; }

}  // namespace

TEST_GROUP(BatchRecord){};

TEST(BatchRecord, BytesAreVersionStatusSequenceFrame) {
    const auto frame = frame_bytes(300);
    const auto rec = loop::encode_batch_record(loop::SendStatus::Refused, 0x0102030405060708ull, frame);
    LONGS_EQUAL(10 + frame.size(), rec.size());
    const std::uint8_t header[] = {1, 1, 1, 2, 3, 4, 5, 6, 7, 8};
    CHECK(std::equal(std::begin(header), std::end(header), rec.begin()));
    CHECK(std::equal(frame.begin(), frame.end(), rec.begin() + 10));
    const auto back = loop::decode_batch_record(rec);
    CHECK(back.ok());
    CHECK(back.value().status == loop::SendStatus::Refused);
    CHECK(back.value().snapshot_sequence == 0x0102030405060708ull);
    LONGS_EQUAL(300, back.value().frame.sequence);
    LONGS_EQUAL(4, back.value().frame.robots[0].robot_id);
}

TEST(BatchRecord, DamagedRecordsAreRefusedWithTheirReason) {
    const auto good = loop::encode_batch_record(loop::SendStatus::Sent, 9, frame_bytes(1));
    auto short_one = std::vector<std::uint8_t>(good.begin(), good.begin() + 9);
    CHECK(loop::decode_batch_record(short_one).error() == loop::BatchRecordError::TooShort);
    auto version = good;
    version[0] = 2;
    CHECK(loop::decode_batch_record(version).error() == loop::BatchRecordError::BadVersion);
    auto status = good;
    status[1] = 2;
    CHECK(loop::decode_batch_record(status).error() == loop::BatchRecordError::BadStatus);
    auto frame = good;
    frame.back() ^= 0x40;  // the frame's CRC
    const auto r = loop::decode_batch_record(frame);
    CHECK(r.error() == loop::BatchRecordError::BadFrame);
    STRCMP_CONTAINS("CRC", r.message().c_str());
}

TEST_GROUP(Sources){};

namespace {

void send_to(std::uint16_t port, std::uint8_t tag) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const std::uint8_t byte = tag;
    CHECK(::sendto(fd, &byte, 1, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 1);
    ::close(fd);
}

struct UdpPair {
    vision::UdpReceiver vision = std::move(vision::UdpReceiver::open({"", 0, "127.0.0.1"}).value());
    vision::UdpReceiver referee = std::move(vision::UdpReceiver::open({"", 0, "127.0.0.1"}).value());
    void send(std::uint8_t vision_n, std::uint8_t referee_n) {
        for (std::uint8_t i = 0; i < vision_n; ++i) send_to(vision.local_port(), static_cast<std::uint8_t>(10 + i));
        for (std::uint8_t i = 0; i < referee_n; ++i) send_to(referee.local_port(), static_cast<std::uint8_t>(20 + i));
    }
};

}  // namespace

TEST(Sources, UdpSourceTakingWhatIsKnownToWaitGivesNextsOrderWithoutAskingEmptySockets) {
    loop::ManualClock clock;
    UdpPair asked, told;
    loop::UdpSource by_asking(asked.vision, asked.referee, clock);
    loop::UdpSource by_count(told.vision, told.referee, clock);
    loop::Packet a, b;
    // Three rounds as a simulator's frames: vision packets and a referee message or none.
    for (const auto& [v, r] : {std::pair<std::uint8_t, std::uint8_t>{4, 1}, {4, 0}, {1, 2}}) {
        asked.send(v, r);
        told.send(v, r);
        loop::UdpSource::Waiting waiting{v, r};
        for (int i = 0; i < v + r; ++i) {
            CHECK(by_asking.next(a, 1000).value() == loop::SourceStatus::Packet);
            CHECK(by_count.next_waiting(b, waiting, 1000).value() == loop::SourceStatus::Packet);
            CHECK(a.kind == b.kind);
            CHECK(a.bytes == b.bytes);
        }
        UNSIGNED_LONGS_EQUAL(0, waiting.vision + waiting.referee);
        CHECK(by_count.next_waiting(b, waiting, 1000).value() == loop::SourceStatus::Idle);
    }
    // A datagram it is not told of stays where it is.
    told.send(0, 1);
    loop::UdpSource::Waiting none{};
    CHECK(by_count.next_waiting(b, none, 1000).value() == loop::SourceStatus::Idle);
    CHECK(by_count.next(b, 1000).value() == loop::SourceStatus::Packet);
    CHECK(b.kind == loop::PacketKind::Referee);
}

TEST(Sources, LogRecordsOfOneReceiveTimeAreOneArrival) {
    const std::string path = testkit::temp_path("_arrival.log");
    {
        auto w = log::LogWriter::create(path);
        const std::vector<std::uint8_t> b{7};
        for (const auto& [ns, type] : {std::pair{10, log::MessageType::Vision2014},
                                       {10, log::MessageType::Blank},  // skipped: not a packet
                                       {10, log::MessageType::Vision2014},
                                       {10, log::MessageType::Referee2013},
                                       {10, log::kRdCommandBatch},
                                       {10, log::MessageType::Vision2014},
                                       {20, log::MessageType::Vision2014},
                                       {30, log::MessageType::Vision2014}})
            CHECK(w.value().write(ns, type, b).ok());
        CHECK(w.value().close().ok());
    }
    auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
    std::remove(path.c_str());
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    const std::pair<std::int64_t, loop::Arrival> want[] = {
        {10, loop::Arrival::More}, {10, loop::Arrival::More}, {10, loop::Arrival::Last}, {10, loop::Arrival::Last},
        {10, loop::Arrival::Last}, {20, loop::Arrival::Last}, {30, loop::Arrival::Last}};
    loop::Packet p;
    for (const auto& [ns, arrival] : want) {
        CHECK(source.next(p, 0).value() == loop::SourceStatus::Packet);
        LONGS_EQUAL(ns, p.receive_ns);
        LONGS_EQUAL(ns, clock.now_ns());  // read ahead, but on the clock only when given
        CHECK(p.arrival == arrival);
    }
    CHECK(source.next(p, 0).value() == loop::SourceStatus::End);
}

TEST(Sources, UdpDatagramsOneReadFindsAreOneArrivalWithOneReceiveTime) {
    loop::ManualClock clock;
    UdpPair live, sim;
    loop::UdpSource asked(live.vision, live.referee, clock);
    loop::UdpSource told(sim.vision, sim.referee, clock);
    live.send(4, 1);
    sim.send(4, 1);
    loop::Packet p;
    // Live: the referee's datagram alone; the four cameras' in one read, the same time for
    // all though the clock goes on, the last one saying the arrival is over.
    std::vector<std::pair<loop::PacketKind, loop::Arrival>> got;
    std::vector<std::int64_t> vision_ns;
    for (int i = 0; i < 5; ++i) {
        clock.set(1000 + i);
        CHECK(asked.next(p, 1000).value() == loop::SourceStatus::Packet);
        got.emplace_back(p.kind, p.arrival);
        if (p.kind == loop::PacketKind::Vision) vision_ns.push_back(p.receive_ns);
    }
    const std::vector<std::pair<loop::PacketKind, loop::Arrival>> want{{loop::PacketKind::Referee, loop::Arrival::Last},
                                                                       {loop::PacketKind::Vision, loop::Arrival::More},
                                                                       {loop::PacketKind::Vision, loop::Arrival::More},
                                                                       {loop::PacketKind::Vision, loop::Arrival::More},
                                                                       {loop::PacketKind::Vision, loop::Arrival::Last}};
    CHECK(got == want);
    CHECK(vision_ns == std::vector<std::int64_t>(4, 1001));
    // The simulator's: all it said it sent, both sockets, is one arrival.
    loop::UdpSource::Waiting waiting{4, 1};
    for (int i = 0; i < 5; ++i) {
        CHECK(told.next_waiting(p, waiting, 1000).value() == loop::SourceStatus::Packet);
        CHECK(p.arrival == (i < 4 ? loop::Arrival::More : loop::Arrival::Last));
    }
}

TEST(Sources, LogSourceGivesOurRecordsAndSkipsOthersAndDrivesTheClock) {
    const std::string path = testkit::temp_path("_kinds.log");
    {
        auto w = log::LogWriter::create(path);  // plain, with the index record at the end
        const std::vector<std::uint8_t> b{7};
        CHECK(w.value().write(10, log::MessageType::Vision2014, b).ok());
        CHECK(w.value().write(20, log::MessageType::Tracker2020, b).ok());
        CHECK(w.value().write(30, log::kRdCommandBatch, b).ok());
        CHECK(w.value().write(40, log::MessageType::Blank, b).ok());
        CHECK(w.value().write(50, log::kRdTelemetry, b).ok());
        CHECK(w.value().write(60, log::MessageType::Vision2010, b).ok());
        CHECK(w.value().write(70, log::MessageType::Referee2013, b).ok());
        CHECK(w.value().close().ok());
    }
    auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
    std::remove(path.c_str());
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    const std::pair<std::int64_t, loop::PacketKind> want[] = {{10, loop::PacketKind::Vision},
                                                              {30, loop::PacketKind::RecordedBatch},
                                                              {50, loop::PacketKind::Telemetry},
                                                              {60, loop::PacketKind::VisionLegacy},
                                                              {70, loop::PacketKind::Referee}};
    loop::Packet p;
    for (const auto& [ns, kind] : want) {
        CHECK(source.next(p, 0).value() == loop::SourceStatus::Packet);
        LONGS_EQUAL(ns, p.receive_ns);
        LONGS_EQUAL(ns, clock.now_ns());
        CHECK(p.kind == kind);
        CHECK(p.arrival == loop::Arrival::Last);  // each at a time of its own
        LONGS_EQUAL(1, p.bytes.size());
    }
    CHECK(source.next(p, 0).value() == loop::SourceStatus::End);
    CHECK(source.next(p, 0).value() == loop::SourceStatus::End);
    const auto& st = source.stats();
    LONGS_EQUAL(8, st.records);  // with the index
    CHECK(st.index_entries.has_value());
    LONGS_EQUAL(7, *st.index_entries);
    LONGS_EQUAL(2, st.skipped);
    LONGS_EQUAL(2, st.vision);
    LONGS_EQUAL(1, st.batches);
    LONGS_EQUAL(1, st.telemetry);
}

TEST(Sources, QueueSourceKeepsOrderAndBoundsAndEnds) {
    loop::QueueSource q(2);
    loop::Packet p;
    CHECK(q.next(p, 0).value() == loop::SourceStatus::Idle);
    CHECK(q.push(packet(1, 1)));
    CHECK(q.push(packet(2, 2)));
    CHECK_FALSE(q.push(packet(3, 3)));  // full
    LONGS_EQUAL(1, q.dropped());
    CHECK(q.next(p, 0).value() == loop::SourceStatus::Packet);
    LONGS_EQUAL(1, p.receive_ns);
    q.close();
    CHECK_FALSE(q.push(packet(4, 4)));
    CHECK(q.next(p, 5).value() == loop::SourceStatus::Packet);
    LONGS_EQUAL(2, p.receive_ns);
    CHECK(q.next(p, 5).value() == loop::SourceStatus::End);
}

TEST(Sources, MultiSourceTakesTurnsAndEndsWhenAllEnd) {
    loop::QueueSource a;
    loop::QueueSource b;
    for (std::uint8_t i = 0; i < 3; ++i) CHECK(a.push(packet(i, 'a')));
    CHECK(b.push(packet(10, 'b')));
    b.close();
    loop::PacketSource* list[] = {&a, &b};
    loop::MultiSource both(list);
    std::string order;
    loop::Packet p;
    for (int i = 0; i < 4; ++i) {
        CHECK(both.next(p, 0).value() == loop::SourceStatus::Packet);
        order += static_cast<char>(p.bytes[0]);
    }
    STRCMP_EQUAL("abaa", order.c_str());                         // b's packet does not wait behind all of a's
    CHECK(both.next(p, 1).value() == loop::SourceStatus::Idle);  // a is open
    a.close();
    CHECK(both.next(p, 1).value() == loop::SourceStatus::End);
}

// The recorder writes in a thread of its own, and CppUTest's leak detector counts
// allocations without a lock: plain new and delete while these tests run.
TEST_GROUP(Recorder){void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override { MemoryLeakWarningPlugin::restoreNewDeleteOverloads(); }
}
;

TEST(Recorder, TheThreadWritesEveryRecordInOrder) {
    const std::string path = testkit::temp_path("_threaded.log.gz");
    {
        loop::ThreadedRecorder recorder(std::move(log::LogWriter::create(path).value()), 1000);
        for (std::uint32_t i = 0; i < 5000; ++i) {
            const std::vector<std::uint8_t> payload(i % 300, static_cast<std::uint8_t>(i));
            CHECK(recorder.write(i, log::MessageType::Vision2014, payload).ok());
        }
        CHECK(recorder.close().ok());
        CHECK(recorder.close().ok());  // once closed, stays closed
        CHECK_FALSE(recorder.write(0, log::MessageType::Vision2014, {}).ok());
    }
    auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
    std::remove(path.c_str());
    for (std::uint32_t i = 0; i < 5000; ++i) {
        auto r = reader.value().next();
        CHECK(r.ok() && r.value().has_value());
        LONGS_EQUAL(i, r.value()->receive_ns);
        LONGS_EQUAL(i % 300, r.value()->payload.size());
    }
    auto index = reader.value().next();  // the writer's index record, last
    LONGS_EQUAL(static_cast<int>(log::MessageType::Index2021), index.value()->type);
    CHECK_FALSE(reader.value().next().value().has_value());
}

TEST(Recorder, AFullDiskIsReported) {
    loop::ThreadedRecorder recorder(std::move(log::LogWriter::create("/dev/full").value()));
    const std::vector<std::uint8_t> payload(4000, 1);
    bool refused = false;
    for (int i = 0; i < 2000 && !refused; ++i) refused = !recorder.write(i, log::MessageType::Vision2014, payload).ok();
    const auto closed = recorder.close();
    CHECK_FALSE(closed.ok());
    CHECK(closed.error() == log::LogError::Io);
}

TEST_GROUP(ChaseController){};

TEST(ChaseController, DrivesAtTheBallInTheRobotFrameAndKicksWhenClose) {
    world::Snapshot s;
    s.ball = world::Ball{{1.0, 0.0}, {0.0, 0.0}, 0.0, 0.0, std::nullopt, std::nullopt};
    s.ours = {world::Robot{2, {0.0, 0.0}, std::numbers::pi / 2, {}, 0.0, 0.0},  // facing +y
              world::Robot{5, {0.9, 0.0}, 0.0, {}, 0.0, 0.0}};                  // 0.1 m away, facing it
    loop::ChaseController chase;
    const auto d = chase.tick(s);
    LONGS_EQUAL(2, d.commands.size());
    const auto& far = d.commands[0];
    LONGS_EQUAL(2, far.robot_id);
    DOUBLES_EQUAL(0.0, far.vx_mps, 1e-6);        // the ball is to its right:
    DOUBLES_EQUAL(-1.5, far.vy_mps, 1e-6);       // full speed, robot frame -y
    DOUBLES_EQUAL(-4.0, far.omega_radps, 1e-6);  // turning right, at the limit
    CHECK(far.kick.kind == codec::KickKind::None);
    const auto& near = d.commands[1];
    DOUBLES_EQUAL(0.2, near.vx_mps, 1e-6);  // gain 2/s x 0.1 m
    DOUBLES_EQUAL(0.0, near.omega_radps, 1e-6);
    CHECK(near.kick.kind == codec::KickKind::Straight);
    CHECK(near.kick.trigger == codec::KickTrigger::WhenBallSensed);
    CHECK(near.dribbler_radps > 0.0f);
    s.ball.reset();
    for (const auto& c : chase.tick(s).commands) {
        CHECK(c.vx_mps == 0.0f && c.vy_mps == 0.0f && c.omega_radps == 0.0f);
    }
}
