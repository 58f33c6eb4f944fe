#pragma once
// A small game controller inside the simulator: it watches the true state of the field
// and sends the league's Referee message. What it runs and enforces:
//   - the match: first half, half time (sides swap), second half, post game; a kickoff
//     (PREPARE_KICKOFF, then NORMAL_START) at the start of each half and after each goal;
//   - goals (the ball wholly over the goal line between the posts, below the crossbar
//     height), with the kickoff for the team that conceded;
//   - the ball out over a touch line (free kick for the other team 0.2 m inside) or a goal
//     line (free kick at the corner 0.2 m inside both lines);
//   - defense-area fouls: a defender other than the keeper touching the ball partly inside
//     its own defense area, an attacker touching it partly inside the other's (a direct
//     free kick for the other team, 0.3 m outside the area; the rules give a penalty for
//     the first, which this controller does not play);
//   - while the ball is out of play (after 2 s to react): robots faster than 1.5 m/s in
//     STOP (bot_too_fast_in_stop), defenders nearer than 0.5 m to a free kick or kickoff
//     (defender_too_close_to_kick_point), attackers nearer than 0.2 m to the other's
//     defense area (attacker_too_close_to_defense_area): each a foul, once per robot per
//     stoppage; STOP distance (0.5 m) is measured and counted, not punished;
//   - a free kick not taken within 10 s (Division B) is turned into FORCE_START;
//   - ball placement before a free kick by the team awarded it, when that team can place
//     the ball (TeamInfo.can_place_ball): BALL_PLACEMENT_<team> with the designated
//     position, succeeded once the ball lies still within 0.15 m of it with the placing
//     team's robots 0.05 m clear (PLACEMENT_SUCCEEDED, with the time taken and the
//     precision), failed after 30 s (PLACEMENT_FAILED: the free kick goes to the other
//     team, placed by it or, when it cannot place either, by the controller, as Division
//     B allows); the other team's robots nearer than 0.5 m to the ball's path for more
//     than 2 s interfere (BOT_INTERFERED_PLACEMENT), once per robot per placement.
// A team that cannot place has the ball placed by the controller (the simulator puts it at
// the designated position during STOP), and so is the ball of every kickoff; direct free
// kicks only (the league no longer sends indirect ones). Not enforced: cards, double touch,
// dribbling distance, kick speed, crashes, pushing, timeouts, robot substitution.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/sim/sim_world.hpp"
#include "rd/sim/vision_emitter.hpp"

namespace rd::sim {

struct GameConfig {
    double half_s = 150.0;
    double half_time_s = 5.0;
    double stop_s = 3.0;     // STOP before a placed ball's free kick (placed half way)
    double prepare_s = 3.0;  // PREPARE_KICKOFF before NORMAL_START
    double kick_timeout_s = 10.0;
    double grace_s = 2.0;  // to react to a stoppage before fouls count
    double stop_speed_mps = 1.5;
    double stop_distance_m = 0.5;
    double defense_distance_m = 0.2;
    double message_period_s = 0.1;
    double placement_timeout_s = 30.0;
    double placement_tolerance_m = 0.15;
    double placement_clearance_m = 0.05;               // the placing team's robots from the placed ball
    double placement_corridor_m = 0.5;                 // the other team from the ball's path
    double placement_settle_s = 1.0;                   // STOP before a placement, and after its success
    double put_back_settle_s = 1.0;                    // a ball put back on its spot lies this long before the kick
    std::array<bool, 2> can_place_ball{false, false};  // per team (yellow, blue)
    std::uint8_t keeper_id = 0;
    TeamColor first_kickoff = TeamColor::Blue;
    std::array<const char*, 2> names{"yellow", "blue"};
};

struct Touch {
    std::int64_t at_ns = 0;
    TeamColor team = TeamColor::Yellow;
    std::uint8_t id = 0;
    Eigen::Vector2d where_m{0.0, 0.0};
    bool in_play = true;  // the game was running (or a kick was being taken)
};

struct Legality {  // robot-frames (100 Hz checks) that broke a rule, per team
    std::uint64_t stop_distance = 0;
    std::uint64_t stop_speed = 0;
    std::uint64_t defense_area = 0;  // attackers within 0.2 m of the other's area while out of play
};

struct PlacementCounters {  // ball placements by a team
    std::uint32_t tried = 0;
    std::uint32_t succeeded = 0;
    std::uint32_t failed = 0;
    double time_s = 0.0;  // summed over the successes
};

struct TeamCounters {
    std::uint32_t fouls = 0;
    std::map<std::string, std::uint32_t> foul_types;  // by the game event's name
    Legality legality;
    PlacementCounters placements;
};

class GameController {
   public:
    GameController(const FieldConfig& field, const GameConfig& config, double epoch_s);

