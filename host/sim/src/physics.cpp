#include "rd/sim/physics.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "robot_contact.hpp"
#include "robot_hull.hpp"

namespace rd::sim {

namespace {

// Who may touch whom: the floor carries only the ball (robots glide 2 mm above it on
// their wheels' forces), so Bullet never tests robots against the floor.
constexpr int kFloor = 1;
constexpr int kStatic = 2;
constexpr int kRobot = 4;
constexpr int kBall = 8;

btScalar s(double v) { return static_cast<btScalar>(v); }
constexpr double kPi = std::numbers::pi;

}  // namespace

// A robot turns about z alone: its heading is an angle, advanced by its turn rate each step
// and turned into the basis by one cosine and sine (Bullet would go through quaternions,
// and reading the heading back would take an arctangent).
struct Heading {
    btRigidBody* body = nullptr;
    double theta_rad = 0.0;  // in [-pi, pi]
    Eigen::Vector2d cos_sin{1.0, 0.0};

    void set(double theta) {
        theta_rad = std::remainder(theta, 2.0 * kPi);
        cos_sin = {std::cos(theta_rad), std::sin(theta_rad)};
    }
    void place(const btVector3& origin) const {
        const btScalar c = s(cos_sin.x());
        const btScalar n = s(cos_sin.y());
        body->setWorldTransform(btTransform(btMatrix3x3(c, -n, 0, n, c, 0, 0, 0, 1), origin));
    }
    // Bullet's explicit step: the body moves by its velocity after the contacts.
    void advance(btScalar h) {
        theta_rad += static_cast<double>(body->getAngularVelocity().z()) * static_cast<double>(h);
        if (theta_rad > kPi) theta_rad -= 2.0 * kPi;
        if (theta_rad < -kPi) theta_rad += 2.0 * kPi;
        cos_sin = {std::cos(theta_rad), std::sin(theta_rad)};
        place(body->getWorldTransform().getOrigin() + body->getLinearVelocity() * h);
    }
};

// Bullet's world, spared work whose result nobody reads: to find the bodies that sweep
// (continuous collision detection) Bullet predicts every body's motion, then integrates
// them all anyway; only the ball sweeps. A robot's predicted place would only stretch its
// bounding box by its millimetre of travel, well inside the 2 cm that box keeps round it.
// The robots' steps are their Headings' (the ball's is Bullet's, with its sweep). Their
// inverse inertia in the world stays Bullet's first one: about z alone, turned about z.
class FieldWorld final : public btDiscreteDynamicsWorld {
   public:
    using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
    void set_sweeping(btRigidBody* body) { sweeping_ = body; }
    std::vector<Heading>& headings() { return headings_; }

   protected:
    void predictUnconstraintMotion(btScalar h) override {
        for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
            btRigidBody* body = m_nonStaticRigidBodies[i];
            // Undamped (the bodies here): Bullet would scale the velocities by pow(1, h), exactly 1.
            if (body->getLinearDamping() != 0 || body->getAngularDamping() != 0) body->applyDamping(h);
            if (body == sweeping_)
                body->predictIntegratedTransform(h, body->getInterpolationWorldTransform());
            else
                body->setInterpolationWorldTransform(body->getWorldTransform());
        }
    }
    void createPredictiveContacts(btScalar h) override {
        releasePredictiveContacts();
        if (sweeping_ != nullptr) createPredictiveContactsInternal(&sweeping_, 1, h);
    }
    // A robot's box once, where it is: Bullet would take it at the predicted place too and
    // join the two, and the prediction is where it is (above).
    void updateAabbs() override {
        const btVector3 reach(gContactBreakingThreshold, gContactBreakingThreshold, gContactBreakingThreshold);
        for (const Heading& r : headings_) {
            btVector3 low, high;
            r.body->getCollisionShape()->getAabb(r.body->getWorldTransform(), low, high);
            getBroadphase()->setAabb(r.body->getBroadphaseHandle(), low - reach, high + reach, getDispatcher());
        }
        if (sweeping_ != nullptr) updateSingleAabb(sweeping_);
    }
    void integrateTransforms(btScalar h) override {
        if (sweeping_ != nullptr) integrateTransformsInternal(&sweeping_, 1, h);
        for (Heading& r : headings_) r.advance(h);
    }

   private:
    btRigidBody* sweeping_ = nullptr;
    std::vector<Heading> headings_;  // the robots, in order
};

