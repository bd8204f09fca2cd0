// The Python side's SerialArm and SerialPlant: a SerialArm (SerialPlant) of 1
// to max_joints joints behind one type, its inputs checked (ValueError naming
// the field); shared by the arm's, the plant's and the chain's bindings.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <limits>
#include <optional>

#include "anmpc/serial_arm.hpp"
#include "anmpc/serial_plant.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"

namespace anmpc::bindings {

namespace py = pybind11;

inline constexpr int max_joints = 8;

template <std::size_t... K>
std::variant<SerialArm<static_cast<int>(K) + 1>...> arms_of(std::index_sequence<K...>);
using AnyArm = decltype(arms_of(std::make_index_sequence<max_joints>{}));

// The arm with as many joints as `joints` holds (1 to max_joints).
template <int N = 1>
AnyArm make_arm(const std::vector<SerialJoint>& joints, const serial_arm::Vec3& gravity) {
  if constexpr (N < max_joints) {
    if (static_cast<int>(joints.size()) != N) return make_arm<N + 1>(joints, gravity);
  }
  typename SerialArm<N>::Joints fixed;
  std::copy(joints.begin(), joints.end(), fixed.begin());
  return SerialArm<N>(fixed, gravity);
}

inline std::vector<SerialJoint> as_joints(const std::vector<Eigen::Matrix3d>& rotations,
                                          const std::vector<Eigen::Vector3d>& translations,
                                          const std::vector<Eigen::Vector3d>& axes,
                                          const std::vector<bool>& prismatic) {
  const std::size_t n = rotations.size();
  require(n >= 1 && n <= static_cast<std::size_t>(max_joints),
          "rotations: needs 1 to " + std::to_string(max_joints) + " joints, got " + std::to_string(n));
  require(translations.size() == n, "translations: needs one per joint (" + std::to_string(n) + ")");
  require(axes.size() == n, "axes: needs one per joint (" + std::to_string(n) + ")");
  require(prismatic.size() == n, "prismatic: needs one per joint (" + std::to_string(n) + ")");
  std::vector<SerialJoint> joints(n);
  for (std::size_t i = 0; i < n; ++i) {
    joints[i] = SerialJoint{rotations[i], translations[i], axes[i], prismatic[i]};
    const char* error = joint_error(joints[i]);
    require(error == nullptr, "joint " + std::to_string(i) + ": " + (error ? error : ""));
  }
  return joints;
}

class PySerialArm {
 public:
  PySerialArm(const std::vector<SerialJoint>& joints, const Eigen::Vector3d& gravity)
      : arm_(make_arm(joints, gravity)), dof_(static_cast<int>(joints.size())) {}

  int dof() const { return dof_; }
  const AnyArm& arm() const { return arm_; }

  void check_parameters(const Eigen::VectorXd& pi) const {
    const int n = (serial_arm::link_parameters + serial_arm::joint_parameters) * dof_;
    require(pi.size() == n && pi.allFinite(), "parameters: needs " + std::to_string(n) + " finite numbers, got " +
                                                  std::to_string(pi.size()));
  }
  void check(const char* name, const Eigen::VectorXd& x) const {
    require(x.size() == dof_ && x.allFinite(),
            std::string(name) + ": needs " + std::to_string(dof_) + " finite numbers, got " + std::to_string(x.size()));
  }

  Eigen::MatrixXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                         double coulomb_width) const {
    check("q", q), check("v", v), check("a", a);
    require(coulomb_width > 0.0, "coulomb_width: must be positive");
    return regressor([&](const auto& arm, auto& y, auto vec) { arm.torque_regressor(vec(q), vec(v), vec(a), coulomb_width, y); });
  }
  Eigen::MatrixXd momentum(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    check("q", q), check("v", v);
    return regressor([&](const auto& arm, auto& y, auto vec) { arm.momentum_regressor(vec(q), vec(v), y); });
  }
  Eigen::MatrixXd gravity(const Eigen::VectorXd& q) const {
    check("q", q);
    return regressor([&](const auto& arm, auto& y, auto vec) { arm.gravity_regressor(vec(q), y); });
  }
  Eigen::MatrixXd kinetic_gradient(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    check("q", q), check("v", v);
    return regressor([&](const auto& arm, auto& y, auto vec) { arm.kinetic_gradient_regressor(vec(q), vec(v), y); });
  }
  py::tuple momentum_rows(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    check("q", q), check("v", v);
    return evaluate<py::tuple>([&](const auto& arm, auto vec, auto) {
      typename std::decay_t<decltype(arm)>::Regressor momentum, gravity, gradient;
      arm.momentum_rows(vec(q), vec(v), momentum, gravity, gradient);
      return py::make_tuple(Eigen::MatrixXd(momentum), Eigen::MatrixXd(gravity), Eigen::MatrixXd(gradient));
    });
  }
  Eigen::VectorXd rigid_torque(const Eigen::VectorXd& pi, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& a) const {
    check_parameters(pi), check("q", q), check("v", v), check("a", a);
    return evaluate<Eigen::VectorXd>([&](const auto& arm, auto vec, auto params) {
      return arm.rigid_torque(params(pi), vec(q), vec(v), vec(a));
    });
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& pi, const Eigen::VectorXd& q) const {
    check_parameters(pi), check("q", q);
    return evaluate<Eigen::MatrixXd>([&](const auto& arm, auto vec, auto params) { return arm.mass_matrix(params(pi), vec(q)); });
  }
  Eigen::VectorXd acceleration(const Eigen::VectorXd& pi, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& tau) const {
    check_parameters(pi), check("q", q), check("v", v), check("tau", tau);
    return evaluate<Eigen::VectorXd>([&](const auto& arm, auto vec, auto params) {
      return arm.acceleration(params(pi), vec(q), vec(v), vec(tau));
    });
  }