    // Every millisecond, with the true state after the physics step.
    void update(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                const std::vector<KickRecord>& kicks);
    // An operator put the ball at `pos_m` by hand: a kickoff or free kick still to come is
    // taken from there, not put back on its spot.
    void ball_placed_by_operator(const Eigen::Vector2d& pos_m);
    // Where the simulator must put the ball (at rest), once.
    [[nodiscard]] std::optional<Eigen::Vector2d> take_ball_placement();
    // A message now and then, and at once after a change.
    [[nodiscard]] bool message_due(std::int64_t now_ns) const;
    [[nodiscard]] std::vector<std::uint8_t> message(std::int64_t now_ns);

    [[nodiscard]] const referee::RefereeMessage& state() const { return msg_; }
    [[nodiscard]] bool finished() const { return msg_.stage == referee::Stage::PostGame; }
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] std::uint32_t score(TeamColor t) const { return msg_.team(t).score; }
    [[nodiscard]] const TeamCounters& counters(TeamColor t) const { return counters_[static_cast<std::size_t>(t)]; }
    // New touches (a robot coming into contact with the ball) since the last call.
    [[nodiscard]] std::vector<Touch> take_touches();
    [[nodiscard]] std::optional<Touch> last_touch() const { return last_touch_; }
    [[nodiscard]] bool blue_on_positive_half() const { return blue_positive_; }
    // The goal this team attacks: +1 at +x.
    [[nodiscard]] double attack_sign(TeamColor t) const;

   private:
    enum class Pending : std::uint8_t { None, Stop, Prepare, Start, Placement, FreeKick, SecondHalf };

    struct Placing {
        TeamColor team = TeamColor::Blue;
        std::int64_t since_ns = 0;
        bool second_try = false;  // the other team's, after a failure
    };

    void command(referee::Command c, std::int64_t now_ns);
    void stop_play(std::int64_t now_ns, referee::GameEvent event, bool record = true);
    void free_kick_after_stop(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m);
    bool put_back_first(std::int64_t now_ns, const BallState& ball, const Eigen::Vector2d& spot, Pending then);
    void award_free_kick(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m, bool second_try);
    void controller_places(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m);
    void check_placement(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots);
    void foul(TeamColor by, referee::GameEventType type, std::uint8_t robot, const Eigen::Vector2d& where);
    void detect_touches(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                        const std::vector<KickRecord>& kicks);
    void check_running(std::int64_t now_ns, const BallState& ball);
    void check_stopped(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots);
    void advance_schedule(std::int64_t now_ns, const BallState& ball);
    [[nodiscard]] bool in_defense_area(const Eigen::Vector2d& p, double sign, double margin) const;
    [[nodiscard]] Eigen::Vector2d outside_defense_area(const Eigen::Vector2d& p, double sign) const;

    FieldConfig field_;
    GameConfig config_;
    double epoch_s_;
    referee::RefereeMessage msg_;
    std::array<TeamCounters, 2> counters_{};
    bool blue_positive_ = false;
    bool running_ = false;       // ball in play
    bool kick_pending_ = false;  // kickoff or free kick allowed, ball not moved yet
    TeamColor kicker_ = TeamColor::Blue;
    Eigen::Vector2d kick_spot_m{0.0, 0.0};
    std::int64_t kick_allowed_ns_ = 0;
    std::int64_t stoppage_ns_ = 0;  // when play last stopped
    std::int64_t placed_ns_ = 0;    // ... or the ball was last placed (distances count from then)
    static constexpr int kMaxPutBacks = 3;
    int put_backs_ = 0;  // for the command now due
    Pending pending_ = Pending::Stop;
    std::int64_t pending_at_ns_ = 0;
    TeamColor pending_team_ = TeamColor::Blue;
    std::int64_t stage_end_ns_ = 0;
    std::int64_t last_message_ns_ = -1'000'000'000'000;
    bool changed_ = true;
    std::optional<Eigen::Vector2d> placement_;
    std::optional<std::pair<std::int64_t, Eigen::Vector2d>> place_later_;
    std::optional<Placing> placing_;
    // Where a placing team or an operator's hand left the ball for the coming kick: the kick
    // counts from there.
    std::optional<Eigen::Vector2d> placed_m_;
    bool next_placement_second_try_ = false;
    std::vector<std::int64_t> interfering_since_ns_;  // per robot: in the corridor since, or -1
    std::optional<Touch> last_touch_;
    std::vector<Touch> touches_;
    std::vector<std::uint8_t> touching_;  // per robot (team-major): in contact at the last update
    std::vector<std::uint8_t> fouled_;    // per robot: already fouled in this stoppage
    std::int64_t last_check_ns_ = 0;
};

}  // namespace rd::sim
