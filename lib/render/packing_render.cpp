// POV-Ray scene of a packing, the ray-tracing run, and the gnuplot colour bar.
#include "render/packing_render.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unistd.h>
#include "core/error.hpp"
#include "core/signals.hpp"
#include "core/vec.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "io/h5.hpp"
#include "io/trajectory_file.hpp"

namespace sizetopo::render {

View parse_view(const std::string& name) {
    if (name == "side") return View::side;
    if (name == "cutaway" || name == "cut-away") return View::cutaway;
    if (name == "slab") return View::slab;
    usage_error("--view: expected side, cutaway or slab, got '" + name + "'");
}

std::string to_string(View v) {
    switch (v) {
        case View::side: return "side";
        case View::cutaway: return "cutaway";
        case View::slab: return "slab";
    }
    return "?";
}

namespace {
// Stops of the palette (t, r, g, b): one list for POV-Ray's sphere colours and gnuplot's bar.
constexpr double kStops[][4] = {
    {0.00, 0.16, 0.20, 0.62}, {0.25, 0.17, 0.56, 0.90}, {0.50, 0.30, 0.78, 0.50},
    {0.75, 0.98, 0.80, 0.20}, {1.00, 0.82, 0.18, 0.13}};

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}
// POV-Ray is y-up (and left-handed): a packing's (x, y, z) is POV's <x, z, y>, which also keeps the
// picture unmirrored (two axes swapped and the handedness changed).
std::string pov(double x, double y, double z) { return "<" + fmt(x) + "," + fmt(z) + "," + fmt(y) + ">"; }

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) { if (c == '\'') q += "'\\''"; else q += c; }
    return q + "'";
}
std::string gp_quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) { if (c == '"' || c == '\\') q += '\\'; q += c; }
    return q + "\"";
}

// The camera of a view, orthographic (no perspective distortion, like the paper's figure): the
// look-at point and direction in packing coordinates (units of r_p0) and the half extents of the
// visible rectangle, fitted to the box's corners widened by the largest radius.
struct Camera { Vec3 at, dir, right, up; double half_w, half_h; };
Camera camera_for(double lx, double ly, double height, double pad, View view) {
    Camera c;
    c.at = Vec3(lx / 2, ly / 2, height / 2);
    // side and cutaway: from the (x = Lx, y = 0) corner, about 25 degrees above the horizon; slab: face on (-y).
    c.dir = view == View::slab ? Vec3(0, -1, 0.12).normalized() : Vec3(0.62, -1.0, 0.55).normalized();
    c.right = (-c.dir).cross(Vec3(0, 0, 1)).normalized();
    c.up = c.right.cross(-c.dir);
    c.half_w = c.half_h = 0;
    for (double x : {0.0, lx})
        for (double y : {0.0, ly})
            for (double z : {0.0, height}) {
                const Vec3 q = Vec3(x, y, z) - c.at;
                c.half_w = std::max(c.half_w, std::abs(q.dot(c.right)));
                c.half_h = std::max(c.half_h, std::abs(q.dot(c.up)));
            }
    c.half_w = 1.03 * (c.half_w + pad);
    c.half_h = 1.03 * (c.half_h + pad);
    return c;
}
}  // namespace

std::array<double, 3> palette(double t) {
    t = std::clamp(t, 0.0, 1.0);
    for (size_t k = 1; k < std::size(kStops); ++k)
        if (t <= kStops[k][0]) {
            const double u = (t - kStops[k - 1][0]) / (kStops[k][0] - kStops[k - 1][0]);
            return {kStops[k - 1][1] + u * (kStops[k][1] - kStops[k - 1][1]), kStops[k - 1][2] + u * (kStops[k][2] - kStops[k - 1][2]),
                    kStops[k - 1][3] + u * (kStops[k][3] - kStops[k - 1][3])};
        }
    return {kStops[std::size(kStops) - 1][1], kStops[std::size(kStops) - 1][2], kStops[std::size(kStops) - 1][3]};
}

std::string gnuplot_palette() {
    std::string s = "set palette defined (";
    for (size_t k = 0; k < std::size(kStops); ++k)
        s += (k ? ", " : "") + fmt(kStops[k][0]) + " " + fmt(kStops[k][1]) + " " + fmt(kStops[k][2]) + " " + fmt(kStops[k][3]);
    return s + ")";
}

