#include "rd/flash/flasher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace rd::flash {
namespace {

using codec::FlashState;

constexpr int kQueryMs = 300;
constexpr int kQueryTries = 3;
constexpr int kSendWaitMs = 20000;  // a window of chunks through the modem
constexpr int kBeginTries = 3;

enum class Phase : std::uint8_t { Erasing, Receiving, Complete, Committed, Restarting, Done, GivenUp };

struct Robot {
    RobotOutcome outcome;
    Phase phase = Phase::Erasing;
    std::uint32_t received = 0;
    std::int64_t heard_ns = 0;  // its last answer
    std::int64_t phase_ns = 0;  // since when in this phase
    int begins = 0;
    bool in_session = false;  // it has answered with our session
};

std::string version_text(std::uint32_t v) {
    std::array<char, 12> text{};
    return codec::format_version(v, text);
}

class Flasher {
   public:
    Flasher(radio::Station& st, const ImageFile& image, const FlashConfig& cfg, FlashOutput& out,
            const std::atomic<bool>& stop)
        : st_(st), image_(image), cfg_(cfg), out_(out), stop_(stop) {
        session_ = cfg.session != 0 ? cfg.session : static_cast<std::uint16_t>((st.now_ns() / 1'000'000) % 65535 + 1);
    }

    Result<FlashReport, FlashError> run() {
        const std::int64_t t0 = st_.now_ns();
        if (auto r = identify(); !r) return fail(r.error(), r.message());
        begin_all();
        const std::int64_t t_data = st_.now_ns();
        if (!send_payload()) return finish(t0, t_data);
        commit();
        restart();
        return finish(t0, t_data);
    }

   private:
    [[nodiscard]] double since_s(std::int64_t t) const { return static_cast<double>(st_.now_ns() - t) * 1e-9; }
    [[nodiscard]] std::uint32_t size() const { return image_.header.payload_bytes; }

    void give_up(Robot& r, const std::string& why) {
        r.phase = Phase::GivenUp;
        r.outcome.problem = why;
        out_.line(fmt::format("robot {}: {}", r.outcome.robot, why));
    }

    std::uint16_t mask_of(Phase phase) const {
        std::uint16_t m = 0;
        for (const auto& r : robots_)
            if (r.phase == phase) m = static_cast<std::uint16_t>(m | 1u << r.outcome.robot);
        return m;
    }

    // Sends a frame and runs the radio until the modem is done with it.
    bool send_and_wait(std::optional<std::uint8_t> robot, std::span<const std::uint8_t> frame) {
        auto id = st_.send(robot, frame);
        if (!id) {
            out_.line("rd flash: " + id.message());
            return false;
        }
        (void)st_.pump(kSendWaitMs, [&] { return stop_.load() || st_.outcome(id.value()).has_value(); });
        return !stop_.load();
    }

    void control(codec::FrameType type, std::optional<std::uint8_t> robot, std::uint16_t robots) {
        std::array<std::uint8_t, codec::kFlashControlFrameBytes> frame{};
        const auto e = codec::encode_flash_control({type, st_.team(), st_.next_sequence(), robots, session_}, frame);
        (void)send_and_wait(robot, std::span<const std::uint8_t>(frame).first(e.size));
    }

    // Asks one robot how far it is; nullopt if it does not answer (after a few tries).
    std::optional<codec::FlashStatus> query(std::uint8_t robot) {
        for (int attempt = 0; attempt < kQueryTries && !stop_.load(); ++attempt) {
            const std::int64_t asked = st_.now_ns();
            ++queries_;
            control(codec::FrameType::FlashQuery, robot, static_cast<std::uint16_t>(1u << robot));
            (void)st_.pump(kQueryMs, [&] {
                const auto heard = st_.flash_heard(robot);
                return stop_.load() || (heard && heard->at_ns >= asked);
            });
            const auto heard = st_.flash_heard(robot);
            if (heard && heard->at_ns >= asked) return st_.flash_status(robot);
        }
        return std::nullopt;
    }

