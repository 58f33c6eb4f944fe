#include "drive_model.hpp"

#include <algorithm>
#include <cmath>

namespace rd::simboard {
namespace {

constexpr int kSolverIterations = 12;

}  // namespace

DriveModel::DriveModel(const DriveParams& params, float step_s)
    : params_(params),
      h_(step_s),
      encoders_{EncoderCounter(params.encoder_counts_per_rev), EncoderCounter(params.encoder_counts_per_rev),
                EncoderCounter(params.encoder_counts_per_rev), EncoderCounter(params.encoder_counts_per_rev)} {
    const float g = params_.gear_motor_per_wheel;
    wheel_inertia_ = params_.motor.rotor_inertia_kgm2 * g * g + params_.wheel_inertia_kgm2;
    max_push_N_ = params_.floor_friction * params_.mass_kg * constants::kGravity_mps2 / static_cast<float>(kWheels);
    for (std::size_t i = 0; i < kWheels; ++i) {
        const float a = params_.wheel_angle_rad[i];
        jacobian_[i] = {-std::sin(a), std::cos(a), params_.base_radius_m};
    }
    const std::array<float, 3> inverse_mass{1.0f / params_.mass_kg, 1.0f / params_.mass_kg,
                                            1.0f / params_.yaw_inertia_kgm2};
    for (std::size_t i = 0; i < kWheels; ++i)
        for (std::size_t j = 0; j < kWheels; ++j) {
            float sum = 0.0f;
            for (std::size_t k = 0; k < 3; ++k) sum += jacobian_[i][k] * inverse_mass[k] * jacobian_[j][k];
            coupling_[i][j] = h_ * sum;
        }
    build_system();
}

float DriveModel::contact_speed(std::size_t wheel, const BodyVelocity& body) const {
    const auto& j = jacobian_[wheel];
    return j[0] * body.vx_mps + j[1] * body.vy_mps + j[2] * body.omega_radps;
}

const DriveForces& DriveModel::step(const std::array<float, kWheels>& duty, float supply_V, const BodyVelocity& body) {
    const float r = params_.wheel_radius_m;
    const float g = params_.gear_motor_per_wheel;
    std::array<float, kWheels> axle_torque{};
    supply_current_A_ = 0.0f;
    for (std::size_t i = 0; i < kWheels; ++i) {
        const MotorOutput m = drive_motor(params_.motor, duty[i], supply_V, wheel_radps_[i] * g);
        current_A_[i] = m.current_A;
        supply_current_A_ += motor_supply_current_A(duty[i], m);
        axle_torque[i] = jammed_[i] ? 0.0f : g * m.torque_Nm;
        if (jammed_[i]) wheel_radps_[i] = 0.0f;
    }
    // Right-hand side of the grip condition: how far the wheel's rim, driven by its own
    // torque alone, would run ahead of the contact point at the step's end.
    std::array<float, kWheels> rhs{};
    for (std::size_t i = 0; i < kWheels; ++i) {
        const float rim = jammed_[i] ? 0.0f : r * (wheel_radps_[i] + h_ * axle_torque[i] / wheel_inertia_);
        rhs[i] = rim - contact_speed(i, body);
    }
    solve_contacts(rhs);
    for (std::size_t i = 0; i < kWheels; ++i) {
        if (jammed_[i]) continue;
        const float before = wheel_radps_[i];
        wheel_radps_[i] += h_ * (axle_torque[i] - r * forces_.wheel_force_N[i]) / wheel_inertia_;
        encoders_[i].turn(0.5 * static_cast<double>((before + wheel_radps_[i]) * g * h_));
    }
    forces_.fx_N = forces_.fy_N = forces_.torque_Nm = 0.0f;
    for (std::size_t i = 0; i < kWheels; ++i) {
        forces_.fx_N += jacobian_[i][0] * forces_.wheel_force_N[i];
        forces_.fy_N += jacobian_[i][1] * forces_.wheel_force_N[i];
        forces_.torque_Nm += jacobian_[i][2] * forces_.wheel_force_N[i];
    }
    return forces_;
}

void DriveModel::set_jammed(std::size_t wheel, bool jammed) {
    jammed_[wheel] = jammed;
    build_system();
}

// A = h J M^-1 J^T + diag(h r^2 / J_w) (a jammed wheel: infinite inertia, no own term),
// and its inverse, for the grip that holds on every wheel (the usual case).
void DriveModel::build_system() {
    const float r = params_.wheel_radius_m;
    std::array<std::array<double, 2 * kWheels>, kWheels> m{};
    for (std::size_t i = 0; i < kWheels; ++i) {
        own_[i] = jammed_[i] ? 0.0f : h_ * r * r / wheel_inertia_;
        for (std::size_t j = 0; j < kWheels; ++j) m[i][j] = coupling_[i][j] + (i == j ? own_[i] : 0.0f);
        m[i][kWheels + i] = 1.0;
        diagonal_inverse_[i] = 1.0f / (coupling_[i][i] + own_[i]);
    }
    // Gauss-Jordan with partial pivoting (A is symmetric positive definite: it never fails).
    for (std::size_t c = 0; c < kWheels; ++c) {
        std::size_t pivot = c;
        for (std::size_t i = c + 1; i < kWheels; ++i)
            if (std::fabs(m[i][c]) > std::fabs(m[pivot][c])) pivot = i;
        std::swap(m[c], m[pivot]);
        const double d = m[c][c];
        for (auto& v : m[c]) v /= d;
        for (std::size_t i = 0; i < kWheels; ++i) {
            if (i == c) continue;
            const double f = m[i][c];
            for (std::size_t j = 0; j < 2 * kWheels; ++j) m[i][j] -= f * m[c][j];
        }
    }
    for (std::size_t i = 0; i < kWheels; ++i)
        for (std::size_t j = 0; j < kWheels; ++j) inverse_[i][j] = static_cast<float>(m[i][kWheels + j]);
}

void DriveModel::solve_contacts(const std::array<float, kWheels>& rhs) {
    auto& f = forces_.wheel_force_N;
    // Every wheel gripping: the 4x4 system solved at once.
    bool within = true;
    for (std::size_t i = 0; i < kWheels; ++i) {
        float sum = 0.0f;
        for (std::size_t j = 0; j < kWheels; ++j) sum += inverse_[i][j] * rhs[j];
        f[i] = sum;
        within = within && std::fabs(sum) <= max_push_N_;
    }
    forces_.slipping = 0;
    if (within) return;
    // Some wheel would need more than the floor gives: projected Gauss-Seidel from there,
    // until a sweep changes no push (every later sweep would repeat it exactly).
    bool changed = true;
    for (int iteration = 0; changed && iteration < kSolverIterations; ++iteration) {
        changed = false;
        for (std::size_t i = 0; i < kWheels; ++i) {
            float residual = rhs[i] - own_[i] * f[i];
            for (std::size_t j = 0; j < kWheels; ++j) residual -= coupling_[i][j] * f[j];
            const float next = std::clamp(f[i] + residual * diagonal_inverse_[i], -max_push_N_, max_push_N_);
            changed = changed || next != f[i];
            f[i] = next;
        }
    }
    for (std::size_t i = 0; i < kWheels; ++i)
        if (std::fabs(f[i]) >= max_push_N_ * 0.999f)
            forces_.slipping = static_cast<std::uint8_t>(forces_.slipping | (1u << i));
}

BodyVelocity DriveModel::body_after(const BodyVelocity& before) const {
    return {before.vx_mps + h_ * forces_.fx_N / params_.mass_kg, before.vy_mps + h_ * forces_.fy_N / params_.mass_kg,
            before.omega_radps + h_ * forces_.torque_Nm / params_.yaw_inertia_kgm2};
}

}  // namespace rd::simboard
