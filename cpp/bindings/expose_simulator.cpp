// Trajectories and the whole-run simulator (the GIL is released while it runs).
#include <iterator>
#include <memory>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/simulator.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <class T>
py::array_t<T> to_array(LogColumn<T>&& column, py::ssize_t rows, py::ssize_t cols) {
  auto* owned = new LogColumn<T>(std::move(column));
  py::capsule release(owned, [](void* p) { delete static_cast<LogColumn<T>*>(p); });
  if (cols == 1) return py::array_t<T>({rows}, owned->data(), release);
  return py::array_t<T>({rows, cols}, owned->data(), release);
}

std::vector<Vec2> as_rows(const char* name, const RowMatrix& table) {
  require(table.cols() == 2, std::string(name) + ": needs shape (n, 2), got (" +
                                 std::to_string(table.rows()) + ", " +
                                 std::to_string(table.cols()) + ")");
  std::vector<Vec2> rows(static_cast<std::size_t>(table.rows()));
  for (Eigen::Index i = 0; i < table.rows(); ++i) rows[static_cast<std::size_t>(i)] = table.row(i);
  return rows;
}

RowMatrix as_table(const std::vector<Vec2>& rows) {
  RowMatrix table(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t i = 0; i < rows.size(); ++i) table.row(static_cast<Eigen::Index>(i)) = rows[i];
  return table;
}

template <class Knotted>
Knotted make_knotted(const Eigen::VectorXd& t, const RowMatrix& theta) {
  return Knotted(std::vector<double>(t.data(), t.data() + t.size()), as_rows("theta", theta));
}

// Pickling through __reduce__ (constructor and its arguments) works with every
// pickle protocol; pybind11's __getstate__/__setstate__ pair fails under 0 and 1.
template <class Knotted>
py::tuple reduce_knotted(const py::object& self) {
  const KnotTable& knots = self.cast<const Knotted&>().knots();
  const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(
      knots.times().data(), static_cast<Eigen::Index>(knots.times().size()));
  return py::make_tuple(py::type::of(self), py::make_tuple(t, as_table(knots.theta())));
}

template <class Knotted>
void expose_knotted(py::module_& m, const char* name, const char* doc) {
  guarded_class<Knotted, Trajectory, std::shared_ptr<Knotted>>(m, name, doc)
      .def(py::init(&make_knotted<Knotted>), py::arg("t"), py::arg("theta"))
      .def_property_readonly("t", [](const Knotted& k) { return k.knots().times(); })
      .def_property_readonly("theta", [](const Knotted& k) { return as_table(k.knots().theta()); })
      .def("__reduce__", &reduce_knotted<Knotted>);
}

Eigen::VectorXd evaluate(const Trajectory& trajectory, const Eigen::VectorXd& t) {
  Eigen::VectorXd out(2 * t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) out.segment<2>(2 * i) = trajectory.at(t(i));
  return out;
}

void require_valid(const SimulationSetup& setup) {
  const std::string error = validation_error(setup);
  require(error.empty(), error);
}

SensorFault sensor_fault_kind(const std::string& kind) {
  for (std::size_t i = 0; i < std::size(sensor_fault_names); ++i) {
    if (kind == sensor_fault_names[i]) return static_cast<SensorFault>(i);
  }
  throw std::invalid_argument("events: SensorFault.kind must be 'stuck' or 'dropout' (got '" + kind + "')");
}

// simulate()'s positional arguments, as Python's anmpc.simulate packs them.
SimulationSetup make_setup(const py::args& args) {
  require(args.size() == 12, "simulate: needs 12 arguments, got " + std::to_string(args.size()));
  SimulationSetup setup;
  setup.steps = args[0].cast<std::int64_t>();
  setup.dt = args[1].cast<double>();
  setup.substeps = args[2].cast<std::int64_t>();
  setup.plant_params = args[3].cast<ArmParams>();
  setup.initial_estimate = args[4].cast<ArmParams>();
  setup.controller = args[5].cast<ControllerConfig>();
  setup.sensor = args[6].cast<EncoderConfig>();
  setup.desired = args[7].cast<std::shared_ptr<Trajectory>>();
  for (const auto& [t, p] : args[8].cast<std::vector<std::pair<double, ArmParams>>>()) {
    setup.param_changes.push_back({t, p});
  }
  for (const auto& [t, joint, gain] : args[9].cast<std::vector<std::tuple<double, int, double>>>()) {
    setup.faults.push_back({t, joint, gain});
  }
  for (const auto& [t, duration, joint, kind] :
       args[10].cast<std::vector<std::tuple<double, double, int, std::string>>>()) {
    setup.sensor_faults.push_back({t, duration, joint, sensor_fault_kind(kind)});
  }
  setup.max_log_bytes = args[11].cast<std::int64_t>();
  return setup;
}

