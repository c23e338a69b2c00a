// voro++ 0.4.6, the reference of the lib/tess tests: every cell of a packing in the box
// [0,Lx]x[0,Ly]x[0,H], periodic in x and y, walls at z = 0 and H; radical (container_poly) or
// ordinary Voronoi.
#pragma once
#include <voro++/voro++.hh>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include "tess/tessellation.hpp"

namespace sizetopo::tess::testing {

/// Calls visit(particle index, cell) for every cell voro++ computes.
template <class Visit>
void for_each_voro_cell(const Input& in, double height, bool radical, Visit visit) {
    const int n = static_cast<int>(in.positions.size());
    const int blocks = std::max(1, static_cast<int>(std::cbrt(n / 5.0)));
    auto run = [&](auto& con) {
        voro::c_loop_all loop(con);
        voro::voronoicell_neighbor c;
        if (loop.start()) do {
                if (con.compute_cell(c, loop)) visit(static_cast<std::size_t>(loop.pid()), c);
            } while (loop.inc());
    };
    if (radical) {
        voro::container_poly con(0, in.box.x(), 0, in.box.y(), 0, height, blocks, blocks, blocks, true, true, false, 8);
        for (int i = 0; i < n; ++i) con.put(i, in.positions[i].x(), in.positions[i].y(), in.positions[i].z(), in.radii[i]);
        run(con);
    } else {
        voro::container con(0, in.box.x(), 0, in.box.y(), 0, height, blocks, blocks, blocks, true, true, false, 8);
        for (int i = 0; i < n; ++i) con.put(i, in.positions[i].x(), in.positions[i].y(), in.positions[i].z());
        run(con);
    }
}

}  // namespace sizetopo::tess::testing
