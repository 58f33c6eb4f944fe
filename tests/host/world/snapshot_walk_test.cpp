// The snapshot's field walk: it reaches every field (each one, changed alone, changes the
// digest, and so does every optional made absent and every list made shorter), and the
// JSON written through it names every field.
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "rd/world/digest.hpp"
#include "rd/world/snapshot_json.hpp"
#include "rd/world/snapshot_walk.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;

namespace {

world::Robot robot(std::uint8_t id, double x) { return {id, {x, 0.5}, 0.3, {0.1, -0.2}, 0.7, 4.5}; }

referee::TeamInfo team(const char* name, std::uint8_t keeper) {
    referee::TeamInfo t;
    t.name = name;
    t.score = 2;
    t.red_cards = 1;
    t.yellow_cards = 3;
    t.timeouts_left = 4;
    t.timeout_time_us = 150'000'000;
    t.goalkeeper_id = keeper;
    t.can_place_ball = true;
    t.bot_substitution_intent = true;
    t.max_allowed_bots = 6;
    t.yellow_card_times_us = {90'000'000};
    t.foul_counter = 2;
    t.ball_placement_failures = 1;
    t.ball_placement_failures_reached = true;
    t.bot_substitution_allowed = true;
    t.bot_substitutions_left = 4;
    t.bot_substitution_time_left_us = 10'000'000;
    t.hull_color = referee::HullColor::Dark;
    return t;
}

referee::GameEvent event() {
    referee::GameEvent e;
    e.type = referee::GameEventType::BotCrashUnique;
    e.team = vision::TeamColor::Yellow;
    e.robot = 3;
    e.other_robot = 4;
    e.kicking_team = vision::TeamColor::Blue;
    e.location_m = Eigen::Vector2d(1.0, 1.0);
    e.kick_location_m = Eigen::Vector2d(2.0, 1.0);
    e.end_location_m = Eigen::Vector2d(3.0, 1.0);
    e.ball_location_m = Eigen::Vector2d(4.0, 1.0);
    e.speed_mps = 2.5;
    e.distance_m = 0.3;
    e.duration_s = 1.5;
    e.text = "crash";
    e.wire_type = 22;
    e.created_timestamp_us = 12345;
    e.id = "ev-1";
    e.origins = {"TIGERs AutoRef"};
    return e;
}

vision::FieldGeometry field() {
    vision::FieldGeometry f;
    f.length_m = 9.0;
    f.width_m = 6.0;
    f.goal_substitution_area_width_m = 2.0;
    f.penalty_area_from = vision::SizeSource::Lines;
    f.center_circle_from = vision::SizeSource::Message;
    vision::FieldMarkings m;
    m.lines.push_back({"LeftGoalLine", vision::FieldShape::LeftGoalLine, {-4.5, -3.0}, {-4.5, 3.0}, 0.01});
    m.arcs.push_back({"CenterCircle", vision::FieldShape::CenterCircle, {0.0, 0.0}, 0.5, 0.0, 6.28, 0.01});
    f.markings = std::make_shared<const vision::FieldMarkings>(m);
    f.from_vision = true;
    return f;
}

// Every optional holds a value and every list has an element, so the walk goes everywhere.
world::Snapshot full_snapshot() {
    world::Snapshot s;
    s.sequence = 41;
    s.receive_ns = 1'700'000'000'123'456'789;
    s.t_capture_s = 12.25;
    s.t_s = 12.28;
    s.our_color = vision::TeamColor::Blue;
    s.flipped = true;
    s.ball = world::Ball{{1.5, -0.25}, {2.0, 0.5}, 12.24, 0.4, Eigen::Vector2d(2.5, 0.0), 12.6};
    s.ours = {robot(1, -2.0), robot(3, -1.0)};
    s.theirs = {robot(0, 2.0)};
    s.field = field();
    s.referee.game = {referee::Phase::FreeKick, vision::TeamColor::Blue, true, Eigen::Vector2d(0.5, 0.5), 7u};
    s.referee.ours = true;
    referee::RefereeMessage m;
    m.packet_timestamp_us = 99;
    m.stage = referee::Stage::NormalSecondHalf;
    m.stage_time_left_us = -3'000'000'000;
    m.command = referee::Command::DirectFreeBlue;
    m.command_counter = 7;
    m.command_timestamp_us = 98;
    m.yellow = team("Yellow Team", 0);
    m.blue = team("Blue \"Team\"", 5);
    m.designated_position_m = Eigen::Vector2d(-1.0, 2.0);
    m.blue_team_on_positive_half = true;
    m.next_command = referee::Command::NormalStart;
    m.current_action_time_remaining_us = -5;
    m.source_identifier = "gc-1";
    m.match_type = referee::MatchType::EliminationPhase;
    m.game_events = {event()};
    m.status_message = "crash";
    m.unknown.stage = 40;
    m.unknown.command = 41;
    m.unknown.next_command = 42;
    m.unknown.match_type = 43;
    m.unknown.game_events = 1;
    s.referee.last_message = m;
    s.referee.designated_position_m = Eigen::Vector2d(-1.0, 2.0);
    s.referee.our_goalkeeper_id = 5;
    s.referee.their_goalkeeper_id = 0;
    world::GameEvent g;
    g.type = referee::GameEventType::Goal;
    g.team = vision::TeamColor::Blue;
    g.ours = true;
    g.robot = 2;
    g.other_robot = 5;
    g.location_m = Eigen::Vector2d(-1.0, -1.0);
    g.kick_location_m = Eigen::Vector2d(-2.0, -1.0);
    g.end_location_m = Eigen::Vector2d(-3.0, -1.0);
    g.ball_location_m = Eigen::Vector2d(-4.0, -1.0);
    g.speed_mps = 5.0;
    g.distance_m = 0.1;
    g.duration_s = 0.2;
    s.referee.game_events = {g};
    vision::CameraInfo cam;
    cam.id = 2;
    cam.focal_length_px = 600.0;
    cam.principal_point_px = {390.0, 290.0};
    cam.distortion = 0.1;
    cam.q = {0.1, 0.2, 0.3, 0.9};
    cam.translation_m = {0.1, 0.2, 4.0};
    cam.position_m = Eigen::Vector3d(1.0, 2.0, 4.0);
    cam.image_width_px = 780;
    cam.image_height_px = 580;
    s.cameras = std::make_shared<const std::vector<vision::CameraInfo>>(std::vector<vision::CameraInfo>{cam});
    s.ball_models = vision::BallModels{vision::BallModelTwoPhase{3.0, 0.5, 0.6}, vision::BallModelChip{0.7, 0.6, 0.5}};
    s.vision_source = vision::VisionSource::GrSim;
    world::RobotTelemetry t;
    t.id = 3;
    t.sequence = 8;
    t.battery_V = 15.9;
    t.capacitor_V = 190.0;
    t.ir_pairs_blocked = 2;
    t.ball_sensed = true;
    t.kicker_state = codec::KickerState::Armed;
    t.wheel_speed_radps = {1.0, 2.0, 3.0, 4.0};
    t.faults = 3;
    t.last_command_sequence = 500;
    t.link_quality = 0.9;
    t.last_kick = world::KickSeen{codec::KickKind::Straight, 1'700'000'000'050'000'000, 0.073};
    t.receive_ns = 1'700'000'000'100'000'000;
    t.age_s = 0.023;
    s.telemetry = {t};
    s.detections.camera_id = 3;
    s.detections.frame_number = 77;
    s.detections.t_capture_s = 12.2;
    s.detections.balls = {{{1.45, -0.24}, 0.9}};
    s.detections.ours = {{1, {-2.01, 0.5}, 0.31, 0.8}};
    s.detections.theirs = {{0, {2.01, 0.49}, -0.1, 0.7}};
    return s;
}

template <typename T>
void change(T& x) {
    if constexpr (std::is_same_v<T, bool>) {
        x = !x;
    } else if constexpr (std::is_same_v<T, double>) {
        x = std::nextafter(x, 1e300);  // the smallest change there is
    } else if constexpr (std::is_enum_v<T>) {
        x = static_cast<T>(static_cast<std::underlying_type_t<T>>(x) + 1);
    } else if constexpr (std::is_integral_v<T>) {
        x = static_cast<T>(x + 1);
    } else {
        x += "!";
    }
}

// Visits a mutable snapshot and changes exactly one thing: the target-th change point.
// Change points, in walk order: every scalar (a vector's x and y are two), every
// optional (made absent) and every list (made one shorter).
class ChangeOne {
   public:
    explicit ChangeOne(std::size_t target) : target_(target) {}