py::dict log_arrays(SimulationLog&& log, std::int64_t steps) {
  const auto n = static_cast<py::ssize_t>(steps);
  py::dict out;
  out["t"] = to_array(std::move(log.t), n, 1);
  out["theta"] = to_array(std::move(log.theta), n, 2);
  out["theta_measured"] = to_array(std::move(log.theta_measured), n, 2);
  out["theta_des"] = to_array(std::move(log.theta_des), n, 2);
  out["velocity"] = to_array(std::move(log.velocity), n, 2);
  out["tau"] = to_array(std::move(log.tau), n, 2);
  out["estimate"] = to_array(std::move(log.estimate), n, 5);
  out["true_params"] = to_array(std::move(log.true_params), n, 5);
  out["gains"] = to_array(std::move(log.gains), n, 2);
  out["v"] = to_array(std::move(log.v), n, 2);
  out["raw_p1"] = to_array(std::move(log.raw_p1), n, 4);
  out["raw_p2"] = to_array(std::move(log.raw_p2), n, 3);
  out["fault"] = to_array(std::move(log.fault), n, 2);
  out["fault_kind"] = to_array(std::move(log.fault_kind), n, 2);
  out["statistic"] = to_array(std::move(log.statistic), n, 2);
  out["h_hat"] = to_array(std::move(log.h_hat), n, 2);
  out["residual"] = to_array(std::move(log.residual), n, 2);
  out["residual_spread"] = to_array(std::move(log.residual_spread), n, 2);
  out["tested_gain"] = to_array(std::move(log.tested_gain), n, 2);
  out["mode"] = to_array(std::move(log.mode), n, 1);
  out["reason"] = to_array(std::move(log.reason), n, 1);
  return out;
}

}  // namespace

