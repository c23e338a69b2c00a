// The modified granocentric model: parameters and their checks (the cells: fast_cells.cpp).
#include "model/granocentric.hpp"
#include <cmath>
#include <sstream>
#include "core/error.hpp"

namespace sizetopo::model {

namespace {
constexpr double pi = std::numbers::pi;
template <class E>
E parse_choice(const std::string& s, const char* option, std::initializer_list<std::pair<const char*, E>> choices) {
    std::string known;
    for (const auto& [name, value] : choices) {
        if (s == name) return value;
        known += std::string(known.empty() ? "" : ", ") + name;
    }
    usage_error(std::string(option) + ": unknown value '" + s + "' (expected " + known + ")");
}
}  // namespace

IncludeNext parse_include_next(const std::string& s) {
    return parse_choice<IncludeNext>(s, "--include-next", {{"random", IncludeNext::random}, {"never", IncludeNext::never}, {"always", IncludeNext::always}});
}
Redistribution parse_redistribution(const std::string& s) {
    return parse_choice<Redistribution>(s, "--redistribute", {{"proportional", Redistribution::proportional}, {"equal", Redistribution::equal}, {"none", Redistribution::none}, {"occlusion", Redistribution::occlusion}});
}
GapScaling parse_gap_scaling(const std::string& s) {
    return parse_choice<GapScaling>(s, "--gap-scaling", {{"absolute", GapScaling::absolute}, {"pair", GapScaling::pair}});
}
std::string to_string(IncludeNext v) { return v == IncludeNext::random ? "random" : v == IncludeNext::never ? "never" : "always"; }
std::string to_string(Redistribution v) {
    switch (v) {
        case Redistribution::proportional: return "proportional";
        case Redistribution::equal: return "equal";
        case Redistribution::none: return "none";
        case Redistribution::occlusion: return "occlusion";
    }
    return "?";
}
std::string to_string(GapScaling v) { return v == GapScaling::absolute ? "absolute" : "pair"; }

void ModelParams::validate() const {
    sizes.validate();
    if (!(p_c >= 0.0 && p_c <= 1.0))
        usage_error("--pc: the contact probability must lie in [0, 1], got " + std::to_string(p_c));
    if (!(omega_star > 0.0 && omega_star <= 4.0 * pi * (1 + 1e-12)))
        usage_error("--omega-star: Omega*_tot must lie in (0, 4] in units of pi, got " + std::to_string(omega_star / pi));
    if (z_min < 0) usage_error("--zmin: must be >= 0, got " + std::to_string(z_min));
    if (!(neighbour_bias >= 0.0) || !std::isfinite(neighbour_bias))
        usage_error("--neighbour-bias: must be a finite number >= 0, got " + std::to_string(neighbour_bias));
    if (max_neighbours < 0) usage_error("--max-neighbours: must be >= 0 (0 = unlimited), got " + std::to_string(max_neighbours));
}

std::string ModelParams::describe() const {
    std::ostringstream o;
    o << sizes.describe() << " omega*=" << omega_star / pi << "pi p_c=" << p_c << " z_min=" << z_min << " gap=" << gap
      << " m=" << (max_neighbours ? std::to_string(max_neighbours) : std::string("unlimited"))
      << " include_next=" << to_string(include_next) << " redistribute=" << to_string(redistribution)
      << " gap_scaling=" << to_string(gap_scaling);
    if (neighbour_bias != 0.0) o << " neighbour_bias=" << neighbour_bias;
    return o.str();
}

Granocentric::Granocentric(const ModelParams& p) : p_(p) {
    p_.validate();
    gap_ = make_gap_law(p_.gap);
    neighbour_sizes_ = neighbour_size_distribution(p_.sizes, p_.neighbour_bias);
    biased_ = p_.neighbour_bias > 0.0 && !p_.sizes.single_size();
}

}  // namespace sizetopo::model
