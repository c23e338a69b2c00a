// The tessellation driver: candidate sites per cell from a periodic cell list, growth of the
// search until proven sufficient, OpenMP over cells (docs/tessellation-method.md, section 4).
#include "tess/tessellation.hpp"
#include <omp.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include "core/error.hpp"
#include "tess/backend.hpp"
#include "tess/cell_solver.hpp"

namespace sizetopo::tess {
namespace {

constexpr double pi = std::numbers::pi;
// Faces whose area is below this fraction of the cell's surface are degeneracies (an edge or a
// vertex shared by several cells, as in lattices), not faces.
constexpr double degenerate_face_fraction = 1e-11;
// Sites farther than this factor times the sampled cell radius are left out of the triangulation;
// the final check puts them back if the exact farthest point says they might matter.
constexpr double prune_factor = 1.15;
constexpr double growth = 1.6;
// First search radius beyond r_i + r_max, in mean radii.
constexpr double initial_margin = 4.0;

/// What a site of a cell stands for.
struct SiteMeta {
    SiteKind kind;
    std::int64_t particle = -1;
    std::array<std::int32_t, 3> shift{0, 0, 0};
    double centre_distance = 0.0;  // |D| (scaled), spheres only
    double closest = 0.0;          // closest approach of the site's face, 1 / (|a| + b)
};

/// Uniform grid over the (scaled, wrapped) centres.
struct CellList {
    std::array<int, 3> n{1, 1, 1};
    Vec3 origin = Vec3::Zero(), size = Vec3::Ones();
    std::vector<int> start;  // CSR over grid cells
    std::vector<int> items;
    int index(int x, int y, int z) const { return (z * n[1] + y) * n[0] + x; }
};

std::string describe(std::int64_t i) { return "sphere " + std::to_string(i); }

/// Fibonacci directions on the unit sphere (quasi-uniform), for the first estimate of a cell's size.
std::vector<Vec3> sample_directions(int count) {
    std::vector<Vec3> dirs;
    const double golden = pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
        const double z = 1.0 - (2.0 * k + 1.0) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        dirs.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
    }
    return dirs;
}

/// Everything one thread needs to build and solve cells.
struct Worker {
    CellSolver solver;
    std::vector<Site> gathered, used;
    std::vector<SiteMeta> gathered_meta, used_meta;
    std::vector<double> h_max;  // per sampling direction
    std::vector<int> order;
};

struct FaceOut {
    std::int64_t neighbour;
    std::array<std::int32_t, 3> shift;
    double area, gap, solid_angle, volume;
};

struct CellOut {
    double volume = 0.0, max_distance = 0.0, wall_area = 0.0;
    std::int32_t status = 0;
    std::vector<FaceOut> faces;
    std::string error;
};

class Driver {
public:
    Driver(const Input& in, const Options& opt, const std::string& where)
        : opt_(opt), where_(where), backend_(find_backend(opt.method)) {
        validate_and_scale(in);
        build_cell_list();
        for (const Vec3& d : sample_directions(128)) {
            dir_x_.push_back(d.x());
            dir_y_.push_back(d.y());
            dir_z_.push_back(d.z());
        }
    }

    Result run() {
        const std::int64_t n = static_cast<std::int64_t>(pos_.size());
        std::vector<CellOut> cells(static_cast<std::size_t>(n));
        const int threads = opt_.threads > 0 ? opt_.threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
        {
            Worker worker;
#pragma omp for schedule(dynamic, 16)
            for (std::int64_t i = 0; i < n; ++i) {
                try {
                    solve_cell(static_cast<int>(i), worker, cells[static_cast<std::size_t>(i)]);
                } catch (const std::exception& e) {
                    cells[static_cast<std::size_t>(i)].error = e.what();
                }
            }
        }
        for (const CellOut& c : cells)
            if (!c.error.empty()) data_error(where_, c.error);
        return assemble(cells);
    }

private:
    const Options& opt_;
    std::string where_;
    const Backend& backend_;
    double scale_ = 1.0;  // mean radius: internal lengths are in units of it
    std::vector<Vec3> pos_;  // scaled, wrapped into the box on periodic axes
    std::vector<std::array<std::int32_t, 3>> wrap_;  // original = wrapped - wrap * box
    std::vector<double> rad_;
    std::vector<double> orig_radius_;
    Vec3 box_ = Vec3::Zero();
    std::array<bool, 3> periodic_{};
    double r_max_ = 0.0;
    double top_ = std::numeric_limits<double>::quiet_NaN();  // scaled top plane (clip or open)
    bool top_is_clip_ = false;
    double search_limit_ = 0.0;
    CellList grid_;
    std::vector<double> dir_x_, dir_y_, dir_z_;  // sampling directions

