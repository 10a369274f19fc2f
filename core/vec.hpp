#pragma once
// The vocabulary every library shares: vectors and particle indices.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>

namespace soilbin {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;

}  // namespace soilbin
