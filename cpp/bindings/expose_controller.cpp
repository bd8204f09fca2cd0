// The core ControllerConfig (filled by the Python dataclass anmpc.ControllerConfig),
// the Controller and its enums.
#include <cmath>

#include <pybind11/eigen.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "anmpc/controller.hpp"
#include "anmpc/validation_messages.hpp"
#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

void require_differentiation(const Controller& c, Differentiation wanted, const char* method) {
  require(c.config().differentiation == wanted,
          std::string("differentiation: ") + method + " needs differentiation='" +
              (wanted == Differentiation::exact ? "exact" : "backward") + "'");
}

// One backward-difference control period from Python: `step`, and `update` under the lifecycle's name.
Vec2 step_from_python(Controller& c, double t, py::handle theta, py::handle desired, py::handle ahead) {
  require_differentiation(c, Differentiation::backward, "step");
  return c.step(t, as_pair("theta", theta), as_pair("theta_des", desired), as_pair("theta_des_ahead", ahead));
}

// A lifecycle call's Issue as Python's ValueError.
void raise_issue(const Issue& issue) {
  require(!issue, issue ? message(issue) : std::string());
}

template <class Vector>
py::object ok_or_none(EstimateStatus status, const Vector& x) {
  return status == EstimateStatus::ok ? py::cast(Vector(x)) : py::none();
}

// A mode filter on its own owns the scratch the controller's filters share.
struct StandaloneModeFilter {
  ModeFilter filter;
  std::vector<double> scratch;
};

// The estimator stages on their own, for tests and studies of the method.
template <int N>
void expose_estimator(py::module_& m, const char* name) {
  using Estimator = WindowEstimator<N>;
  guarded_class<Estimator>(m, name, "Exact solve of the last N regressor rows (docs/design.md §5).")
      .def(py::init<double, double>(), py::arg("tau_min") = 1e-9, py::arg("cond_max") = 1e18)
      .def("reset", &Estimator::reset)
      .def("push", &Estimator::push, py::arg("row"), py::arg("torque"))
      .def("solve", [](const Estimator& e) {
        typename Estimator::Vector x = Estimator::Vector::Zero();
        const EstimateStatus status = e.solve(x);
        return py::make_tuple(status,
                              status == EstimateStatus::ok ? py::cast(x) : py::none());
      }, "(status, estimate or None).")
      .def("__reduce__", refuse_pickle("an estimator holds its window of rows"));
}

using Table = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Runs the momentum rows over sampled (theta, velocity) and the torque applied
// after each sample: (rows1 (m, 8), rows2 (m, 6), torque integrals (m, 2)),
// the columns (c1, c2, c3, mu1, fc1, G) and (c2, c3, mu2, a2, fc2, G(2), G(3)) (Row1Params, Row2Params).
py::tuple momentum_rows(const Table& theta, const Table& velocity, const Table& torque, double dt,
                        double span, double block, double coulomb_width) {
  require(theta.cols() == 2 && velocity.cols() == 2 && torque.cols() == 2 &&
              velocity.rows() == theta.rows() && torque.rows() == theta.rows(),
          "theta: theta, velocity and torque need the same shape (n, 2)");
  require(dt > 0.0 && block >= dt && span >= block, "span: needs dt > 0, block >= dt, span >= block");
  ControllerConfig c;
  c.dt = dt;
  c.momentum.span = span;
  c.momentum.block = block;
  c.momentum.coulomb_width = coulomb_width;
  c.momentum.gravity_sd = c.momentum.coulomb_sd = 1.0;  // every term's columns
  const std::string error = validation_error(c);
  require(error.empty(), error);
  MomentumRows rows(dt, c.momentum);
  std::vector<MomentumRow1> r1;
  std::vector<MomentumRow2> r2;
  std::vector<Vec2> integrals;
  for (Eigen::Index k = 0; k < theta.rows(); ++k) {
    Measurement m;
    m.theta = theta.row(k).transpose();
    m.velocity = velocity.row(k).transpose();
    const Vec2 applied = k > 0 ? Vec2(torque.row(k - 1).transpose()) : Vec2::Zero();
    MomentumRow1 a;
    MomentumRow2 b;
    Vec2 integral;
    const ElbowAngle elbow(m.theta(1));
    if (rows.update(MomentumSample::of(m, elbow, true, coulomb_width), applied, a, b, integral)) {
      r1.push_back(a);
      r2.push_back(b);
      integrals.push_back(integral);
    }
  }
  const auto n = static_cast<Eigen::Index>(r1.size());
  constexpr Eigen::Index a_columns = MomentumRow1::ColsAtCompileTime, b_columns = MomentumRow2::ColsAtCompileTime;
  Table out1(n, a_columns), out2(n, b_columns), out3(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    out1.row(i) = r1[static_cast<std::size_t>(i)];
    out2.row(i) = r2[static_cast<std::size_t>(i)];
    out3.row(i) = integrals[static_cast<std::size_t>(i)].transpose();
  }
  return py::make_tuple(out1, out2, out3);
}

