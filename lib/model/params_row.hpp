// Model parameters from one row of the params.csv that `fitparams` writes (--params FILE --row KEY).
#pragma once
#include <string>
#include "io/csv.hpp"
#include "model/granocentric.hpp"

namespace sizetopo::model {

/// What a params.csv row sets.
struct ParamsRow {
    std::size_t row = 0;            ///< 0-based data row
    double ad = NAN;                ///< the row's adhesion number (NaN when not numeric, e.g. non-adhesive)
    std::string ad_text;
    std::string p_c_column;         ///< the column p_c was read from
    int z_min = 2;                  ///< the row's z_min column, else by Ad: 2 if Ad > 0.48, else 0 (docs/model.md, open choice 4)
    bool z_min_from_column = false; ///< z_min came from the z_min column
};

/// Selects the row matching `key` — a 0-based row number, or comma-separated column=value pairs
/// (numbers compared numerically, text case-insensitively), e.g. "ad=12,sigma=0.4,distribution=lognormal"
/// — and copies into `p`: sizes (distribution, sigma), omega_star (omega_tot_mean, sr), p_c
/// (column `pc_column`; "" picks p_c_model if present, else p_c), gap (ds_model:ds_scale) and
/// z_min (the z_min column when present: the value fitparams used to read p_c; else from ad).
/// Bad-data errors name the file, column and row; no or several matching rows are bad-data
/// errors too.
ParamsRow apply_params_row(const io::CsvTable& table, const std::string& key, const std::string& pc_column,
                           ModelParams& p);

}  // namespace sizetopo::model
