// gnuplot rendering.
#include "compare/figure.hpp"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include "core/error.hpp"
#include "core/signals.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"

namespace sizetopo::compare {

namespace {
std::string gp_quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) { if (c == '"' || c == '\\') q += '\\'; q += c; }
    return q + "\"";
}
// A legend entry shown literally: '_' and '^' escaped from gnuplot's enhanced-text markup.
std::string literal_title(const std::string& s) {
    std::string t;
    for (char c : s) { if (c == '_' || c == '^') t += "\\"; t += c; }
    return gp_quoted(t);
}
std::string num(double v) { return std::isfinite(v) ? io::format_double(v) : "NaN"; }
}  // namespace

std::string gnuplot_script(const Figure& f, const std::string& terminal, const std::string& output) {
    std::string s;
    s += "set terminal " + terminal + "\n";
    s += "set output " + gp_quoted(output) + "\n";
    s += "set encoding utf8\nset datafile missing 'NaN'\n";
    if (!f.title.empty()) s += "set title " + gp_quoted(f.title) + "\n";
    s += "set xlabel " + gp_quoted(f.xlabel) + "\nset ylabel " + gp_quoted(f.ylabel) + "\n";
    s += "set key " + f.key + " box opaque\nset grid\n";
    if (f.log_x) s += "set logscale x\nset format x '10^{%T}'\n";
    if (f.x_range) s += "set xrange [" + num(f.x_range->first) + ":" + num(f.x_range->second) + "]\n";
    if (f.y_range) s += "set yrange [" + num(f.y_range->first) + ":" + num(f.y_range->second) + "]\n";
    bool three_d = false;
    for (size_t i = 0; i < f.series.size(); ++i) {
        const Series& se = f.series[i];
        three_d |= se.style == SeriesStyle::points3d;
        s += "$d" + std::to_string(i) + " << EOD\n";
        for (size_t k = 0; k < se.x.size(); ++k) {
            s += num(se.x[k]) + " " + num(se.y[k]);
            if (se.style == SeriesStyle::errorbars) s += " " + num(k < se.yerr.size() ? se.yerr[k] : 0.0);
            if (se.style == SeriesStyle::points3d)
                s += " " + num(se.z[k]) + " " + num(k < se.colour.size() ? se.colour[k] : 0.0) + " " + num(k < se.size.size() ? se.size[k] : 1.0);
            s += "\n";
        }
        s += "EOD\n";
    }
    if (three_d) {
        s += "set zlabel " + gp_quoted(f.zlabel) + " rotate parallel\nset view equal xyz\nset view 65,30\nset palette rgbformulae 33,13,10\n";
        s += "set cblabel " + gp_quoted(f.colour_label) + "\nunset key\n";
    }
    s += three_d ? "splot " : "plot ";
    for (size_t i = 0; i < f.series.size(); ++i) {
        const Series& se = f.series[i];
        const std::string d = "$d" + std::to_string(i);
        if (i) s += ", \\\n     ";
        switch (se.style) {
            case SeriesStyle::points: s += d + " using 1:2 with points pt 7 ps 0.8"; break;
            case SeriesStyle::lines: s += d + " using 1:2 with lines lw 2 dt " + std::to_string(se.dash); break;
            case SeriesStyle::errorbars: s += d + " using 1:2:3 with yerrorbars pt 7 ps 0.8"; break;
            case SeriesStyle::steps: s += d + " using 1:2 with histeps lw 2 dt " + std::to_string(se.dash); break;
            case SeriesStyle::points3d: s += d + " using 1:2:3:5:4 with points pt 7 ps variable lc palette"; break;
        }
        s += " title " + literal_title(se.title);
    }
    return s + "\n";
}

bool render(const Figure& f, const std::string& base) {
    bool any = false;
    for (const auto& se : f.series) any |= !se.x.empty();
    if (!any) return false;
    struct Target { std::string ext, terminal; };
    const Target targets[] = {{".png", "pngcairo size 1000,720 font 'sans,14'"}, {".svg", "svg size 1000,720 dynamic font 'sans,14'"}};
    for (const auto& t : targets) {
        const std::string out = base + t.ext;
        io::check_writable(out);
        const std::string tmp = out + ".tmp." + std::to_string(::getpid());
        const std::string script_path = base + t.ext + ".gp.tmp." + std::to_string(::getpid());
        signals::register_temporary(tmp);
        signals::register_temporary(script_path);
        {
            std::ofstream script(script_path);
            script << gnuplot_script(f, t.terminal, tmp);
        }
        const std::string cmd = "gnuplot " + gp_quoted(script_path) + " 2>/dev/null";
        const int rc = std::system(cmd.c_str());
        std::filesystem::remove(script_path);
        signals::unregister_temporary(script_path);
        std::error_code ec;
        if (rc != 0 || !std::filesystem::exists(tmp, ec) || std::filesystem::file_size(tmp, ec) == 0) {
            std::filesystem::remove(tmp, ec);
            signals::unregister_temporary(tmp);
            io_error(out, "gnuplot failed (is gnuplot installed? apt-get install gnuplot-nox)");
        }
        std::filesystem::rename(tmp, out);
        signals::unregister_temporary(tmp);
    }
    return true;
}

bool looks_like_png(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    return in.gcount() == 8 && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

bool looks_like_svg(const std::string& path) {
    std::ifstream in(path);
    std::string head(4096, '\0');
    in.read(head.data(), head.size());
    head.resize(size_t(in.gcount()));
    return head.find("<svg") != std::string::npos;
}

}  // namespace sizetopo::compare
