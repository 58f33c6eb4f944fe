#include <array>
#include <cmath>

#include "game_event_decode.hpp"

namespace rd::referee {

namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

struct EventWire {
    GameEventType type;
    std::uint32_t oneof_field;  // the case of GameEvent.event
    std::uint32_t type_number;  // GameEvent.Type
    std::string_view name;
};

// From the game controller's ssl_gc_game_event.proto. Index = GameEventType.
constexpr std::array<EventWire, kGameEventTypeCount> kEvents{{
    {GameEventType::Unknown, 0, 0, "UNKNOWN_GAME_EVENT_TYPE"},
    {GameEventType::BallLeftFieldTouchLine, 6, 6, "BALL_LEFT_FIELD_TOUCH_LINE"},
    {GameEventType::BallLeftFieldGoalLine, 7, 7, "BALL_LEFT_FIELD_GOAL_LINE"},
    {GameEventType::AimlessKick, 11, 11, "AIMLESS_KICK"},
    {GameEventType::AttackerTooCloseToDefenseArea, 19, 19, "ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA"},
    {GameEventType::DefenderInDefenseArea, 31, 31, "DEFENDER_IN_DEFENSE_AREA"},
    {GameEventType::BoundaryCrossing, 43, 41, "BOUNDARY_CROSSING"},
    {GameEventType::KeeperHeldBall, 13, 13, "KEEPER_HELD_BALL"},
    {GameEventType::BotDribbledBallTooFar, 17, 17, "BOT_DRIBBLED_BALL_TOO_FAR"},
    {GameEventType::BotPushedBot, 24, 24, "BOT_PUSHED_BOT"},
    {GameEventType::BotHeldBallDeliberately, 26, 26, "BOT_HELD_BALL_DELIBERATELY"},
    {GameEventType::BotTippedOver, 27, 27, "BOT_TIPPED_OVER"},
    {GameEventType::BotDroppedParts, 51, 47, "BOT_DROPPED_PARTS"},
    {GameEventType::AttackerTouchedBallInDefenseArea, 15, 15, "ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA"},
    {GameEventType::BotKickedBallTooFast, 18, 18, "BOT_KICKED_BALL_TOO_FAST"},
    {GameEventType::BotCrashUnique, 22, 22, "BOT_CRASH_UNIQUE"},
    {GameEventType::BotCrashDrawn, 21, 21, "BOT_CRASH_DRAWN"},
    {GameEventType::DefenderTooCloseToKickPoint, 29, 29, "DEFENDER_TOO_CLOSE_TO_KICK_POINT"},
    {GameEventType::BotTooFastInStop, 28, 28, "BOT_TOO_FAST_IN_STOP"},
    {GameEventType::BotInterferedPlacement, 20, 20, "BOT_INTERFERED_PLACEMENT"},
    {GameEventType::PossibleGoal, 39, 39, "POSSIBLE_GOAL"},
    {GameEventType::Goal, 8, 8, "GOAL"},
    {GameEventType::InvalidGoal, 44, 42, "INVALID_GOAL"},
    {GameEventType::AttackerDoubleTouchedBall, 14, 14, "ATTACKER_DOUBLE_TOUCHED_BALL"},
    {GameEventType::PlacementSucceeded, 5, 5, "PLACEMENT_SUCCEEDED"},
    {GameEventType::PenaltyKickFailed, 45, 43, "PENALTY_KICK_FAILED"},
    {GameEventType::NoProgressInGame, 2, 2, "NO_PROGRESS_IN_GAME"},
    {GameEventType::PlacementFailed, 3, 3, "PLACEMENT_FAILED"},
    {GameEventType::MultipleCards, 32, 32, "MULTIPLE_CARDS"},
    {GameEventType::MultipleFouls, 34, 34, "MULTIPLE_FOULS"},
    {GameEventType::BotSubstitution, 37, 37, "BOT_SUBSTITUTION"},
    {GameEventType::ExcessiveBotSubstitution, 52, 48, "EXCESSIVE_BOT_SUBSTITUTION"},
    {GameEventType::TooManyRobots, 38, 38, "TOO_MANY_ROBOTS"},
    {GameEventType::ChallengeFlag, 46, 44, "CHALLENGE_FLAG"},
    {GameEventType::ChallengeFlagHandled, 48, 46, "CHALLENGE_FLAG_HANDLED"},
    {GameEventType::EmergencyStop, 47, 45, "EMERGENCY_STOP"},
    {GameEventType::UnsportingBehaviorMinor, 35, 35, "UNSPORTING_BEHAVIOR_MINOR"},
    {GameEventType::UnsportingBehaviorMajor, 36, 36, "UNSPORTING_BEHAVIOR_MAJOR"},
    {GameEventType::Prepared, 1, 1, "PREPARED"},
    {GameEventType::IndirectGoal, 9, 9, "INDIRECT_GOAL"},
    {GameEventType::ChippedGoal, 10, 10, "CHIPPED_GOAL"},
    {GameEventType::KickTimeout, 12, 12, "KICK_TIMEOUT"},
    {GameEventType::AttackerTouchedOpponentInDefenseArea, 16, 16, "ATTACKER_TOUCHED_OPPONENT_IN_DEFENSE_AREA"},
    {GameEventType::AttackerTouchedOpponentInDefenseAreaSkipped, 42, 40,
     "ATTACKER_TOUCHED_OPPONENT_IN_DEFENSE_AREA_SKIPPED"},
    {GameEventType::BotCrashUniqueSkipped, 23, 23, "BOT_CRASH_UNIQUE_SKIPPED"},
    {GameEventType::BotPushedBotSkipped, 25, 25, "BOT_PUSHED_BOT_SKIPPED"},
    {GameEventType::DefenderInDefenseAreaPartially, 30, 30, "DEFENDER_IN_DEFENSE_AREA_PARTIALLY"},
    {GameEventType::MultiplePlacementFailures, 33, 33, "MULTIPLE_PLACEMENT_FAILURES"},
}};

constexpr bool table_in_enum_order() {
    for (std::size_t i = 0; i < kEvents.size(); ++i) {
        if (static_cast<std::size_t>(kEvents[i].type) != i) return false;
    }
    return true;
}
static_assert(table_in_enum_order());

const EventWire& wire(GameEventType t) { return kEvents[static_cast<std::size_t>(t)]; }

std::optional<GameEventType> by_oneof(std::uint32_t field) {
    for (const auto& e : kEvents) {
        if (e.oneof_field == field && field != 0) return e.type;
    }
    return std::nullopt;
}

std::optional<GameEventType> by_type(std::int32_t number) {
    for (const auto& e : kEvents) {
        if (static_cast<std::int32_t>(e.type_number) == number && number != 0) return e.type;
    }
    return std::nullopt;
}

std::optional<vision::TeamColor> team_of(int team) {
    if (team == proto::YELLOW) return vision::TeamColor::Yellow;
    if (team == proto::BLUE) return vision::TeamColor::Blue;
    return std::nullopt;
}

// The event messages share field names (by_team, by_bot, location, ...) but not field
// numbers, so the fields are read by name through reflection.
class Fields {
   public:
    explicit Fields(const Message& m) : m_(m), r_(*m.GetReflection()) {}