    Result<Ok, FlashError> identify() {
        std::vector<std::uint8_t> ids = cfg_.robots;
        if (ids.empty()) {
            const std::int64_t asked = st_.now_ns();
            for (int round = 0; round < 2; ++round) {
                control(codec::FrameType::FlashQuery, std::nullopt, 0xFFFF);
                (void)st_.pump(static_cast<int>(cfg_.discover_s * 500), [&] { return stop_.load(); });
            }
            for (std::uint8_t id = 0; id <= codec::kMaxRobotId; ++id) {
                const auto heard = st_.flash_heard(id);
                if (heard && heard->at_ns >= asked) ids.push_back(id);
            }
            if (ids.empty()) {
                return fail(FlashError::NoRobot, fmt::format("rd flash: no robot of team {} answered on {} in {:.1f} s",
                                                             st_.team(), st_.describe(), cfg_.discover_s));
            }
        }
        for (const std::uint8_t id : ids) {
            Robot r;
            r.outcome.robot = id;
            const auto s = query(id);
            if (!s) {
                r.phase = Phase::GivenUp;
                r.outcome.problem = "does not answer";
                out_.line(fmt::format("robot {}: does not answer (no flash status in {} tries)", id, kQueryTries));
                robots_.push_back(r);
                continue;
            }
            r.outcome.board = s->board;
            r.outcome.version_before = s->running_version;
            r.heard_ns = st_.now_ns();
            out_.line(fmt::format("robot {}: board {}, running {}", id, codec::board_name(s->board),
                                  version_text(s->running_version)));
            if (s->board != image_.header.board) {
                r.phase = Phase::GivenUp;
                r.outcome.problem = fmt::format(
                    "refused: the image is for board {}, this robot is board {} (nothing "
                    "was erased)",
                    codec::board_name(image_.header.board), codec::board_name(s->board));
                out_.line(fmt::format("robot {}: {}", id, r.outcome.problem));
            }
            robots_.push_back(r);
        }
        if (mask_of(Phase::Erasing) == 0) {
            if (std::any_of(robots_.begin(), robots_.end(), [](const Robot& r) { return r.outcome.board != 0; }))
                return fail(FlashError::Refused, "rd flash: no robot takes this image");
            return fail(FlashError::NoRobot, "rd flash: no robot answers");
        }
        return Ok{};
    }

    void send_begin(std::optional<std::uint8_t> robot, std::uint16_t robots) {
        std::array<std::uint8_t, codec::kFlashBeginFrameBytes> frame{};
        const codec::FlashBegin b{st_.team(), st_.next_sequence(), robots, session_, cfg_.chunk_bytes, image_.header};
        const auto e = codec::encode_flash_begin(b, frame);
        (void)send_and_wait(robot, std::span<const std::uint8_t>(frame).first(e.size));
    }

    void begin_all() {
        send_begin(std::nullopt, mask_of(Phase::Erasing));
        for (auto& r : robots_) {
            if (r.phase != Phase::Erasing) continue;
            r.phase_ns = st_.now_ns();
            r.begins = 1;
        }
        out_.line(fmt::format("flashing {} ({} chunks of {} bytes, session {:04x})", describe(image_.header),
                              (size() + cfg_.chunk_bytes - 1) / cfg_.chunk_bytes, cfg_.chunk_bytes, session_));
    }

