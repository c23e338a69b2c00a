// A packing as a picture (the paper's Fig. 1a): the spheres at their true radii, ray-traced by
// POV-Ray (Debian `povray`), coloured by r / r_p0, the periodic box outlined, a side, cut-away or
// slab view; gnuplot then adds the colour bar and the labels. docs/render.md.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sizetopo::io {
struct Packing;
struct ProvenanceRecord;
}  // namespace sizetopo::io

namespace sizetopo::render {

enum class View {
    side,     ///< the whole bed from a front corner, slightly above
    cutaway,  ///< the same, without the spheres whose centres lie in the quarter nearest the camera
    slab,     ///< only the spheres whose centres lie within a slab at mid-depth, seen face on
};
/// Parses "side" | "cutaway" | "slab" (usage error otherwise).
View parse_view(const std::string& name);
std::string to_string(View v);

struct RenderOptions {
    View view = View::cutaway;
    int width = 0;             ///< pixels of the ray-traced image (the colour bar is added beside it);
    int height = 0;            ///< 0 for either: from the view's shape, 0 for both: 1200 on the longer side
    double r0 = 0;             ///< length unit r_p0 in m; 0: /parameters r0, else the mean radius
    std::optional<std::pair<double, double>> colour_range;  ///< r / r_p0 at the two ends of the bar
    double slab_half_width = 0;  ///< slab view: half-thickness in units of r_p0 (0: 3 mean radii)
    int threads = 1;
    std::string title;         ///< above the picture (default: none)
    bool antialias = true;
    std::string scene;         ///< also write the POV-Ray scene here (to tweak and render by hand)
    double bed_height = 0;     ///< box height in r_p0 (0: the top of the highest sphere); frames share one
};

/// Colour of the palette at t in [0, 1] (clamped): dark blue -> cyan -> green -> yellow -> red.
std::array<double, 3> palette(double t);
/// The same palette for gnuplot: "set palette defined (...)".
std::string gnuplot_palette();

/// What a picture shows: the box in units of r_p0, the spheres kept by the view, the colour range.
struct Scene {
    double r0 = 0, lx = 0, ly = 0, height = 0;  ///< box footprint and bed height (top of the highest sphere), / r_p0
    double pad = 0;                             ///< the largest radius, / r_p0
    std::pair<double, double> colour_range{0, 0};
    std::vector<size_t> shown;                  ///< indices of the spheres in the picture
    int width = 0, height_px = 0;
};
Scene plan_scene(const io::Packing& p, const RenderOptions& o);
/// The POV-Ray scene description of `plan` (a complete .pov file).
std::string pov_scene(const io::Packing& p, const Scene& plan, const RenderOptions& o);

/// Renders `p` into the PNG `output` (atomically; a tEXt "provenance" chunk records the chain).
/// Throws an I/O error naming the output when povray or gnuplot fails or is missing.
/// Returns the seconds spent in POV-Ray.
double render_packing(const io::Packing& p, const RenderOptions& o, const std::string& output,
                      const std::vector<io::ProvenanceRecord>& provenance);

/// Adds tEXt chunks (keyword, text) after the IHDR chunk of the PNG bytes `png`.
std::string png_with_text(const std::string& png, const std::vector<std::pair<std::string, std::string>>& text);

}  // namespace sizetopo::render

namespace sizetopo::render {
/// The `render` tool: reads the packing `input` ("-": stdin), records the options and the input in
/// the provenance, renders into `output`. Returns the seconds spent in POV-Ray.
double render_file(const std::string& input, const RenderOptions& o, const std::string& output);
/// The frames of a trajectory.h5 (deposit --trajectory) into DIR/frame_NNNNN.png, every `every`-th
/// frame, with one camera, box and colour range for all (those of the fullest frame), so the
/// pictures make a movie (e.g. ffmpeg -i DIR/frame_%05d.png movie.mp4). Returns the frames written.
int render_frames(const std::string& input, RenderOptions o, const std::string& dir, int every);
}  // namespace sizetopo::render