    template <typename T>
    void leaf(std::string_view name, T& x) {
        if constexpr (std::is_same_v<T, Eigen::Vector2d> || std::is_same_v<T, Eigen::Vector3d>) {
            for (Eigen::Index i = 0; i < x.size(); ++i) {
                if (hit(std::string(name) + "[" + std::to_string(i) + "]")) change(x[i]);
            }
        } else {
            if (hit(std::string(name))) change(x);
        }
    }
    void begin_object(std::string_view name) { path_.emplace_back(name); }
    void end_object() { path_.pop_back(); }
    template <typename O>
    void optional(std::string_view name, O& o) {
        if (!o) absent_.push_back(where(name));
        if (hit(std::string(name) + "?")) o.reset();
    }
    template <typename R>
    void begin_array(std::string_view name, R& r) {
        if (r.empty()) absent_.push_back(where(name));
        if constexpr (requires { r.pop_back(); }) {
            if (hit(std::string(name) + "[]")) r.pop_back();
        }
        path_.emplace_back(name);
    }
    void end_array() { path_.pop_back(); }

    [[nodiscard]] std::size_t points() const { return index_; }
    [[nodiscard]] const std::string& changed() const { return changed_; }
    [[nodiscard]] const std::vector<std::string>& absent() const { return absent_; }

