// The one figure style of sizetopo: colours, markers, dashes, names and sizes every figure uses.
// Colour belongs to a case's Ad (the same in every figure, for its points and its model line);
// marker and dash belong to its size distribution and sigma. Colours are the Okabe-Ito
// colour-blind-safe set (Okabe & Ito 2008, "Color Universal Design"), yellow left out (it does
// not show on white), black kept for the paper's reference marks; more Ad values than colours
// fall back to viridis (ordered values).
#pragma once
#include <string>
#include <vector>
#include "compare/inputs.hpp"

namespace sizetopo::compare::style {

/// "#RRGGBB" of the paper's reference marks.
inline const std::string reference_colour = "#000000";

/// The six Okabe-Ito colours used for cases, in the order they are handed out.
const std::vector<std::string>& case_colours();
/// `n` colours sampled evenly from viridis (for more ordered values than case_colours()).
std::vector<std::string> viridis(int n);

/// The dash types of model lines, one per size distribution in order (never 1, solid: the
/// DEM's): gnuplot's own 2-5, then custom patterns the figure script defines as types 11-15 with
/// custom_dash_definitions(), so that nine size distributions (a full study) get nine dashes.
const std::vector<int>& model_dashes();
/// "set dashtype 11 (...)" lines for the custom types of model_dashes().
std::string custom_dash_definitions();

/// How one case is drawn.
struct CaseLook {
    std::string rgb;   ///< by Ad
    int point_type;    ///< gnuplot point type, by (distribution, sigma): filled shapes first
    int dash;          ///< gnuplot dash type of its model line, by (distribution, sigma); never 1 (solid)
};

/// The looks of a study's cases, fixed once from every case so that a case looks the same in
/// every figure.
class Palette {
public:
    explicit Palette(const std::vector<CaseKey>& cases);
    CaseLook of(const CaseKey& key) const;
    std::string of_ad(double ad) const;
    int point_type_of(const std::string& distribution, double sigma) const;
private:
    std::vector<double> ads_;
    std::vector<std::pair<std::string, double>> sizes_;   ///< (distribution, sigma), sorted
};

/// "Gaussian", "log-normal", "monodisperse" (any other name is returned unchanged).
/// A value for a table or a key: `digits` significant digits, "–" when not finite.
std::string shown(double v, int digits);
std::string distribution_name(const std::string& distribution);
/// "Ad = 12" or "non-adhesive".
std::string ad_label(double ad);
/// "Gaussian σ = 0.1" (the size distribution of a case).
std::string size_label(const std::string& distribution, double sigma);
/// "Gaussian σ = 0.1, Ad = 12" (legends and tables).
std::string case_label(const CaseKey& key);
/// The paper's placement of the non-adhesive case on a log Ad axis (Fig. 5 caption): 1e-5.
double plot_ad(double ad);
/// The side of a shared x on which a size distribution's points are set, so that the error bars
/// of the two distributions at one x do not overlap: -1 Gaussian, +1 log-normal, 0 otherwise.
int distribution_side(const std::string& distribution);

/// gnuplot terminals: a figure one journal column wide (8.5 cm) at 300 dpi for the PNG, the
/// same size for the SVG; fonts sized to stay readable at that width.
/// `key_rows` entries in a one-column key below the axes make the canvas taller, not the axes smaller.
std::string png_terminal(int key_rows = 0);
std::string svg_terminal(int key_rows = 0);
/// The key's place: below the axes, never on the data.
inline const std::string key_outside = "outside below center horizontal maxcols 2 box";
/// Key text a little smaller than the axes' (long entries must fit the column width).
inline const std::string key_font = "font ',18' samplen 4";

}  // namespace sizetopo::compare::style
