// Fixed-size vector types shared by every stage of the core.
#pragma once

#include <Eigen/Core>

namespace anmpc {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;

}  // namespace anmpc
