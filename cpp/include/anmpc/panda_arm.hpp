// The Franka Emika Panda as a SerialArm<7>, without Pinocchio: its joint
// frames, inertial parameters and limits from example-robot-data's
// panda.urdf with the fingers locked (their masses are link 7's), as
// anmpc.Robot.from_example("panda") reads them through Pinocchio. An arm to
// host the n-joint chain on in C++ (cpp/examples/consumer/panda_loop.cpp,
// bench/bench_latency.cpp); tests/test_robot.py checks it against Pinocchio's
// (long tier). The numbers were printed by that Robot's joint placements,
// parameters() and model limits.
#pragma once

#include "anmpc/serial_arm.hpp"

ANMPC_NAMESPACE_BEGIN

namespace panda {

constexpr int joints = 7;
using Arm = SerialArm<joints>;

// Each joint's frame in its parent's: a translation and a roll of +-90
// degrees about x (0 for the first), every axis z; gravity along -z.
inline Arm arm() noexcept {
  const Real translation[joints][3] = {{0, 0, 0.333}, {0, 0, 0}, {0, -0.316, 0}, {0.0825, 0, 0},
                                       {-0.0825, 0.384, 0}, {0, 0, 0}, {0.088, 0, 0}};
  const int roll_sign[joints] = {0, -1, 1, 1, -1, 1, 1};  // sin(roll)
  Arm::Joints frames;
  for (int i = 0; i < joints; ++i) {
    SerialJoint& joint = frames[static_cast<std::size_t>(i)];
    joint.translation << translation[i][0], translation[i][1], translation[i][2];
    const Real s = roll_sign[i], c = roll_sign[i] == 0 ? 1.0 : 0.0;
    joint.rotation << 1, 0, 0, 0, c, -s, 0, s, c;
  }
  return Arm(frames, serial_arm::Vec3(0.0, 0.0, -9.81));
}

// Per link (m, m c, the inertia about the link frame's origin: Ixx, Ixy,
// Iyy, Ixz, Iyz, Izz), then per joint (viscous, Coulomb, rotor inertia): the
// URDF's damping of 0.003 N m s/rad, no friction or armature.
inline Arm::Parameters parameters() noexcept {
  const Real links[joints][serial_arm::link_parameters] = {
      {4.970684, 0.0192614005, 0.010343993404000001, -0.23670397208000002, 0.7146633690007234,
       -0.0001790829744405, 0.7179564810773871, 0.007689227891810001, 0.019661580965898477, 0.009213163777211224},
      {0.646926, -0.002031994566, -0.018579714719999998, 0.0022610063699999997, 0.00850351162402155,
       -0.00398335888393552, 0.028124284712194955, 0.01026110182100817, 0.0007689361029464, 0.026534991901690206},
      {3.228604, 0.088844724872, 0.126729164208, -0.214708623208, 0.05649492601407083, -0.008248333140675744,
       0.05287838199960611, -0.005487648106562255, -0.0043772571218395825, 0.01824920229252011},
      {3.587895, -0.19076837714999995, 0.3746444080049999, 0.09850206932999996, 0.06767727025085987,
       0.027715843173625836, 0.032399430424451314, 0.003905355026276097, -0.0016444875773692635, 0.07758614905253955},
      {1.225946, -0.014653732538, 0.05034347249, -0.047121686402, 0.03942757095803552, -0.0015152444733270301,
       0.03146037232526039, -0.004600245517563105, 0.0021640520520981297, 0.010869510762828563},
      {1.666555, 0.10024161669500001, -0.023526756935, -0.017527158935000002, 0.00248046035817079,
       0.001524110902883315, 0.010567766133106952, -0.00010375891721868492, 9.3569097314605e-05, 0.01179456023023895},
      {1.4955219999999998, 0.0025736053713382055, 0.002034439958661797, 0.150277948634, 0.031633343190949584,
       0.0003913912816842479, 0.02921239941242836, -0.000965305169919112, -0.0012555365982728983,
       0.006684151967360946}};
  Arm::Parameters pi = Arm::Parameters::Zero();
  for (int j = 0; j < joints; ++j) {
    for (int k = 0; k < serial_arm::link_parameters; ++k) pi(serial_arm::link_parameters * j + k) = links[j][k];
    pi(serial_arm::link_parameters * joints + serial_arm::joint_parameters * j) = 0.003;
  }
  return pi;
}

// The actuators' limits [N m] and the joints' [rad]: the URDF's.
inline Arm::Vector torque_limit() noexcept { return (Arm::Vector() << 87, 87, 87, 87, 12, 12, 12).finished(); }
inline Arm::Vector lower_limit() noexcept {
  return (Arm::Vector() << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973).finished();
}
inline Arm::Vector upper_limit() noexcept {
  return (Arm::Vector() << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished();
}

}  // namespace panda

ANMPC_NAMESPACE_END
