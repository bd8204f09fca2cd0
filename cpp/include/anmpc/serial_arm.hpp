// Any serial arm's dynamics as regressors, linear in its parameters: the
// rows the n-joint real-sensor chain fits (docs/nlink.md).
//
// Parameters, as Pinocchio orders them: per link (m, m c_x, m c_y, m c_z,
// I_xx, I_xy, I_yy, I_xz, I_yz, I_zz) about its joint frame's origin, in
// that frame; then per joint its viscous friction, Coulomb friction and rotor
// inertia. Spatial vectors are (linear; angular), at a frame's origin, in its
// coordinates. The recursion is Newton-Euler's in regressor form: joint i's
// row for link j >= i is S_i, carried out to link j's frame, dotted with that
// link's wrench (or momentum) regressor. No allocation, no exception: every
// size is fixed by N.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>  // link_is_physical
#include <Eigen/Geometry>  // cross products

#include "anmpc/arm_model.hpp"  // smooth_sign
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

namespace serial_arm {
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Vec6 = Eigen::Matrix<Real, 6, 1>;
// A link's wrench (or momentum) as a linear function of its 10 parameters.
using LinkRegressor = Eigen::Matrix<Real, 6, 10>;
constexpr int link_parameters = 10;
constexpr int joint_parameters = 3;  // viscous friction, Coulomb friction, rotor inertia
using LinkParameters = Eigen::Matrix<Real, link_parameters, 1>;

// Whether a link's ten parameters are a rigid body's: its pseudo-inertia
// [[tr(I)/2 1 - I, m c], [m c^T, m]] positive semi-definite (a non-negative
// mass, its centre within the body, the inertia's triangle inequalities;
// the check Robot.is_physical makes), to round-off of its largest entry.
inline bool link_is_physical(const LinkParameters& p) noexcept {
  Mat3 inertia;
  inertia << p(4), p(5), p(7), p(5), p(6), p(8), p(7), p(8), p(9);
  Eigen::Matrix<Real, 4, 4> pseudo;
  pseudo.template topLeftCorner<3, 3>() = 0.5 * inertia.trace() * Mat3::Identity() - inertia;
  pseudo.template topRightCorner<3, 1>() = p.template segment<3>(1);
  pseudo.template bottomLeftCorner<1, 3>() = p.template segment<3>(1).transpose();
  pseudo(3, 3) = p(0);
  if (!pseudo.allFinite()) return false;
  const Real scale = pseudo.cwiseAbs().maxCoeff();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Real, 4, 4>> solver(pseudo, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff() >= -1e-12 * scale;
}
}  // namespace serial_arm

// One joint: its frame's pose in its parent's at q = 0 (x_parent = rotation
// x + translation), and the unit axis it turns about or slides along, in its
// own frame.
struct SerialJoint {
  serial_arm::Mat3 rotation = serial_arm::Mat3::Identity();
  serial_arm::Vec3 translation = serial_arm::Vec3::Zero();
  serial_arm::Vec3 axis = serial_arm::Vec3::UnitZ();
  bool prismatic = false;
};

// Why `joint` is not a joint (nullptr: it is): finite entries, a rotation
// (orthonormal, determinant +1) and a unit axis, each within 1e-9.
inline const char* joint_error(const SerialJoint& joint) noexcept {
  constexpr Real tolerance = 1e-9;
  if (!joint.rotation.allFinite() || !joint.translation.allFinite() || !joint.axis.allFinite()) {
    return "every entry must be finite";
  }
  const bool orthonormal = (joint.rotation.transpose() * joint.rotation - serial_arm::Mat3::Identity())
                               .cwiseAbs().maxCoeff() <= tolerance;
  const Real determinant = joint.rotation.col(0).dot(joint.rotation.col(1).cross(joint.rotation.col(2)));
  if (!orthonormal || !(determinant > 0.0)) return "rotation: not a rotation matrix";
  if (!(std::fabs(joint.axis.norm() - 1.0) <= tolerance)) return "axis: not a unit vector";
  return nullptr;
}

template <int N>
class SerialArm {
 public:
  static_assert(N >= 1, "a serial arm has a joint");
  static constexpr int parameters = (serial_arm::link_parameters + serial_arm::joint_parameters) * N;
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Regressor = Eigen::Matrix<Real, N, parameters, Eigen::RowMajor>;
  using Joints = std::array<SerialJoint, N>;
  using Parameters = Eigen::Matrix<Real, parameters, 1>;
  using Matrix = Eigen::Matrix<Real, N, N>;

