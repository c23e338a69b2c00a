// granocentric-mc's parameter precedence (model::resolve_model_params): explicit options > the
// --params row > the --preset > ModelParams' defaults.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "core/error.hpp"
#include "model/params_row.hpp"
#include "model/presets.hpp"

using namespace sizetopo;
using namespace sizetopo::model;

namespace {
std::string params_csv() {
    const auto path = std::filesystem::temp_directory_path() / ("sizetopo_choices_" + std::to_string(::getpid()) + ".csv");
    std::ofstream f(path);
    f << "ad,sigma,distribution,omega_tot_mean,p_c,ds_model,ds_scale,z_min\n"
         "12,0.4,lognormal,7.5,0.35,uniform,0.9,3\n";
    return path.string();
}
}  // namespace

TEST(ModelChoices, PrecedenceExplicitRowPresetDefaults) {
    io::Provenance prov;
    ModelChoices c;
    const ModelParams defaults = resolve_model_params(c, prov);
    EXPECT_EQ(defaults.p_c, ModelParams{}.p_c);

    c.preset = "non-adhesive";
    ModelParams preset;
    apply_preset("non-adhesive", preset);
    const ModelParams from_preset = resolve_model_params(c, prov);
    EXPECT_EQ(from_preset.p_c, preset.p_c);
    EXPECT_EQ(from_preset.z_min, preset.z_min);
    EXPECT_EQ(from_preset.gap, preset.gap);

    const std::string file = params_csv();
    c.params_file = file;
    c.row_key = "ad=12";
    const ModelParams from_row = resolve_model_params(c, prov);  // the row beats the preset
    EXPECT_EQ(from_row.p_c, 0.35);
    EXPECT_EQ(from_row.z_min, 3);
    EXPECT_EQ(from_row.omega_star, 7.5);
    EXPECT_EQ(from_row.sizes.sigma, 0.4);

    c.p_c = 0.2;  // explicit beats the row
    c.z_min = 1;
    c.omega_star = "2.5";
    c.sigma = 0.1;
    const ModelParams explicit_ = resolve_model_params(c, prov);
    EXPECT_EQ(explicit_.p_c, 0.2);
    EXPECT_EQ(explicit_.z_min, 1);
    EXPECT_DOUBLE_EQ(explicit_.omega_star, 2.5 * std::numbers::pi);
    EXPECT_EQ(explicit_.sizes.sigma, 0.1);
    EXPECT_EQ(explicit_.gap, from_row.gap);  // not given: still the row's
    std::filesystem::remove(file);

    ModelChoices half;
    half.row_key = "0";  // --row without --params
    EXPECT_THROW(resolve_model_params(half, prov), Error);
}

TEST(ModelChoices, OmegaStarUnits) {
    EXPECT_DOUBLE_EQ(parse_omega_star("2"), 2 * std::numbers::pi);
    EXPECT_EQ(parse_omega_star("6.5sr"), 6.5);
    EXPECT_THROW(parse_omega_star("two"), Error);
}

TEST(ModelChoices, MeasuredIngredientsFromTheRow) {
    const auto path = std::filesystem::temp_directory_path() / ("sizetopo_measured_" + std::to_string(::getpid()) + ".csv");
    {
        std::ofstream f(path);
        f << "ad,sigma,distribution,omega_tot_mean,p_c,ds_model,ds_scale,z_min,neighbour_bias,z_min_measured,p_c_measured\n"
             "12,0.4,lognormal,7.5,0.06,rayleigh,1.3,2,0.83,1,0.13\n";
    }
    io::Provenance prov;
    ModelChoices c;
    c.params_file = path.string();
    c.row_key = "0";
    const ModelParams fitted = resolve_model_params(c, prov);
    EXPECT_EQ(fitted.neighbour_bias, 0.0) << "without --measured the paper's model";
    EXPECT_EQ(fitted.z_min, 2);
    c.measured = true;
    const ModelParams m = resolve_model_params(c, prov);
    EXPECT_EQ(m.neighbour_bias, 0.83);
    EXPECT_EQ(m.z_min, 1);
    EXPECT_EQ(m.p_c, 0.13);
    EXPECT_EQ(m.omega_star, 7.5) << "the rest of the row as fitted";
    c.p_c = 0.2;   // explicit options still win
    EXPECT_EQ(resolve_model_params(c, prov).p_c, 0.2);
    c.p_c.reset();
    c.z_min = 2;   // a z_min without its p_c would unpair p_c_measured from z_min_measured
    EXPECT_THROW(resolve_model_params(c, prov), Error);
    c.z_min.reset();
    c.pc_column = "p_c_pooled";
    EXPECT_THROW(resolve_model_params(c, prov), Error);
    c.pc_column.clear();
    {
        std::ofstream f(path);   // a params.csv of an older fitparams: named, not guessed
        f << "ad,sigma,distribution,omega_tot_mean,p_c,ds_model,ds_scale,z_min\n12,0.4,lognormal,7.5,0.06,rayleigh,1.3,2\n";
    }
    try {
        resolve_model_params(c, prov);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("neighbour_bias"), std::string::npos) << e.what();
    }
    ModelChoices alone;
    alone.measured = true;
    EXPECT_THROW(resolve_model_params(alone, prov), Error);
    std::filesystem::remove(path);
}

