// Model parameters from one row of the params.csv that `fitparams` writes (--params FILE --row KEY),
// and the precedence of granocentric-mc's sources: explicit options > that row > a preset.
#pragma once
#include <optional>
#include <string>
#include "io/csv.hpp"
#include "io/provenance.hpp"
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

/// The measured-ingredient variant (docs/model.md): from row `row` of fitparams' table, the
/// neighbours' size bias K (column neighbour_bias), z_min (z_min_measured) and p_c at that z_min
/// (p_c_measured). Bad-data errors name the file, column and line (a table from an older fitparams
/// lacks the columns).
void apply_measured_ingredients(const io::CsvTable& table, std::size_t row, ModelParams& p);

/// The model parameters a command line gave: "" or nullopt where it gave none.
struct ModelChoices {
    std::string preset;                    ///< --preset (presets.hpp)
    std::string params_file, row_key;      ///< --params FILE --row KEY (both or neither)
    std::string pc_column;                 ///< --pc-column ("" : p_c_model, else p_c)
    bool measured = false;                 ///< --measured: the row's measured ingredients too
    bool paper_values = false;             ///< --paper-values: the row's case, the paper's values at its Ad (preset_for_ad)
    std::optional<std::string> distribution, omega_star, gap, include_next, redistribute, gap_scaling;
    std::optional<double> sigma, r_min, r_max, p_c, neighbour_bias;
    std::optional<int> z_min, max_neighbours;
};

/// The model's parameters by precedence: each explicit choice > the --params row > the --preset >
/// ModelParams' defaults (the ad12 values, monodisperse). With `paper_values` the row gives the
/// case (sizes and Ad) and the preset of its Ad gives Ω*, p_c, z_min and the gap law (a bad-data
/// error at an Ad the paper gives no values for); explicit choices still win. Reads the params file and records it,
/// the row, the p_c column and where z_min came from in `prov`. Usage errors for bad words.
ModelParams resolve_model_params(const ModelChoices& choices, io::Provenance& prov);

/// --omega-star: "2.2" (units of π) or "6.9115sr" (steradians), in steradians.
double parse_omega_star(const std::string& text);

}  // namespace sizetopo::model
