// docs/design.md §10: after construction, Controller::step and Plant::step never touch
// the heap. A counting global operator new catches any allocation, Eigen's or not.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "anmpc/paper_loop.hpp"
#include "anmpc/panda_arm.hpp"
#include "anmpc/serial_arm.hpp"
#include "anmpc/serial_chain.hpp"
#include "anmpc/serial_plant.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (counting.load()) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

// 1e5 closed-loop steps of `config`, counting the allocations after construction.
long allocations_in_loop(const anmpc::ControllerConfig& config) {
  anmpc::PaperLoop loop;  // constructed (and allocated) before counting
  loop.controller = anmpc::Controller(config, anmpc::ArmParams::nominal());
  double checksum = 0.0;
  allocations = 0;
  counting = true;
  for (int i = 0; i < 100000; ++i) checksum += loop.step().sum();
  counting = false;
  CHECK(std::isfinite(checksum));
  CHECK(loop.controller.mode() == anmpc::Mode::anmpc);
  return allocations.load();
}

using Arm7 = anmpc::SerialArm<7>;

// A 7-joint arm (not a real one: its joints alternate two axes, its links
// are 1 kg rods) and its parameters, friction and rotor inertias included.
Arm7 seven_joint_arm() {
  Arm7::Joints joints;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    joints[i].translation << 0.0, 0.1 * static_cast<double>(i), 0.3;
    joints[i].axis = i % 2 == 0 ? anmpc::serial_arm::Vec3::UnitZ() : anmpc::serial_arm::Vec3::UnitY();
  }
  return Arm7(joints, anmpc::serial_arm::Vec3(0.0, 0.0, -9.81));
}
Arm7::Parameters seven_joint_parameters() {
  Arm7::Parameters parameters = Arm7::Parameters::Zero();
  for (int j = 0; j < 7; ++j) {
    parameters(10 * j) = 1.0;                                          // m
    parameters(10 * j + 4) = parameters(10 * j + 6) = parameters(10 * j + 9) = 0.01;  // I_xx, I_yy, I_zz
  }
  parameters.segment<21>(70).setConstant(0.05);  // friction and rotor inertias
  return parameters;
}

// 100 evaluations of a 7-joint arm's four regressors (the n-joint chain's
// rows) and of its dynamics from the parameters, 100 periods of its plant
// with stiction, lag, delay and noise: every call's path allocates or not
// alike, and more would take minutes under the sanitizers' debug build.
long allocations_in_serial_arm() {
  using anmpc::SerialPlant;
  using Arm = Arm7;
  const Arm arm = seven_joint_arm();
  const Arm::Parameters parameters = seven_joint_parameters();
  Arm::Regressor y, gravity, gradient;
  double checksum = 0.0;
  allocations = 0;
  counting = true;
  for (int i = 0; i < 100; ++i) {
    const Arm::Vector q = Arm::Vector::Constant(1e-2 * i), v = Arm::Vector::Constant(0.5);
    arm.torque_regressor(q, v, v, 0.05, y);
    checksum += y.sum();
    arm.momentum_regressor(q, v, y);
    checksum += y.sum();
    arm.gravity_regressor(q, y);
    checksum += y.sum();
    arm.kinetic_gradient_regressor(q, v, y);
    checksum += y.sum();
    checksum += arm.acceleration(parameters, q, v, arm.rigid_torque(parameters, q, v, v)).sum();
    arm.momentum_rows(q, v, y, gravity, gradient);
    checksum += y.sum() + gravity.sum() + gradient.sum();
  }
  SerialPlant<7>::Effects effects;
  effects.actuator_lag = 0.002;
  effects.torque_delay = 1;
  effects.torque_noise = 0.01;
  SerialPlant<7> plant(arm, parameters, 1e-3, 4, effects);
  plant.reset(Arm::Vector::Zero(), Arm::Vector::Zero());
  for (int i = 0; i < 100; ++i) {
    plant.step(Arm::Vector::Constant(0.5 * std::sin(0.1 * i)));
    checksum += plant.position().sum();
  }
  counting = false;
  CHECK(std::isfinite(checksum));
  return allocations.load();
}

// 5 s of the Panda's chain in closed loop on its plant (lag 2 ms, a period
// of delay, both known to the chain, whose law predicts through them), 1 kg
// gripped at 2.5 s (after the noise is learned) and actuator 2 failed from
// 4 s: the update's every stage, the change measured and the fault sized
// included.
long allocations_in_serial_chain() {
  namespace panda = anmpc::panda;
  const panda::Arm arm = panda::arm();
  const panda::Arm::Parameters parameters = panda::parameters();
  anmpc::SerialChainConfig config;
  config.actuator_lag = 0.002;
  config.torque_delay = 1;
  CHECK(!check(config));
  anmpc::SerialPlant<7>::Effects effects;
  effects.actuator_lag = config.actuator_lag;
  effects.torque_delay = config.torque_delay;
  effects.torque_limit = panda::torque_limit();
  anmpc::SerialPlant<7> plant(arm, parameters, config.dt, 2, effects);
  const panda::Arm::Vector middle = 0.5 * (panda::lower_limit() + panda::upper_limit());
  plant.reset(middle, panda::Arm::Vector::Zero());
  anmpc::SerialChain<7> chain(arm, parameters, panda::torque_limit(), config);
  panda::Arm::Parameters gripped = parameters;
  gripped(60) += 1.0;   // 1 kg on the last link,
  gripped(63) += 0.05;  // 5 cm along its z axis (m c_z)
  gripped(64) += 0.0025;  // and its inertia about the frame's x and y axes, m c_z^2
  gripped(66) += 0.0025;
  panda::Arm::Vector failed = panda::Arm::Vector::Ones();
  failed(1) = 0.0;
  double checksum = 0.0;
  allocations = 0;
  counting = true;
  for (int k = 0; k < 5000; ++k) {
    if (k == 2500) plant.set_parameters(gripped);
    if (k == 4000) plant.set_fault_gains(failed);
    const double t = k * config.dt;
    const panda::Arm::Vector desired = middle + panda::Arm::Vector::Constant(0.3 * std::sin(t));
    const panda::Arm::Vector ahead = middle + panda::Arm::Vector::Constant(0.3 * std::sin(t + config.horizon_time()));
    plant.step(chain.update(plant.position(), desired, ahead));
    checksum += plant.position().sum();
  }
  counting = false;
  CHECK(std::isfinite(checksum));
  CHECK(chain.verdict().payload_changes >= 1);
  CHECK(chain.verdict().fault[1] != anmpc::FaultKind::none);
  return allocations.load();
}

int main() {
  const long paper_chain = allocations_in_loop(anmpc::ControllerConfig{});
  const long momentum_chain = allocations_in_loop(anmpc::momentum_chain_config());
  CHECK(paper_chain == 0);
  CHECK(momentum_chain == 0);
  const long serial_arm = allocations_in_serial_arm();
  CHECK(serial_arm == 0);
  const long serial_chain = allocations_in_serial_chain();
  CHECK(serial_chain == 0);
  std::printf("no_allocation: %ld allocations in 5,000 updates of the Panda's chain with its actuator in the model\n",
              serial_chain);
  std::printf("no_allocation: %ld allocations in 100 evaluations of a 7-joint arm's regressors and dynamics and 100 of its plant's periods\n", serial_arm);
  std::printf("no_allocation: %ld (paper chain) and %ld (momentum chain) allocations in 1e5 closed-loop steps\n",
              paper_chain, momentum_chain);
  return anmpc_test::failures == 0 ? 0 : 1;
}