  // `gravity`: the gravitational acceleration in the base frame (m/s^2).
  SerialArm(const Joints& joints, const serial_arm::Vec3& gravity) noexcept : joints_(joints), gravity_(gravity) {}

  // Y with Y pi = the joint torques of motion (q, v, a), gravity included;
  // Coulomb friction as the smooth sign v / sqrt(v^2 + w^2).
  void torque_regressor(const Vector& q, const Vector& v, const Vector& a, Real coulomb_width,
                        Regressor& y) const noexcept {
    const State s = state(q, v, a, gravity_);
    contract(s, each_link([&](int j) { return wrench_regressor(s, j); }), [&](int i) { return motion_subspace(i); }, y);
    for (int i = 0; i < N; ++i) {
      joint_columns(y, i, v(i), smooth_sign(v(i), coulomb_width), a(i));
    }
  }

  // Y_p with Y_p pi = M(q) v, the generalized momentum, rotor inertia included.
  void momentum_regressor(const Vector& q, const Vector& v, Regressor& y) const noexcept {
    const State s = state(q, v, Vector::Zero(), serial_arm::Vec3::Zero());
    contract(s, each_link([&](int j) { return momentum_link_regressor(s, j); }), [&](int i) { return motion_subspace(i); }, y);
    for (int i = 0; i < N; ++i) joint_columns(y, i, 0.0, 0.0, v(i));
  }

  // Y_g with Y_g pi = g(q), the torques that hold the arm still.
  void gravity_regressor(const Vector& q, Regressor& y) const noexcept {
    const State s = state(q, Vector::Zero(), Vector::Zero(), gravity_);
    contract(s, each_link([&](int j) { return wrench_regressor(s, j); }), [&](int i) { return motion_subspace(i); }, y);
  }

  // dT/dq as a regressor, exactly: dT/dq_i = (v_i x S_i) . H_i, with v_i
  // joint i's frame's velocity and H_i the momentum of the links it carries
  // (so that dp/dt = tau - f + dT/dq - g(q), the momentum rows' last term).
  void kinetic_gradient_regressor(const Vector& q, const Vector& v, Regressor& y) const noexcept {
    const State s = state(q, v, Vector::Zero(), serial_arm::Vec3::Zero());
    contract(s, each_link([&](int j) { return momentum_link_regressor(s, j); }), kinetic_direction(s), y);
  }

  // The three at once on one kinematics pass, what the n-joint chain takes
  // each period: the same rows as momentum_regressor, gravity_regressor and
  // kinetic_gradient_regressor, for three quarters of their cost (the
  // Panda's: 31,539 instructions against 40,454, docs/nlink.md).
  void momentum_rows(const Vector& q, const Vector& v, Regressor& momentum, Regressor& gravity,
                     Regressor& kinetic_gradient) const noexcept {
    const State moving = state(q, v, Vector::Zero(), serial_arm::Vec3::Zero());
    const State still = at_rest_under_gravity(moving);
    const Links links = each_link([&](int j) { return momentum_link_regressor(moving, j); });
    const auto subspace = [&](int i) { return motion_subspace(i); };
    contract(moving, links, subspace, momentum);
    contract(still, each_link([&](int j) { return wrench_regressor(still, j); }), subspace, gravity);
    contract(moving, links, kinetic_direction(moving), kinetic_gradient);
    for (int i = 0; i < N; ++i) joint_columns(momentum, i, 0.0, 0.0, v(i));
  }

  // The same dynamics from the parameters, without forming a regressor (a
  // plant's and a law's): M(q) a + C(q, v) v + g(q), rotor inertia included,
  // friction left out (the caller's: a plant holds a stuck joint, a law
  // feeds friction forward).
  Vector rigid_torque(const Parameters& pi, const Vector& q, const Vector& v, const Vector& a) const noexcept {
    const State s = state(q, v, a, gravity_);
    Vector tau;
    Vec6 carried = Vec6::Zero();  // the wrench the links beyond pass on
    for (int j = N - 1; j >= 0; --j) {
      const auto k = static_cast<std::size_t>(j);
      const Mat6 inertia = spatial_inertia(pi, j);
      const Vec6 momentum = inertia * s.velocity[k];
      carried += inertia * s.acceleration[k] + cross_force(s.velocity[k], momentum);
      tau(j) = motion_subspace(j).dot(carried) + armature(pi, j) * a(j);
      if (j > 0) carried = to_parent(s.rotation[k], s.translation[k], carried);
    }
    return tau;
  }