struct Physics::Bullet {
    btDefaultCollisionConfiguration config;
    RobotContactAlgorithm::CreateFunc robot_pairs;  // robot against robot: in the plane
    btCollisionDispatcher dispatcher{&config};
    // Few bodies in a known box; no ray casts, so no tree kept for them beside the sweep.
    btAxisSweep3 broadphase{btVector3(-20, -20, -5), btVector3(20, 20, 10), 64, nullptr, true};
    btSequentialImpulseConstraintSolver solver;
    FieldWorld world{&dispatcher, &broadphase, &solver, &config};
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> statics;
    std::vector<std::unique_ptr<btRigidBody>> robots;
    std::unique_ptr<btRigidBody> ball;
    std::vector<std::optional<btVector3>> holds;  // per robot, this step

    btRigidBody& add_static(std::unique_ptr<btCollisionShape> shape, const btVector3& at, double restitution,
                            double friction, int group = kStatic, int mask = kRobot | kBall) {
        btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
        info.m_startWorldTransform.setOrigin(at);
        info.m_restitution = s(restitution);
        info.m_friction = s(friction);
        auto body = std::make_unique<btRigidBody>(info);
        world.addRigidBody(body.get(), group, mask);
        // Bullet keeps a static body asleep and, told to update only awake ones' bounding
        // boxes, computes this one's just here: as each step would, with the contact margin.
        world.updateSingleAabb(body.get());
        shapes.push_back(std::move(shape));
        statics.push_back(std::move(body));
        return *statics.back();
    }
    void add_box(const btVector3& half, const btVector3& at, double restitution) {
        add_static(std::make_unique<btBoxShape>(half), at, restitution, 0.2);
    }
};