    [[nodiscard]] const FieldDescriptor* field(std::string_view name) const {
        const FieldDescriptor* f = m_.GetDescriptor()->FindFieldByName(std::string(name));
        return f != nullptr && !f->is_repeated() && r_.HasField(m_, f) ? f : nullptr;
    }
    [[nodiscard]] std::optional<vision::TeamColor> team(std::string_view name) const {
        const FieldDescriptor* f = field(name);
        if (f == nullptr || f->cpp_type() != FieldDescriptor::CPPTYPE_ENUM) return std::nullopt;
        return team_of(r_.GetEnumValue(m_, f));
    }
    [[nodiscard]] std::optional<std::uint8_t> robot(std::string_view name) const {
        const FieldDescriptor* f = field(name);
        if (f == nullptr || f->cpp_type() != FieldDescriptor::CPPTYPE_UINT32) return std::nullopt;
        const std::uint32_t id = r_.GetUInt32(m_, f);
        if (id > vision::kMaxRobotId) return std::nullopt;  // not a robot id: dropped, the event kept
        return static_cast<std::uint8_t>(id);
    }
    [[nodiscard]] std::optional<Eigen::Vector2d> point(std::string_view name) const {
        const FieldDescriptor* f = field(name);
        if (f == nullptr || f->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) return std::nullopt;
        const auto* v = dynamic_cast<const proto::Vector2*>(&r_.GetMessage(m_, f));
        if (v == nullptr || !v->has_x() || !v->has_y()) return std::nullopt;
        const Eigen::Vector2d p(v->x(), v->y());  // metres on the wire
        if (!p.allFinite() || p.cwiseAbs().maxCoeff() > vision::kMaxAbsCoordinate_m) return std::nullopt;
        return p;
    }
    [[nodiscard]] std::optional<double> number(std::string_view name) const {
        const FieldDescriptor* f = field(name);
        if (f == nullptr || f->cpp_type() != FieldDescriptor::CPPTYPE_FLOAT) return std::nullopt;
        const double v = r_.GetFloat(m_, f);
        if (!std::isfinite(v)) return std::nullopt;
        return v;
    }
    [[nodiscard]] std::string text(std::string_view name) const {
        const FieldDescriptor* f = field(name);
        if (f == nullptr || f->cpp_type() != FieldDescriptor::CPPTYPE_STRING) return {};
        return r_.GetString(m_, f).substr(0, kMaxTextBytes);
    }

