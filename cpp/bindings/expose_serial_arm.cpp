// SerialArm and SerialPlant: any serial arm's regressors, dynamics and
// simulation, for up to max_joints joints.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/panda_arm.hpp"
#include "anmpc/serial_plant.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"
#include "py_serial_arm.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

// The C++ core's built-in Panda (anmpc/panda_arm.hpp), for checking it against Pinocchio's.
py::dict panda_table() {
  const panda::Arm arm = panda::arm();
  py::dict out;
  out["arm"] = PySerialArm(std::vector<SerialJoint>(arm.joints().begin(), arm.joints().end()), arm.gravity());
  out["parameters"] = Eigen::VectorXd(panda::parameters());
  out["torque_limit"] = Eigen::VectorXd(panda::torque_limit());
  out["lower_limit"] = Eigen::VectorXd(panda::lower_limit());
  out["upper_limit"] = Eigen::VectorXd(panda::upper_limit());
  return out;
}

}  // namespace

void expose_serial_arm(py::module_& m) {
  m.def("panda_table", &panda_table,
        "The C++ core's built-in Franka Panda (anmpc/panda_arm.hpp): its SerialArm, parameters, torque and joint "
        "limits, as a dict.");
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

  guarded_class<PySerialPlant>(m, "SerialPlant",
                               "Any serial arm, simulated (anmpc/serial_plant.hpp): the arm's true parameters, "
                               "RK4 over substeps, the two-link plant's actuator line and stiction.")
      .def(py::init<const PySerialArm&, const Eigen::VectorXd&, double, int, double, int, double,
                    const std::optional<Eigen::VectorXd>&, std::uint64_t>(),
           py::arg("arm"), py::arg("parameters"), py::arg("dt"), py::arg("substeps") = 4, py::arg("actuator_lag") = 0.0,
           py::arg("torque_delay") = 0, py::arg("torque_noise") = 0.0, py::arg("torque_limit") = py::none(), py::arg("seed") = 0)
      .def("reset", &PySerialPlant::reset, py::arg("q"), py::arg("v"), py::arg("time") = 0.0,
           "Starts at (q, v); a joint at rest starts held by its Coulomb friction.")
      .def("step", &PySerialPlant::step, py::arg("tau"), "One control period under the command tau.")
      .def("set_parameters", &PySerialPlant::set_parameters, py::arg("parameters"),
           "A change of the arm from now on (a payload gripped or released).")
      .def("set_fault_gains", &PySerialPlant::set_fault_gains, py::arg("gains"), "Each actuator's gain h from now on.")
      .def_property_readonly("position", &PySerialPlant::position)
      .def_property_readonly("velocity", &PySerialPlant::velocity)
      .def_property_readonly("applied_torque", &PySerialPlant::applied_torque,
                             "The torque the joints received over the last period, its mean.")
      .def_property_readonly("time", &PySerialPlant::time)
      .def("__reduce__", refuse_pickle("a SerialPlant holds a running state"));
}

}  // namespace anmpc::bindings