    // What one robot's answer means for it, in whatever phase it is.
    void absorb(Robot& r) {
        const std::uint8_t id = r.outcome.robot;
        const auto s = query(id);
        if (!s) {
            if (since_s(r.heard_ns) > cfg_.silence_s)
                give_up(r, fmt::format("stopped answering at {} of {} bytes; it keeps running {}", r.received, size(),
                                       version_text(r.outcome.version_before)));
            return;
        }
        r.heard_ns = st_.now_ns();
        if (s->session != session_) {
            if (r.in_session) {
                // It knew our transfer and has forgotten it: it restarted (its power went).
                r.in_session = false;
                ++r.outcome.restarts_seen;
                out_.line(
                    fmt::format("robot {}: restarted in the middle of the flash, at {} of {} bytes (it runs {}); "
                                "starting over",
                                id, r.received, size(), version_text(s->running_version)));
                if (r.outcome.restarts_seen > cfg_.max_restarts) {
                    give_up(r, fmt::format("restarted {} time{} during the flash; given up (it runs {})",
                                           r.outcome.restarts_seen, r.outcome.restarts_seen == 1 ? "" : "s",
                                           version_text(s->running_version)));
                    return;
                }
            } else if (r.phase == Phase::Erasing && since_s(r.phase_ns) < 1.0) {
                return;  // the begin may still be on its way
            }
            if (r.begins >= kBeginTries + cfg_.max_restarts) {
                give_up(r, "does not take the flash begin");
                return;
            }
            ++r.begins;
            r.phase = Phase::Erasing;
            r.phase_ns = st_.now_ns();
            r.received = 0;
            send_begin(id, static_cast<std::uint16_t>(1u << id));
            return;
        }
        r.in_session = true;
        switch (s->state) {
            case FlashState::Failed:
                give_up(r, std::string("the robot says: ") + codec::to_string(s->fault) +
                               (r.phase == Phase::Erasing ? " (nothing was erased)" : "") + "; it keeps running " +
                               version_text(s->running_version));
                return;
            case FlashState::Erasing:
                if (since_s(r.phase_ns) > cfg_.erase_limit_s) give_up(r, "still erasing after the limit");
                return;
            case FlashState::Receiving:
                r.received = s->received;
                if (r.phase == Phase::Erasing) r.phase = Phase::Receiving;
                if (r.received >= size() && r.phase == Phase::Receiving) r.phase = Phase::Complete;
                if (r.phase == Phase::Committed) r.phase = Phase::Complete;  // the commit found bytes missing
                return;
            case FlashState::Verifying: return;
            case FlashState::Committed:
                if (r.phase == Phase::Complete) r.phase = Phase::Committed;
                return;
            case FlashState::Idle:
            case FlashState::Restarting: return;
        }
    }

    [[nodiscard]] bool any(Phase a, Phase b = Phase::GivenUp) const {
        return std::any_of(robots_.begin(), robots_.end(),
                           [&](const Robot& r) { return r.phase == a || (b != Phase::GivenUp && r.phase == b); });
    }

    std::uint32_t slowest() const {
        std::uint32_t low = size();
        for (const auto& r : robots_)
            if (r.phase == Phase::Receiving || r.phase == Phase::Erasing) low = std::min(low, r.received);
        return low;
    }

    void report_progress(std::int64_t t_data) {
        if (!any(Phase::Receiving, Phase::Erasing) && !any(Phase::Complete)) return;
        const std::uint32_t low = slowest();
        const double s = std::max(since_s(t_data), 1e-3);
        int in = 0;
        for (const auto& r : robots_) in += r.phase != Phase::GivenUp ? 1 : 0;
        out_.progress(static_cast<double>(low) / size(),
                      fmt::format("{:.1f}/{:.1f} KB, {:.2f} KB/s, {} robot{}", low / 1000.0, size() / 1000.0,
                                  low / 1000.0 / s, in, in == 1 ? "" : "s"));
    }

    bool send_payload() {
        const std::int64_t t_data = st_.now_ns();
        for (;;) {
            if (stop_.load()) return false;
            for (auto& r : robots_)
                if (r.phase == Phase::Erasing) absorb(r);
            if (!any(Phase::Receiving)) {
                if (!any(Phase::Erasing)) break;
                continue;
            }
            const std::uint32_t from = slowest();
            std::uint32_t at = from;
            for (int k = 0; k < cfg_.window_chunks && at < size(); ++k) {
                if (cfg_.abandon_after_bytes > 0 && at >= cfg_.abandon_after_bytes) {
                    out_.line(fmt::format("rd flash: abandoned after {} bytes (as a lost link)", at));
                    for (auto& r : robots_)
                        if (r.phase != Phase::GivenUp) r.outcome.problem = "abandoned";
                    return false;
                }
                const std::uint32_t n = std::min<std::uint32_t>(cfg_.chunk_bytes, size() - at);
                std::array<std::uint8_t, codec::kMaxFlashDataFrameBytes> frame{};
                const codec::FlashData d{st_.team(), st_.next_sequence(), session_, at,
                                         std::span(image_.payload).subspan(at, n)};
                const auto e = codec::encode_flash_data(d, frame);
                if (!send_and_wait(std::nullopt, std::span<const std::uint8_t>(frame).first(e.size))) return false;
                ++chunks_;
                at += n;
            }
            for (auto& r : robots_)
                if (r.phase == Phase::Receiving) absorb(r);
            report_progress(t_data);
        }
        data_s_ = since_s(t_data);
        return any(Phase::Complete);
    }