    static constexpr std::size_t kMaxTextBytes = 256;

   private:
    const Message& m_;
    const Reflection& r_;
};

template <typename T>
std::optional<T> first(std::optional<T> a, std::optional<T> b) {
    return a ? a : b;
}

void read_details(const Message& m, GameEvent& out) {
    const Fields f(m);
    out.team = f.team("by_team");
    out.kicking_team = f.team("kicking_team");
    out.robot = first(f.robot("by_bot"), first(f.robot("kicking_bot"), f.robot("violator")));
    out.other_robot = f.robot("victim");
    if (out.type == GameEventType::BotCrashDrawn) {
        out.robot = f.robot("bot_yellow");
        out.other_robot = f.robot("bot_blue");
    }
    out.location_m = first(f.point("location"), f.point("start"));
    out.kick_location_m = f.point("kick_location");
    out.end_location_m = f.point("end");
    out.ball_location_m = f.point("ball_location");
    out.speed_mps = first(f.number("speed"), first(f.number("initial_ball_speed"), f.number("crash_speed")));
    out.distance_m = first(f.number("distance"), first(f.number("remaining_distance"), f.number("pushed_distance")));
    out.duration_s = first(f.number("duration"), first(f.number("time"), f.number("time_taken")));
    out.text = f.text("reason");
    if (out.text.empty()) out.text = f.text("message");
}

}  // namespace

std::string_view name(GameEventType t) {
    const auto i = static_cast<std::size_t>(t);
    return i < kEvents.size() ? kEvents[i].name : "UNKNOWN_GAME_EVENT_TYPE";
}
std::uint32_t oneof_field(GameEventType t) { return wire(t).oneof_field; }
std::uint32_t type_number(GameEventType t) { return wire(t).type_number; }

