// Tessellation backends (navigation map, radical): how a neighbouring sphere becomes a Site.
#pragma once
#include <string>
#include <vector>
#include "tess/site.hpp"

namespace sizetopo::tess {

/// One tessellation = one rule mapping a neighbour sphere to its direction-space site. The
/// cell engine (cell_solver.hpp) and the driver (tessellation.hpp) are shared by every backend.
/// A new backend is one file defining a Backend plus one line in backends.cpp.
struct Backend {
    const char* name;
    const char* description;
    /// Site of sphere j (centre offset d = c_j - c_i, radii r_i, r_j) for the cell of i.
    /// Returns false when the centre c_i is not inside its own cell with respect to j (one
    /// sphere contains the other for the navigation map); the driver reports it as bad data.
    bool (*sphere_site)(const Vec3& d, double r_i, double r_j, Site& out);
    /// A lower bound of closest_distance() over every sphere with |d| >= distance and
    /// r_j <= r_max: spheres beyond `distance` cannot touch a cell whose farthest point is nearer.
    double (*closest_distance_bound)(double distance, double r_i, double r_max);
    /// Whether the floor can be an object (the set Voronoi region of the plane z = 0).
    bool supports_floor_object;
};

/// The backend called `name`; throws a usage error listing the known names otherwise.
const Backend& find_backend(const std::string& name);
/// Names of every registered backend, in registry order.
std::vector<std::string> backend_names();

}  // namespace sizetopo::tess
