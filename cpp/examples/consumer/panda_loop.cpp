// A 1 kHz control loop hosting the n-joint chain on a 7-joint arm, the Franka
// Panda (anmpc/panda_arm.hpp, no Pinocchio needed): made before the loop,
// updated every period at a fixed rate. The "hardware" is the simulated Panda
// with an actuator lag of 2 ms and a period of delay (which the chain is
// told), a 2^17 counts/rev encoder and 1.5 kg gripped at 3 s; joint 2's
// actuator fails at 6 s. Put your encoder read in read_angles() and your
// torque write in write_torque().
//   panda_loop [seconds]   (default 8)
// Prints the periods run, the deadlines missed, the update's time, the
// payloads the chain took on, the joints it flagged and the largest tracking
// error before the fault.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "anmpc/panda_arm.hpp"
#include "anmpc/serial_chain.hpp"
#include "anmpc/serial_loop.hpp"  // encoder_reading
#include "anmpc/serial_plant.hpp"

namespace {

using namespace anmpc;
using Clock = std::chrono::steady_clock;
using Vector = panda::Arm::Vector;

constexpr double dt = 1e-3;  // the loop's period, s
constexpr double counts_per_rev = 131072.0;

SerialChainConfig chain_config() {
  SerialChainConfig config;  // the n-joint chain's defaults
  config.dt = dt;
  config.actuator_lag = 0.002;  // the actuator as identified
  config.torque_delay = 1;
  return config;
}

SerialPlant<7> make_arm() {
  SerialPlant<7>::Effects effects;
  effects.actuator_lag = chain_config().actuator_lag;
  effects.torque_delay = chain_config().torque_delay;
  effects.torque_limit = panda::torque_limit();
  return SerialPlant<7>(panda::arm(), panda::parameters(), dt, 2, effects);
}

SerialPlant<7> arm = make_arm();  // stands in for the robot

Vector read_angles() {
  Vector theta;
  for (int j = 0; j < panda::joints; ++j) theta(j) = encoder_reading(arm.position()(j), counts_per_rev);
  return theta;
}
void write_torque(const Vector& tau) { arm.step(tau); }

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 8.0;
  const long periods = static_cast<long>(seconds / dt + 0.5);
  const SerialChainConfig config = chain_config();
  if (const Issue issue = check(config)) {
    std::fprintf(stderr, "config: %s %s\n", issue.field, issue.rule);
    return 2;
  }
  const Vector middle = 0.5 * (panda::lower_limit() + panda::upper_limit());
  const Vector frequency = Vector::LinSpaced(0.15, 0.35);  // Hz, one per joint
  const auto path = [&](double t) { return Vector(middle + 0.3 * (two_pi * t * frequency).array().sin().matrix()); };
  arm.reset(path(0.0), Vector::Zero());
  panda::Arm::Parameters gripped = panda::parameters();
  gripped(60) += 1.5;                            // kg on the last link,
  gripped(63) += 1.5 * 0.05;                     // 5 cm along its z axis,
  gripped(64) += 1.5 * 0.0025;                   // its inertia about x
  gripped(66) += 1.5 * 0.0025;                   // and y
  Vector failed = Vector::Ones();
  failed(1) = 0.0;

  // Made before the loop: the chain's update never allocates.
  SerialChain<7> chain(panda::arm(), panda::parameters(), panda::torque_limit(), config);
  std::vector<double> update_us;
  update_us.reserve(static_cast<std::size_t>(periods));
  long missed = 0;
  double worst_error = 0.0;  // from 1 s to the fault
  Clock::time_point tick = Clock::now();
  for (long k = 0; k < periods; ++k) {
    if (k == 3000) arm.set_parameters(gripped);  // the world, not the chain: it is told nothing
    if (k == 6000) arm.set_fault_gains(failed);
    const double t = static_cast<double>(k) * dt;
    const Clock::time_point begin = Clock::now();
    const Vector tau = chain.update(read_angles(), path(t), path(t + config.horizon_time()));
    update_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - begin).count());
    write_torque(tau);
    if (k >= 1000 && k < 6000) worst_error = std::max(worst_error, (path(t) - arm.position()).cwiseAbs().maxCoeff());
    tick += std::chrono::microseconds(1000);
    if (Clock::now() > tick) ++missed;  // this period's work ran past its deadline
    std::this_thread::sleep_until(tick);
  }

  std::sort(update_us.begin(), update_us.end());
  const auto at = [&](double q) { return update_us[static_cast<std::size_t>(q * (update_us.size() - 1))]; };
  std::printf("periods %ld, deadlines missed %ld, update median %.2f us, p99 %.2f us, max %.2f us\n", periods,
              missed, at(0.5), at(0.99), update_us.back());
  std::printf("payload changes %lld, flagged:", static_cast<long long>(chain.verdict().payload_changes));
  for (int j = 0; j < panda::joints; ++j) {
    const FaultKind kind = chain.verdict().fault[static_cast<std::size_t>(j)];
    if (kind != FaultKind::none) std::printf(" joint %d (%s, h %.2f)", j, fault_kind_names[static_cast<int>(kind)],
                                             chain.verdict().h_hat(j));
  }
  std::printf("\nlargest tracking error from 1 s to the fault %.2e rad\n", worst_error);
  return 0;
}