// Statuses are enum.IntEnum (`result.mode == anmpc.Mode.ANMPC` compares as
// users expect, and the logs hold their values); choices are enum.Enum.
void expose_enums(py::module_& m) {
  expose_enum<Mode>(m, "Mode", mode_names, "enum.IntEnum",
                    "What the supervisor chose in the last step (docs/design.md §7).");
  expose_enum<StopReason>(m, "StopReason", stop_reason_names, "enum.IntEnum",
                          "Why the controller is in SAFE_STOP (none: it is not).");
  expose_enum<EstimateStatus>(m, "EstimateStatus", estimate_status_names, "enum.IntEnum",
                              "Whether a step produced a raw estimate, and why not.");
  expose_enum<FaultKind>(m, "FaultKind", fault_kind_names, "enum.IntEnum");
  expose_enum<Sigmoid>(m, "Sigmoid", sigmoid_names, "enum.Enum");
  expose_enum<Differentiation>(m, "Differentiation", differentiation_names, "enum.Enum");
  expose_enum<ChainKind>(m, "ChainKind", chain_kind_names, "enum.Enum");
  expose_enum<OnPartial>(m, "OnPartial", on_partial_names, "enum.Enum");
  expose_enum<LawActuator>(m, "LawActuator", law_actuator_names, "enum.Enum");
  expose_enum<OnLostTracking>(m, "OnLostTracking", on_lost_tracking_names, "enum.Enum");
  expose_enum<Pairing>(m, "Pairing", pairing_names, "enum.Enum");
  expose_enum<OnFault>(m, "OnFault", on_fault_names, "enum.Enum");
  expose_enum<StopCategory>(m, "StopCategory", stop_category_names, "enum.Enum");
  expose_enum<StopPhase>(m, "StopPhase", stop_phase_names, "enum.IntEnum",
                         "Where a joint is in a safe stop (docs/design.md §7, \"Stops\").");
  expose_enum<ModeMethod>(m, "ModeMethod", mode_method_names, "enum.Enum");
}

