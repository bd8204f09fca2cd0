// ArmParams, the rigid-body functions and Plant.
#include <sstream>
#include <stdexcept>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/arm_model.hpp"
#include "anmpc/physical_plant.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

ArmParams make_params(double c1, double c2, double c3, double mu1, double mu2) {
  const ArmParams p{c1, c2, c3, mu1, mu2};
  const std::string error = validation_error(p);
  require(error.empty(), error);
  return p;
}

std::string repr(const ArmParams& p) {
  std::ostringstream out;
  out.precision(6);
  out << "ArmParams(c1=" << p.c1 << ", c2=" << p.c2 << ", c3=" << p.c3 << ", mu1=" << p.mu1
      << ", mu2=" << p.mu2 << ")";
  return out.str();
}

Vec4 as_state(const Eigen::VectorXd& x) {
  require(x.size() == 4, "state: needs 4 values (theta1, theta2, dtheta1, dtheta2), got " +
                             std::to_string(x.size()));
  require(x.allFinite(), "state: every entry must be finite");
  return x;
}

Vec2 as_torque(const Eigen::VectorXd& tau) {
  require(tau.size() == 2, "tau: needs 2 values (tau1, tau2), got " + std::to_string(tau.size()));
  require(tau.allFinite(), "tau: every entry must be finite");
  return tau;
}

// The arm's fixed part; anmpc.ArmModel builds it.
void expose_model(py::module_& m) {
  guarded_class<ArmModel>(m, "CoreArmModel", "The arm's fixed part, as the core holds it (anmpc.ArmModel).")
      .def(py::init<>())
      .def_readwrite("link1_length", &ArmModel::link1_length)
      .def_readwrite("actuator_lag", &ArmModel::actuator_lag)
      .def_readwrite("torque_delay", &ArmModel::torque_delay)
      .def_readonly_static("max_torque_delay", &ArmModel::max_torque_delay)
      .def_readonly_static("max_predicted_periods", &ArmModel::max_predicted_periods)
      .def("validation_error", [](const ArmModel& model) { return validation_error(model); },
           "'' when valid, else 'field: rule'.")
      .def("__reduce__", refuse_pickle("pickle the anmpc.ArmModel it was built from"));
}

// The lumped parameters.
void expose_params(py::module_& m) {
  guarded_class<ArmParams>(m, "ArmParams",
                        "Lumped parameters of the two-link arm (docs/design.md §1); immutable.")
      .def(py::init(&make_params), py::arg("c1"), py::arg("c2"), py::arg("c3"), py::arg("mu1"),
           py::arg("mu2"))
      .def_readonly("c1", &ArmParams::c1)
      .def_readonly("c2", &ArmParams::c2)
      .def_readonly("c3", &ArmParams::c3)
      .def_readonly("mu1", &ArmParams::mu1)
      .def_readonly("mu2", &ArmParams::mu2)
      .def_static("nominal", &ArmParams::nominal, "Table II of the paper.")
      .def_static("payload", &ArmParams::payload, "With a 1 kg object gripped (section IV).")
      .def_static(
          "from_physical",
          [](double m1, double m2, double l1, double l2, double lc1, double lc2, double I1,
             double I2, double mu1, double mu2) {
            const ArmParams p = ArmParams::from_physical(m1, m2, l1, l2, lc1, lc2, I1, I2, mu1, mu2);
            return make_params(p.c1, p.c2, p.c3, p.mu1, p.mu2);
          },
          py::arg("m1"), py::arg("m2"), py::arg("l1"), py::arg("l2"), py::arg("lc1"),
          py::arg("lc2"), py::arg("I1"), py::arg("I2"), py::arg("mu1"), py::arg("mu2"))
      .def("to_array",
           [](const ArmParams& p) {
             return Eigen::Matrix<double, 5, 1>(p.c1, p.c2, p.c3, p.mu1, p.mu2);
           },
           "(c1, c2, c3, mu1, mu2) as a numpy array.")
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__hash__",
           [](const ArmParams& p) {
             return py::hash(py::make_tuple(p.c1, p.c2, p.c3, p.mu1, p.mu2));
           })
      .def("__repr__", &repr)
      // __reduce__ (constructor and arguments) pickles under every protocol;
      // pybind11's __getstate__/__setstate__ pair aborts under 0 and 1.
      .def("__reduce__", [](const py::object& self) {
        const auto& p = self.cast<const ArmParams&>();
        return py::make_tuple(py::type::of(self), py::make_tuple(p.c1, p.c2, p.c3, p.mu1, p.mu2));
      });
}

