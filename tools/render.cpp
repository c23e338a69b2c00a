// render: a packing as a picture like the paper's Fig. 1a (POV-Ray; docs/render.md).
#include <cstdio>
#include "cli/app.hpp"
#include "core/error.hpp"
#include "render/packing_render.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    render::RenderOptions opt;
    std::string input, output, view = "cutaway", range;
    bool frames = false;
    int every = 1;
    const cli::ToolInfo info{
        "render",
        "Renders a packing.h5 as a picture like the paper's Fig. 1a: every sphere at its true radius, ray-traced "
        "by POV-Ray (Debian package povray), coloured by r / r_p0 with a colour bar (gnuplot), the periodic box "
        "outlined. Views: cutaway (default: the quarter of the bed nearest the camera removed, so the inside shows), "
        "side (the whole bed) and slab (a slab of about one sphere diameter at mid-depth, face on). The PNG carries "
        "the provenance chain in tEXt chunks.",
        "  render packing.h5 -o packing.png\n"
        "  render packing.h5 -o side.png --view side --height 1600\n"
        "  render packing.h5 -o slab.png --view slab --colour-range 0.5,1.5\n"
        "  render traj.h5 --frames -o frames/ --every 5 --width 600   # then: ffmpeg -i frames/frame_%05d.png movie.mp4"};
    return cli::run_tool(argc, argv, info, cli::Common::threads | cli::Common::progress, common,
        [&](CLI::App& app) {
            app.add_option("input", input, "packing.h5, or - for stdin")->required();
            app.add_option("-o,--output", output, "output PNG")->required();
            app.add_option("--view", view, "cutaway (default), side or slab");
            app.add_option("--width", opt.width, "width of the rendered bed in pixels (the colour bar adds 190; default: from --height and the view's shape, or 1200 px on the longer side)");
            app.add_option("--height", opt.height, "height in pixels (default: from --width and the view's shape)");
            app.add_option("--r0", opt.r0, "length unit r_p0 in m (default: the packing's /parameters r0, else its mean radius)");
            app.add_option("--colour-range", range, "LO,HI: r / r_p0 at the ends of the colour bar (default: the radii's range)");
            app.add_option("--slab-half-width", opt.slab_half_width, "slab view: half-thickness in units of r_p0 (default: 3 mean radii)");
            app.add_option("--title", opt.title, "a line of text above the picture");
            app.add_option("--scene", opt.scene, "also write the POV-Ray scene (.pov) to this file");
            app.add_flag("--frames", frames, "INPUT is a trajectory.h5 (deposit --trajectory): -o is a directory for frame_NNNNN.png, one camera and colour range for all");
            app.add_option("--every", every, "with --frames: every K-th frame (default 1)");
        },
        [&] {
            opt.view = render::parse_view(view);
            opt.threads = common.thread_count();
            if (!range.empty()) {
                const auto v = cli::parse_list(range, "--colour-range");
                if (v.size() != 2) usage_error("--colour-range: expected LO,HI");
                opt.colour_range = std::pair{v[0], v[1]};
            }
            if (frames) {
                const int n = render::render_frames(input, opt, output, every);
                if (!common.quiet) std::fprintf(stderr, "render: %d frames in %s\n", n, output.c_str());
                return;
            }
            const double s = render::render_file(input, opt, output);
            if (!common.quiet) std::fprintf(stderr, "render: %s (POV-Ray %.1f s)\n", output.c_str(), s);
        });
}
