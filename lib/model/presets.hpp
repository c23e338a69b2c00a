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
};

/// Registered presets, one line each in presets.cpp.
const std::vector<Preset>& presets();
/// Sets Omega*, p_c, z_min and the gap law of `p` from preset `name`; usage error if unknown.
void apply_preset(const std::string& name, ModelParams& p);

}  // namespace sizetopo::model