void expose_simulator(py::module_& m) {
  guarded_class<Trajectory, std::shared_ptr<Trajectory>>(m, "Trajectory")
      .def("__call__", [](const Trajectory& tr, double t) { return tr.at(t); }, py::arg("t"),
           "theta_s(t) as (theta1, theta2).")
      .def("sample",
           [](const Trajectory& tr, const Eigen::VectorXd& t) {
             Eigen::VectorXd flat = evaluate(tr, t);
             return RowMatrix(Eigen::Map<RowMatrix>(flat.data(), t.size(), 2));
           },
           py::arg("t"), "theta_s at each time, shape (n, 2).");
  guarded_class<CosineTrajectory, Trajectory, std::shared_ptr<CosineTrajectory>>(
      m, "CosineTrajectory", "theta_s_i(t) = offset_i + A_i (1 - cos(2 pi f_i t)).")
      .def(py::init<const Vec2&, const Vec2&, const Vec2&>(),
           py::arg("amplitude") = Vec2(0.5, 0.4), py::arg("frequency") = Vec2(0.5, 0.7),
           py::arg("offset") = Vec2(0.0, 0.0))
      .def_property_readonly("amplitude", [](const CosineTrajectory& c) { return Vec2(c.amplitude()); })
      .def_property_readonly("frequency", [](const CosineTrajectory& c) { return Vec2(c.frequency()); })
      .def_property_readonly("offset", [](const CosineTrajectory& c) { return Vec2(c.offset()); })
      .def("__reduce__", [](const py::object& self) {
        const auto& c = self.cast<const CosineTrajectory&>();
        return py::make_tuple(py::type::of(self),
                              py::make_tuple(Vec2(c.amplitude()), Vec2(c.frequency()), Vec2(c.offset())));
      });
  expose_knotted<SampledTrajectory>(
      m, "SampledTrajectory", "Linear interpolation in (t, theta) samples, held outside their span.");
  expose_knotted<WaypointTrajectory>(
      m, "WaypointTrajectory",
      "Minimum-jerk moves from knot to knot, at rest at every knot; two equal knots make a rest.");
  guarded_class<SineSumTrajectory, Trajectory, std::shared_ptr<SineSumTrajectory>>(
      m, "SineSumTrajectory",
      "theta_s(t) = offset + r(t) sum_k A_k (sin(2 pi f_k t + phi_k) - sin phi_k), r a\n"
      "minimum-jerk ramp from 0 to 1 over ramp_time; tables of shape (sines, 2).")
      .def(py::init([](const Vec2& offset, const RowMatrix& amplitude, const RowMatrix& frequency,
                       const RowMatrix& phase, double ramp_time) {
             return SineSumTrajectory(offset, as_rows("amplitude", amplitude),
                                      as_rows("frequency", frequency), as_rows("phase", phase),
                                      ramp_time);
           }),
           py::arg("offset"), py::arg("amplitude"), py::arg("frequency"), py::arg("phase"),
           py::arg("ramp_time") = 1.0)
      .def_property_readonly("offset", [](const SineSumTrajectory& s) { return Vec2(s.offset()); })
      .def_property_readonly("amplitude", [](const SineSumTrajectory& s) { return as_table(s.amplitude()); })
      .def_property_readonly("frequency", [](const SineSumTrajectory& s) { return as_table(s.frequency()); })
      .def_property_readonly("phase", [](const SineSumTrajectory& s) { return as_table(s.phase()); })
      .def_property_readonly("ramp_time", &SineSumTrajectory::ramp_time)
      .def("__reduce__", [](const py::object& self) {
        const auto& s = self.cast<const SineSumTrajectory&>();
        return py::make_tuple(py::type::of(self),
                              py::make_tuple(Vec2(s.offset()), as_table(s.amplitude()),
                                             as_table(s.frequency()), as_table(s.phase()),
                                             s.ramp_time()));
      });

  guarded_class<EncoderConfig>(m, "CoreEncoderConfig", "Plain C++ sensor config; build it with anmpc.Encoder.")
      .def(py::init<>())
      .def_readwrite("counts_per_rev", &EncoderConfig::counts_per_rev)
      .def_readwrite("noise_std", &EncoderConfig::noise_std)
      .def_readwrite("delay_periods", &EncoderConfig::delay_periods)
      .def_readwrite("seed", &EncoderConfig::seed)
      .def("validation_error", [](const EncoderConfig& c) { return validation_error(c); },
           "Empty when valid, else 'field: rule (got value)'.")
      .def("__reduce__", refuse_pickle("pickle the anmpc.Encoder it was built from"));

  m.attr("default_max_log_bytes") = default_max_log_bytes;
  m.attr("max_substeps") = max_substeps;
  m.def("simulation_error", [](const py::args& args) { return validation_error(make_setup(args)); },
        "The rules of a scenario, checked in the core: '' when valid, else 'field: rule'.\n"
        "Takes simulate()'s arguments.");
  m.def(
      "simulate",
      [](const py::args& args) {
        SimulationSetup setup = make_setup(args);
        require_valid(setup);
        // Ctrl-C: the run polls for signals every few ms and stops early.
        setup.interrupted = [] {
          py::gil_scoped_acquire gil;
          return PyErr_CheckSignals() != 0;
        };
        SimulationLog log;
        {
          py::gil_scoped_release release;
          log = simulate(setup);
        }
        if (log.steps_run < setup.steps) throw py::error_already_set();
        return log_arrays(std::move(log), setup.steps);
      },
      "simulate(steps, dt, substeps, plant_params, initial_estimate, controller, sensor, desired,\n"
      "         param_changes, faults, sensor_faults, max_log_bytes) -> dict of arrays.\n"
      "Low-level whole-run simulation; use anmpc.simulate(Scenario).");
}

}  // namespace anmpc::bindings
