// The n-joint chain's closed loop (anmpc/serial_loop.hpp): `run_serial_loop`
// on a SerialPlant as Python built and reset it.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/serial_loop.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"
#include "py_serial_arm.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

using Table = SerialLog::Table;
// (period, changes_arm, the arm's new parameters or the actuators' gains)
using EventTuple = std::tuple<std::int64_t, bool, Eigen::VectorXd>;

void check_model(const PySerialArm& arm, const Eigen::VectorXd& model) {
  arm.check_parameters(model);
  for (int j = 0; j < arm.dof(); ++j) {
    const serial_arm::LinkParameters link = model.segment<serial_arm::link_parameters>(serial_arm::link_parameters * j);
    require(serial_arm::link_is_physical(link), "model: link " + std::to_string(j) + " is not a rigid body");
  }
  const Eigen::Index links = serial_arm::link_parameters * arm.dof();
  require((model.tail(model.size() - links).array() >= 0.0).all(),
          "model: the joints' frictions and rotor inertias must be >= 0");
}

void check_path(const char* name, const Table& path, int dof) {
  require(path.cols() == dof && path.rows() >= 1 && path.allFinite(),
          std::string(name) + ": needs a finite (periods, " + std::to_string(dof) + ") array");
}

template <int N>
std::vector<SerialEvent<N>> as_events(const PySerialArm& arm, const std::vector<EventTuple>& tuples,
                                      Eigen::Index periods) {
  std::vector<SerialEvent<N>> events;
  for (const auto& [period, changes_arm, values] : tuples) {
    require(period >= 0 && period < periods, "events: period " + std::to_string(period) + " is outside the run");
    SerialEvent<N> e;
    e.period = period;
    e.changes_arm = changes_arm;
    if (changes_arm) {
      check_model(arm, values);
      e.parameters = values;
    } else {
      arm.check("gains", values);
      require((values.array() >= 0.0).all(), "gains: must be >= 0");
      e.gains = values;
    }
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.period < b.period; });
  return events;
}

py::dict as_dict(const SerialLog& log, const Eigen::VectorXd& final_model) {
  py::dict out;
  out["theta"] = log.theta;
  out["velocity"] = log.velocity;
  out["torque"] = log.torque;
  out["residual"] = log.residual;
  out["spread"] = log.spread;
  out["statistic"] = log.statistic;
  out["h_hat"] = log.h_hat;
  out["fault"] = Eigen::Matrix<std::int8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>(log.fault);
  out["payload_changes"] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(log.payload_changes.size()),
                                                     log.payload_changes.data());
  py::array_t<bool> waiting(static_cast<py::ssize_t>(log.waiting.size()));
  for (std::size_t k = 0; k < log.waiting.size(); ++k) waiting.mutable_at(static_cast<py::ssize_t>(k)) = log.waiting[k];
  out["waiting"] = waiting;
  out["model"] = final_model;
  return out;
}

// The chain's own settings, beside the two-link controller's.
struct ChainSettings {
  double noise_floor, payload_window, payload_mass, payload_radius, actuator_lag;
  int torque_delay;
};

py::dict run(PySerialPlant& plant, const Eigen::VectorXd& model, const ControllerConfig& shared,
             const ChainSettings& own, const Table& desired, const Table& desired_ahead, double counts_per_rev,
             const std::optional<Eigen::VectorXd>& torque_limit, const std::vector<EventTuple>& events) {
  const PySerialArm& arm = plant.arm();
  check_model(arm, model);
  check_path("desired", desired, arm.dof());
  check_path("desired_ahead", desired_ahead, arm.dof());
  require(desired_ahead.rows() == desired.rows(), "desired_ahead: needs as many periods as desired");
  require(std::isfinite(counts_per_rev) && counts_per_rev >= 0.0, "counts_per_rev: must be finite and >= 0 (0: exact)");
  const Eigen::VectorXd limit =
      torque_limit.value_or(Eigen::VectorXd::Constant(arm.dof(), std::numeric_limits<double>::infinity()));
  require(limit.size() == arm.dof() && (limit.array() > 0.0).all(), "torque_limit: needs one number > 0 per joint");
  SerialChainConfig config;
  config.noise_floor = own.noise_floor;
  config.payload_window = own.payload_window;
  config.payload_mass = own.payload_mass;
  config.payload_radius = own.payload_radius;
  config.actuator_lag = own.actuator_lag;
  config.torque_delay = own.torque_delay;
  const std::string error = message(serial_chain_config(shared, config));
  require(error.empty(), error);
  return std::visit([&](auto& p) {
    constexpr int n = std::decay_t<decltype(p)>::Vector::RowsAtCompileTime;
    using Chain = SerialChain<n>;
    const auto& a = std::get<SerialArm<n>>(arm.arm());
    const std::vector<SerialEvent<n>> fixed_events = as_events<n>(arm, events, desired.rows());
    Chain chain(a, typename Chain::Parameters(model), typename Chain::Vector(limit), config);
    SerialLog log;
    {
      py::gil_scoped_release release;
      log = run_serial_loop(p, chain, desired, desired_ahead, fixed_events, counts_per_rev);
    }
    return as_dict(log, Eigen::VectorXd(chain.model()));
  }, plant.plant());
}

}  // namespace

void expose_serial_chain(py::module_& m) {
  const SerialChainConfig defaults;
  m.def(
      "serial_chain_defaults",
      [defaults] {
        py::dict out;
        out["horizon"] = defaults.horizon;
        out["t_max"] = defaults.t_max;
        out["law_actuator"] = std::string(law_actuator_names[static_cast<int>(defaults.law_actuator)]);
        return out;
      },
      "The n-joint chain's defaults that differ from the two-link controller's (anmpc/serial_chain.hpp): horizon "
      "[periods], t_max [s], law_actuator.");
  m.def(
      "run_serial_loop",
      [](PySerialPlant& plant, const Eigen::VectorXd& model, const ControllerConfig& config, const Table& desired,
         const Table& desired_ahead, double counts_per_rev, const std::optional<Eigen::VectorXd>& torque_limit,
         const std::vector<EventTuple>& events, double noise_floor, double payload_window, double payload_mass,
         double payload_radius, double actuator_lag, int torque_delay) {
        const ChainSettings own{noise_floor, payload_window, payload_mass, payload_radius, actuator_lag, torque_delay};
        return run(plant, model, config, own, desired, desired_ahead, counts_per_rev, torque_limit, events);
      },
      py::arg("plant"), py::arg("model"), py::arg("config"), py::arg("desired"), py::arg("desired_ahead"),
      py::arg("counts_per_rev") = 0.0, py::arg("torque_limit") = py::none(),
      py::arg("events") = std::vector<EventTuple>{}, py::arg("noise_floor") = defaults.noise_floor,
      py::arg("payload_window") = defaults.payload_window, py::arg("payload_mass") = defaults.payload_mass,
      py::arg("payload_radius") = defaults.payload_radius, py::arg("actuator_lag") = defaults.actuator_lag,
      py::arg("torque_delay") = defaults.torque_delay,
      "The n-joint chain (anmpc/serial_chain.hpp) in closed loop with `plant` from its state, one period per row "
      "of `desired` (and `desired_ahead`, a horizon on); `model`: the arm as the chain knows it; `config`: the "
      "two-link controller's (its per-joint pairs one value each); events: (period, changes_arm, parameters or "
      "gains); actuator_lag [s], torque_delay [periods]: the actuator as the chain knows it (config.law_actuator: "
      "whether its law predicts through it). Returns the log as arrays, per period and joint.");
}

}  // namespace anmpc::bindings
