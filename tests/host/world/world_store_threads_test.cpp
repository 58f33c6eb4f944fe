// What WorldStore's header promises, with real threads (and run under ThreadSanitizer by
// the tsan preset): one writer, several readers, no torn or half-built snapshot, never
// an older one after a newer one, and every snapshot freed once its last reader lets go.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "rd/world/digest.hpp"
#include "rd/world/world_store.hpp"

#include <CppUTest/TestHarness.h>

using namespace rd;

namespace {

constexpr std::uint64_t kPublishes = 20'000;
constexpr int kReaders = 3;
constexpr std::size_t kRobots = 11;

// Every value derived from the sequence, so a reader can tell a whole snapshot from a torn one.
std::shared_ptr<const world::Snapshot> snapshot_number(std::uint64_t n, std::atomic<long>& alive) {
    struct Counted : world::Snapshot {
        explicit Counted(std::atomic<long>& a) : alive(a) { alive.fetch_add(1); }
        Counted(const Counted&) = delete;
        Counted& operator=(const Counted&) = delete;
        ~Counted() { alive.fetch_sub(1); }
        std::atomic<long>& alive;
    };
    auto s = std::make_shared<Counted>(alive);
    s->sequence = n;
    s->t_capture_s = static_cast<double>(n) * 1e-3;
    for (std::size_t i = 0; i < kRobots; ++i) {
        world::Robot r;
        r.id = static_cast<std::uint8_t>(i);
        r.pos_m = {static_cast<double>(n), static_cast<double>(i)};
        s->ours.push_back(r);
    }
    return s;
}

struct ReaderResult {
    std::uint64_t reads = 0;
    std::uint64_t went_back = 0;
    std::uint64_t torn = 0;
    std::uint64_t last = 0;
};

}  // namespace

TEST_GROUP(WorldStoreThreads){void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override { MemoryLeakWarningPlugin::restoreNewDeleteOverloads(); }
}
;

TEST(WorldStoreThreads, ReadersSeeWholeSnapshotsInOrderWhileOneWriterPublishes) {
    std::atomic<long> alive{0};
    std::atomic<bool> done{false};
    std::vector<ReaderResult> results(kReaders);
    {
        world::WorldStore store;
        std::vector<std::thread> readers;
        for (int k = 0; k < kReaders; ++k) {
            readers.emplace_back([&, k] {
                ReaderResult& r = results[static_cast<std::size_t>(k)];
                while (!done.load(std::memory_order_acquire) || r.last < kPublishes) {
                    const auto s = store.latest();
                    if (!s) continue;
                    ++r.reads;
                    if (s->sequence < r.last) ++r.went_back;
                    r.last = s->sequence;
                    bool whole = s->ours.size() == kRobots && s->t_capture_s == static_cast<double>(s->sequence) * 1e-3;
                    for (std::size_t i = 0; whole && i < s->ours.size(); ++i) {
                        whole = s->ours[i].pos_m.x() == static_cast<double>(s->sequence) &&
                                s->ours[i].pos_m.y() == static_cast<double>(i);
                    }
                    if (!whole) ++r.torn;
                }
            });
        }
        for (std::uint64_t n = 1; n <= kPublishes; ++n) store.publish(snapshot_number(n, alive));
        done.store(true, std::memory_order_release);
        for (auto& t : readers) t.join();
        LONGS_EQUAL(1, alive.load());  // only the store's latest is left
    }
    LONGS_EQUAL(0, alive.load());
    for (const ReaderResult& r : results) {
        CHECK(r.reads > 0);
        LONGS_EQUAL(0, r.went_back);
        LONGS_EQUAL(0, r.torn);
        LONGS_EQUAL(kPublishes, r.last);
    }
}

TEST(WorldStoreThreads, ASnapshotHeldByAReaderOutlivesItsReplacement) {
    std::atomic<long> alive{0};
    world::WorldStore store;
    store.publish(snapshot_number(1, alive));
    std::shared_ptr<const world::Snapshot> held;
    std::thread reader([&] { held = store.latest(); });
    reader.join();
    std::thread writer([&] {
        for (std::uint64_t n = 2; n <= 100; ++n) store.publish(snapshot_number(n, alive));
    });
    writer.join();
    LONGS_EQUAL(2, alive.load());
    LONGS_EQUAL(1, held->sequence);
    CHECK(world::digest(*held) == world::digest(*snapshot_number(1, alive)));
}