  // M(q), rotor inertia included, by composite rigid bodies.
  Matrix mass_matrix(const Parameters& pi, const Vector& q) const noexcept {
    const State s = state(q, Vector::Zero(), Vector::Zero(), serial_arm::Vec3::Zero());
    Matrix m;
    Mat6 composite = Mat6::Zero();  // of links j..N-1, in link j's frame
    for (int j = N - 1; j >= 0; --j) {
      const auto k = static_cast<std::size_t>(j);
      composite += spatial_inertia(pi, j);
      Vec6 force = composite * motion_subspace(j);
      m(j, j) = motion_subspace(j).dot(force) + armature(pi, j);
      for (int i = j - 1; i >= 0; --i) {
        const auto c = static_cast<std::size_t>(i + 1);
        force = to_parent(s.rotation[c], s.translation[c], force);
        m(i, j) = m(j, i) = motion_subspace(i).dot(force);
      }
      if (j > 0) composite = inertia_to_parent(s.rotation[k], s.translation[k], composite);
    }
    return m;
  }

  // The joints' acceleration under the joint torques `tau` (friction already
  // in them): M(q)^-1 (tau - C(q, v) v - g(q)), by the articulated-body
  // algorithm (three passes, no matrix of the joints' size to factor; a
  // joint's rotor inertia adds to its articulated inertia's pivot).
  Vector acceleration(const Parameters& pi, const Vector& q, const Vector& v, const Vector& tau) const noexcept {
    const State s = state(q, v, Vector::Zero(), serial_arm::Vec3::Zero());
    std::array<Mat6, N> inertia;  // articulated, of links j..N-1, in link j's frame
    std::array<Vec6, N> bias;     // its bias force
    std::array<Vec6, N> coriolis;  // v_j x S_j dq_j: link j's velocity-product acceleration
    for (int j = 0; j < N; ++j) {
      const auto k = static_cast<std::size_t>(j);
      inertia[k] = spatial_inertia(pi, j);
      bias[k] = cross_force(s.velocity[k], inertia[k] * s.velocity[k]);
      coriolis[k] = cross_motion(s.velocity[k], motion_subspace(j) * v(j));
    }
    std::array<Vec6, N> u_columns;  // I^A S
    Vector pivot, reduced;          // S^T I^A S + armature, tau - S^T p^A
    for (int j = N - 1; j >= 0; --j) {
      const auto k = static_cast<std::size_t>(j);
      const Vec6 subspace = motion_subspace(j);
      u_columns[k] = inertia[k] * subspace;
      pivot(j) = subspace.dot(u_columns[k]) + armature(pi, j);
      reduced(j) = tau(j) - subspace.dot(bias[k]);
      if (j == 0) break;
      const Mat6 passed = inertia[k] - u_columns[k] * u_columns[k].transpose() / pivot(j);
      const Vec6 passed_bias = bias[k] + passed * coriolis[k] + u_columns[k] * (reduced(j) / pivot(j));
      inertia[k - 1] += inertia_to_parent(s.rotation[k], s.translation[k], passed);
      bias[k - 1] += to_parent(s.rotation[k], s.translation[k], passed_bias);
    }
    Vector a;
    Vec6 parent = Vec6::Zero();
    parent.template head<3>() = -gravity_;
    for (int j = 0; j < N; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const Vec6 link = to_child(s.rotation[k], s.translation[k], parent) + coriolis[k];
      a(j) = (reduced(j) - u_columns[k].dot(link)) / pivot(j);
      parent = link + motion_subspace(j) * a(j);
    }
    return a;
  }

  const Joints& joints() const noexcept { return joints_; }
  const serial_arm::Vec3& gravity() const noexcept { return gravity_; }

 private:
  using Vec3 = serial_arm::Vec3;
  using Mat3 = serial_arm::Mat3;
  using Vec6 = serial_arm::Vec6;
  using LinkRegressor = serial_arm::LinkRegressor;
  using Mat6 = Eigen::Matrix<Real, 6, 6>;

  // Each link frame's pose in its parent's, spatial velocity and acceleration.
  struct State {
    std::array<Mat3, N> rotation;
    std::array<Vec3, N> translation;
    std::array<Vec6, N> velocity;
    std::array<Vec6, N> acceleration;
  };

  static Mat3 skew(const Vec3& x) noexcept {
    Mat3 m;
    m << 0.0, -x(2), x(1), x(2), 0.0, -x(0), -x(1), x(0), 0.0;
    return m;
  }

