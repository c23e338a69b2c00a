// Small geometric types shared by every library folder.
#pragma once
#include <Eigen/Core>

namespace sizetopo {
using Vec3 = Eigen::Vector3d;
}