    void commit() {
        const std::int64_t t0 = st_.now_ns();
        while (any(Phase::Complete) && since_s(t0) < 10.0 && !stop_.load()) {
            control(codec::FrameType::FlashCommit, std::nullopt, mask_of(Phase::Complete));
            (void)st_.pump(200);
            for (auto& r : robots_)
                if (r.phase == Phase::Complete) absorb(r);
        }
        for (auto& r : robots_)
            if (r.phase == Phase::Complete) give_up(r, "never confirmed the commit");
        for (const auto& r : robots_)
            if (r.phase == Phase::Committed)
                out_.line(fmt::format("robot {}: verified and committed", r.outcome.robot));
    }

    void restart() {
        const std::uint16_t mask = mask_of(Phase::Committed);
        if (mask == 0) return;
        control(codec::FrameType::FlashRestart, std::nullopt, mask);
        const std::int64_t t0 = st_.now_ns();
        for (auto& r : robots_)
            if (r.phase == Phase::Committed) r.phase = Phase::Restarting;
        while (any(Phase::Restarting) && since_s(t0) < cfg_.restart_limit_s && !stop_.load()) {
            (void)st_.pump(200);
            for (auto& r : robots_) {
                if (r.phase != Phase::Restarting) continue;
                const auto s = query(r.outcome.robot);
                if (!s || s->session == session_) continue;  // not back yet
                r.outcome.version_after = s->running_version;
                if (s->running_version == image_.header.version) {
                    r.phase = Phase::Done;
                    r.outcome.done = true;
                    out_.line(fmt::format("robot {}: {} -> {} (restarted in {:.2f} s)", r.outcome.robot,
                                          version_text(r.outcome.version_before), version_text(s->running_version),
                                          since_s(t0)));
                } else {
                    give_up(r, fmt::format("came back with {}: its bootloader did not install the image",
                                           version_text(s->running_version)));
                }
            }
        }
        for (auto& r : robots_)
            if (r.phase == Phase::Restarting)
                give_up(r, fmt::format("did not come back within {:.0f} s of the restart", cfg_.restart_limit_s));
    }

    Result<FlashReport, FlashError> finish(std::int64_t t0, std::int64_t t_data) {
        FlashReport report;
        for (const auto& r : robots_) report.robots.push_back(r.outcome);
        report.data_s = data_s_ > 0.0 ? data_s_ : since_s(t_data);
        report.total_s = since_s(t0);
        report.chunks_sent = chunks_;
        report.queries = queries_;
        report.payload_bytes = size();
        if (stop_.load()) return fail(FlashError::Stopped, "rd flash: stopped; the robots keep their old images");
        return report;
    }

    radio::Station& st_;
    const ImageFile& image_;
    FlashConfig cfg_;
    FlashOutput& out_;
    const std::atomic<bool>& stop_;
    std::uint16_t session_ = 1;
    std::vector<Robot> robots_;
    std::uint64_t chunks_ = 0;
    std::uint64_t queries_ = 0;
    double data_s_ = 0.0;
};

}  // namespace

bool FlashReport::all_done() const {
    return !robots.empty() && std::all_of(robots.begin(), robots.end(), [](const RobotOutcome& r) { return r.done; });
}

Result<FlashReport, FlashError> flash_robots(radio::Station& station, const ImageFile& image, const FlashConfig& config,
                                             FlashOutput& out, const std::atomic<bool>& stop) {
    Flasher f(station, image, config, out, stop);
    return f.run();
}

}  // namespace rd::flash
