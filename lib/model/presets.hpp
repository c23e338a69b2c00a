// The paper's two fully specified parameter sets, as named presets (arXiv:1805.12391, Results).
#pragma once
#include <string>
#include <vector>
#include "model/granocentric.hpp"

namespace sizetopo::model {

struct Preset {
    const char* name;
    const char* help;
    double omega_star_over_pi;
    double p_c;
    int z_min;
    const char* gap;
    double ad;   ///< the adhesion number the paper gives these values for (0: non-adhesive)
};

/// Registered presets, one line each in presets.cpp.
const std::vector<Preset>& presets();
/// Sets Omega*, p_c, z_min and the gap law of `p` from preset `name`; usage error if unknown.
void apply_preset(const std::string& name, ModelParams& p);
/// The preset of the paper's values at adhesion number `ad` (0: non-adhesive), or nullptr: the
/// paper gives its model's values at Ad = 12 and for jammed non-adhesive packings only.
const Preset* preset_for_ad(double ad);

}  // namespace sizetopo::model