    void validate_and_scale(const Input& in) {
        const std::size_t n = in.positions.size();
        if (n == 0) data_error(where_, "the packing has no spheres");
        if (in.radii.size() != n)
            data_error(where_, "radius has " + std::to_string(in.radii.size()) + " entries for " + std::to_string(n) + " positions");
        if (opt_.floor == Floor::object && !backend_.supports_floor_object)
            usage_error(std::string("--floor object is not defined for --method ") + backend_.name);
        if (!(opt_.area_threshold >= 0.0 && opt_.area_threshold < 1.0))
            usage_error("--area-threshold must be in [0, 1)");
        periodic_ = in.periodic;
        double sum_r = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& p = in.positions[i];
            if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
                data_error(where_ + ": position", describe(i) + " has a non-finite coordinate");
            if (!std::isfinite(in.radii[i]) || !(in.radii[i] > 0.0))
                data_error(where_ + ": radius", describe(i) + " has radius " + std::to_string(in.radii[i]) + ", expected a finite value > 0");
            sum_r += in.radii[i];
            r_max_ = std::max(r_max_, in.radii[i]);
        }
        for (int ax = 0; ax < 3; ++ax) {
            const bool walls = ax < 2 && !periodic_[ax];
            if ((periodic_[ax] || walls) && !(std::isfinite(in.box[ax]) && in.box[ax] > 0.0))
                data_error(where_ + ": box", std::string("edge ") + "xyz"[ax] + " must be finite and > 0, found " + std::to_string(in.box[ax]));
            if (periodic_[ax] && in.box[ax] <= 2.0 * r_max_)
                data_error(where_ + ": box", std::string("periodic edge ") + "xyz"[ax] + " = " + std::to_string(in.box[ax]) +
                                                 " is not longer than the largest sphere diameter " + std::to_string(2.0 * r_max_) +
                                                 ": a sphere would overlap its own periodic image");
        }
        scale_ = sum_r / static_cast<double>(n);
        r_max_ /= scale_;
        box_ = in.box / scale_;
        pos_.resize(n);
        wrap_.resize(n);
        rad_.resize(n);
        orig_radius_ = in.radii;
        double z_top = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) {
            rad_[i] = in.radii[i] / scale_;
            Vec3 p = in.positions[i] / scale_;
            for (int ax = 0; ax < 3; ++ax) {
                if (periodic_[ax]) {
                    const double k = std::floor(p[ax] / box_[ax]);
                    p[ax] -= k * box_[ax];
                    if (p[ax] >= box_[ax]) { p[ax] -= box_[ax]; wrap_[i][ax] = static_cast<std::int32_t>(-k - 1); }
                    else wrap_[i][ax] = static_cast<std::int32_t>(-k);
                } else if (ax < 2 && !(p[ax] > 0.0 && p[ax] < box_[ax])) {
                    data_error(where_ + ": position", describe(i) + std::string(" has its centre outside the walls of the non-periodic ") + "xyz"[ax] + " axis");
                }
            }
            pos_[i] = p;
            z_top = std::max(z_top, p.z() + rad_[i]);
            if (!periodic_[2]) {
                if (opt_.floor == Floor::clip && !(p.z() > 0.0))
                    data_error(where_ + ": position", describe(i) + " has its centre at or below the floor z = 0");
                if (opt_.floor == Floor::object && !(p.z() + rad_[i] > 0.0))
                    data_error(where_ + ": position", describe(i) + " lies entirely below the floor z = 0");
            }
        }
        if (!periodic_[2]) {
            if (std::isfinite(opt_.top_clip)) {
                top_ = opt_.top_clip / scale_;
                top_is_clip_ = true;
                for (std::size_t i = 0; i < n; ++i)
                    if (!(pos_[i].z() < top_))
                        data_error(where_ + ": position", describe(i) + " has its centre at or above the top clip plane z = " + std::to_string(opt_.top_clip));
            } else {
                // The free top: an internal plane one mean diameter above the highest sphere top.
                // Cells reaching it are reported unbounded.
                top_ = z_top + 2.0;
            }
        }
        // No cell can need a search radius beyond this (a box diagonal plus margins).
        double extent = 0.0;
        for (int ax = 0; ax < 3; ++ax) extent += std::pow(ax == 2 && !periodic_[2] ? top_ : box_[ax], 2);
        search_limit_ = 4.0 * std::sqrt(extent) + 4.0 * r_max_ + 10.0;
    }

    void build_cell_list() {
        const double cell = 2.0;  // one mean diameter
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vec3& p : pos_) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
        for (int ax = 0; ax < 3; ++ax) {
            if (periodic_[ax]) {
                grid_.origin[ax] = 0.0;
                grid_.n[ax] = std::max(1, static_cast<int>(std::floor(box_[ax] / cell)));
                grid_.size[ax] = box_[ax] / grid_.n[ax];
            } else {
                grid_.origin[ax] = lo[ax];
                const double span = hi[ax] - lo[ax];
                grid_.n[ax] = std::max(1, std::min(4096, static_cast<int>(std::floor(span / cell)) + 1));
                grid_.size[ax] = span > 0.0 ? span / grid_.n[ax] : cell;
            }
        }
        const std::size_t n_cells = static_cast<std::size_t>(grid_.n[0]) * grid_.n[1] * grid_.n[2];
        std::vector<int> count(n_cells + 1, 0), cell_of(pos_.size());
        for (std::size_t i = 0; i < pos_.size(); ++i) {
            int c[3];
            for (int ax = 0; ax < 3; ++ax)
                c[ax] = std::clamp(static_cast<int>(std::floor((pos_[i][ax] - grid_.origin[ax]) / grid_.size[ax])), 0, grid_.n[ax] - 1);
            cell_of[i] = grid_.index(c[0], c[1], c[2]);
            ++count[static_cast<std::size_t>(cell_of[i]) + 1];
        }
        for (std::size_t k = 1; k <= n_cells; ++k) count[k] += count[k - 1];
        grid_.start = count;
        grid_.items.resize(pos_.size());
        for (std::size_t i = 0; i < pos_.size(); ++i) grid_.items[static_cast<std::size_t>(count[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<int>(i);
    }

    void add_wall(Worker& w, SiteKind kind, const Vec3& a, double b) {
        Site s;
        s.a = a;
        s.b = b;
        w.gathered.push_back(s);
        SiteMeta meta{kind};
        meta.closest = s.closest_distance();
        w.gathered_meta.push_back(meta);
    }

    /// Sites of cell i: infinity, walls, spheres with centre distance < cutoff.
    void gather(int i, double cutoff, Worker& w) {
        w.gathered.clear();
        w.gathered_meta.clear();
        add_wall(w, SiteKind::infinity, Vec3::Zero(), 0.0);
        const Vec3& p = pos_[static_cast<std::size_t>(i)];
        const double r = rad_[static_cast<std::size_t>(i)];
        for (int ax = 0; ax < 2; ++ax)
            if (!periodic_[ax]) {
                add_wall(w, SiteKind::side_wall, -Vec3::Unit(ax) / p[ax], 0.0);
                add_wall(w, SiteKind::side_wall, Vec3::Unit(ax) / (box_[ax] - p[ax]), 0.0);
            }
        if (!periodic_[2]) {
            // docs/tessellation-method.md, section 1: clip plane z = 0: a = (0,0,-1/z_i), b = 0; floor as
            // an object: a = (0,0,-1)/(z_i + r_i), b = 1/(z_i + r_i); plane z = H: a = (0,0,1/(H - z_i)).
            if (opt_.floor == Floor::clip) add_wall(w, SiteKind::floor, Vec3(0, 0, -1.0 / p.z()), 0.0);
            else add_wall(w, SiteKind::floor, Vec3(0, 0, -1.0 / (p.z() + r)), 1.0 / (p.z() + r));
            add_wall(w, SiteKind::top, Vec3(0, 0, 1.0 / (top_ - p.z())), 0.0);
        }
        int lo[3], hi[3];
        for (int ax = 0; ax < 3; ++ax) {
            double first = std::floor((p[ax] - cutoff - grid_.origin[ax]) / grid_.size[ax]);
            double last = std::floor((p[ax] + cutoff - grid_.origin[ax]) / grid_.size[ax]);
            if (!periodic_[ax]) { first = std::max(first, 0.0); last = std::min(last, grid_.n[ax] - 1.0); }
            lo[ax] = static_cast<int>(first);
            hi[ax] = static_cast<int>(last);
        }
        const double cutoff2 = cutoff * cutoff;
        for (int gz = lo[2]; gz <= hi[2]; ++gz)
            for (int gy = lo[1]; gy <= hi[1]; ++gy)
                for (int gx = lo[0]; gx <= hi[0]; ++gx) {
                    const int g[3] = {gx, gy, gz};
                    int wrapped[3];
                    std::array<std::int32_t, 3> shift{0, 0, 0};
                    Vec3 offset = Vec3::Zero();
                    for (int ax = 0; ax < 3; ++ax) {
                        const int nn = grid_.n[ax];
                        const int q = g[ax] >= 0 ? g[ax] / nn : -((-g[ax] + nn - 1) / nn);
                        wrapped[ax] = g[ax] - q * nn;
                        shift[ax] = q;
                        offset[ax] = q * box_[ax];
                    }
                    const int cell = grid_.index(wrapped[0], wrapped[1], wrapped[2]);
                    for (int s = grid_.start[static_cast<std::size_t>(cell)]; s < grid_.start[static_cast<std::size_t>(cell) + 1]; ++s) {
                        const int j = grid_.items[static_cast<std::size_t>(s)];
                        if (j == i && shift[0] == 0 && shift[1] == 0 && shift[2] == 0) continue;
                        const Vec3 d = pos_[static_cast<std::size_t>(j)] + offset - p;
                        const double d2 = d.squaredNorm();
                        if (d2 >= cutoff2) continue;
                        Site site;
                        if (!backend_.sphere_site(d, r, rad_[static_cast<std::size_t>(j)], site)) {
                            std::ostringstream msg;
                            msg << describe(i) << " and " << describe(j) << ": centre distance " << std::sqrt(d2) * scale_
                                << " with radii " << orig_radius_[static_cast<std::size_t>(i)] << " and " << orig_radius_[static_cast<std::size_t>(j)]
                                << (opt_.method == "navigation" ? ": one sphere contains the other (centre distance <= radius difference), the navigation map is undefined"
                                                                : ": the overlap puts the centre outside its own radical cell");
                            throw std::runtime_error(msg.str());
                        }
                        w.gathered.push_back(site);
                        SiteMeta meta{SiteKind::sphere, j, shift, std::sqrt(d2), site.closest_distance()};
                        w.gathered_meta.push_back(meta);
                    }
                }
    }

    /// Farthest boundary distance over the sampled directions; infinite if one is uncovered.
    /// Sites outer, directions inner (structure of arrays) so that the compiler vectorises it.
    double sampled_radius(const std::vector<Site>& sites, Worker& w) const {
        const std::size_t nd = dir_x_.size();
        w.h_max.assign(nd, 0.0);
        double* h = w.h_max.data();
        const double *dx = dir_x_.data(), *dy = dir_y_.data(), *dz = dir_z_.data();
        for (const Site& s : sites) {
            const double ax = s.a.x(), ay = s.a.y(), az = s.a.z(), b = s.b;
            for (std::size_t d = 0; d < nd; ++d) {
                const double v = ax * dx[d] + ay * dy[d] + az * dz[d] + b;
                h[d] = v > h[d] ? v : h[d];
            }
        }
        double lowest = std::numeric_limits<double>::infinity();
        for (std::size_t d = 0; d < nd; ++d) lowest = std::min(lowest, h[d]);
        return lowest > 0.0 ? 1.0 / lowest : std::numeric_limits<double>::infinity();
    }

    /// True (and `out` an unbounded cell without faces) when the search must go beyond max_reach;
    /// throws when it would leave a closed box, which cannot happen for a valid cell.
    bool beyond_reach(int i, double cutoff, CellOut& out) const {
        if (cutoff > rad_[static_cast<std::size_t>(i)] + r_max_ + opt_.max_reach) {
            out = CellOut{};
            out.status = status_unbounded;
            out.volume = std::numeric_limits<double>::quiet_NaN();
            out.max_distance = std::numeric_limits<double>::infinity();
            return true;
        }
        if (cutoff > search_limit_) throw std::runtime_error(describe(i) + ": the cell does not close within the box (internal error)");
        return false;
    }

    void solve_cell(int i, Worker& w, CellOut& out) {
        const double r = rad_[static_cast<std::size_t>(i)];
        double cutoff = r + r_max_ + initial_margin;
        gather(i, cutoff, w);
        double estimate = sampled_radius(w.gathered, w);
        while (!std::isfinite(estimate)) {  // some sampled direction is not closed yet
            cutoff *= growth;
            if (beyond_reach(i, cutoff, out)) return;
            gather(i, cutoff, w);
            estimate = sampled_radius(w.gathered, w);
        }
        double keep_radius = prune_factor * estimate;
        bool need_solve = true;
        for (int round = 0;; ++round) {
            if (round > 64) throw std::runtime_error(describe(i) + ": the candidate search did not converge (internal error)");
            if (need_solve) {
                select(w, keep_radius);
                w.solver.solve(w.used, opt_.all_pairs ? CellSolver::Pairs::all : CellSolver::Pairs::triangulation);
                need_solve = false;
            }
            if (w.solver.open()) {  // pruned too hard, or the gathered sites do not close the cell
                keep_radius *= 2.0;
                if (keep_radius > cutoff) {
                    cutoff *= growth;
                    if (beyond_reach(i, cutoff, out)) return;
                    gather(i, cutoff, w);
                }
                need_solve = true;
                continue;
            }
            const double far = w.solver.max_distance() * (1.0 + 1e-12);
            // Spheres beyond the cutoff have closest_distance >= bound: if that is below the farthest
            // cell point, search farther. Only sites that come within `far` can change the cell.
            if (backend_.closest_distance_bound(cutoff, r, r_max_) <= far) {
                const double old_cutoff = cutoff;
                cutoff = std::max(cutoff * growth, 2.0 * far - r + r_max_ + 1e-9);
                if (beyond_reach(i, cutoff, out)) return;
                gather(i, cutoff, w);
                for (std::size_t k = 0; k < w.gathered.size(); ++k)
                    if (w.gathered_meta[k].kind == SiteKind::sphere && w.gathered_meta[k].centre_distance >= old_cutoff &&
                        w.gathered_meta[k].closest <= far) {
                        need_solve = true;
                        break;
                    }
                if (need_solve) keep_radius = std::max(keep_radius, far * 1.05);
                continue;
            }
            // Every gathered site left out of the solve must stay beyond the farthest point.
            bool missing = false;
            for (std::size_t k = 1; k < w.gathered.size() && !missing; ++k)
                missing = w.gathered_meta[k].closest > keep_radius && w.gathered_meta[k].closest <= far;
            if (!missing) break;
            keep_radius = far * 1.05;
            need_solve = true;
        }
        record(i, w, out);
    }

    /// The gathered sites whose closest point is within keep_radius (and the infinity site).
    /// Nearest faces first: the triangulation is then built from the sites that matter, and the
    /// far ones mostly arrive hidden.
    void select(Worker& w, double keep_radius) const {
        w.order.clear();
        for (std::size_t k = 1; k < w.gathered.size(); ++k)
            if (w.gathered_meta[k].closest <= keep_radius) w.order.push_back(static_cast<int>(k));
        std::sort(w.order.begin(), w.order.end(), [&](int x, int y) {
            const double cx = w.gathered_meta[static_cast<std::size_t>(x)].closest, cy = w.gathered_meta[static_cast<std::size_t>(y)].closest;
            return cx != cy ? cx < cy : x < y;
        });
        w.used.assign(1, w.gathered[0]);
        w.used_meta.assign(1, w.gathered_meta[0]);
        for (int k : w.order) {
            w.used.push_back(w.gathered[static_cast<std::size_t>(k)]);
            w.used_meta.push_back(w.gathered_meta[static_cast<std::size_t>(k)]);
        }
    }

    void record(int i, const Worker& w, CellOut& out) const {
        const CellAccumulator& acc = w.solver.faces();
        const std::size_t m = w.used.size();
        double surface = 0.0;
        for (std::size_t k = 0; k < m; ++k) surface += acc.has_arc[k] ? std::abs(acc.area[k]) : 0.0;
        const double s2 = scale_ * scale_, s3 = s2 * scale_;
        out.volume = w.solver.volume() * s3;
        out.max_distance = w.solver.max_distance() * scale_;
        out.status = 0;
        out.wall_area = 0.0;
        out.faces.clear();
        const std::array<std::int32_t, 3>& wrap_i = wrap_[static_cast<std::size_t>(i)];
        for (std::size_t k = 0; k < m; ++k) {
            if (!acc.has_arc[k] || !(acc.area[k] > degenerate_face_fraction * surface)) continue;
            const SiteMeta& meta = w.used_meta[k];
            switch (meta.kind) {
                case SiteKind::infinity: break;  // cannot happen for a solved cell
                case SiteKind::floor: out.status |= status_touches_floor; out.wall_area += acc.area[k] * s2; break;
                case SiteKind::top:
                    out.status |= top_is_clip_ ? status_touches_top : status_unbounded;
                    out.wall_area += acc.area[k] * s2;
                    break;
                case SiteKind::side_wall: out.status |= status_touches_wall; out.wall_area += acc.area[k] * s2; break;
                case SiteKind::sphere: {
                    if (opt_.area_threshold > 0.0 && acc.area[k] < opt_.area_threshold * surface) break;
                    const std::size_t j = static_cast<std::size_t>(meta.particle);
                    FaceOut f;
                    f.neighbour = meta.particle;
                    for (int ax = 0; ax < 3; ++ax) f.shift[ax] = wrap_[j][ax] + meta.shift[ax] - wrap_i[ax];
                    f.area = acc.area[k] * s2;
                    f.solid_angle = acc.solid_angle[k];
                    f.volume = acc.cone_volume[k] * s3;
                    f.gap = (meta.centre_distance - rad_[static_cast<std::size_t>(i)] - rad_[j]) * scale_;
                    out.faces.push_back(f);
                    break;
                }
            }
        }
        std::sort(out.faces.begin(), out.faces.end(), [](const FaceOut& a, const FaceOut& b) {
            return a.neighbour != b.neighbour ? a.neighbour < b.neighbour : a.shift < b.shift;
        });
        if (out.status & status_unbounded) { out.volume = std::numeric_limits<double>::quiet_NaN(); out.max_distance = std::numeric_limits<double>::infinity(); }
    }

    Result assemble(const std::vector<CellOut>& cells) const {
        Result res;
        const std::size_t n = cells.size();
        res.volume.resize(n);
        res.phi_local.resize(n);
        res.status.resize(n);
        res.max_distance.resize(n);
        res.wall_area.resize(n);
        res.neighbour_offsets.assign(n + 1, 0);
        for (std::size_t i = 0; i < n; ++i) res.neighbour_offsets[i + 1] = res.neighbour_offsets[i] + static_cast<std::int64_t>(cells[i].faces.size());
        const std::size_t k_total = static_cast<std::size_t>(res.neighbour_offsets[n]);
        res.neighbours.reserve(k_total);
        res.image_shift.reserve(k_total);
        res.face_area.reserve(k_total);
        res.gap.reserve(k_total);
        res.face_solid_angle.reserve(k_total);
        res.face_volume.reserve(k_total);
        for (std::size_t i = 0; i < n; ++i) {
            const CellOut& c = cells[i];
            res.volume[i] = c.volume;
            const double r = orig_radius_[i];
            res.phi_local[i] = 4.0 / 3.0 * pi * r * r * r / c.volume;
            res.status[i] = c.status;
            res.max_distance[i] = c.max_distance;
            res.wall_area[i] = c.wall_area;
            for (const FaceOut& f : c.faces) {
                res.neighbours.push_back(f.neighbour);
                res.image_shift.push_back(f.shift);
                res.face_area.push_back(f.area);
                res.gap.push_back(f.gap);
                res.face_solid_angle.push_back(f.solid_angle);
                res.face_volume.push_back(f.volume);
            }
        }
        if (!top_is_clip_ && !periodic_[2]) res.open_top_height = top_ * scale_;
        return res;
    }
};

}  // namespace

Result tessellate(const Input& input, const Options& options, const std::string& where) {
    Driver driver(input, options, where);
    return driver.run();
}

}  // namespace sizetopo::tess
