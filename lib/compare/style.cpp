// The figure style (style.hpp).
#include "compare/style.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include "io/provenance.hpp"

namespace sizetopo::compare::style {

const std::vector<std::string>& case_colours() {
    // Okabe-Ito: blue, vermillion, bluish green, reddish purple, orange, sky blue.
    static const std::vector<std::string> c{"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};
    return c;
}

std::vector<std::string> viridis(int n) {
    // Nine anchors of matplotlib's viridis map (van der Walt & Smith 2015), linearly interpolated.
    static const std::array<std::array<int, 3>, 9> anchor{{{68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142}, {33, 144, 141},
                                                           {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}}};
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i) {
        // Stop at 0.85 of the map: its yellow end does not show on white.
        const double t = n > 1 ? 0.85 * i / (n - 1) : 0.0, s = t * (anchor.size() - 1);
        const size_t k = std::min(size_t(s), anchor.size() - 2);
        const double f = s - double(k);
        char b[8];
        int rgb[3];
        for (int c = 0; c < 3; ++c) rgb[c] = int(std::lround(anchor[k][c] + f * (anchor[k + 1][c] - anchor[k][c])));
        std::snprintf(b, sizeof b, "#%02X%02X%02X", rgb[0], rgb[1], rgb[2]);
        out.push_back(b);
    }
    return out;
}

Palette::Palette(const std::vector<CaseKey>& cases) {
    for (const auto& k : cases) {
        ads_.push_back(k.ad);
        sizes_.emplace_back(k.distribution, k.sigma);
    }
    std::sort(ads_.begin(), ads_.end());
    ads_.erase(std::unique(ads_.begin(), ads_.end()), ads_.end());
    std::sort(sizes_.begin(), sizes_.end());
    sizes_.erase(std::unique(sizes_.begin(), sizes_.end()), sizes_.end());
}

std::string Palette::of_ad(double ad) const {
    const size_t i = size_t(std::lower_bound(ads_.begin(), ads_.end(), ad) - ads_.begin());
    if (ads_.size() <= case_colours().size()) return case_colours()[std::min(i, case_colours().size() - 1)];
    return viridis(int(ads_.size()))[std::min(i, ads_.size() - 1)];
}

int Palette::point_type_of(const std::string& distribution, double sigma) const {
    // filled circle, square, up-triangle, diamond, down-triangle, pentagon; then the open ones.
    static const int types[] = {7, 5, 9, 13, 11, 15, 6, 4, 8, 12, 10, 14};
    const auto it = std::lower_bound(sizes_.begin(), sizes_.end(), std::make_pair(distribution, sigma));
    return types[size_t(it - sizes_.begin()) % (sizeof types / sizeof types[0])];
}

namespace {
// Custom dash patterns (segment, gap, ... in units of the line width): long-short, long gaps,
// dash-dot-dot-dot, short dashes, long dash-dot.
const std::pair<int, const char*> custom_dashes[] = {
    {11, "(16,4,4,4)"}, {12, "(10,10)"}, {13, "(10,4,2,4,2,4,2,4)"}, {14, "(4,4)"}, {15, "(24,6,2,6)"}};
}  // namespace

const std::vector<int>& model_dashes() {
    // gnuplot's dashed, dash-dot, dash-dot-dot, dotted (its type 6 is solid again on cairo),
    // then the custom ones
    static const std::vector<int> d = [] {
        std::vector<int> v = {2, 4, 5, 3};
        for (const auto& c : custom_dashes) v.push_back(c.first);
        return v;
    }();
    return d;
}

std::string custom_dash_definitions() {
    std::string s;
    for (const auto& [type, pattern] : custom_dashes) s += "set dashtype " + std::to_string(type) + " " + pattern + "\n";
    return s;
}

CaseLook Palette::of(const CaseKey& key) const {
    const auto it = std::lower_bound(sizes_.begin(), sizes_.end(), std::make_pair(key.distribution, key.sigma));
    const size_t index = size_t(it - sizes_.begin());
    const std::vector<int>& dashes = model_dashes();
    return {of_ad(key.ad), point_type_of(key.distribution, key.sigma), dashes[index % dashes.size()]};
}

std::string shown(double v, int digits) {
    if (!std::isfinite(v)) return "–";
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string distribution_name(const std::string& d) {
    if (d == "gaussian") return "Gaussian";
    if (d == "lognormal") return "log-normal";
    if (d == "mono") return "monodisperse";
    return d;
}

std::string ad_label(double ad) { return ad > 0 ? "Ad = " + io::format_double(ad) : std::string("non-adhesive"); }

std::string size_label(const std::string& distribution, double sigma) {
    return distribution == "mono" ? distribution_name(distribution) : distribution_name(distribution) + " σ = " + io::format_double(sigma);
}

std::string case_label(const CaseKey& key) { return size_label(key.distribution, key.sigma) + ", " + ad_label(key.ad); }

double plot_ad(double ad) { return ad > 0 ? ad : 1e-5; }

int distribution_side(const std::string& distribution) { return distribution == "gaussian" ? -1 : distribution == "lognormal" ? 1 : 0; }

namespace {
int canvas_height(int key_rows) { return 640 + 32 * std::max(key_rows, 6); }
}  // namespace
std::string png_terminal(int key_rows) {
    return "pngcairo size 1050," + std::to_string(canvas_height(key_rows)) + " font 'sans,21' linewidth 1.5";
}

std::string svg_terminal(int key_rows) {
    return "svg size 1050," + std::to_string(canvas_height(key_rows)) + " dynamic font 'sans,21' linewidth 1.5";
}

}  // namespace sizetopo::compare::style
