// Vec3 by name only, for headers that pass it by reference or in std::vector and need not
// parse Eigen (a few seconds of every translation unit that includes it). Vec3 here and in
// core/vec.hpp is the same type: Eigen::Vector3d is Matrix<double, 3, 1, 0, 3, 1> (Options 0 =
// column-major, auto-aligned; Eigen/src/Core/util/ForwardDeclarations.h). Include core/vec.hpp
// wherever a Vec3 is made, read or stored by value.
#pragma once

namespace Eigen {
template <typename Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
class Matrix;
}  // namespace Eigen

namespace sizetopo {
using Vec3 = Eigen::Matrix<double, 3, 1, 0, 3, 1>;
}  // namespace sizetopo