Scene plan_scene(const io::Packing& p, const RenderOptions& o) {
    if (p.size() == 0) data_error(p.source, "/particles: no spheres to render");
    Scene s;
    const double mean_r = std::accumulate(p.radius.begin(), p.radius.end(), 0.0) / p.size();
    s.r0 = o.r0 > 0 ? o.r0 : p.parameters.number("r0").value_or(mean_r);
    if (!(s.r0 > 0) || !std::isfinite(s.r0)) data_error(p.source, "/parameters r0: not a positive length");
    s.lx = p.edges[0] / s.r0;
    s.ly = p.edges[1] / s.r0;
    double top = 0, lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < p.size(); ++i) {
        top = std::max(top, (p.position[i][2] + p.radius[i]) / s.r0);
        lo = std::min(lo, p.radius[i] / s.r0);
        hi = std::max(hi, p.radius[i] / s.r0);
    }
    s.height = o.bed_height > 0 ? o.bed_height : top;
    if (o.colour_range) {
        s.colour_range = *o.colour_range;
    } else {  // the radii's range, outward to multiples of 0.05; a monodisperse bed gets 1 +- 0.1
        lo = std::floor(lo * 20 + 1e-9) / 20;
        hi = std::ceil(hi * 20 - 1e-9) / 20;
        if (hi - lo < 0.1) { const double m = 0.5 * (lo + hi); lo = m - 0.1; hi = m + 0.1; }
        s.colour_range = {lo, hi};
    }
    if (!(s.colour_range.second > s.colour_range.first)) usage_error("--colour-range: expected LO,HI with LO < HI");
    const double half = o.slab_half_width > 0 ? o.slab_half_width : 3 * mean_r / s.r0;
    for (size_t i = 0; i < p.size(); ++i) {
        const double x = p.position[i][0] / s.r0, y = p.position[i][1] / s.r0;
        if (o.view == View::cutaway && x > s.lx / 2 && y < s.ly / 2) continue;
        if (o.view == View::slab && std::abs(y - s.ly / 2) > half) continue;
        s.shown.push_back(i);
    }
    s.pad = hi;  // the largest radius, / r_p0: spheres stick out of the box by up to this
    const Camera cam = camera_for(s.lx, s.ly, s.height, s.pad, o.view);
    const double shape = cam.half_h / cam.half_w;  // height / width of the fitted view
    if (o.width > 0 && o.height > 0) { s.width = o.width; s.height_px = o.height; }
    else if (o.width > 0) { s.width = o.width; s.height_px = int(std::lround(o.width * shape)); }
    else if (o.height > 0) { s.height_px = o.height; s.width = int(std::lround(o.height / shape)); }
    else if (shape > 1) { s.height_px = 1200; s.width = int(std::lround(1200 / shape)); }
    else { s.width = 1200; s.height_px = int(std::lround(1200 * shape)); }
    if (s.width < 16 || s.height_px < 16 || s.width > 8000 || s.height_px > 8000)
        usage_error("--width/--height: between 16 and 8000 pixels");
    return s;
}

std::string pov_scene(const io::Packing& p, const Scene& s, const RenderOptions& o) {
    Camera cam = camera_for(s.lx, s.ly, s.height, s.pad, o.view);
    const double aspect = double(s.width) / s.height_px;  // widen one extent to the picture's shape
    if (cam.half_w / cam.half_h < aspect) cam.half_w = cam.half_h * aspect; else cam.half_h = cam.half_w / aspect;
    std::ostringstream f;
    f << "// sizetopo render: " << p.source << ", view " << to_string(o.view) << ", lengths in units of r_p0 = " << fmt(s.r0) << " m\n";
    f << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb 1 }\n";
    f << "background { rgb 1 }\n";
    const double far = 4 * std::max({s.lx, s.ly, s.height});
    const Vec3 from = cam.at + far * cam.dir;
    f << "camera { orthographic location " << pov(from[0], from[1], from[2]) << " look_at " << pov(cam.at[0], cam.at[1], cam.at[2])
      << " right x*" << fmt(2 * cam.half_w) << " up y*" << fmt(2 * cam.half_h) << " }\n";
    // Key light above and to the left of the camera (shadows), a weak fill light from the right.
    const Vec3 key = cam.at + far * (cam.dir - 0.7 * cam.right + 1.2 * cam.up);
    const Vec3 fill = cam.at + far * (cam.dir + 0.9 * cam.right - 0.1 * cam.up);
    f << "light_source { " << pov(key[0], key[1], key[2]) << " rgb 0.85 }\n";
    f << "light_source { " << pov(fill[0], fill[1], fill[2]) << " rgb 0.45 shadowless }\n";
    f << "#declare F = finish { ambient 0.18 diffuse 0.75 specular 0.25 roughness 0.03 }\n";
    // The floor: a thin light-grey slab under the footprint.
    const double t = 0.01 * std::max({s.lx, s.ly, s.height});
    f << "box { " << pov(0, 0, -t) << ", " << pov(s.lx, s.ly, 0) << " pigment { rgb 0.86 } finish { ambient 0.2 diffuse 0.7 } }\n";
    // The box outline: its 12 edges, to the bed's height.
    const double w = 0.0025 * std::max({s.lx, s.ly, s.height}) + 0.02;
    const double X[2] = {0, s.lx}, Y[2] = {0, s.ly}, Z[2] = {0, s.height};
    f << "#declare E = texture { pigment { rgb 0.15 } finish { ambient 0.3 diffuse 0.5 } }\n";
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
            f << "cylinder { " << pov(X[0], Y[a], Z[b]) << ", " << pov(X[1], Y[a], Z[b]) << ", " << fmt(w) << " texture { E } }\n";
            f << "cylinder { " << pov(X[a], Y[0], Z[b]) << ", " << pov(X[a], Y[1], Z[b]) << ", " << fmt(w) << " texture { E } }\n";
            f << "cylinder { " << pov(X[a], Y[b], Z[0]) << ", " << pov(X[a], Y[b], Z[1]) << ", " << fmt(w) << " texture { E } }\n";
        }
    const auto [lo, hi] = s.colour_range;
    f << "union {\n";
    for (size_t i : s.shown) {
        const auto c = palette((p.radius[i] / s.r0 - lo) / (hi - lo));
        f << "sphere { " << pov(p.position[i][0] / s.r0, p.position[i][1] / s.r0, p.position[i][2] / s.r0) << ", " << fmt(p.radius[i] / s.r0)
          << " pigment { rgb <" << fmt(c[0]) << "," << fmt(c[1]) << "," << fmt(c[2]) << "> } finish { F } }\n";
    }
    f << "}\n";
    return f.str();
}