// The dynamics and the regressor rows as functions of the parameters.
void expose_dynamics(py::module_& m) {
  m.def("mass_matrix", [](const ArmParams& p, double theta2) { return mass_matrix(p, ElbowAngle(theta2)); },
        py::arg("params"), py::arg("theta2"));
  m.def("coriolis",
        [](const ArmParams& p, double theta2, const Vec2& velocity) {
          return coriolis(p, ElbowAngle(theta2), velocity);
        },
        py::arg("params"), py::arg("theta2"), py::arg("velocity"));
  m.def("inverse_dynamics",
        [](const ArmParams& p, double theta2, const Vec2& velocity, const Vec2& acceleration) {
          return inverse_dynamics(p, ElbowAngle(theta2), velocity, acceleration);
        },
        py::arg("params"), py::arg("theta2"), py::arg("velocity"), py::arg("acceleration"),
        "M(theta) acc + phi + psi: the joint torque that produces `acceleration`.");
  m.def("regressor_joint1",
        [](double theta2, const Vec2& velocity, const Vec2& acceleration) {
          return regressor_joint1(ElbowAngle(theta2), velocity, acceleration);
        },
        py::arg("theta2"), py::arg("velocity"), py::arg("acceleration"), "D1 of (14).");
  m.def("regressor_joint2",
        [](double theta2, const Vec2& velocity, const Vec2& acceleration) {
          return regressor_joint2(ElbowAngle(theta2), velocity, acceleration);
        },
        py::arg("theta2"), py::arg("velocity"), py::arg("acceleration"), "D2 of (17).");
}

// The effects of a real arm, as anmpc.PlantEffects fills them.
void expose_plant_effects(py::module_& m) {
  guarded_class<PlantEffects>(m, "CorePlantEffects", "Plain C++ plant effects; build them with anmpc.PlantEffects.")
      .def(py::init<>())
      .def_readwrite("coulomb", &PlantEffects::coulomb)
      .def_readwrite("armature", &PlantEffects::armature)
      .def_readwrite("gravity", &PlantEffects::gravity)
      .def_readwrite("gravity_direction", &PlantEffects::gravity_direction)
      .def_readwrite("actuator_lag", &PlantEffects::actuator_lag)
      .def_readwrite("torque_delay", &PlantEffects::torque_delay)
      .def_readwrite("torque_noise", &PlantEffects::torque_noise)
      .def_readwrite("torque_limit", &PlantEffects::torque_limit)
      .def_readwrite("seed", &PlantEffects::seed)
      .def("validation_error", [](const PlantEffects& e) { return message(check(e)); },
           "Empty when valid, else 'field: rule (got value)'.")
      .def("__reduce__", refuse_pickle("pickle the anmpc.PlantEffects it was built from"));
}

// The simulated arm (PhysicalPlant: the ideal Plant when there is no effect).
void expose_plant(py::module_& m) {
  using P = PhysicalPlant;
  guarded_class<P>(m, "Plant",
                   "The simulated arm: zero-order-hold torque, RK4 with `substeps` per period, and a real\n"
                   "arm's effects (none by default: the controller's own model).")
      .def(py::init<const ArmParams&, double, int, const PlantEffects&>(), py::arg("params"), py::arg("dt"),
           py::arg("substeps") = 4, py::arg("effects") = PlantEffects{})
      .def("reset", [](P& p, const Eigen::VectorXd& x) { p.reset(as_state(x)); }, py::arg("state"))
      .def("step", [](P& p, const Eigen::VectorXd& tau) { return Vec4(p.step(as_torque(tau))); },
           py::arg("tau"), "Advance one period under the command tau; returns the new state.")
      .def_property_readonly("state", [](const P& p) { return Vec4(p.state()); })
      .def_property_readonly("time", &P::time)
      .def_property_readonly("params", [](const P& p) { return ArmParams(p.params()); },
                             "The plant's parameters now (a copy).")
      .def_property_readonly("fault_gains", [](const P& p) { return Vec2(p.fault_gains()); })
      .def_property_readonly("applied_torque", [](const P& p) { return Vec2(p.applied_torque()); },
                             "The torque the joints received over the last period, its mean.")
      .def_property_readonly("dt", &P::dt)
      .def_property_readonly("substeps", &P::substeps)
      .def("set_params", &P::set_params, py::arg("params"))
      .def("set_fault_gains", [](P& p, double h1, double h2) { p.set_fault_gains(Vec2(h1, h2)); },
           py::arg("h1"), py::arg("h2"))
      .def("acceleration",
           [](const P& p, const Eigen::VectorXd& x, const Eigen::VectorXd& tau) {
             return p.acceleration(as_state(x), as_torque(tau));
           },
           py::arg("state"), py::arg("tau"))
      .def("__reduce__", refuse_pickle("a Plant holds a running state; pickle its ArmParams, dt and "
                                       "substeps (or the Scenario) instead"));
}

}  // namespace

void expose_arm(py::module_& m) {
  expose_model(m);
  expose_params(m);
  expose_dynamics(m);
  expose_plant_effects(m);
  expose_plant(m);
}

}  // namespace anmpc::bindings
