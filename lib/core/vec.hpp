// Small geometric types shared by every library folder.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace sizetopo {
using Vec3 = Eigen::Vector3d;
}