namespace {
std::uint32_t crc32(const std::string& bytes) {  // PNG's CRC (ISO 3309, polynomial 0xEDB88320)
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}
std::string be32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
}
}  // namespace

std::string png_with_text(const std::string& png, const std::vector<std::pair<std::string, std::string>>& text) {
    // signature (8 bytes), then IHDR: length (4) type (4) data (13) crc (4) = 33 bytes.
    if (png.size() < 33 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0)
        throw std::runtime_error("png_with_text: not a PNG");
    std::string chunks;
    for (const auto& [key, value] : text) {
        std::string data = key + '\0';
        for (char c : value) data += (c == '\0' ? ' ' : c);
        const std::string body = "tEXt" + data;
        chunks += be32(std::uint32_t(data.size())) + body + be32(crc32(body));
    }
    return png.substr(0, 33) + chunks + png.substr(33);
}

double render_packing(const io::Packing& p, const RenderOptions& o, const std::string& output,
                      const std::vector<io::ProvenanceRecord>& provenance) {
    io::check_writable(output);
    const Scene s = plan_scene(p, o);
    char pattern[] = "/tmp/sizetopo-render.XXXXXX";
    if (!::mkdtemp(pattern)) io_error(output, "cannot create a temporary directory in /tmp");
    const std::string dir = pattern;
    // The signal handler unlinks files only: register each file the two programs write.
    struct Cleanup {
        std::string dir;
        std::vector<std::string> files;
        ~Cleanup() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
            for (const auto& f : files) signals::unregister_temporary(f);
        }
    } cleanup{dir, {}};
    for (const char* f : {"/scene.pov", "/raw.png", "/povray.log", "/compose.gp", "/gnuplot.log", "/final.png"}) {
        cleanup.files.push_back(dir + f);
        signals::register_temporary(dir + f);
    }
    const std::string scene_text = pov_scene(p, s, o);
    {
        std::ofstream scene(dir + "/scene.pov");
        scene << scene_text;
        if (!scene) io_error(output, "cannot write the POV-Ray scene in " + dir);
    }
    if (!o.scene.empty()) io::write_output(o.scene, scene_text);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string pov_cmd = "povray -D +I" + quoted(dir + "/scene.pov") + " +O" + quoted(dir + "/raw.png") + " +FN +W" +
                                std::to_string(s.width) + " +H" + std::to_string(s.height_px) + (o.antialias ? " +A0.1 +AM2 +R2" : " -A") +
                                " +WT" + std::to_string(std::max(1, o.threads)) + " > " + quoted(dir + "/povray.log") + " 2>&1";
    if (std::system(pov_cmd.c_str()) != 0 || !std::filesystem::exists(dir + "/raw.png")) {
        std::ifstream log(dir + "/povray.log");
        std::string line, last;
        while (std::getline(log, line)) if (!line.empty()) last = line;
        io_error(output, "povray failed (is it installed? apt-get install povray): " + last);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // gnuplot: the picture at 1:1 pixels, the colour bar on its right, an optional title above.
    const int bar = 190, top = o.title.empty() ? 10 : 50;
    const int W = s.width + bar, H = s.height_px + top;
    std::ostringstream g;
    g << "set terminal pngcairo size " << W << "," << H << " font 'sans,15'\n";
    g << "set output " << gp_quoted(dir + "/final.png") << "\n";
    g << "set encoding utf8\nunset key\nunset border\nunset xtics\nunset ytics\n";
    g << "set lmargin at screen 0\nset rmargin at screen " << fmt(double(s.width) / W) << "\n";
    g << "set bmargin at screen 0\nset tmargin at screen " << fmt(double(s.height_px) / H) << "\n";
    g << "set xrange [-0.5:" << s.width - 0.5 << "]\nset yrange [-0.5:" << s.height_px - 0.5 << "]\n";
    if (!o.title.empty()) g << "set label 1 " << gp_quoted(o.title) << " at screen 0.5, screen " << fmt(1 - 25.0 / H) << " center font 'sans,17'\n";
    g << gnuplot_palette() << "\n";
    g << "set cbrange [" << fmt(s.colour_range.first) << ":" << fmt(s.colour_range.second) << "]\n";
    g << "set colorbox vertical user origin screen " << fmt((s.width + 30.0) / W) << ", screen " << fmt(0.2 * s.height_px / H) << " size screen "
      << fmt(28.0 / W) << ", screen " << fmt(0.6 * s.height_px / H) << "\n";
    g << "set cblabel 'r_p / r_{p0}' offset 1,0\nset cbtics out nomirror\n";
    g << "plot " << gp_quoted(dir + "/raw.png") << " binary filetype=png with rgbimage, '+' using (-1e9):(-1e9):("
      << fmt(s.colour_range.first) << ") with points lc palette\n";
    {
        std::ofstream script(dir + "/compose.gp");
        script << g.str();
    }
    const std::string gp_cmd = "gnuplot " + quoted(dir + "/compose.gp") + " > " + quoted(dir + "/gnuplot.log") + " 2>&1";
    if (std::system(gp_cmd.c_str()) != 0 || !std::filesystem::exists(dir + "/final.png"))
        io_error(output, "gnuplot failed adding the colour bar (is gnuplot installed? apt-get install gnuplot-nox)");

    std::vector<std::pair<std::string, std::string>> text{{"Software", "sizetopo render (POV-Ray, gnuplot)"}};
    for (size_t k = 0; k < provenance.size(); ++k)
        for (const auto& [key, value] : provenance[k].fields)
            text.emplace_back("provenance." + std::to_string(k) + "." + key, value);
    for (auto& [key, value] : text) if (key.size() > 79) key.resize(79);  // PNG keywords: 1-79 bytes
    io::write_output(output, png_with_text(io::read_input(dir + "/final.png"), text));
    return seconds;
}

}  // namespace sizetopo::render

