#pragma once
// Vector types shared by every component. Positions are double (DEM overlaps need them, see
// DESIGN.md "Positions in double"); per-particle velocities and normals are float.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace blocksph {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3d;

}  // namespace blocksph