  // Rodrigues: the rotation by `angle` about the unit `axis`.
  static Mat3 turn(const Vec3& axis, Real angle) noexcept {
    const Mat3 k = skew(axis);
    return Mat3::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * (k * k);
  }

  // The motion vector u (at the parent's origin, in its coordinates) at the
  // child's origin in the child's coordinates.
  static Vec6 to_child(const Mat3& r, const Vec3& p, const Vec6& u) noexcept {
    Vec6 out;
    out.template head<3>() = r.transpose() * (u.template head<3>() + u.template tail<3>().cross(p));
    out.template tail<3>() = r.transpose() * u.template tail<3>();
    return out;
  }

  // The wrench f (at the child's origin, in its coordinates) at the parent's
  // origin in the parent's coordinates: the transpose of to_child.
  static Vec6 to_parent(const Mat3& r, const Vec3& p, const Vec6& f) noexcept {
    Vec6 out;
    out.template head<3>() = r * f.template head<3>();
    out.template tail<3>() = r * f.template tail<3>() + p.cross(out.template head<3>());
    return out;
  }

  // The child's spatial inertia about the parent's origin, in its coordinates:
  // X^T I X with X the motion transform to_child.
  static Mat6 inertia_to_parent(const Mat3& r, const Vec3& p, const Mat6& inertia) noexcept {
    Mat6 x = Mat6::Zero();
    x.template block<3, 3>(0, 0) = r.transpose();
    x.template block<3, 3>(0, 3) = -r.transpose() * skew(p);
    x.template block<3, 3>(3, 3) = r.transpose();
    return x.transpose() * inertia * x;
  }

  // Spatial force cross product u x* f.
  static Vec6 cross_force(const Vec6& u, const Vec6& f) noexcept {
    Vec6 out;
    out.template head<3>() = u.template tail<3>().cross(f.template head<3>());
    out.template tail<3>() =
        u.template head<3>().cross(f.template head<3>()) + u.template tail<3>().cross(f.template tail<3>());
    return out;
  }

  // Link j's spatial inertia about its frame's origin: [[m 1, -[h]x], [[h]x, I]], h = m c.
  static Mat6 spatial_inertia(const Parameters& pi, int j) noexcept {
    const int first = serial_arm::link_parameters * j;
    const Vec3 h(pi(first + 1), pi(first + 2), pi(first + 3));
    Mat3 inertia;
    inertia << pi(first + 4), pi(first + 5), pi(first + 7), pi(first + 5), pi(first + 6), pi(first + 8),
        pi(first + 7), pi(first + 8), pi(first + 9);
    Mat6 out;
    out.template block<3, 3>(0, 0) = pi(first) * Mat3::Identity();
    out.template block<3, 3>(0, 3) = -skew(h);
    out.template block<3, 3>(3, 0) = skew(h);
    out.template block<3, 3>(3, 3) = inertia;
    return out;
  }

  static Real armature(const Parameters& pi, int j) noexcept {
    return pi(serial_arm::link_parameters * N + serial_arm::joint_parameters * j + 2);
  }

  // Spatial motion cross product u x w.
  static Vec6 cross_motion(const Vec6& u, const Vec6& w) noexcept {
    Vec6 out;
    out.template head<3>() =
        u.template tail<3>().cross(w.template head<3>()) + u.template head<3>().cross(w.template tail<3>());
    out.template tail<3>() = u.template tail<3>().cross(w.template tail<3>());
    return out;
  }

  // v_i x S_i: the direction whose dot with H_i is dT/dq_i.
  auto kinetic_direction(const State& s) const noexcept {
    return [this, &s](int i) { return cross_motion(s.velocity[static_cast<std::size_t>(i)], motion_subspace(i)); };
  }

  Vec6 motion_subspace(int i) const noexcept {
    const SerialJoint& joint = joints_[static_cast<std::size_t>(i)];
    Vec6 s = Vec6::Zero();
    if (joint.prismatic) {
      s.template head<3>() = joint.axis;
    } else {
      s.template tail<3>() = joint.axis;
    }
    return s;
  }