namespace detail {

std::optional<GameEvent> decode_game_event(const proto::GameEvent& e) {
    GameEvent out;
    if (e.has_type()) out.wire_type = e.type();
    const auto by_case = by_oneof(static_cast<std::uint32_t>(e.event_case()));
    const auto by_number = e.has_type() ? by_type(e.type()) : std::nullopt;
    if (!by_case && !by_number) return std::nullopt;
    out.type = by_case ? *by_case : *by_number;
    if (by_case) {
        const Reflection& r = *e.GetReflection();
        const FieldDescriptor* f = e.GetDescriptor()->FindFieldByNumber(static_cast<int>(e.event_case()));
        read_details(r.GetMessage(e, f), out);
    }
    if (e.has_created_timestamp()) out.created_timestamp_us = e.created_timestamp();
    out.id = e.id().substr(0, Fields::kMaxTextBytes);
    for (const auto& origin : e.origin()) {
        if (out.origins.size() == 8) break;
        out.origins.push_back(origin.substr(0, Fields::kMaxTextBytes));
    }
    return out;
}

void encode_game_event(const GameEvent& in, proto::GameEvent& out) {
    out.set_type(static_cast<std::int32_t>(type_number(in.type)));
    if (in.created_timestamp_us) out.set_created_timestamp(*in.created_timestamp_us);
    if (!in.id.empty()) out.set_id(in.id);
    for (const auto& o : in.origins) out.add_origin(o);
    const FieldDescriptor* f = out.GetDescriptor()->FindFieldByNumber(static_cast<int>(oneof_field(in.type)));
    if (f == nullptr) return;
    Message& m = *out.GetReflection()->MutableMessage(&out, f);
    const Reflection& r = *m.GetReflection();
    const auto* d = m.GetDescriptor();
    const auto set_team = [&](std::string_view field, std::optional<vision::TeamColor> t) {
        const FieldDescriptor* fd = d->FindFieldByName(std::string(field));
        if (fd == nullptr || !t) return;
        r.SetEnumValue(&m, fd, *t == vision::TeamColor::Yellow ? proto::YELLOW : proto::BLUE);
    };
    const auto set_robot = [&](std::initializer_list<std::string_view> fields, std::optional<std::uint8_t> id) {
        for (const auto field : fields) {
            const FieldDescriptor* fd = d->FindFieldByName(std::string(field));
            if (fd == nullptr || !id) continue;
            r.SetUInt32(&m, fd, *id);
            return;
        }
    };
    const auto set_point = [&](std::initializer_list<std::string_view> fields,
                               const std::optional<Eigen::Vector2d>& p) {
        for (const auto field : fields) {
            const FieldDescriptor* fd = d->FindFieldByName(std::string(field));
            if (fd == nullptr || !p) continue;
            auto* v = dynamic_cast<proto::Vector2*>(r.MutableMessage(&m, fd));
            v->set_x(static_cast<float>(p->x()));
            v->set_y(static_cast<float>(p->y()));
            return;
        }
    };
    const auto set_number = [&](std::initializer_list<std::string_view> fields, std::optional<double> value) {
        for (const auto field : fields) {
            const FieldDescriptor* fd = d->FindFieldByName(std::string(field));
            if (fd == nullptr || !value) continue;
            r.SetFloat(&m, fd, static_cast<float>(*value));
            return;
        }
    };
    set_team("by_team", in.team);
    set_team("kicking_team", in.kicking_team);
    if (in.type == GameEventType::BotCrashDrawn) {
        set_robot({"bot_yellow"}, in.robot);
        set_robot({"bot_blue"}, in.other_robot);
    } else {
        set_robot({"by_bot", "kicking_bot", "violator"}, in.robot);
        set_robot({"victim"}, in.other_robot);
    }
    set_point({"location", "start"}, in.location_m);
    set_point({"kick_location"}, in.kick_location_m);
    set_point({"end"}, in.end_location_m);
    set_point({"ball_location"}, in.ball_location_m);
    set_number({"speed", "initial_ball_speed", "crash_speed"}, in.speed_mps);
    set_number({"distance", "remaining_distance", "pushed_distance"}, in.distance_m);
    set_number({"duration", "time", "time_taken"}, in.duration_s);
    for (const auto field : {"reason", "message"}) {
        const FieldDescriptor* fd = d->FindFieldByName(field);
        if (fd != nullptr && !in.text.empty()) {
            r.SetString(&m, fd, in.text);
            break;
        }
    }
}

}  // namespace detail

}  // namespace rd::referee