// The stages on their own, for tests and studies of the method.
void expose_stages(py::module_& m) {
  m.def("momentum_rows", &momentum_rows, py::arg("theta"), py::arg("velocity"), py::arg("torque"),
        py::arg("dt"), py::arg("span") = MomentumConfig{}.span, py::arg("block") = MomentumConfig{}.block,
        py::arg("coulomb_width") = MomentumConfig{}.coulomb_width,
        "The momentum regressor's rows over sampled motion (for tests and studies of the method).");
  m.def("kinematic_filter",
        [](const Table& theta, double bandwidth, double dt) {
          require(theta.cols() == 2, "theta: needs shape (n, 2)");
          require(bandwidth > 0.0 && dt > 0.0, "bandwidth: needs bandwidth > 0 and dt > 0");
          KinematicFilter filter(bandwidth, dt);
          Table out(theta.rows(), 6);
          for (Eigen::Index k = 0; k < theta.rows(); ++k) {
            const Measurement& e = filter.update(theta.row(k).transpose());
            out.row(k) << e.theta.transpose(), e.velocity.transpose(), e.acceleration.transpose();
          }
          return out;
        },
        py::arg("theta"), py::arg("bandwidth"), py::arg("dt"),
        "The kinematic filter over sampled angles: columns theta1, theta2, v1, v2, a1, a2.");
  expose_estimator<4>(m, "WindowEstimator4");
  expose_estimator<3>(m, "WindowEstimator3");
  const ModeFilterConfig defaults{};
  static const std::string default_method =
      std::string("ModeMethod.") + mode_method_names[static_cast<int>(defaults.method)];
  guarded_class<StandaloneModeFilter>(m, "ModeFilter",
                                      "Histogram mode of the last `window` samples (docs/design.md §6).")
      .def(py::init([](int window, int min_fill, double trim, int bins, int levels, int stride,
                       int phase, double prior, ModeMethod method) {
             ControllerConfig c;
             c.paper.mode_filter = ModeFilterConfig{window, min_fill, trim, bins, levels, stride, method};
             const std::string error = validation_error(c);
             require(error.empty(), error);
             require(phase >= 0 && phase < stride, "phase: must be in [0, stride)");
             return StandaloneModeFilter{ModeFilter(c.paper.mode_filter, prior, phase),
                                         std::vector<double>(static_cast<std::size_t>(window))};
           }),
           py::arg("window") = defaults.window, py::arg("min_fill") = defaults.min_fill,
           py::arg("trim") = defaults.trim, py::arg("bins") = defaults.bins,
           py::arg("levels") = defaults.levels, py::arg("stride") = defaults.stride,
           py::arg("phase") = 0, py::arg("prior") = 0.0,
           py::arg_v("method", defaults.method, default_method.c_str()))
      .def("push", [](StandaloneModeFilter& f, double x) {
        require(std::isfinite(x), "sample: must be finite");
        f.filter.push(x, f.scratch.data());
      }, py::arg("sample"))
      .def("reset", [](StandaloneModeFilter& f, double prior) { f.filter.reset(prior); }, py::arg("prior"))
      .def_property_readonly("value", [](const StandaloneModeFilter& f) { return f.filter.value(); })
      .def_property_readonly("size", [](const StandaloneModeFilter& f) { return f.filter.size(); })
      .def_property_readonly("rebuilds", [](const StandaloneModeFilter& f) { return f.filter.rebuilds(); },
                             "Grid method: rebuilds of the grid since the last reset.")
      .def("__reduce__", refuse_pickle("a mode filter holds its window of samples"));
}