  // The base does not move; a gravity field is an upward acceleration of it.
  State state(const Vector& q, const Vector& v, const Vector& a, const Vec3& gravity) const noexcept {
    State s;
    Vec6 parent_velocity = Vec6::Zero();
    Vec6 parent_acceleration = Vec6::Zero();
    parent_acceleration.template head<3>() = -gravity;
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const SerialJoint& joint = joints_[k];
      s.rotation[k] = joint.rotation;
      s.translation[k] = joint.translation;
      if (joint.prismatic) {
        s.translation[k] += joint.rotation * (joint.axis * q(i));
      } else {
        s.rotation[k] = joint.rotation * turn(joint.axis, q(i));
      }
      const Vec6 subspace = motion_subspace(i);
      s.velocity[k] = to_child(s.rotation[k], s.translation[k], parent_velocity) + subspace * v(i);
      s.acceleration[k] = to_child(s.rotation[k], s.translation[k], parent_acceleration) + subspace * a(i) +
                          cross_motion(s.velocity[k], subspace * v(i));
      parent_velocity = s.velocity[k];
      parent_acceleration = s.acceleration[k];
    }
    return s;
  }

  // L(w) with L(w) (I_xx, I_xy, I_yy, I_xz, I_yz, I_zz) = I w.
  static Eigen::Matrix<Real, 3, 6> inertia_map(const Vec3& w) noexcept {
    Eigen::Matrix<Real, 3, 6> l;
    l << w(0), w(1), 0.0, w(2), 0.0, 0.0,
         0.0, w(0), w(1), 0.0, w(2), 0.0,
         0.0, 0.0, 0.0, w(0), w(1), w(2);
    return l;
  }

  // Link j's wrench I a + v x* I v as a function of its parameters.
  LinkRegressor wrench_regressor(const State& s, int j) const noexcept {
    const auto k = static_cast<std::size_t>(j);
    const Vec3 v = s.velocity[k].template head<3>(), w = s.velocity[k].template tail<3>();
    const Vec3 a = s.acceleration[k].template head<3>(), alpha = s.acceleration[k].template tail<3>();
    const Mat3 sw = skew(w);
    LinkRegressor phi = LinkRegressor::Zero();
    phi.template block<3, 1>(0, 0) = a + w.cross(v);
    phi.template block<3, 3>(0, 1) = skew(alpha) + sw * sw;
    phi.template block<3, 3>(3, 1) = skew(v.cross(w) - a);
    phi.template block<3, 6>(3, 4) = inertia_map(alpha) + sw * inertia_map(w);
    return phi;
  }

  // Link j's momentum I v as a function of its parameters.
  LinkRegressor momentum_link_regressor(const State& s, int j) const noexcept {
    const auto k = static_cast<std::size_t>(j);
    const Vec3 v = s.velocity[k].template head<3>(), w = s.velocity[k].template tail<3>();
    LinkRegressor phi = LinkRegressor::Zero();
    phi.template block<3, 1>(0, 0) = v;
    phi.template block<3, 3>(0, 1) = skew(w);
    phi.template block<3, 3>(3, 1) = -skew(v);
    phi.template block<3, 6>(3, 4) = inertia_map(w);
    return phi;
  }

  using Links = std::array<LinkRegressor, N>;

  template <class LinkOf>
  static Links each_link(const LinkOf& link_of) noexcept {
    Links links;
    for (int j = 0; j < N; ++j) links[static_cast<std::size_t>(j)] = link_of(j);
    return links;
  }

  // Row i, link j >= i: direction(i) carried out to link j, dotted with link
  // j's regressor (the force transform's dual); links before i and the
  // joint columns: zero.
  template <class DirectionOf>
  void contract(const State& s, const Links& links, const DirectionOf& direction_of, Regressor& y) const noexcept {
    y.setZero();
    for (int i = 0; i < N; ++i) {
      Vec6 u = direction_of(i);
      for (int j = i; j < N; ++j) {
        const auto k = static_cast<std::size_t>(j);
        if (j > i) u = to_child(s.rotation[k], s.translation[k], u);
        y.template block<1, serial_arm::link_parameters>(i, serial_arm::link_parameters * j) = u.transpose() * links[k];
      }
    }
  }

  // The poses of `moving`, at rest, under gravity alone.
  State at_rest_under_gravity(const State& moving) const noexcept {
    State s = moving;
    Vec6 parent = Vec6::Zero();
    parent.template head<3>() = -gravity_;
    for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k) {
      s.velocity[k].setZero();
      s.acceleration[k] = to_child(s.rotation[k], s.translation[k], parent);
      parent = s.acceleration[k];
    }
    return s;
  }

  static void joint_columns(Regressor& y, int i, Real viscous, Real coulomb, Real armature) noexcept {
    const int first = serial_arm::link_parameters * N + serial_arm::joint_parameters * i;
    y(i, first) = viscous;
    y(i, first + 1) = coulomb;
    y(i, first + 2) = armature;
  }

  Joints joints_;
  serial_arm::Vec3 gravity_;
};

ANMPC_NAMESPACE_END