TEST(ModelChoices, ThePapersValuesAtTheRowsAd) {
    const auto path = std::filesystem::temp_directory_path() / ("sizetopo_paper_values_" + std::to_string(::getpid()) + ".csv");
    {
        std::ofstream f(path);   // fitted values far from the paper's, so that every one is seen replaced
        f << "ad,sigma,distribution,omega_tot_mean,p_c,ds_model,ds_scale,z_min\n"
             "12,0.4,lognormal,6.5,0.06,rayleigh,1.1,0\n"
             "0,0.2,gaussian,10.0,0.35,rayleigh,0.36,2\n"
             "2.4,0.4,gaussian,8.0,0.11,rayleigh,0.85,2\n"
             "non-adhesive,0.3,lognormal,10.1,0.36,rayleigh,0.37,2\n";
    }
    io::Provenance prov;
    ModelChoices c;
    c.params_file = path.string();
    c.paper_values = true;
    c.row_key = "0";   // Ad = 12: the paper's Monte Carlo example (2.2π, 0.3, z_min 2, Rayleigh 1.28)
    const ModelParams ad12 = resolve_model_params(c, prov);
    EXPECT_NEAR(ad12.omega_star, 2.2 * std::numbers::pi, 1e-12);
    EXPECT_EQ(ad12.p_c, 0.3);
    EXPECT_EQ(ad12.z_min, 2);
    EXPECT_EQ(ad12.gap, "rayleigh:1.28");
    EXPECT_EQ(ad12.sizes.kind, SizeKind::lognormal) << "the case's sizes from the row";
    EXPECT_EQ(ad12.sizes.sigma, 0.4);
    c.row_key = "1";   // non-adhesive: the jammed values (3.2π, 0.41, z_min 0, uniform on [0, r_p0])
    const ModelParams jammed = resolve_model_params(c, prov);
    EXPECT_NEAR(jammed.omega_star, 3.2 * std::numbers::pi, 1e-12);
    EXPECT_EQ(jammed.p_c, 0.41);
    EXPECT_EQ(jammed.z_min, 0);
    EXPECT_EQ(jammed.gap, "uniform:1");
    EXPECT_EQ(jammed.sizes.kind, SizeKind::gaussian);
    EXPECT_EQ(jammed.sizes.sigma, 0.2);
    c.row_key = "3";   // a non-adhesive case written in words is Ad = 0
    const ModelParams words = resolve_model_params(c, prov);
    EXPECT_EQ(words.p_c, 0.41);
    EXPECT_EQ(words.z_min, 0);
    EXPECT_EQ(words.sizes.kind, SizeKind::lognormal);
    c.row_key = "1";
    c.p_c = 0.25;      // explicit options still win
    c.gap = "rayleigh:0.5";
    const ModelParams over = resolve_model_params(c, prov);
    EXPECT_EQ(over.p_c, 0.25);
    EXPECT_EQ(over.gap, "rayleigh:0.5");
    EXPECT_EQ(over.z_min, 0) << "the rest still the preset's";
    c.p_c.reset();
    c.gap.reset();
    c.preset = "ad12";  // the preset is the row's Ad's: another one is refused, not silently replaced
    EXPECT_THROW(resolve_model_params(c, prov), Error);
    c.preset.clear();
    c.pc_column = "p_c_pooled";  // p_c is the preset's
    EXPECT_THROW(resolve_model_params(c, prov), Error);
    c.pc_column.clear();
    c.row_key = "2";   // the paper gives no values at Ad = 2.4: named, not guessed
    try {
        resolve_model_params(c, prov);
        ADD_FAILURE() << "no error at Ad = 2.4";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not at '2.4'"), std::string::npos) << e.what();
    }
    c.row_key = "0";
    c.measured = true;  // two sets of ingredients at once
    EXPECT_THROW(resolve_model_params(c, prov), Error);
    ModelChoices alone;  // the case comes from a row
    alone.paper_values = true;
    EXPECT_THROW(resolve_model_params(alone, prov), Error);
    std::filesystem::remove(path);
}
