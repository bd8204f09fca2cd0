// Trajectories and the whole-run simulator (the GIL is released while it runs).
#include <iterator>
#include <memory>
#include <optional>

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

SensorFault sensor_fault_kind(const std::string& kind) {
  for (std::size_t i = 0; i < std::size(sensor_fault_names); ++i) {
    if (kind == sensor_fault_names[i]) return static_cast<SensorFault>(i);
  }
  throw std::invalid_argument("events: SensorFault.kind must be 'stuck' or 'dropout' (got '" + kind + "')");
}

using ParamChanges = std::vector<std::tuple<double, ArmParams, std::optional<Vec2>>>;
using Faults = std::vector<std::tuple<double, int, double>>;
using SensorFaults = std::vector<std::tuple<double, double, int, std::string>>;

// The events as Python writes them: (t, params, gravity or None), (t, joint, gain), (t, duration, joint, kind).
void set_events(SimulationSetup& setup, const ParamChanges& changes, const Faults& faults,
                const SensorFaults& sensor_faults) {
  for (const auto& [t, p, gravity] : changes) {
    setup.param_changes.push_back({t, p, gravity.has_value(), gravity.value_or(Vec2::Zero())});
  }
  for (const auto& [t, joint, gain] : faults) setup.faults.push_back({t, joint, gain});
  for (const auto& [t, duration, joint, kind] : sensor_faults) {
    setup.sensor_faults.push_back({t, duration, joint, sensor_fault_kind(kind)});
  }
}

SimulationSetup make_setup(std::int64_t steps, double dt, std::int64_t substeps, const ArmParams& plant_params,
                           const ArmParams& initial_estimate, const ArmModel& model,
                           const ControllerConfig& controller,
                           const EncoderConfig& sensor, const PlantEffects& effects,
                           std::shared_ptr<Trajectory> desired,
                           const ParamChanges& param_changes, const Faults& faults,
                           const SensorFaults& sensor_faults, std::int64_t max_log_bytes) {
  SimulationSetup setup;
  setup.steps = steps;
  setup.dt = dt;
  setup.substeps = substeps;
  setup.plant_params = plant_params;
  setup.initial_estimate = initial_estimate;
  setup.model = model;
  setup.controller = controller;
  setup.sensor = sensor;
  setup.effects = effects;
  setup.desired = std::move(desired);
  setup.max_log_bytes = max_log_bytes;
  set_events(setup, param_changes, faults, sensor_faults);
  return setup;
}

py::dict log_arrays(SimulationLog&& log, std::int64_t steps) {
  const auto n = static_cast<py::ssize_t>(steps);
  py::dict out;
  // A column the run does not keep (another chain's own) is None.
#define ANMPC_LOG_ARRAY(name, scalar, width, whose) \
  out[#name] = log.keeps(LogOf::whose) ? py::object(to_array(std::move(log.name), n, width)) : py::object(py::none());
  ANMPC_LOG_COLUMNS(ANMPC_LOG_ARRAY)
#undef ANMPC_LOG_ARRAY
  return out;
}

py::dict run(const SimulationSetup& given) {
  SimulationSetup setup = given;
  // Ctrl-C: the run polls for signals every few ms and stops early.
  setup.interrupted = [] {
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  };
  SimulationLog log;
  {
    py::gil_scoped_release release;
    log = simulate(setup);  // refuses an invalid setup (ValueError) before any work
  }
  if (log.steps_run < setup.steps) throw py::error_already_set();
  return log_arrays(std::move(log), setup.steps);
}

void expose_setup(py::module_& m) {
  guarded_class<SimulationSetup>(m, "SimulationSetup",
                                 "Everything one run needs, by name; anmpc.Scenario builds it.")
      .def(py::init(&make_setup), py::kw_only(), py::arg("steps"), py::arg("dt"), py::arg("substeps"),
           py::arg("plant_params"), py::arg("initial_estimate"), py::arg("model"), py::arg("controller"),
           py::arg("sensor"),
           py::arg("effects"), py::arg("desired"), py::arg("param_changes"), py::arg("faults"), py::arg("sensor_faults"),
           py::arg("max_log_bytes"))
      .def_readwrite("steps", &SimulationSetup::steps)
      .def_readwrite("max_log_bytes", &SimulationSetup::max_log_bytes)
      .def("validation_error", [](const SimulationSetup& s) { return validation_error(s); },
           "The rules of a scenario, checked in the core: '' when valid, else 'field: rule'.")
      .def("__reduce__", refuse_pickle("pickle the anmpc.Scenario it was built from"));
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
  expose_setup(m);
  py::list columns;
#define ANMPC_LOG_NAME(name, scalar, width, whose) columns.append(py::make_tuple(#name, width, #whose));
  ANMPC_LOG_COLUMNS(ANMPC_LOG_NAME)
#undef ANMPC_LOG_NAME
  m.attr("log_columns") = py::tuple(columns);
  m.def("simulate", &run, py::arg("setup"),
        "The whole run of a SimulationSetup -> dict of arrays (the GIL released).\n"
        "Low-level; use anmpc.simulate(Scenario).");
}

}  // namespace anmpc::bindings
