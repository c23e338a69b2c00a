// Statistic "phi_cone_faces": the model's capped cones (Liu et al., arXiv:1805.12391, Eqs. 5 and
// 7) over the cell's own counted neighbours with their actual r_p and d_s, but each cone given the
// solid angle its true face subtends (tess.h5 /faces/solid_angle, scaled so the cones fill 4π)
// instead of the proportional share of Eq. 4's Ω. The three-way comparison
//   phi_cone (paper's shares) -- phi_cone_faces (true shares, circular caps) -- phi_local (true cell)
// splits the model's geometry error into the error of its shares (step vi) and the error of
// replacing a face by a circular cap of the same solid angle (step vii). Needs a tess.h5 written
// with face solid angles (tessellate from 2026-12-24 on).
#include "stats/model_cones.hpp"

namespace sizetopo::stats {
namespace {
class StatPhiConeFaces final : public ParticleStatistic {
public:
    std::string name() const override { return "phi_cone_faces"; }
    std::string description() const override {
        return "phi of the model's capped cones (Eqs. 5, 7) over the cell's own neighbours, each with its true face's solid angle";
    }
    bool available(const StatsContext& ctx) const override { return !ctx.cells.face_solid_angle.empty(); }
    std::vector<double> compute(const StatsContext& ctx) const override {
        // proportional redistribution of the faces' own solid angles: Omega'_i = 4 pi Omega_face,i / sum Omega_face
        static const model::Granocentric paper{model::ModelParams{}};
        return model_cones(ctx, paper, [&](std::int64_t k) { return ctx.cells.face_solid_angle[std::size_t(k)]; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_phi_cone_faces() { return std::make_unique<StatPhiConeFaces>(); }
}  // namespace sizetopo::stats
