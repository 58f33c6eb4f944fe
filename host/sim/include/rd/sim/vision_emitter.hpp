#pragma once
// What SSL-Vision would send about the simulated field: each camera sees its part of the
// field (a grid of cameras, with overlap), all capturing at once at the frame rate; every
// detection has Gaussian noise, a camera frame can be lost and a detection missed; a ball
// in the air is seen where the camera's ray through it meets the floor (as a real camera
// sees it). Each frame arrives `latency` after its capture (t_sent = capture + processing).
// Geometry (field size, the field lines, camera positions, ball models) is sent every
// geometry period, as SSL-Vision does. Output: SSL_WrapperPacket bytes with the time the
// receiver gets them.
#include <cstdint>
#include <vector>

#include "rd/sim/physics.hpp"
#include "rd/sim/random.hpp"
#include "rd/vision/types.hpp"

namespace rd::sim {

struct VisionConfig {
    int camera_columns = 2;  // along the field's length
    int camera_rows = 2;
    double camera_height_m = 4.0;
    double overlap_m = 0.3;
    double frame_rate_hz = 60.0;
    double position_noise_m = 0.002;  // standard deviation, each axis
    double angle_noise_rad = 0.01;
    double processing_s = 0.004;  // capture -> t_sent
    double latency_s = 0.010;     // capture -> the receiver has it
    double frame_drop_probability = 0.0;
    double detection_miss_probability = 0.0;
    double geometry_period_s = 1.0;
};

struct TruthRobot {
    vision::TeamColor team = vision::TeamColor::Yellow;
    std::uint8_t id = 0;
    PlanarState state;
};

struct OutgoingPacket {
    std::int64_t deliver_ns = 0;
    std::vector<std::uint8_t> bytes;
};

class VisionEmitter {
   public:
    // epoch_s: the vision clock's value at simulated time 0.
    VisionEmitter(const FieldConfig& field, const BallParams& ball, const VisionConfig& config, std::uint64_t seed,
                  double epoch_s);

    // Whether a frame is captured at this simulated time.
    [[nodiscard]] bool due(std::int64_t now_ns) const { return now_ns >= next_frame_ns_; }
    [[nodiscard]] std::int64_t next_frame_ns() const { return next_frame_ns_; }
    // Captures every camera now; appends its packets (and geometry when due).
    void capture(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                 std::vector<OutgoingPacket>& out);

    [[nodiscard]] const vision::FieldGeometry& geometry() const { return geometry_; }
    [[nodiscard]] const std::vector<vision::CameraInfo>& cameras() const { return cameras_; }
    [[nodiscard]] std::int64_t frame_period_ns() const { return period_ns_; }

   private:
    struct Area {
        double x0, x1, y0, y1;
        [[nodiscard]] bool contains(const Eigen::Vector2d& p) const {
            return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
        }
    };

    VisionConfig config_;
    Random random_;
    double epoch_s_;
    std::int64_t period_ns_;
    std::int64_t next_frame_ns_ = 0;
    std::int64_t next_geometry_ns_ = 0;
    std::uint32_t frame_number_ = 0;
    vision::FieldGeometry geometry_;
    vision::BallModels models_;
    std::vector<vision::CameraInfo> cameras_;
    std::vector<Area> areas_;
};

// The field as SSL-Vision's geometry describes it (sizes and the named lines and arcs).
[[nodiscard]] vision::FieldGeometry field_geometry(const FieldConfig& field, const BallParams& ball);

}  // namespace rd::sim
