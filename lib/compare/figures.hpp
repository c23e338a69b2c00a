// The paper's figures from a loaded study, in the one style (style.hpp): each built as a Figure
// description (which the tests inspect) with its caption, then rendered.
#pragma once
#include <string>
#include <vector>
#include "compare/figure.hpp"
#include "compare/study.hpp"

namespace sizetopo::compare {

enum class ProfileQuantity { phi, z, nb };
/// Fig. 2a, 2b, 3: <phi_local>(r), <Z_local>(r), <n_b>(r); DEM points ± SE and model lines.
Figure profile_figure(const Study& s, ProfileQuantity q);
/// Fig. 5a: CDF of Omega_tot / pi, DEM (solid) and model (dashed), the paper's means marked.
Figure omega_cdf_figure(const Study& s);
/// Fig. 7: PDF of phi_local, DEM points and model lines.
Figure phi_pdf_figure(const Study& s);
/// Fig. 6: PDF of d_s / r_p0 per Ad (runs of every sigma and distribution pooled), the law
/// fitted to each pooled sample, the paper's Rayleigh 1.28 r_p0 at Ad = 12.
Figure ds_pdf_figure(const Study& s);
enum class AdPanel { omega, p_c };
/// Fig. 5b, 5d: <Omega_tot> and p_c of params.csv against Ad, each point labelled, the laws of
/// laws.csv over the data's range (dotted beyond it: extrapolation), the paper's values marked.
/// Empty (no series) without --params.
Figure vs_ad_figure(const Study& s, AdPanel panel);
enum class SigmaPanel { p_c, omega, rayleigh };
/// A quantity of every case against its size variance sigma, mean ± SE over seeds, one line per
/// (Ad, size distribution) through sigma, the paper's values marked. p_c is Fig. 5c, in both
/// readings (the pooled ratio sum Z / sum n_b and the Bernoulli one the model draws with);
/// <Omega_tot> / pi and the Rayleigh scale of the gaps go beyond the paper (its claims that they
/// depend on Ad only read best there). Empty without cases (or without any finite value).
Figure vs_sigma_figure(const Study& s, SigmaPanel panel);
enum class GlobalQuantity { phi, z };
/// Beyond the paper: the global phi = sum V_p / sum V_c of the bulk and <Z> of every case against
/// Ad (mean ± SE over seeds), with the adhesive loose packing limits (phi -> 1/8, Z -> 2) and
/// random loose packing (phi 0.536-0.555, Z = 4) the paper reads its trends against.
Figure global_vs_ad_figure(const Study& s, GlobalQuantity q);
/// y of a law row of laws.csv at Ad, through the fit library's form (fit::law_forms()); NaN for
/// an unknown form.
double law_value(const std::string& form, double a, double b, double c, double ad);

struct DrawnFigure {
    std::string base;     ///< path without extension (BASE.png, BASE.svg)
    std::string caption;
};
/// Builds and renders every figure the inputs allow into `dir`.
std::vector<DrawnFigure> draw_figures(const Study& s, const std::string& dir);

}  // namespace sizetopo::compare
