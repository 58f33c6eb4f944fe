#include "rd/robot/sim_port.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

namespace rd::robot {
namespace {

// Two byte queues between the host's thread and the desk's.
struct Wire {
    std::mutex mutex;
    std::condition_variable to_host_ready;
    std::deque<std::uint8_t> to_desk;
    std::deque<std::uint8_t> to_host;
};

constexpr std::size_t kQueueLimit = 64 * 1024;  // a real tty's buffer is of this order

class DeskSide final : public HostPort {
   public:
    explicit DeskSide(Wire& wire) : wire_(wire) {}
    std::size_t read(std::span<std::uint8_t> out) override {
        std::lock_guard lock(wire_.mutex);
        std::size_t n = 0;
        while (n < out.size() && !wire_.to_desk.empty()) {
            out[n++] = wire_.to_desk.front();
            wire_.to_desk.pop_front();
        }
        return n;
    }
    std::size_t write(std::span<const std::uint8_t> bytes) override {
        std::size_t n = 0;
        {
            std::lock_guard lock(wire_.mutex);
            while (n < bytes.size() && wire_.to_host.size() < kQueueLimit) wire_.to_host.push_back(bytes[n++]);
        }
        if (n > 0) wire_.to_host_ready.notify_all();
        return n;
    }
    std::string describe() const override { return "in-process"; }

   private:
    Wire& wire_;
};

class SimPort final : public radio::SerialPort {
   public:
    explicit SimPort(const DeskOptions& options) : options_(options), desk_side_(wire_) {
        options_.quiet = true;
        thread_ = std::thread([this] { (void)run_desk(options_, desk_side_, stop_, stderr); });
    }
    ~SimPort() override {
        stop_.store(true);
        thread_.join();
    }
    SimPort(const SimPort&) = delete;
    SimPort& operator=(const SimPort&) = delete;

    Result<std::size_t, radio::PortError> read(std::span<std::uint8_t> out, int wait_ms) override {
        std::unique_lock lock(wire_.mutex);
        if (wait_ms > 0)
            wire_.to_host_ready.wait_for(lock, std::chrono::milliseconds(wait_ms),
                                         [&] { return !wire_.to_host.empty(); });
        std::size_t n = 0;
        while (n < out.size() && !wire_.to_host.empty()) {
            out[n++] = wire_.to_host.front();
            wire_.to_host.pop_front();
        }
        return n;
    }
    Result<Ok, radio::PortError> write(std::span<const std::uint8_t> bytes) override {
        std::lock_guard lock(wire_.mutex);
        if (wire_.to_desk.size() + bytes.size() > kQueueLimit)
            return fail(radio::PortError::Io, describe() + ": the simulated modem takes no more");
        wire_.to_desk.insert(wire_.to_desk.end(), bytes.begin(), bytes.end());
        return Ok{};
    }
    std::string describe() const override {
        std::string ids;
        for (const int id : options_.ids) ids += (ids.empty() ? "" : ",") + std::to_string(id);
        return "sim:" + ids + " (in-process robots, team " + std::to_string(options_.team) + ")";
    }

   private:
    DeskOptions options_;
    Wire wire_;
    DeskSide desk_side_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace

std::unique_ptr<radio::SerialPort> open_sim_port(const DeskOptions& options) {
    return std::make_unique<SimPort>(options);
}

SteppedSimPort::SteppedSimPort(const DeskOptions& options) : world_(options) { world_.power_on(); }

void SteppedSimPort::advance_ms(std::uint32_t ms) {
    for (std::uint32_t i = 0; i < ms; ++i) {
        if (!to_modem_.empty()) {
            const std::size_t taken = world_.host_port().dte_write(to_modem_, world_.fleet().now());
            to_modem_.erase(to_modem_.begin(), to_modem_.begin() + static_cast<std::ptrdiff_t>(taken));
        }
        world_.step_ms(1);
    }
}

Result<std::size_t, radio::PortError> SteppedSimPort::read(std::span<std::uint8_t> out, int wait_ms) {
    for (int waited = 0;; ++waited) {
        const std::size_t n = world_.host_port().dte_read(out, world_.fleet().now());
        if (n > 0 || waited >= wait_ms) return n;
        advance_ms(1);
    }
}

Result<Ok, radio::PortError> SteppedSimPort::write(std::span<const std::uint8_t> bytes) {
    to_modem_.insert(to_modem_.end(), bytes.begin(), bytes.end());
    const std::size_t taken = world_.host_port().dte_write(to_modem_, world_.fleet().now());
    to_modem_.erase(to_modem_.begin(), to_modem_.begin() + static_cast<std::ptrdiff_t>(taken));
    return Ok{};
}

}  // namespace rd::robot
