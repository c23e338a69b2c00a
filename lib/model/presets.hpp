// The paper's two fully specified parameter sets, as named presets (arXiv:1805.12391, Results).
#pragma once
#include <string>
#include <vector>
#include "model/granocentric.hpp"

namespace sizetopo::model {

/// The paper's own numbers (Liu, Chen, Wu & Li; section "Modified granocentric model"): the
/// presets, and compare's claims and reference marks.
namespace paper_values {
inline constexpr double omega_nonadhesive_over_pi = 3.2;  ///< <Omega_tot> of jammed non-adhesive packings (after Clusel et al. 2009)
inline constexpr double omega_ad12_over_pi = 2.2;         ///< <Omega_tot> at Ad = 12 (Omega*_tot of its MC example)
inline constexpr double p_c_nonadhesive = 0.41;           ///< after Clusel et al. 2009
inline constexpr double p_c_ad12 = 0.3;                   ///< "around 0.3 for the adhesive particles"; the MC example at Ad = 12
inline constexpr double rayleigh_ad12 = 1.28;             ///< Rayleigh scale of d_s / r_p0 at Ad = 12
}  // namespace paper_values

struct Preset {
    const char* name;
    const char* help;
    double omega_star_over_pi;
    double p_c;
    int z_min;
    std::string gap;
    double ad;   ///< the adhesion number the paper gives these values for (0: non-adhesive); the study runs
                 ///< --paper-values at these Ad (pipelines/study.mk, its _PAPER list)
};

/// Registered presets, one line each in presets.cpp.
const std::vector<Preset>& presets();
/// Sets Omega*, p_c, z_min and the gap law of `p` from preset `name`; usage error if unknown.
void apply_preset(const std::string& name, ModelParams& p);
/// Sets them from a preset already found (presets(), preset_for_ad).
void apply_preset(const Preset& preset, ModelParams& p);
/// The preset of the paper's values at adhesion number `ad` (0: non-adhesive), or nullptr: the
/// paper gives its model's values at Ad = 12 and for jammed non-adhesive packings only.
const Preset* preset_for_ad(double ad);

}  // namespace sizetopo::model
