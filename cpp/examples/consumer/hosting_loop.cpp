// A 1 kHz control loop that hosts the controller through its lifecycle, as a
// robot's control framework does (ros2_control: configure, activate, update
// every period, deactivate): the controller is made and configured before the
// loop, activated when the loop starts, updated at a fixed rate, deactivated
// at the end. The "hardware" is the simulated arm: put your encoder read in
// read_angles() and your torque write in write_torque().
//   hosting_loop [seconds]   (default 2)
// Prints the periods run, the deadlines missed and the update's time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"

namespace {

using namespace anmpc;
using Clock = std::chrono::steady_clock;

constexpr double dt = 1e-3;  // the loop's period, s

Plant arm(ArmParams::nominal(), dt, 4);  // stands in for the robot

Vec2 read_angles() { return arm.state().head<2>(); }
void write_torque(const Vec2& tau) { arm.step(tau); }

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  const long periods = static_cast<long>(seconds / dt + 0.5);
  const CosineTrajectory desired(Vec2(0.5, 0.4), Vec2(0.5, 0.7), Vec2(0.0, 0.0));
  Vec4 start;
  start << desired.at(0.0), 0.0, 0.0;
  arm.reset(start);

  // configure: not real-time (the paper chain's filters allocate); here the
  // real-sensor chain. A refused config says which field and why.
  Controller controller(ControllerConfig{}, ArmParams::nominal());
  if (const Issue issue = controller.configure(momentum_chain_config())) {
    std::fprintf(stderr, "configure: %s %s\n", issue.field, issue.rule);
    return 2;
  }
  const double horizon = controller.config().horizon_time();
  std::vector<double> update_us;
  update_us.reserve(static_cast<std::size_t>(periods));  // no allocation in the loop
  long missed = 0;

  controller.activate(ArmParams::nominal());
  Clock::time_point tick = Clock::now();
  for (long k = 0; k < periods; ++k) {
    const double t = k * dt;
    const Clock::time_point begin = Clock::now();
    const Vec2 tau = controller.update(t, read_angles(), desired.at(t), desired.at(t + horizon));
    update_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - begin).count());
    write_torque(tau);
    tick += std::chrono::microseconds(1000);
    if (Clock::now() > tick) ++missed;  // this period's work ran past its deadline
    std::this_thread::sleep_until(tick);
  }
  write_torque(controller.deactivate());  // the torque to leave on: zero

  std::sort(update_us.begin(), update_us.end());
  const auto at = [&](double q) { return update_us[static_cast<std::size_t>(q * (update_us.size() - 1))]; };
  std::printf("periods %ld, deadlines missed %ld, update median %.2f us, p99 %.2f us, max %.2f us\n",
              periods, missed, at(0.5), at(0.99), update_us.back());
  std::printf("after deactivate: mode %s, reason %s, active %s\n",
              mode_names[static_cast<int>(controller.mode())],
              stop_reason_names[static_cast<int>(controller.reason())], controller.active() ? "yes" : "no");
  return controller.active() ? 1 : 0;
}