   private:
    bool hit(const std::string& name) {
        if (index_++ != target_) return false;
        changed_ = where(name);
        return true;
    }
    std::string where(std::string_view name) const {
        std::string w;
        for (const auto& p : path_) w += p.empty() ? "" : p + ".";
        return w + std::string(name);
    }
    std::size_t target_;
    std::size_t index_ = 0;
    std::string changed_;
    std::vector<std::string> path_;
    std::vector<std::string> absent_;
};

// The names of every field visited.
class Names {
   public:
    template <typename T>
    void leaf(std::string_view name, const T&) {
        add(name);
    }
    void begin_object(std::string_view name) { add(name); }
    void end_object() {}
    template <typename O>
    void optional(std::string_view name, const O&) {
        add(name);
    }
    template <typename R>
    void begin_array(std::string_view name, const R&) {
        add(name);
    }
    void end_array() {}
    std::set<std::string> names;

   private:
    void add(std::string_view n) {
        if (!n.empty()) names.emplace(n);
    }
};

}  // namespace

TEST_GROUP(SnapshotWalk){};

TEST(SnapshotWalk, EveryFieldChangedAloneChangesTheDigest) {
    const world::Snapshot base = full_snapshot();
    const std::uint64_t base_digest = world::digest(base);
    ChangeOne count(static_cast<std::size_t>(-1));
    world::Snapshot copy = base;
    world::walk(count, copy);
    CHECK_EQUAL(0u, count.absent().size());  // the fixture reaches every field
    CHECK(count.points() > 200);
    std::set<std::uint64_t> digests{base_digest};
    for (std::size_t k = 0; k < count.points(); ++k) {
        world::Snapshot s = base;
        ChangeOne one(k);
        world::walk(one, s);
        const std::uint64_t d = world::digest(s);
        if (d == base_digest) FAIL(("the digest misses " + one.changed()).c_str());
        digests.insert(d);
    }
    LONGS_EQUAL(count.points() + 1, digests.size());  // and no two changes collide
}

TEST(SnapshotWalk, JsonNamesEveryFieldTheWalkVisits) {
    const world::Snapshot s = full_snapshot();
    const std::string json = world::to_json(s);
    Names names;
    world::walk(names, s);
    CHECK(names.names.size() > 120);
    for (const auto& n : names.names) {
        if (json.find("\"" + n + "\":") == std::string::npos) FAIL(("JSON lacks " + n).c_str());
    }
    CHECK(json.starts_with("{\"sequence\":41,\"receive_ns\":1700000000123456789,\"t_capture_s\":12.25,"));
    CHECK(json.find("\"our_color\":\"blue\"") != std::string::npos);
    CHECK(json.find("\"ball\":{\"pos_m\":[1.5,-0.25],") != std::string::npos);
    // The chip's keys after the ones other tools read (unchanged, in their order).
    CHECK(json.find("\"ball\":{\"pos_m\":[1.5,-0.25],\"vel_mps\":[2,0.5],\"last_seen_s\":12.24,\"height_m\":0.4,"
                    "\"landing_m\":[2.5,0],\"landing_s\":12.6}") != std::string::npos);
    CHECK(json.find("\"name\":\"Blue \\\"Team\\\"\"") != std::string::npos);
    CHECK(json.find("\"stage_time_left_us\":-3000000000") != std::string::npos);
    CHECK(json.find("\"kicker_state\":\"armed\"") != std::string::npos);
    CHECK(json.find("\"wheel_speed_radps\":[1,2,3,4]") != std::string::npos);
    CHECK(json.find("\"age_s\":0.023}]") != std::string::npos);
    CHECK(json.ends_with("\"theirs\":[{\"id\":0,\"pos_m\":[2.01,0.49],\"theta_rad\":-0.1,\"confidence\":0.7}]}}"));
    CHECK(json.find("\"shape\":\"LeftGoalLine\"") != std::string::npos);
    CHECK(json.find("\"position_m\":[1,2,4]") != std::string::npos);
    CHECK(json.find("\"vision_source\":\"grsim\"") != std::string::npos);
    CHECK(json.find("\"type\":\"BOT_CRASH_UNIQUE\"") != std::string::npos);
    world::Snapshot empty;
    const std::string e = world::to_json(empty);
    CHECK(e.find("\"ball\":null,\"ours\":[],\"theirs\":[]") != std::string::npos);
    CHECK(e.find("\"last_message\":null") != std::string::npos);
    world::Snapshot rolling;
    rolling.ball = world::Ball{};  // on the floor: no landing
    CHECK(world::to_json(rolling).find("\"height_m\":0,\"landing_m\":null,\"landing_s\":null}") != std::string::npos);
}

TEST(SnapshotWalk, JsonStringsAreAlwaysValid) {
    world::Snapshot s = full_snapshot();
    s.referee.last_message->yellow.name = std::string(
        "a\x01\xff"
        "b\xc3\xa9",
        6);  // control, not UTF-8, UTF-8
    s.ball->pos_m.x() = std::numeric_limits<double>::quiet_NaN();
    const std::string json = world::to_json(s);
    CHECK(json.find("\"name\":\"a\\u0001\\ufffdb\xc3\xa9\"") != std::string::npos);
    CHECK(json.find("\"pos_m\":[null,-0.25]") != std::string::npos);
}