// The plain config the Python dataclass fills, one property per setting.
void expose_core_config(py::module_& m) {
  auto config = guarded_class<ControllerConfig>(m, "CoreConfig",
                                                "Plain C++ config; build it with anmpc.ControllerConfig.");
  config.def(py::init<>());
  py::list field_names, field_docs;
  // One property per setting, from the one list of them (ANMPC_CONFIG_FIELDS).
#define ANMPC_CONFIG_PROPERTY(name, member, unit, rule, doc)                                  \
  config.def_property(                                                                        \
      #name, [](const ControllerConfig& c) { return c.member; },                              \
      [](ControllerConfig& c, const std::decay_t<decltype(ControllerConfig{}.member)>& v) { c.member = v; }, \
      doc);                                                                                   \
  field_names.append(#name);                                                                  \
  field_docs.append(py::make_tuple(#name, unit, ANMPC_RULE_TEXT rule, doc));
  ANMPC_CONFIG_FIELDS(ANMPC_CONFIG_PROPERTY)
#undef ANMPC_CONFIG_PROPERTY
  m.attr("config_fields") = py::tuple(field_names);
  m.attr("config_field_docs") = py::tuple(field_docs);  // (name, unit, rule, doc) per setting
  config
      .def("validation_error",
           [](const ControllerConfig& c) { return validation_error(c); },
           "Empty when valid, else 'field: rule (got value)'.")
      .def("__reduce__", refuse_pickle("pickle the anmpc.ControllerConfig it was built from"));
  m.def("momentum_chain_config", &momentum_chain_config,
        "The momentum chain's core config (anmpc.ControllerConfig.momentum_chain() makes the same).");
}

// A member of the chain's own output, or None when the chain that ran has
// no such output (the paper chain's V under the momentum chain, and so on).
template <class Output>
py::object chain_output(const StepInfo& info, Vec2 Output::*member) {
  const auto* output = std::get_if<Output>(&info.output);
  return output ? py::cast(Vec2(output->*member)) : py::none();
}

// A step's whole outcome, as a snapshot.
void expose_step_info(py::module_& m) {
  guarded_class<StepInfo>(m, "StepInfo", "What one controller step decided and saw (a snapshot).")
      .def_readonly("mode", &StepInfo::mode)
      .def_readonly("reason", &StepInfo::reason)
      .def_readonly("estimate", &StepInfo::estimate, "ArmParams the control law used.")
      .def_property_readonly("raw_p1", [](const StepInfo& i) { return ok_or_none(i.status_p1, i.raw_p1); },
                             "Joint 1's raw estimate P1, None where this step produced none.")
      .def_property_readonly("raw_p2", [](const StepInfo& i) { return ok_or_none(i.status_p2, i.raw_p2); },
                             "Joint 2's raw estimate P2, None where this step produced none.")
      .def_readonly("status_p1", &StepInfo::status_p1)
      .def_readonly("status_p2", &StepInfo::status_p2)
      .def_property_readonly("v", [](const StepInfo& i) { return chain_output(i, &PaperOutput::v); },
                             "The paper chain's V per joint (None under the momentum chain).")
      .def_property_readonly("statistic", [](const StepInfo& i) { return Vec2(i.statistic); },
                             "The detector's statistic per joint; a joint is flagged above 1.")
      .def_property_readonly("h_hat", [](const StepInfo& i) { return Vec2(i.h_hat); },
                             "Believed fault gain per joint (1: healthy).")
      .def_property_readonly("residual", [](const StepInfo& i) { return chain_output(i, &MomentumOutput::residual); },
                             "Momentum residual per joint, N m (None under the paper chain).")
      .def_property_readonly("residual_spread",
                             [](const StepInfo& i) { return chain_output(i, &MomentumOutput::residual_spread); },
                             "The residual's expected spread per joint, N m: the residual test's unit "
                             "(None under the paper chain).")
      .def_property_readonly("tested_gain",
                             [](const StepInfo& i) { return chain_output(i, &MomentumOutput::tested_gain); },
                             "The gain the fault hypothesis fits per joint, NaN where the joint is not "
                             "tested (None under the paper chain).")
      .def_property_readonly("fault", [](const StepInfo& i) { return py::make_tuple(i.fault[0], i.fault[1]); })
      .def_property_readonly("fault_kind", [](const StepInfo& i) {
        return py::make_tuple(i.fault_kind[0], i.fault_kind[1]);
      })
      .def_property_readonly("reference", [](const StepInfo& i) { return Vec2(i.reference); },
                             "The angle the law steered toward: the desired path as the limits govern "
                             "it, or a stop's path; NaN where no law ran.")
      .def_property_readonly("stop_phase", [](const StepInfo& i) {
        return py::make_tuple(i.stop_phase[0], i.stop_phase[1]);
      })
      .def("__reduce__", refuse_pickle("a StepInfo is read from a Controller; copy the fields you need"));
}

// The controller: the step, its lifecycle, and its outcome read field by field.
void expose_controller_class(py::module_& m) {
  guarded_class<Controller>(m, "Controller", "The real-time ANMPC controller (docs/design.md §2-§8, §10).")
      .def(py::init<const ControllerConfig&, const ArmParams&, const ArmModel&>(), py::arg("config"),
           py::arg("initial_estimate"), py::arg("model") = ArmModel{})
      .def("reset", &Controller::reset)
      .def("step", &step_from_python, py::arg("t"), py::arg("theta"), py::arg("theta_des"),
           py::arg("theta_des_ahead"),
           "One control period; returns (tau1, tau2). theta_des_ahead is theta_s(t + H dt);\n"
           "each of theta, theta_des, theta_des_ahead is two real numbers.")
      .def("configure", [](Controller& c, const ControllerConfig& config) { raise_issue(c.configure(config)); },
           py::arg("config"),
           "Replaces the config (not real-time); the controller is inactive after it, also when the\n"
           "config is refused (ValueError, the old config kept).")
      .def("activate", [](Controller& c, const ArmParams& estimate) { raise_issue(c.activate(estimate)); },
           py::arg("initial_estimate"), "Starts from initial_estimate as a fresh controller would.")
      .def("update", &step_from_python, py::arg("t"), py::arg("theta"), py::arg("theta_des"),
           py::arg("theta_des_ahead"), "step() under the lifecycle's name.")
      .def("deactivate", &Controller::deactivate,
           "Latches SAFE_STOP (reason inactive) and returns the torque to leave on: (0, 0).")
      .def_property_readonly("active", &Controller::active,
                             "Activated and not deactivated since (a fault's SAFE_STOP is still active).")
      .def(
          "step_exact",
          [](Controller& c, double t, const Eigen::VectorXd& state, py::handle desired,
             py::handle ahead, py::handle acceleration) {
            require_differentiation(c, Differentiation::exact, "step_exact");
            require(state.size() == 4, "state: needs 4 values (theta1, theta2, dtheta1, dtheta2)");
            const Measurement m{state.head<2>(), state.tail<2>(), as_pair("acceleration", acceleration)};
            return c.step_exact(t, m, as_pair("theta_des", desired), as_pair("theta_des_ahead", ahead));
          },
          py::arg("t"), py::arg("state"), py::arg("theta_des"), py::arg("theta_des_ahead"),
          py::arg("acceleration"))
      .def_property_readonly("info", [](const Controller& c) { return StepInfo(c.info()); },
                             "The last step's outcome, as a snapshot.")
      .def_property_readonly("mode", [](const Controller& c) { return c.info().mode; })
      .def_property_readonly("reason", [](const Controller& c) { return c.info().reason; })
      .def_property_readonly("estimate", [](const Controller& c) { return c.info().estimate; },
                             "ArmParams used by the control law in the last step (a copy).")
      .def_property_readonly(
          "raw_estimate",
          [](const Controller& c) {
            const StepInfo& i = c.info();
            return py::make_tuple(ok_or_none(i.status_p1, i.raw_p1), ok_or_none(i.status_p2, i.raw_p2));
          },
          "(P1, P2) of the last step, each None when that step skipped it.")
      .def_property_readonly("filtered_estimate",
                             [](const Controller& c) {
                               return py::make_tuple(c.filtered_p1(), c.filtered_p2());
                             })
      .def_property_readonly("v", [](const Controller& c) { return chain_output(c.info(), &PaperOutput::v); },
                             "The paper chain's V per joint (None under the momentum chain).")
      .def_property_readonly("statistic", [](const Controller& c) { return Vec2(c.info().statistic); },
                             "The detector's statistic per joint; a joint is flagged above 1.")
      .def_property_readonly("h_hat", [](const Controller& c) { return Vec2(c.info().h_hat); },
                             "Believed fault gain per joint (1: healthy).")
      .def_property_readonly("residual",
                             [](const Controller& c) { return chain_output(c.info(), &MomentumOutput::residual); },
                             "Momentum residual per joint, N m (None under the paper chain).")
      .def_property_readonly("fault_kind", [](const Controller& c) {
        return py::make_tuple(c.info().fault_kind[0], c.info().fault_kind[1]);
      })
      .def_property_readonly("fault", [](const Controller& c) {
        return py::make_tuple(c.info().fault[0], c.info().fault[1]);
      })
      .def("__reduce__", refuse_pickle("a running controller holds its windows and filters; "
                                       "pickle its ControllerConfig and initial estimate instead"));
}

}  // namespace

void expose_controller(py::module_& m) {
  expose_enums(m);
  expose_stages(m);
  expose_core_config(m);
  expose_step_info(m);
  expose_controller_class(m);
}

}  // namespace anmpc::bindings
