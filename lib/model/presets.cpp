// The presets: ad12 (paper, "Omega*_tot = 2.2 pi, p_c = 0.3 and a Rayleigh distribution of d_s
// with the scale parameter equal to 1.28 are used for Ad = 12") and non-adhesive (<Omega_tot>
// ~ 3.2 pi and p_c ~ 0.41 for jammed packings, after Clusel 2009 / Newhall 2011; d_s uniform on
// [0, r_p0]; z_min = 0, docs/model.md, open choice 4).
#include "model/presets.hpp"
#include <numbers>
#include "core/error.hpp"
#include "io/provenance.hpp"

namespace sizetopo::model {

const std::vector<Preset>& presets() {
    using namespace paper_values;
    static const std::vector<Preset> list = {
        {"ad12", "Ad = 12: Omega* = 2.2 pi, p_c = 0.3, z_min = 2, d_s Rayleigh scale 1.28", omega_ad12_over_pi, p_c_ad12, 2,
         "rayleigh:" + io::format_double(rayleigh_ad12), 12},
        {"non-adhesive", "jammed non-adhesive: Omega* = 3.2 pi, p_c = 0.41, z_min = 0, d_s uniform on [0, 1]", omega_nonadhesive_over_pi,
         p_c_nonadhesive, 0, "uniform:1", 0},
    };
    return list;
}

void apply_preset(const Preset& preset, ModelParams& p) {
    p.omega_star = preset.omega_star_over_pi * std::numbers::pi;
    p.p_c = preset.p_c;
    p.z_min = preset.z_min;
    p.gap = preset.gap;
}

void apply_preset(const std::string& name, ModelParams& p) {
    std::string known;
    for (const Preset& preset : presets()) {
        if (name == preset.name) return apply_preset(preset, p);
        known += std::string(known.empty() ? "" : ", ") + preset.name;
    }
    usage_error("--preset: unknown preset '" + name + "' (known: " + known + ")");
}

const Preset* preset_for_ad(double ad) {
    for (const Preset& preset : presets())
        if (preset.ad == ad) return &preset;
    return nullptr;
}

}  // namespace sizetopo::model
