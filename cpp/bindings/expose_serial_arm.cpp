// SerialArm: any serial arm's regressors, for up to max_joints joints.
#include <string>
#include <utility>
#include <variant>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/serial_arm.hpp"
#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

constexpr int max_joints = 8;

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

std::vector<SerialJoint> as_joints(const std::vector<Eigen::Matrix3d>& rotations,
                                   const std::vector<Eigen::Vector3d>& translations,
                                   const std::vector<Eigen::Vector3d>& axes, const std::vector<bool>& prismatic) {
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
  void check_parameters(const Eigen::VectorXd& pi) const {
    const int n = 13 * dof_;
    require(pi.size() == n && pi.allFinite(), "parameters: needs " + std::to_string(n) + " finite numbers, got " +
                                                  std::to_string(pi.size()));
  }

  void check(const char* name, const Eigen::VectorXd& x) const {
    require(x.size() == dof_ && x.allFinite(),
            std::string(name) + ": needs " + std::to_string(dof_) + " finite numbers, got " + std::to_string(x.size()));
  }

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

}  // namespace

void expose_serial_arm(py::module_& m) {
  guarded_class<PySerialArm>(m, "SerialArm",
                             "Any serial arm's regressors and dynamics (anmpc/serial_arm.hpp), 1 to 8 joints: each joint's "
                             "pose in its parent's at q = 0, its unit axis, whether it slides, and gravity.")
      .def(py::init([](const std::vector<Eigen::Matrix3d>& rotations, const std::vector<Eigen::Vector3d>& translations,
                       const std::vector<Eigen::Vector3d>& axes, const std::vector<bool>& prismatic,
                       const Eigen::Vector3d& gravity) {
             require(gravity.allFinite(), "gravity: every entry must be finite");
             return PySerialArm(as_joints(rotations, translations, axes, prismatic), gravity);
           }),
           py::arg("rotations"), py::arg("translations"), py::arg("axes"), py::arg("prismatic"), py::arg("gravity"))
      .def_property_readonly("dof", &PySerialArm::dof)
      .def("torque_regressor", &PySerialArm::torque, py::arg("q"), py::arg("v"), py::arg("a"), py::arg("coulomb_width"),
           "Y with Y @ parameters = the joint torques of motion (q, v, a), gravity included.")
      .def("momentum_regressor", &PySerialArm::momentum, py::arg("q"), py::arg("v"),
           "Y_p with Y_p @ parameters = M(q) v.")
      .def("gravity_regressor", &PySerialArm::gravity, py::arg("q"), "Y_g with Y_g @ parameters = g(q).")
      .def("kinetic_gradient_regressor", &PySerialArm::kinetic_gradient, py::arg("q"), py::arg("v"),
           "dT/dq as a regressor, exact (no finite differences).")
      .def("momentum_rows", &PySerialArm::momentum_rows, py::arg("q"), py::arg("v"),
           "(momentum, gravity, kinetic gradient) regressors on one kinematics pass, as the n-joint chain takes them.")
      .def("rigid_torque", &PySerialArm::rigid_torque, py::arg("parameters"), py::arg("q"), py::arg("v"), py::arg("a"),
           "M(q) a + C(q, v) v + g(q), rotor inertia included, friction left out.")
      .def("mass_matrix", &PySerialArm::mass_matrix, py::arg("parameters"), py::arg("q"),
           "M(q), rotor inertia included.")
      .def("acceleration", &PySerialArm::acceleration, py::arg("parameters"), py::arg("q"), py::arg("v"), py::arg("tau"),
           "M(q)^-1 (tau - C(q, v) v - g(q)): the joints' acceleration, friction already in tau "
           "(physical parameters: Robot.is_physical).")
      .def("__reduce__", refuse_pickle("pickle the Robot (or the joint table) it was built from"));
}

}  // namespace anmpc::bindings
