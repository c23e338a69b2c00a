// collide: binary and particle–wall collisions with the DEM contact model, for calibration.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/contact_options.hpp"
#include "core/error.hpp"
#include "dem/collision.hpp"
#include "io/csv.hpp"
#include "io/provenance.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    dem::CollisionSetup setup;
    setup.radius_2 = 0.0;  // required unless --wall
    std::string speeds, speed_range, output = "-";
    std::optional<cli::ContactCommandLine> contact_cli;
    double wall_modulus = INFINITY, tolerance = 1e-4;
    bool find_sticking = false;
    const cli::ToolInfo info{
        "collide",
        "Runs head-on or oblique collisions of two spheres (or a sphere and a flat wall) with the adhesive DEM "
        "contact model of lib/dem (JKR normal force, damping, sliding, twisting and rolling resistance; "
        "docs/dem-model.md) and writes one CSV row per impact speed: v_impact (m/s), restitution (normal), "
        "restitution_tangential (contact point; nan if it had no tangential velocity), stuck (0/1), contact_time (s), "
        "max_overlap (m), dt (s) and dt_criterion. SI units throughout. --find-sticking-velocity bisects for the "
        "smallest speed that bounces and writes the row of that collision. The contact options are deposit's, "
        "with the seed's defaults; deposit's differ in --rolling-damping only (0.5 there, 0 here): give "
        "--rolling-damping 0.5 to calibrate deposit's model.",
        "  collide --r1 10e-6 --r2 10e-6 --v 0.05,0.1,0.2,0.5\n"
        "  collide --r1 10e-6 --wall --alpha 0 --find-sticking-velocity\n"
        "  collide --r1 10e-6 --r2 5e-6 --v-range 0.1,2,20 --angle 30 --spin 1e4 -o sweep.csv\n"
        "  collide --r1 10e-6 --r2 10e-6 --rupture lammps --rolling-velocity wang --twisting-prefactor 0.6667 --lever-arm lammps --v 0.1"};
    return cli::run_tool(argc, argv, info, 0, common,
        [&](CLI::App& app) {
            app.add_option("--r1", setup.radius_1, "radius of particle 1, m")->required();
            auto* r2 = app.add_option("--r2", setup.radius_2, "radius of particle 2, m");
            auto* wall = app.add_flag("--wall", setup.wall, "collide particle 1 with a flat wall instead");
            r2->excludes(wall);
            cli::add_material_options(app, setup.material);
            contact_cli.emplace(app, setup.options, dem::ContactTool::collide);
            app.add_option("--wall-E", wall_modulus, "wall Young's modulus, Pa (default: rigid)");
            app.add_option("--v", speeds, "impact speeds V1,V2,... m/s (relative; for a wall the particle's)");
            app.add_option("--v-range", speed_range, "LO,HI,N: N speeds evenly spaced from LO to HI, m/s");
            app.add_option("--angle", setup.angle_deg, "impact angle from the line of centres, degrees (default 0)");
            app.add_option("--spin", setup.spin, "angular velocity of particle 1 about z (normal to the impact plane), rad/s");
            app.add_option("--dt", setup.dt, "time step, s (default: min(T_R/20, τ_C/30, 0.05 δ_C/v))");
            app.add_option("--max-time", setup.max_time, "a contact alive this long (s) counts as stuck (default 2000 τ_C + 50 t_Hertz)");
            app.add_flag("--find-sticking-velocity", find_sticking, "bisect for the critical sticking speed");
            app.add_option("--tolerance", tolerance, "relative width of the sticking-speed bisection (default 1e-4)");
            app.add_option("-o,--output", output, "output CSV, or - for stdout (default -)");
        },
        [&] {
            contact_cli->resolve();
            setup.wall_material = dem::Material::rigid(setup.material.poisson_ratio);
            setup.wall_material.youngs_modulus = wall_modulus;
            if (!setup.wall && !(setup.radius_2 > 0)) usage_error("give --r2 R or --wall");
            std::vector<double> v = speeds.empty() ? std::vector<double>{} : cli::parse_list(speeds, "--v");
            if (!speed_range.empty()) {
                const auto r = cli::parse_list(speed_range, "--v-range");
                if (r.size() != 3 || !(r[2] >= 1) || r[2] != std::floor(r[2])) usage_error("--v-range: expected LO,HI,N with N >= 1");
                for (int k = 0; k < r[2]; ++k) v.push_back(r[2] == 1 ? r[0] : r[0] + (r[1] - r[0]) * k / (r[2] - 1));
            }
            if (find_sticking && !v.empty()) usage_error("--find-sticking-velocity takes no --v or --v-range");
            if (!find_sticking && v.empty()) usage_error("give impact speeds with --v or --v-range, or --find-sticking-velocity");
            if (!(tolerance > 0 && tolerance < 1)) usage_error("--tolerance must lie in (0, 1)");
            dem::ContactModel::validate(setup.options);

            io::Provenance prov;
            prov.param("contact_model", dem::describe(setup.options));
            for (auto [k, x] : {std::pair{"r1_m", setup.radius_1}, {"r2_m", setup.wall ? 0.0 : setup.radius_2},
                                {"E_Pa", setup.material.youngs_modulus}, {"nu", setup.material.poisson_ratio},
                                {"gamma_J_per_m2", setup.material.surface_energy}, {"rho_kg_per_m3", setup.material.density},
                                {"wall_E_Pa", wall_modulus}, {"angle_deg", setup.angle_deg}, {"spin_rad_per_s", setup.spin}})
                prov.param(k, x);
            prov.param("target", setup.wall ? "wall" : "sphere");
            if (find_sticking) {
                const double vc = dem::find_sticking_velocity(setup, tolerance);
                prov.param("v_sticking_m_per_s", vc);
                prov.param("bisection_tolerance", tolerance);
                if (vc == 0.0) usage_error("--find-sticking-velocity: the model has no adhesion (nothing sticks)");
                v.push_back(vc);
            }
            io::CsvWriter csv({"v_impact", "restitution", "restitution_tangential", "stuck", "contact_time",
                               "max_overlap", "dt", "dt_criterion"});
            csv.meta(prov.csv_metadata());
            csv.meta("units", "v_impact=m/s contact_time=s max_overlap=m dt=s");
            for (double speed : v) {
                setup.speed = speed;
                const auto r = dem::run_collision(setup);
                csv.row({io::format_double(r.speed), io::format_double(r.restitution),
                         io::format_double(r.tangential_restitution), r.stuck ? "1" : "0",
                         io::format_double(r.contact_time), io::format_double(r.max_overlap),
                         io::format_double(r.time_step.dt), r.time_step.criterion});
            }
            csv.commit(output);
        });
}