namespace sizetopo::render {

double render_file(const std::string& input, const RenderOptions& o, const std::string& output) {
    io::check_writable(output);
    const io::Packing p = io::read_packing(input);
    io::Provenance prov;
    prov.input(p.source, p.sha256, p.provenance);
    prov.param("view", to_string(o.view));
    prov.param("width", double(o.width));
    prov.param("height", double(o.height));
    if (o.r0 > 0) prov.param("r0", o.r0);
    if (o.colour_range) prov.param("colour_range", io::format_double(o.colour_range->first) + "," + io::format_double(o.colour_range->second));
    if (o.view == View::slab && o.slab_half_width > 0) prov.param("slab_half_width", o.slab_half_width);
    return render_packing(p, o, output, prov.chain());
}

}  // namespace sizetopo::render

namespace sizetopo::render {

int render_frames(const std::string& input, RenderOptions o, const std::string& dir, int every) {
    if (every < 1) usage_error("--every: expected a whole number >= 1");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) io_error(dir, "cannot create directory: " + ec.message());
    const io::H5In in = io::H5In::open(input);
    const io::TrajectoryIndex index = io::read_trajectory_index(in);
    if (index.frames() == 0) data_error(input, "no frames");
    // One framing for all: the last (fullest) frame's r_p0, box height and colour range.
    const io::Packing last = io::read_trajectory_frame(in, -1);
    const Scene whole = plan_scene(last, o);
    o.r0 = whole.r0;
    o.bed_height = whole.height;
    o.colour_range = whole.colour_range;
    if (o.width == 0 && o.height == 0) { o.width = whole.width; o.height = whole.height_px; }
    io::Provenance prov;
    prov.input(in);
    prov.param("frames_every", double(every));
    int written = 0;
    for (std::size_t k = 0; k < index.frames(); k += std::size_t(every)) {
        const io::Packing p = io::read_trajectory_frame(in, std::int64_t(k));
        if (p.size() == 0) continue;
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05d.png", written);  // consecutive, for ffmpeg
        render_packing(p, o, dir + name, prov.chain());
        ++written;
    }
    return written;
}

}  // namespace sizetopo::render