 private:
  // Runs `f(arm, to_vector, to_parameters)` on the arm's own fixed sizes.
  template <class Result, class F>
  Result evaluate(const F& f) const {
    return std::visit([&](const auto& arm) -> Result {
      using Arm = std::decay_t<decltype(arm)>;
      return f(arm, [](const Eigen::VectorXd& x) { return typename Arm::Vector(x); },
               [](const Eigen::VectorXd& x) { return typename Arm::Parameters(x); });
    }, arm_);
  }

  // A regressor that `fill(arm, y, to_vector)` writes.
  template <class Fill>
  Eigen::MatrixXd regressor(const Fill& fill) const {
    return evaluate<Eigen::MatrixXd>([&](const auto& arm, auto vec, auto) {
      typename std::decay_t<decltype(arm)>::Regressor y;
      fill(arm, y, vec);
      return Eigen::MatrixXd(y);
    });
  }

  AnyArm arm_;
  int dof_;
};

template <std::size_t... K>
std::variant<SerialPlant<static_cast<int>(K) + 1>...> plants_of(std::index_sequence<K...>);
using AnyPlant = decltype(plants_of(std::make_index_sequence<max_joints>{}));

class PySerialPlant {
 public:
  PySerialPlant(const PySerialArm& arm, const Eigen::VectorXd& pi, double dt, int substeps, double actuator_lag,
                int torque_delay, double torque_noise, const std::optional<Eigen::VectorXd>& torque_limit,
                std::uint64_t seed)
      : arm_(arm),
        plant_(make_plant(arm, pi, dt, substeps, actuator_lag, torque_delay, torque_noise,
                          torque_limit.value_or(Eigen::VectorXd::Constant(arm.dof(), std::numeric_limits<double>::infinity())),
                          seed)) {}

  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double time) {
    arm_.check("q", q), arm_.check("v", v);
    require(std::isfinite(time), "time: must be finite");
    std::visit([&](auto& plant) {
      using Vector = typename std::decay_t<decltype(plant)>::Vector;
      plant.reset(Vector(q), Vector(v), time);
    }, plant_);
  }
  void step(const Eigen::VectorXd& tau) {
    arm_.check("tau", tau);
    std::visit([&](auto& plant) { plant.step(typename std::decay_t<decltype(plant)>::Vector(tau)); }, plant_);
  }
  void set_parameters(const Eigen::VectorXd& pi) {
    arm_.check_parameters(pi);
    require_non_negative_joint_terms(pi);
    std::visit([&](auto& plant) { plant.set_parameters(typename std::decay_t<decltype(plant)>::Parameters(pi)); }, plant_);
  }
  void set_fault_gains(const Eigen::VectorXd& gains) {
    arm_.check("gains", gains);
    std::visit([&](auto& plant) { plant.set_fault_gains(typename std::decay_t<decltype(plant)>::Vector(gains)); }, plant_);
  }
  Eigen::VectorXd position() const { return std::visit([](const auto& p) { return Eigen::VectorXd(p.position()); }, plant_); }
  Eigen::VectorXd velocity() const { return std::visit([](const auto& p) { return Eigen::VectorXd(p.velocity()); }, plant_); }
  Eigen::VectorXd applied_torque() const {
    return std::visit([](const auto& p) { return Eigen::VectorXd(p.applied_torque()); }, plant_);
  }
  double time() const { return std::visit([](const auto& p) { return double(p.time()); }, plant_); }
  const PySerialArm& arm() const { return arm_; }
  AnyPlant& plant() { return plant_; }

 private:
  static void require_non_negative_joint_terms(const Eigen::VectorXd& pi) {
    const Eigen::Index links = pi.size() / (serial_arm::link_parameters + serial_arm::joint_parameters) *
                               serial_arm::link_parameters;
    require((pi.tail(pi.size() - links).array() >= 0.0).all(),
            "parameters: the joints' frictions and rotor inertias must be >= 0");
  }

  static AnyPlant make_plant(const PySerialArm& arm, const Eigen::VectorXd& pi, double dt, int substeps, double lag,
                             int delay, double noise, const Eigen::VectorXd& limit, std::uint64_t seed) {
    arm.check_parameters(pi);
    require_non_negative_joint_terms(pi);
    require(limit.size() == arm.dof(), "torque_limit: needs " + std::to_string(arm.dof()) + " numbers");
    return std::visit([&](const auto& a) -> AnyPlant {
      using Plant = SerialPlant<std::decay_t<decltype(a)>::Vector::RowsAtCompileTime>;
      typename Plant::Effects effects;
      effects.actuator_lag = lag;
      effects.torque_delay = delay;
      effects.torque_noise = noise;
      effects.torque_limit = typename Plant::Vector(limit);
      effects.seed = seed;
      const std::string error = message(check(effects, dt, substeps));
      require(error.empty(), error);
      return Plant(a, typename Plant::Parameters(pi), dt, substeps, effects);
    }, arm.arm());
  }

  PySerialArm arm_;
  AnyPlant plant_;
};

}  // namespace anmpc::bindings
