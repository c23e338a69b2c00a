// fitparams outputs: params.csv (one row per group, read by granocentric-mc --params --row KEY)
// and laws.csv (the exponential laws of <Omega_tot>(Ad) and p_c(Ad), Fig. 5b and 5d).
#pragma once
#include <string>
#include <vector>
#include "fit/exp_law.hpp"
#include "fit/group_params.hpp"
#include "io/csv.hpp"

namespace sizetopo::fit {

/// params.csv rows (columns in docs/fitparams.md); `extra` adds leading columns per row (e.g. source).
io::CsvWriter params_csv(const std::vector<GroupParams>& groups, const std::vector<std::string>& extra_columns = {},
                         const std::vector<std::vector<std::string>>& extra_values = {});

/// The group's pooled gaps d_s / r_p0 as a histogram (columns lo, hi, count, pdf; bins of `width`
/// from 0 to past the largest gap), the form granocentric-mc --gap hist:FILE reads.
io::CsvWriter gap_histogram_csv(const GroupParams& g, double width = 0.02);

struct LawOptions {
    bool include_nonadhesive = true;  ///< non-adhesive groups (Ad = 0) enter at `nonadhesive_ad`
    double nonadhesive_ad = 1e-5;     ///< the paper's plotting value (Fig. 5 caption)
    bool weighted = true;             ///< weights 1/sem^2; false: equal weights
    bool absolute_sigma = false;      ///< true: the sems are absolute (no chi^2/dof scaling)
};

/// One fitted law of one quantity on one subset of groups.
struct LawRow {
    std::string quantity;  ///< "omega_tot" (sr) or "p_c"
    std::string subset;    ///< "all" or "sigma=S,distribution=D"
    const LawForm* form = nullptr;
    LawFit fit;
    std::vector<double> ad;  ///< the Ad values used, per point
    /// The law stays within the quantity's physical bounds (0 < <Omega_tot> <= 4 pi sr,
    /// 0 <= p_c <= 1) over [min ad, max ad] (physical_bounds()); it is never evaluated outside.
    bool in_bounds = true;
};

/// Physical bounds of a fitted quantity ("omega_tot", "p_c"): lower (exclusive for omega_tot),
/// upper (inclusive).
std::pair<double, double> physical_bounds(const std::string& quantity);
/// Data error naming `where` and the column when a group's <Omega_tot> or p_c lies outside its
/// physical bounds (a broken input: no packing gives them).
void check_group_bounds(const GroupParams& g, const std::string& where);

/// Fits both quantities with every registered form on all groups, and on every (sigma, distribution)
/// subset with at least 3 distinct Ad. Too few Ad values over all groups is a data error.
std::vector<LawRow> fit_laws(const std::vector<GroupParams>& groups, const LawOptions& options);
io::CsvWriter laws_csv(const std::vector<LawRow>& laws);

}  // namespace sizetopo::fit
