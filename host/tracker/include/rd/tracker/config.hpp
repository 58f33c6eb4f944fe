#pragma once
// Noise and model parameters of the tracker. Defaults fit a real SSL field with
// SSL-Vision at 60-75 frames/s per camera (see shared/reference/anchors.md).
namespace rd::tracker {

struct BallConfig {
    // The ball model until the vision sends one (SSL_GeometryModels); the decelerations
    // are estimated online from there on either way.
    double rolling_decel_mps2 = 0.5;  // carpets: 0.2-1.0 (teams measure 0.26-0.4, simulators 0.5-0.7)
    double sliding_decel_mps2 = 3.0;  // 2.5-3.9 measured by teams
    double k_switch = 5.0 / 7.0;      // rolling speed / kick speed: a solid sphere's
    double wall_restitution = 0.55;
    double robot_restitution = 0.4;
    double accel_noise_mps2 = 0.05;       // white acceleration noise while rolling
    double slide_accel_noise_mps2 = 0.6;  // ... while sliding: the friction is less regular
    double roll_decel_walk_mps2 = 0.03;   // how fast the rolling deceleration may wander, per sqrt(s)
    double slide_decel_walk_mps2 = 0.5;   // ... the sliding deceleration
    double restitution_sigma = 0.1;       // how well the restitutions are known
    double bounce_speed_sigma = 0.1;      // fraction of the speed uncertain across the contact normal after a bounce
    double meas_sigma_m = 0.003;          // SSL-Vision position noise
    double timing_sigma_s = 0.0006;       // camera clock offsets and exposure jitter, as noise along the motion
    double gate_sigma = 4.5;              // innovation gate in standard deviations
    double gate_min_m = 0.01;             // ... but never tighter than this (a kick shows from 1 cm)
    double kick_gate_sigma = 3.0;         // a ball at rest at a robot: a smaller jump may be a kick
    double kick_reach_m = 0.05;           // ... "at a robot": this close to its body
    double max_speed_mps = 10.0;          // faster "motion" between detections is not a ball
    double reach_margin_m = 0.05;         // a jump this far beyond max_speed reach is not the ball
    double fresh_gap_s = 0.05;            // a reappearance after a longer gap starts at rest
    int confirm_updates = 2;              // a new track (kick, reappearance) is trusted after this many
    double challenger_timeout_s = 0.1;    // ... or dropped after this long without one
    double birth_window_s = 0.15;         // birth: detections older than this are forgotten
    double timeout_s = 1.0;               // no update for this long: the track dies
    // Chip kicks (with the cameras' positions from the geometry): after a kick from rest the
    // detections are fitted as a flight and as a ball on the floor; a flight that explains
    // them this much better (chi-square, in units of the noise) and rises this fast is one.
    double chip_window_s = 0.5;  // tried only this long after the kick
    int chip_min_detections = 6;
    double chip_chi2_gain = 40.0;
    double chip_min_vz_mps = 1.0;
    double flight_gate_m = 0.05;        // a detection this far from where the flight is seen: not it
    double flight_lost_s = 0.1;         // no detection fits the flight for this long: it was no chip
    double flight_end_vz_mps = 0.6;     // hops lower than this (2 cm) are rolling again
    double hop_damping_xy_first = 0.7;  // until the vision sends its chip model
    double hop_damping_xy_other = 0.95;
    double hop_damping_z = 0.6;
};

struct RobotConfig {
    double accel_noise_mps2 = 4.0;  // robots accelerate at 2-3 m/s^2, with jerky starts
    double angular_accel_noise_radps2 = 30.0;
    double turn_noise_radps2 = 1.0;  // how fast the velocity's turn rate may change
    double model_dwell_s = 5.0;      // how long a robot keeps driving straight or turning
    double meas_sigma_m = 0.003;
    double meas_sigma_rad = 0.02;
    double gate_m = 0.2;         // detection farther from the prediction: not this robot
    double max_speed_mps = 4.0;  // widens the gate while a robot is unseen
    int birth_min_samples = 3;   // consistent detections before a track is born
    double birth_min_span_s = 0.02;
    double birth_window_s = 0.2;
    double timeout_s = 0.5;  // unseen for this long: the track dies
    // The ball bounces off a robot's outline: its circle (the geometry's robot radius) cut by
    // the flat front this far from the centre along its heading, where a ball at the dribbler
    // touches (the kick bar's plane: the paper's robot, as the simulator builds it).
    double center_to_dribbler_m = 0.0633;
};

// Latency compensation: the world is predicted to the moment the next command takes
// effect on the robots.
struct LatencyConfig {
    double network_latency_s = 0.001;  // SSL-Vision -> host
    double command_latency_s = 0.030;  // command sent -> robot acting on it (radio + firmware)
    double command_step_s = 0.005;     // integration step over sent commands
    double max_horizon_s = 0.2;        // never extrapolate further than this
};

struct TrackerConfig {
    BallConfig ball;
    RobotConfig robot;
    LatencyConfig latency;
};

}  // namespace rd::tracker