Physics::Physics(const FieldConfig& field, std::size_t robots, const RobotBody& body, const BallParams& ball)
    : field_(field), body_(body), ball_params_(ball), bullet_(std::make_unique<Bullet>()) {
    auto& b = *bullet_;
    b.dispatcher.registerCollisionCreateFunc(CUSTOM_POLYHEDRAL_SHAPE_TYPE, CUSTOM_POLYHEDRAL_SHAPE_TYPE,
                                             &b.robot_pairs);
    b.world.setGravity(btVector3(0, 0, s(-9.81)));
    b.world.setForceUpdateAllAabbs(false);
    // The contacts' sweeps stop once one changes the velocities by no more than 0.1 mm/s
    // (Bullet's residual is the sum of the squared velocity changes): in a scrum that is
    // after 3 sweeps on average, not all 10 of them (Bullet's default goes on to the last).
    b.world.getSolverInfo().m_leastSquaresResidualThreshold = 1e-8f;
    // The floor: the ball's friction with it is modelled by hand (apply_ball_floor).
    b.add_static(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btVector3(0, 0, 0),
                 ball.floor_restitution, 0.0, kFloor, kBall);

    const double hx = 0.5 * field.length_m + field.boundary_width_m;
    const double hy = 0.5 * field.width_m + field.boundary_width_m;
    const double t = 0.05;  // wall thickness
    const double hz = 0.5 * field.wall_height_m;
    b.add_box(btVector3(s(hx + 2 * t), s(t), s(hz)), btVector3(0, s(hy + t), s(hz)), ball.wall_restitution);
    b.add_box(btVector3(s(hx + 2 * t), s(t), s(hz)), btVector3(0, s(-hy - t), s(hz)), ball.wall_restitution);
    b.add_box(btVector3(s(t), s(hy), s(hz)), btVector3(s(hx + t), 0, s(hz)), ball.wall_restitution);
    b.add_box(btVector3(s(t), s(hy), s(hz)), btVector3(s(-hx - t), 0, s(hz)), ball.wall_restitution);

    // Each goal: a back wall and two side walls, goal_height high, open at the top.
    const double gw = 0.5 * field.goal_wall_m;
    const double gz = 0.5 * field.goal_height_m;
    const double half_depth = 0.5 * field.goal_depth_m;
    for (const double side : {-1.0, 1.0}) {
        const double line = side * 0.5 * field.length_m;
        b.add_box(btVector3(s(gw), s(0.5 * field.goal_width_m + 2 * gw), s(gz)),
                  btVector3(s(line + side * (field.goal_depth_m + gw)), 0, s(gz)), ball.goal_restitution);
        for (const double y : {-1.0, 1.0}) {
            b.add_box(btVector3(s(half_depth), s(gw), s(gz)),
                      btVector3(s(line + side * half_depth), s(y * (0.5 * field.goal_width_m + gw)), s(gz)),
                      ball.goal_restitution);
        }
    }

    // Robots: in the plane (no tipping, no falling), off the floor by 2 mm.
    auto hull = std::make_unique<RobotHull>(body);
    btVector3 inertia(0, 0, s(body.yaw_inertia_kgm2));
    for (std::size_t i = 0; i < robots; ++i) {
        // No motion states: the states are read from the bodies (Bullet would interpolate
        // copies of them for a renderer every step).
        btRigidBody::btRigidBodyConstructionInfo info(s(body.mass_kg), nullptr, hull.get(), inertia);
        info.m_startWorldTransform.setOrigin(
            btVector3(s(-10.0 - static_cast<double>(i)), 0, s(0.5 * body.height_m + 0.002)));
        info.m_restitution = s(ball.robot_restitution);
        info.m_friction = s(0.3);
        auto r = std::make_unique<btRigidBody>(info);
        r->setLinearFactor(btVector3(1, 1, 0));
        r->setAngularFactor(btVector3(0, 0, 1));
        // Turning about z alone with inertia about z alone: the gyroscopic torque is zero.
        // Bullet would compute it every step anyway, as rounding noise (|q|^2 not quite 1).
        r->setFlags(r->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
        r->setActivationState(DISABLE_DEACTIVATION);
        b.world.addRigidBody(r.get(), kRobot, kStatic | kRobot | kBall);
        r->setGravity(btVector3(0, 0, 0));
        b.world.headings().push_back({r.get()});
        b.robots.push_back(std::move(r));
    }
    b.shapes.push_back(std::move(hull));
    b.holds.assign(robots, std::nullopt);

    auto sphere = std::make_unique<btSphereShape>(s(ball.radius_m));
    btVector3 ball_inertia(0, 0, 0);
    btRigidBody::btRigidBodyConstructionInfo binfo(s(ball.mass_kg), nullptr, sphere.get(), ball_inertia);
    binfo.m_startWorldTransform.setOrigin(btVector3(0, 0, s(ball.radius_m)));
    binfo.m_restitution = 1.0;  // the other body's restitution decides (Bullet multiplies them)
    binfo.m_friction = 0.0;
    b.ball = std::make_unique<btRigidBody>(binfo);
    b.ball->setAngularFactor(btVector3(0, 0, 0));
    b.ball->setActivationState(DISABLE_DEACTIVATION);
    b.ball->setCcdMotionThreshold(s(0.5 * ball.radius_m));
    b.ball->setCcdSweptSphereRadius(s(0.8 * ball.radius_m));
    b.world.addRigidBody(b.ball.get(), kBall, kFloor | kStatic | kRobot);
    b.world.set_sweeping(b.ball.get());
    b.shapes.push_back(std::move(sphere));
    for (std::size_t i = 0; i < robots; ++i) robot_states_.push_back(read_robot(i));
}

Physics::~Physics() {
    auto& b = *bullet_;
    b.world.removeRigidBody(b.ball.get());
    for (auto& r : b.robots) b.world.removeRigidBody(r.get());
    for (auto& r : b.statics) b.world.removeRigidBody(r.get());
}

std::size_t Physics::robot_count() const { return bullet_->robots.size(); }

const Eigen::Vector2d& Physics::robot_heading(std::size_t i) const { return bullet_->world.headings().at(i).cos_sin; }

void Physics::place_robot(std::size_t i, const Eigen::Vector2d& pos_m, double theta_rad) {
    btRigidBody& r = *bullet_->robots.at(i);
    Heading& h = bullet_->world.headings().at(i);
    h.set(theta_rad);
    h.place(btVector3(s(pos_m.x()), s(pos_m.y()), s(0.5 * body_.height_m + 0.002)));
    r.setLinearVelocity(btVector3(0, 0, 0));
    r.setAngularVelocity(btVector3(0, 0, 0));
    r.clearForces();
    robot_states_[i] = read_robot(i);
}

void Physics::set_robot_velocity(std::size_t i, const Eigen::Vector2d& vel_mps, double omega_radps) {
    btRigidBody& r = *bullet_->robots.at(i);
    r.setLinearVelocity(btVector3(s(vel_mps.x()), s(vel_mps.y()), 0));
    r.setAngularVelocity(btVector3(0, 0, s(omega_radps)));
    r.activate(true);
}

void Physics::place_ball(const Eigen::Vector3d& pos_m, const Eigen::Vector3d& vel_mps, bool rolling) {
    btRigidBody& ball = *bullet_->ball;
    const double z = std::max(pos_m.z(), ball_params_.radius_m);
    btTransform tf(btQuaternion::getIdentity(), btVector3(s(pos_m.x()), s(pos_m.y()), s(z)));
    ball.setWorldTransform(tf);
    ball.clearForces();
    kick_ball(vel_mps);
    if (rolling) switch_speed_mps_ = vel_mps.head<2>().norm();
}

void Physics::kick_ball(const Eigen::Vector3d& vel_mps) {
    bullet_->ball->setLinearVelocity(btVector3(s(vel_mps.x()), s(vel_mps.y()), s(vel_mps.z())));
    switch_speed_mps_ = ball_params_.k_switch * vel_mps.head<2>().norm();
    first_hop_ = true;
    last_vz_ = vel_mps.z();
}

void Physics::push_robot(std::size_t i, const Eigen::Vector2d& force_N, double torque_Nm) {
    btRigidBody& r = *bullet_->robots.at(i);
    r.applyCentralForce(btVector3(s(force_N.x()), s(force_N.y()), 0));
    r.applyTorque(btVector3(0, 0, s(torque_Nm)));
}

void Physics::hold_ball(std::size_t i, const Eigen::Vector2d& mouth_m) {
    bullet_->holds.at(i) = btVector3(s(mouth_m.x()), s(mouth_m.y()), s(ball_params_.radius_m));
}

void Physics::step(double h_s) {
    auto& b = *bullet_;
    btRigidBody& ball = *b.ball;
    // The roller pulls the ball to the mouth, no harder than its grip; the robot's front
    // pushes it (a contact). Damped critically so the ball sits still in the mouth.
    for (std::size_t i = 0; i < b.holds.size(); ++i) {
        if (!b.holds[i]) continue;
        const btRigidBody& r = *b.robots[i];
        const btVector3 to = *b.holds[i] - ball.getWorldTransform().getOrigin();
        const btVector3 rel =
            r.getVelocityInLocalPoint(*b.holds[i] - r.getWorldTransform().getOrigin()) - ball.getLinearVelocity();
        const double k = ball_params_.hold_stiffness_Npm;
        const double c = 2.0 * std::sqrt(k * ball_params_.mass_kg);
        btVector3 f = s(k) * btVector3(to.x(), to.y(), 0) + s(c) * btVector3(rel.x(), rel.y(), 0);
        const double n = f.length();
        if (n > ball_params_.hold_max_force_N) f *= s(ball_params_.hold_max_force_N / n);
        ball.applyCentralForce(f);
        b.holds[i].reset();
    }
    b.world.stepSimulation(s(h_s), 1, s(h_s));
    apply_ball_floor(h_s);
    for (std::size_t i = 0; i < robot_states_.size(); ++i) robot_states_[i] = read_robot(i);
}

void Physics::apply_ball_floor(double h_s) {
    btRigidBody& ball = *bullet_->ball;
    btVector3 v = ball.getLinearVelocity();
    const double z = ball.getWorldTransform().getOrigin().z();
    const bool near_floor = z < ball_params_.radius_m + 0.002;
    // A hop: falling before, rising now, at the floor.
    if (near_floor && last_vz_ < -0.3 && v.z() > 0.0) {
        const double keep = first_hop_ ? ball_params_.hop_damping_first : ball_params_.hop_damping_other;
        v.setX(s(v.x() * keep));
        v.setY(s(v.y() * keep));
        // Bullet's contact adds its penetration recovery to the bounce: the floor's
        // restitution is applied here, exactly.
        v.setZ(s(ball_params_.floor_restitution * -last_vz_));
        first_hop_ = false;
        ++hops_;
        switch_speed_mps_ = ball_params_.k_switch * std::hypot(v.x(), v.y());
    }
    if (near_floor && std::abs(v.z()) < 0.3) {
        const double speed = std::hypot(v.x(), v.y());
        if (speed > 0.0) {
            const double a = speed > switch_speed_mps_ ? ball_params_.slide_decel_mps2 : ball_params_.roll_decel_mps2;
            const double after = std::max(0.0, speed - a * h_s);
            v.setX(s(v.x() * after / speed));
            v.setY(s(v.y() * after / speed));
        }
    }
    ball.setLinearVelocity(v);
    last_vz_ = v.z();
}

PlanarState Physics::read_robot(std::size_t i) const {
    const btRigidBody& r = *bullet_->robots.at(i);
    const btTransform& tf = r.getWorldTransform();
    PlanarState out;
    out.pos_m = {tf.getOrigin().x(), tf.getOrigin().y()};
    out.theta_rad = bullet_->world.headings()[i].theta_rad;
    out.vel_mps = {r.getLinearVelocity().x(), r.getLinearVelocity().y()};
    out.omega_radps = r.getAngularVelocity().z();
    return out;
}

BallState Physics::ball() const {
    const btRigidBody& ball = *bullet_->ball;
    BallState out;
    const btVector3& p = ball.getWorldTransform().getOrigin();
    const btVector3& v = ball.getLinearVelocity();
    out.pos_m = {p.x(), p.y(), p.z()};
    out.vel_mps = {v.x(), v.y(), v.z()};
    return out;
}

}  // namespace rd::sim
