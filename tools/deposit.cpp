// deposit: ballistic deposition of adhesive polydisperse microspheres into an xy-periodic box
// onto a floor, until at rest; also continues stored packings (--from) and checkpoints (--resume).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/app.hpp"
#include "cli/contact_options.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "deposit/deposition.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "io/size_table.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    deposit::Parameters p;
    deposit::RunControl control;
    std::string output, distribution = "mono", from, resume, sleeping = "on", settling_gate = "fill";
    std::optional<cli::ContactCommandLine> contact_cli;
    std::int64_t steps = 0;
    deposit::TrajectoryOptions traj;
    bool no_floor = false, keep_checkpoint = false;
    io::ContactPrecision contact_precision = io::ContactPrecision::double_precision;
    CLI::Option *ad_opt = nullptr, *r0_opt = nullptr, *u0_opt = nullptr, *steps_opt = nullptr, *every_opt = nullptr,
                *interval_opt = nullptr, *settling_opt = nullptr;
    const cli::ToolInfo info{
        "deposit",
        "Drops N adhesive (JKR, Marshall 2009) spheres with Gaussian or lognormal radii at speed U0 into a box "
        "periodic in x and y onto an adhesive floor, under gravity, until everything is at rest, and writes "
        "packing.h5 (H5MD) with positions, radii, velocities, the contact list with forces, every parameter, "
        "provenance and observables, plus an XDMF sidecar. Give two of --ad, --r0, --u0 (Ad = gamma/(rho U0^2 r0)). "
        "--from continues a stored packing for --steps steps; SIGINT/SIGTERM writes a checkpoint and exits 5; "
        "--resume continues it bitwise identically.",
        "  deposit --n 5000 --distribution gaussian --sigma 0.4 --r0 10e-6 --u0 1 -o packing.h5\n"
        "  deposit --n 300 --footprint 10 --ad 12 --r0 2e-6 --feed-fraction 0.2 -o small.h5\n"
        "  deposit --config run.toml -o packing.h5 --checkpoint run.ckpt.h5 --checkpoint-wall 600\n"
        "  deposit --resume run.ckpt.h5 -o packing.h5\n"
        "  deposit --from lammps.h5 --steps 100000 -o relaxed.h5\n"
        "  deposit --n 1000 --r0 10e-6 --u0 1 -o packing.h5 --trajectory traj.h5 --trajectory-every 5000"};
    return cli::run_tool(argc, argv, info, cli::seed | cli::threads | cli::progress, common,
        [&](CLI::App& app) {
            app.add_option("-o,--output", output, "output packing.h5, or - for stdout")->required();
            cli::add_contact_precision_option(app, contact_precision);
            auto* g = "Particles and feed";
            app.add_option("--n", p.n, "number of spheres (default 5000)")->group(g);
            app.add_option("--distribution", distribution, "mono (default), gaussian, lognormal, uniform, bimodal[:RATIO,FRACTION] or table:FILE (a measured size table; docs/size-distributions.md)")->group(g);
            app.add_option("--sigma", p.sizes.sigma, "relative standard deviation of the radii (default 0)")->group(g);
            app.add_option("--r-min", p.sizes.r_min, "truncation: smallest r/r0 (default 0)")->group(g);
            app.add_option("--r-max", p.sizes.r_max, "truncation: largest r/r0 (default inf)")->group(g);
            r0_opt = app.add_option("--r0", p.r0, "mean radius r_p0, m (default 10e-6)")->group(g);
            u0_opt = app.add_option("--u0", p.u0, "insertion speed U0, m/s (default 1)")->group(g);
            ad_opt = app.add_option("--ad", p.ad, "adhesion number gamma/(rho U0^2 r0); give with one of --r0, --u0")->group(g);
            app.add_option("--footprint", p.footprint, "box edge Lx = Ly in units of r0 (default 20)")->group(g);
            app.add_option("--insertion-gap", p.insertion_gap, "insertion plane above the bed top, units of r0 (default 20)")->group(g);
            app.add_option("--lid", p.lid_gap, "frictionless elastic lid this far above the insertion plane, units of r0; it rises with the bed (default 60: the seed's 80 r0 domain above the bed; inf: none)")->group(g);
            app.add_option("--feed-fraction", p.feed_fraction, "feed as a volume flux: solid fraction of the falling stream (default 0.005, dilute)")->group(g);
            app.add_option("--feed-rate", p.feed_rate, "feed as a count per second (overrides --feed-fraction)")->group(g);
            app.add_flag("--feed-one-at-a-time", p.feed_one_at_a_time, "the dilute limit: release each sphere only once the bed is asleep again (nothing awake, nothing falling; tested every --check-every steps); overrides --feed-fraction and --feed-rate")->group(g);
            app.add_option("--gravity", p.gravity, "m/s^2 along -z (default 9.81)")->group(g);
            app.add_flag("--no-floor", no_floor, "no floor wall (for --from runs of free clusters)")->group(g);
            auto* m = "Material and contact model";
            cli::add_material_options(app, p.material, m);
            app.add_option("--wall-E", p.wall_modulus, "floor Young's modulus, Pa (default inf: rigid)")->group(m);
            app.add_option("--floor-normal", p.floor_normal, "the floor's normal model (default: --normal's)")->group(m);
            contact_cli.emplace(app, p.contact, dem::ContactTool::deposit, m);
            auto* n = "Numerics, rest and limits";
            app.add_option("--dt", p.dt, "time step, s (default: min(T_R/20, tau_C/10) of the smallest sphere and pair, without adhesion min(T_R/20, t_Hertz(U0)/50); collide's collision step is finer: docs/deposit.md)")->group(n);
            app.add_flag("--force-dt", p.force_dt, "run with a --dt above the stability bound")->group(n);
            app.add_option("--skin", p.skin, "Verlet skin, units of r0 (default 0.3)")->group(n);
            app.add_option("--check-every", p.check_every, "steps between rest checks and observable samples (default 1000)")->group(n);
            app.add_option("--observable-samples", p.observable_samples, "the packing keeps at most this many samples of the observables' series, every k-th and the last (default 2000; 0: every check; the checkpoint keeps all)")->group(n);
            app.add_option("--rest-checks", p.rest_checks, "consecutive passing checks meaning rest (default 10)")->group(n);
            app.add_option("--rest-kinetic", p.rest_kinetic, "rest: KE < this x N 1/2 m U0^2 (default 1e-8)")->group(n);
            app.add_option("--rest-speed", p.rest_speed, "rest: max|v| < this x U0 (default 1e-4)")->group(n);
            settling_opt = app.add_option("--settling-damping", p.settling_damping, "lambda of Cundall's local damping from --settling-gate on, until rest (default 0.7; 0: none; with --from: 0 unless given)")->group(n);
            app.add_option("--settling-gate", settling_gate, "when the settling damping starts: network (once everything landed and the contact network stayed fixed for --rest-checks checks) or fill (as soon as the last sphere reached the bed; default)")->check(CLI::IsMember({"network", "fill"}))->group(n);
            app.add_option("--sleeping", sleeping, "on: pay only for the spheres that move: a sphere of the bed stops being integrated when it and everything within --sleep-hops contacts of it have been below --sleep-speed for --rest-checks checks, until one of its contacts forms or breaks, a touching sphere is faster than --wake-speed or its contact force moves by --wake-force; released spheres fall in closed form until within reach; time with nothing awake is skipped; off: integrate every sphere at every step (default on)")->check(CLI::IsMember({"on", "off"}))->group(n);
            app.add_option("--sleep-speed", p.sleep_speed, "during the fill a sphere of the bed is quiet below this x U0, for v and for Omega r (default 1e-4, the rest speed; 1e-2 with --fill-damping 0.7 is faster but packs looser, docs/deposit.md); once the last sphere has reached the bed everything wakes and spheres sleep below --rest-speed")->group(n);
            app.add_option("--fill-damping", p.fill_damping, "with sleeping: lambda of the local damping, from the first insertion on, on spheres of the bed none of whose contacts formed or broke within --rest-checks x --check-every steps, so that the bed in place stops ringing and sleeps while arrivals keep the model's dissipation (default 0: none; it changes the packing, docs/deposit.md)")->group(n);
            app.add_option("--sleep-hops", p.sleep_hops, "a quiet sphere sleeps only when everything within this many contacts of it is quiet too (default 3)")->group(n);
            app.add_option("--wake-speed", p.wake_speed, "a sleeping sphere wakes when an awake sphere touching it is faster than this x U0 (default 1e-2)")->group(n);
            app.add_option("--wake-force", p.wake_force, "a sleeping sphere wakes when its contact force moves by more than this fraction of its capacity (weight + carried forces + pull-off forces; default 1e-2)")->group(n);
            app.add_option("--max-time", p.max_time, "limit on simulated time, s")->group(n);
            app.add_option("--max-wall", p.max_wall, "limit on wall-clock time, s")->group(n);
            app.add_option("--max-steps", p.max_steps, "limit on steps")->group(n);
            app.add_option("--bulk-margin", p.bulk_margin, "bulk slab excludes this many r0 at floor and top (default 5)")->group(n);
            auto* c = "Continue, checkpoint, resume";
            app.add_option("--from", from, "continue this packing.h5 without insertion (needs --steps)")->group(c);
            steps_opt = app.add_option("--steps", steps, "steps to run with --from (0: only re-measure and rewrite the packing)")->group(c);
            app.add_option("--checkpoint", control.checkpoint, "checkpoint file (default OUTPUT.ckpt.h5 when interrupted)")->group(c);
            app.add_option("--checkpoint-every", control.checkpoint_every, "checkpoint every K steps")->group(c);
            app.add_option("--checkpoint-wall", control.checkpoint_wall, "checkpoint every T wall seconds")->group(c);
            app.add_option("--resume", resume, "continue a checkpoint (its parameters are used)")->group(c);
            app.add_flag("--keep-checkpoint", keep_checkpoint, "keep the checkpoints (--checkpoint, --resume) once the packing is written (default: removed)")->group(c);
            app.add_option("--stop-after-step", control.stop_after_step, "testing: act as if interrupted after step K")->group("");  // hidden
            auto* t = "Trajectory";
            app.add_option("--trajectory", traj.path, "also write the run's time series (H5MD, + XDMF for ParaView) to FILE; continued by --resume")->group(t);
            every_opt = app.add_option("--trajectory-every", traj.every, "steps between trajectory frames (default 10000)")->group(t);
            interval_opt = app.add_option("--trajectory-interval", traj.interval, "simulated seconds between frames, rounded to whole steps (instead of --trajectory-every)")->group(t)->excludes(every_opt);
            app.add_flag("--no-trajectory", traj.drop, "with --resume: drop the checkpoint's trajectory")->group(t);
        },
        [&] {
            p.seed = common.seed;
            p.floor = !no_floor;
            io::set_size_distribution(p.sizes, distribution, p.sizes.sigma != 0);
            contact_cli->resolve();
            if (!from.empty() && !resume.empty()) usage_error("--from and --resume exclude each other");
            if (!from.empty() && steps_opt->count() == 0) usage_error("--from needs --steps K");
            if (from.empty() && steps_opt->count() > 0) usage_error("--steps applies to --from only (use --max-steps)");
            if (!from.empty() && steps < 0) usage_error("--steps must be >= 0 (0: measure only), got " + std::to_string(steps));
            io::check_writable(output);
            traj.every_given = every_opt->count() > 0;
            traj.interval_given = interval_opt->count() > 0;
            deposit::check_trajectory_options(traj, output, !resume.empty());
            p.sleeping = sleeping == "on";
            p.settling_gate = deposit::parse_settling_gate(settling_gate, "--settling-gate");
            if (control.checkpoint.empty() && output != "-") control.checkpoint = output + ".ckpt.h5";
            if (!control.checkpoint.empty()) io::check_writable(control.checkpoint);
            io::Provenance provenance;
            if (p.sizes.kind == SizeKind::table) provenance.input(p.sizes.table_source, p.sizes.table_sha256, {});
            std::unique_ptr<deposit::Deposition> run;
            if (!resume.empty()) {
                run = deposit::Deposition::resume(resume);
                provenance.input(resume, "", {});
            } else if (!from.empty()) {
                const auto packing = io::read_packing(from);
                p.resolve_continuation(packing.radius, r0_opt->count() > 0, ad_opt->count() > 0, u0_opt->count() > 0,
                                       settling_opt->count() > 0);
                run = std::make_unique<deposit::Deposition>(packing, p, steps);
                provenance.input(packing.source, packing.sha256, packing.provenance);
            } else {
                p.resolve_adhesion(ad_opt->count() > 0, p.take_table_r0(r0_opt->count() > 0), u0_opt->count() > 0);
                run = std::make_unique<deposit::Deposition>(p);
            }
            const auto trajectory = deposit::open_trajectory(*run, traj);
            control.trajectory = trajectory.get();
            signals::set_exit_note(resume.empty() ? "deposit: stopped at once by a third signal; no checkpoint was complete, nothing kept"
                                                  : "deposit: stopped at once by a third signal; kept: " + resume + ", resumed from");
            signals::set_cooperative(true);
            control.cooperative_signals = true;
            control.progress = common.progress_mode();
            const auto stop = run->run(control);
            if (stop == deposit::StopReason::interrupted) {
                std::string kept;
                if (trajectory && !control.checkpoint.empty()) {
                    trajectory->keep();  // the checkpoint records it; --resume continues it
                    kept = "; trajectory kept in " + trajectory->state().temporary;
                }
                throw Error(ExitCode::interrupted, "interrupted at step " + std::to_string(run->step()) +
                                                       (control.checkpoint.empty() ? "; no checkpoint (give --checkpoint)"
                                                                                   : "; checkpoint " + control.checkpoint +
                                                                                         " (continue with --resume " + control.checkpoint + ")") +
                                                       kept);
            }
            auto packing = run->packing();
            for (const auto& [name, value] : packing.parameters.items())
                provenance.param(name, std::holds_alternative<double>(value) ? io::format_double(std::get<double>(value))
                                                                             : std::get<std::string>(value));
            if (trajectory) {
                provenance.param("trajectory", trajectory->target());
                provenance.param("trajectory_every", double(trajectory->every()));
                auto parameters = packing.parameters;
                parameters.set("trajectory_every", double(trajectory->every()));
                parameters.set("trajectory_frames", double(trajectory->frames()));
                trajectory->commit(parameters, provenance);
            }
            io::write_packing(packing, output, provenance, contact_precision);
            // The packing is complete: its checkpoints are obsolete (docs/deposit.md).
            for (const auto& c : {control.checkpoint, resume}) {
                std::error_code ec;
                if (!keep_checkpoint && !c.empty() && std::filesystem::remove(c, ec) && !common.quiet)
                    std::cerr << "deposit: removed the checkpoint " << c << " (the packing is complete; --keep-checkpoint keeps it)\n";
            }
            if (!common.quiet) std::cerr << run->summary() << "\n";
            // Not at rest (any limit but --from's --steps): said even with --quiet (docs/deposit.md).
            if (!run->at_rest() && packing.parameters.as_text("mode") != "continue")
                std::cerr << "deposit: warning: stopped by " << deposit::to_string(stop) << " after " << run->step()
                          << " steps, before the rest criterion was met: " << output << " is not at rest (at_rest = false); "
                             "localstats warns on it, fitparams and compare refuse it without --allow-unfinished\n";
            if (const auto b = run->bulk(); b.empty) {
                char m[160];
                std::snprintf(m, sizeof m, "the slab z in [%.4g, %.4g] m (--bulk-margin %g r_p0 from the floor and the bed top)",
                              b.slab_low * run->units().length, b.slab_high * run->units().length, run->parameters().bulk_margin);
                data_error(output, std::string("no bulk: ") + m + " holds no sphere centre, so phi_bulk and z_bulk are NaN "
                                   "(the packing is written); deposit more spheres or lower --bulk-margin");
            }
        });
}
