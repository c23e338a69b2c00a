// Bed top, exact slab volumes, bulk φ and Z.
#include "deposit/bulk_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sizetopo::deposit {

double sphere_slab_volume(double z, double r, double lo, double hi) {
    const double a = std::max(lo, z - r) - z, b = std::min(hi, z + r) - z;  // relative to the centre
    if (b <= a) return 0.0;
    // ∫_a^b π(r² − u²) du = π[r²u − u³/3]_a^b
    return std::numbers::pi * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
}

double bed_top(const std::vector<Vec3>& position, const std::vector<double>& radius, double lx, double ly,
               const std::vector<char>* in_bed) {
    if (position.empty()) return 0.0;
    double r_mean = 0;
    for (double r : radius) r_mean += r;
    r_mean /= double(radius.size());
    const int nx = std::max(1, int(lx / (2 * r_mean))), ny = std::max(1, int(ly / (2 * r_mean)));
    std::vector<double> top(std::size_t(nx) * ny, -1.0);
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (in_bed && !(*in_bed)[i]) continue;
        const int ix = std::clamp(int(position[i].x() / lx * nx), 0, nx - 1);
        const int iy = std::clamp(int(position[i].y() / ly * ny), 0, ny - 1);
        auto& t = top[std::size_t(iy) * nx + ix];
        t = std::max(t, position[i].z() + radius[i]);
    }
    double sum = 0;
    int filled = 0;
    for (double t : top)
        if (t >= 0) { sum += t; ++filled; }
    return filled ? sum / filled : 0.0;
}

BulkMeasure measure_bulk(const std::vector<Vec3>& position, const std::vector<double>& radius, double lx,
                         double ly, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                         const std::vector<double>& overlap, double margin) {
    BulkMeasure m;
    std::vector<char> in_bed(position.size(), 0);
    for (std::size_t i = 0; i < position.size(); ++i) in_bed[i] = position[i].z() - radius[i] <= 0.01 * radius[i];
    for (const auto& [i, j] : pairs) in_bed[i] = in_bed[j] = 1;
    m.bed_top = bed_top(position, radius, lx, ly, &in_bed);
    m.slab_low = margin;
    m.slab_high = m.bed_top - margin;
    if (m.slab_high <= m.slab_low) {
        m.phi = m.z_mean = m.neck_mean = std::numeric_limits<double>::quiet_NaN();
        return m;
    }
    double solid = 0;
    for (std::size_t i = 0; i < position.size(); ++i)
        solid += sphere_slab_volume(position[i].z(), radius[i], m.slab_low, m.slab_high);
    m.phi = solid / (lx * ly * (m.slab_high - m.slab_low));
    std::vector<int> contacts(position.size(), 0), necks(position.size(), 0);
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        auto& count = overlap[c] >= 0 ? contacts : necks;
        ++count[pairs[c].first];
        ++count[pairs[c].second];
    }
    double z_sum = 0, neck_sum = 0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        const double z = position[i].z();
        if (z < m.slab_low || z > m.slab_high) continue;
        ++m.bulk_particles;
        z_sum += contacts[i];
        neck_sum += necks[i];
        if (contacts[i] + necks[i] == 0) ++m.without_contact;
    }
    if (m.bulk_particles > 0) {
        m.empty = false;
        m.z_mean = z_sum / double(m.bulk_particles);
        m.neck_mean = neck_sum / double(m.bulk_particles);
    } else {
        m.phi = m.z_mean = m.neck_mean = std::numeric_limits<double>::quiet_NaN();
    }
    return m;
}

}  // namespace sizetopo::deposit
