// The modified granocentric model of Liu, Chen, Wu & Li (arXiv:1805.12391, Results, steps
// (i)-(vii), Eqs. 4-7): one local cell from the size distribution, Omega*_tot, p_c, z_min and the
// gap law. The open choices carry the defaults of docs/model.md, "Every open choice and its default".
#pragma once
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>
#include "core/rng.hpp"
#include "core/size_distribution.hpp"
#include "model/gap_law.hpp"
#include "core/ziggurat.hpp"

namespace sizetopo::model {

/// Step (v), "half the time, the next potential neighbour is also included" (docs/model.md, open choice 8).
enum class IncludeNext { random, never, always };
/// Step (vi), how 4 pi - Omega_tot is given to the cones (§5, item 10); occlusion is our variant
/// (docs/model.md, "The occlusion variant"): nearer neighbours' caps first shadow farther ones.
enum class Redistribution { proportional, equal, none, occlusion };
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
    /// Step (i) for the potential neighbours: 0 (default, the paper) draws them from `sizes`;
    /// K > 0 from the neighbour-number-weighted law w(r) P(r), w(r) = max(0, 1 + K (r - 1))
    /// (neighbour_size_distribution; the centre is still drawn from `sizes`).
    double neighbour_bias = 0;

    /// Usage error for p_c outside [0, 1], Omega* outside (0, 4 pi], z_min < 0, m < 0, bad sizes.
    void validate() const;
    /// One line, e.g. "lognormal sigma=0.4 ... omega*=2.2pi p_c=0.3 z_min=2 gap=rayleigh:1.28".
    std::string describe() const;
};

/// The law of the potential neighbours' radii for neighbour_bias K: `parent` itself for K = 0 or
/// one size, else w(r) P(r) / <w>, w(r) = max(0, 1 + K (r - 1)), as a table of 4096 narrow classes
/// between the parent's 1e-10 quantiles (lib/model/neighbour_sizes.cpp). Usage error for K < 0.
SizeDistribution neighbour_size_distribution(const SizeDistribution& parent, double bias);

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

/// Per-thread working memory of the fast path: one cell's neighbours (grows to the largest n_b
/// seen, then stays).
struct CellScratch {
    std::vector<double> r_p, d_s, omega;
    std::vector<double> visible;         ///< the occlusion variant's shadowed solid angles (step vi)
    std::vector<std::uint64_t> contact;  ///< 0 or 1 (64-bit, like the doubles, for the vectoriser)
    void grow(std::size_t n);
};

/// One random stream of cells. Its potential neighbours form one i.i.d. sequence that successive
/// cells consume in order, because a potential neighbour's radius, contact and gap do not depend
/// on the centre (gaps are absolute; --gap-scaling pair is applied when a cell takes it). The
/// sequence is drawn in batches, vectorised: entry i is a radius radius[i] (step (i)) and one
/// uniform uniform[i] that decides the contact, U <= p_c (step (ii)), and otherwise gives the gap
/// gap[i] = Q((U - p_c) / (1 - p_c)), Q the gap law's inverse CDF (step (iii); given U > p_c,
/// (U - p_c) / (1 - p_c) is uniform and independent of the contact draw).
struct CellStream {
    /// Block `stream` of a run seeded with `seed`: rng = Rng(seed, stream), lanes derived from it.
    /// With `centre_sizes`, the centres' radii are drawn from it (one draw from `rng` per cell)
    /// instead of taken from the entries, whose radii then follow `sizes` for the neighbours only
    /// (ModelParams::neighbour_bias; see Granocentric::centre_sizes()).
    CellStream(const SizeDistribution& sizes, std::uint64_t seed, std::uint64_t stream,
               const SizeDistribution* centre_sizes = nullptr)
        : rng(seed, stream), lanes(rng), size(sizes) {
        if (centre_sizes) centre.emplace(*centre_sizes);
    }
    Rng rng;                 ///< the samplers' rare slow branches and truncation redraws
    LaneRng lanes;           ///< the batch draws
    FastSizeSampler size;
    std::optional<FastSizeSampler> centre;  ///< the centres' law when it differs from the entries'
    static constexpr std::size_t batch = 512;  ///< entries drawn per refill (a multiple of LaneRng::lanes)
    static constexpr std::size_t chunk = 8;    ///< neighbours a cell evaluates at a time
    alignas(64) double radius[batch + chunk], uniform[batch + chunk], gap[batch + chunk];
    std::size_t next = 0, filled = 0;  ///< the unconsumed entries are [next, filled)
};

/// The model, ready to draw cells. Thread-safe: cell() only reads the model.
class Granocentric {
public:
    explicit Granocentric(const ModelParams& p);
    const ModelParams& params() const { return p_; }
    const GapLaw& gap_law() const { return *gap_; }
    /// The potential neighbours' size law (params().sizes unless neighbour_bias > 0).
    const SizeDistribution& neighbour_sizes() const { return neighbour_sizes_; }
    /// True when the neighbours' size law differs from the centres' (neighbour_bias > 0, not one size).
    bool biased_neighbours() const { return biased_; }
    /// What a stream of this model takes as CellStream's `centre_sizes`: nullptr, or the centres'
    /// law when the neighbours' differs (then its `sizes` must be neighbour_sizes()).
    const SizeDistribution* centre_sizes() const { return biased_ ? &p_.sizes : nullptr; }

    /// `count` successive cells of the stream into `out` (the fast path, vectorised for the CPU,
    /// core/simd.hpp; the same cells on every CPU). Per cell: the next entry of the stream's
    /// sequence gives the centre r_c (step (i)) and, by its uniform < 1/2, step (v)'s
    /// Bernoulli(1/2); then potential neighbours j = 0, 1, ... are the following entries (a
    /// contact when j < z_min or by its draw) until the running sum of Omega passes Omega*.
    void cells(CellStream& stream, CellScratch& scratch, Cell* out, std::size_t count) const;
    /// One cell: cells(stream, scratch, &c, 1).
    Cell cell(CellStream& stream, CellScratch& scratch) const;
    /// Draws CellStream::batch more entries of the stream's neighbour sequence behind its
    /// unconsumed ones (fewer than CellStream::chunk of them; cells() calls this when it runs short).
    void refill(CellStream& stream) const;

    /// Steps (vi)-(vii) for given neighbours: Omega_tot, the redistributed cones, V_c, phi_local,
    /// validity. `omega[i]` must be solid_angle(r_c, r_p[i], d_s[i]).
    void close_cell(Cell& c, const double* r_p, const double* d_s, const double* omega) const;

private:
    ModelParams p_;
    std::unique_ptr<GapLaw> gap_;
    SizeDistribution neighbour_sizes_;
    bool biased_ = false;
};

/// The plain, obviously-correct per-cell loop: steps (i)-(vii) literally as the paper writes
/// them, with vectors of m potential neighbours drawn step by step (radii, then contact uniforms,
/// then gaps), more potential neighbours appended while the cumulative sum has not passed Omega*.
/// It draws with lib/core's samplers (SizeSampler, sample_rayleigh via GapLaw::sample_reference),
/// not the ziggurat ones, and in a different order, so it checks the fast path independently.
Cell reference_cell(const ModelParams& p, const GapLaw& gap, Rng& rng, SizeSampler& size);

}  // namespace sizetopo::model
