// The modified granocentric model of Liu, Chen, Wu & Li (arXiv:1805.12391, Results, steps
// (i)-(vii), Eqs. 4-7): one local cell from the size distribution, Omega*_tot, p_c, z_min and the
// gap law. The open choices carry the recommended defaults of granocentric.md §5.
#pragma once
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <vector>
#include "core/rng.hpp"
#include "core/size_distribution.hpp"
#include "model/gap_law.hpp"
#include "model/ziggurat.hpp"

namespace sizetopo::model {

/// Step (v), "half the time, the next potential neighbour is also included" (granocentric.md §5, item 8).
enum class IncludeNext { random, never, always };
/// Step (vi), how 4 pi - Omega_tot is given to the cones (§5, item 10).
enum class Redistribution { proportional, equal, none };
/// Step (iii), whether d_s is absolute or scales with the pair's mean radius (§5, item 3).
enum class GapScaling { absolute, pair };

IncludeNext parse_include_next(const std::string& s);
Redistribution parse_redistribution(const std::string& s);
GapScaling parse_gap_scaling(const std::string& s);
std::string to_string(IncludeNext v);
std::string to_string(Redistribution v);
std::string to_string(GapScaling v);

/// The model's parameters. Lengths in r_p0, solid angles in steradians.
struct ModelParams {
    SizeDistribution sizes;                       ///< step (i): P(r_p), also for the centre
    double omega_star = 2.2 * std::numbers::pi;   ///< Omega*_tot, in (0, 4 pi]
    double p_c = 0.3;                             ///< step (ii): contact probability, in [0, 1]
    int z_min = 2;                                ///< step (ii): first z_min potential neighbours forced to contact
    std::string gap = "rayleigh:1.28";            ///< step (iii): gap law spec (see gap_law.hpp)
    int max_neighbours = 0;                       ///< step (i)'s m; 0 = draw until Omega* is passed (default)
    IncludeNext include_next = IncludeNext::random;
    Redistribution redistribution = Redistribution::proportional;
    GapScaling gap_scaling = GapScaling::absolute;

    /// Usage error for p_c outside [0, 1], Omega* outside (0, 4 pi], z_min < 0, m < 0, bad sizes.
    void validate() const;
    /// One line, e.g. "lognormal sigma=0.4 ... omega*=2.2pi p_c=0.3 z_min=2 gap=rayleigh:1.28".
    std::string describe() const;
};

/// One local cell.
struct Cell {
    double r_c = 0;        ///< centre radius / r_p0
    double omega_tot = 0;  ///< sum of the n_b neighbours' solid angles (Eq. 4), sr
    double v_c = 0;        ///< cell volume / r_p0^3 (Eq. 7 summed); +inf when not valid
    double phi_local = 0;  ///< (4/3) pi r_c^3 / V_c; 0 when not valid
    int n_b = 0;           ///< neighbour number
    int z = 0;             ///< contacts among the n_b neighbours
    bool valid = true;     ///< false: a cone passes the sheet's asymptote (V_c infinite, §5 item 11)
    bool saturated = false;///< the m = max_neighbours potential neighbours did not reach Omega*
};

/// Per-thread working memory of the fast path (grows to the largest n_b seen, then stays).
struct CellScratch {
    std::vector<double> r_p, d_s, omega;
    void grow(std::size_t n);
};

/// One random stream of cells: the engine, the fast (ziggurat) size sampler, and a buffer of
/// pre-drawn potential neighbours. A potential neighbour's radius, contact uniform and gap do
/// not depend on the centre (gaps are absolute), so they form one i.i.d. sequence that
/// successive cells consume in order; drawing it in batches lets the CPU overlap the draws.
struct CellStream {
    CellStream(const SizeDistribution& sizes, std::uint64_t seed, std::uint64_t stream)
        : rng(seed, stream), size(sizes) {}
    Rng rng;
    FastSizeSampler size;
    static constexpr std::size_t batch = 256;
    double radius[batch], uniform[batch], gap[batch];
    std::size_t next = 0, filled = 0;  ///< the unconsumed neighbours are [next, filled)
};

/// The model, ready to draw cells. Thread-safe: cell() only reads the model.
class Granocentric {
public:
    explicit Granocentric(const ModelParams& p);
    const ModelParams& params() const { return p_; }
    const GapLaw& gap_law() const { return *gap_; }

    /// One cell (the fast path): r_c from the stream; then potential neighbours j = 0, 1, ...
    /// taken in order from the stream's neighbour sequence (radius; contact when j < z_min or
    /// its uniform <= p_c; its gap used only when not in contact) until the running sum of
    /// Omega passes Omega*; then one uniform for the Bernoulli(1/2) of step (v).
    Cell cell(CellStream& stream, CellScratch& scratch) const;

    /// Steps (vi)-(vii) for given neighbours: Omega_tot, the redistributed cones, V_c, phi_local,
    /// validity. `omega[i]` must be solid_angle(r_c, r_p[i], d_s[i]).
    void close_cell(Cell& c, const double* r_p, const double* d_s, const double* omega) const;

private:
    template <class DrawGap>
    Cell cell_with(CellStream& stream, CellScratch& scratch, DrawGap draw_gap) const;
    ModelParams p_;
    std::unique_ptr<GapLaw> gap_;
};

/// The plain, obviously-correct per-cell loop: steps (i)-(vii) literally as the paper writes
/// them, with vectors of m potential neighbours drawn step by step (radii, then contact uniforms,
/// then gaps), more potential neighbours appended while the cumulative sum has not passed Omega*.
/// It draws with lib/core's samplers (SizeSampler, sample_rayleigh via GapLaw::sample_reference),
/// not the ziggurat ones, and in a different order, so it checks the fast path independently.
Cell reference_cell(const ModelParams& p, const GapLaw& gap, Rng& rng, SizeSampler& size);

}  // namespace sizetopo::model
