// gnuplot rendering.
#include "compare/figure.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include "compare/style.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"

namespace sizetopo::compare {

namespace {
std::string gp_quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '\n') { q += "\\n"; continue; }  // a line break inside a title
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}
// A legend entry shown literally: '_' and '^' escaped from gnuplot's enhanced-text markup.
std::string literal_title(const std::string& s) {
    std::string t;
    for (char c : s) { if (c == '_' || c == '^') t += "\\"; t += c; }
    return gp_quoted(t);
}
std::string num(double v) { return std::isfinite(v) ? io::format_double(v) : "NaN"; }
int titled(const Figure& f) {
    int n = 0;
    for (const auto& se : f.series) n += !se.title.empty();
    return n;
}
// The longest key entry, in characters (UTF-8 code points).
std::size_t longest_title(const Figure& f) {
    std::size_t most = 0;
    for (const auto& se : f.series) {
        std::size_t n = 0;
        for (unsigned char c : se.title) n += (c & 0xC0) != 0x80;
        most = std::max(most, n);
    }
    return most;
}
// A two-column key below the axes becomes one column with few entries, or with entries too long
// for half the width (26 characters at the key's font; gnuplot would fall back to one column
// itself, and the canvas, sized for two, would squeeze the axes).
std::string key_of(const Figure& f) {
    std::string k = f.key;
    const auto at = k.find("maxcols 2");
    if (at != std::string::npos && (titled(f) <= 10 || longest_title(f) > 26)) k.replace(at, 9, "maxcols 1");
    return k;
}
}  // namespace

std::string gnuplot_script(const Figure& f, const std::string& terminal, const std::string& output) {
    std::string s;
    s += "set terminal " + terminal + "\n";
    s += "set output " + gp_quoted(output) + "\n";
    s += "set encoding utf8\nset datafile missing 'NaN'\n";
    s += style::custom_dash_definitions();
    if (!f.title.empty()) s += "set title " + gp_quoted(f.title) + "\n";
    s += "set xlabel " + gp_quoted(f.xlabel) + "\nset ylabel " + gp_quoted(f.ylabel) + "\n";
    bool three_d = false;
    for (const Series& se : f.series) three_d |= se.style == SeriesStyle::points3d;
    s += "set key " + key_of(f) + " " + style::key_font + "\nset grid lc rgb '#d0d0d0'\n";
    if (!three_d) s += "set border 3\nset tics nomirror out\n";
    if (f.log_x) s += "set logscale x\nset format x '10^{%T}'\n";
    if (f.log_y) s += "set logscale y\nset format y '10^{%T}'\n";
    // A NaN bound of a range is left to gnuplot ("*").
    auto bound = [](double v) { return std::isfinite(v) ? num(v) : std::string("*"); };
    if (f.x_range) s += "set xrange [" + bound(f.x_range->first) + ":" + bound(f.x_range->second) + "]\n";
    if (f.y_range) s += "set yrange [" + bound(f.y_range->first) + ":" + bound(f.y_range->second) + "]\n";
    for (size_t i = 0; i < f.series.size(); ++i) {
        const Series& se = f.series[i];
        if (se.key_only) continue;
        s += "$d" + std::to_string(i) + " << EOD\n";
        const bool joined = se.style == SeriesStyle::lines || se.style == SeriesStyle::steps;
        for (size_t k = 0; k < se.x.size(); ++k) {
            // A NaN breaks a line only as a blank line: as a 'missing' value gnuplot joins across it.
            if (joined && !(std::isfinite(se.x[k]) && std::isfinite(se.y[k]))) {
                s += "\n";
                continue;
            }
            s += num(se.x[k]) + " " + num(se.y[k]);
            if (se.style == SeriesStyle::labels) s += " " + gp_quoted(k < se.text.size() ? se.text[k] : "");
            if (se.style == SeriesStyle::errorbars) s += " " + num(k < se.yerr.size() ? se.yerr[k] : 0.0);
            if (se.style == SeriesStyle::points3d)
                s += " " + num(se.z[k]) + " " + num(k < se.colour.size() ? se.colour[k] : 0.0) + " " + num(k < se.size.size() ? se.size[k] : 1.0);
            s += "\n";
        }
        s += "EOD\n";
    }
    if (three_d) {
        s += "set zlabel " + gp_quoted(f.zlabel) + " rotate parallel\nset view equal xyz\nset view 65,30\n";
        // viridis (style.hpp), not a rainbow: ordered values, colour-blind safe.
        const auto v = style::viridis(9);
        s += "set palette defined (";
        for (size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + std::to_string(k) + " " + gp_quoted(v[k]);
        s += ")\n";
        s += "set cblabel " + gp_quoted(f.colour_label) + "\nunset key\n";
    }
    s += three_d ? "splot " : "plot ";
    for (size_t i = 0; i < f.series.size(); ++i) {
        const Series& se = f.series[i];
        const std::string d = se.key_only ? std::string("keyentry") : "$d" + std::to_string(i);
        if (i) s += ", \\\n     ";
        const std::string pt = " pt " + std::to_string(se.point_type) + " ps " + num(se.point_size);
        const std::string lt = " lw " + num(se.line_width) + " dt " + std::to_string(se.dash);
        auto cols = [&](const char* u) { return se.key_only ? std::string() : std::string(" using ") + u; };
        switch (se.style) {
            case SeriesStyle::points: s += d + cols("1:2") + " with points" + pt; break;
            case SeriesStyle::lines: s += d + cols("1:2") + " with lines" + lt; break;
            case SeriesStyle::errorbars: s += d + cols("1:2:3") + " with yerrorbars" + pt + " lw 1.5"; break;
            case SeriesStyle::steps: s += d + cols("1:2") + " with steps" + lt; break;
            case SeriesStyle::points3d: s += d + " using 1:2:3:5:4 with points pt 7 ps variable lc palette"; break;
            case SeriesStyle::labels: s += d + " using 1:2:3 with labels font ',16'"; break;
        }
        if (!se.rgb.empty() && se.style != SeriesStyle::points3d) s += (se.style == SeriesStyle::labels ? " tc rgb " : " lc rgb ") + gp_quoted(se.rgb);
        if (!se.options.empty()) s += " " + se.options;
        s += se.title.empty() ? std::string(" notitle") : " title " + literal_title(se.title);
    }
    return s + "\n";
}

bool render(const Figure& f, const std::string& base) {
    bool any = false;
    for (const auto& se : f.series) any |= !se.x.empty() && !se.key_only;
    if (!any) return false;
    struct Target { std::string ext, terminal; };
    const std::string key = key_of(f);   // key rows: titled series over the key's columns
    const int columns = key.find("maxcols 2") != std::string::npos ? 2 : 1;
    const int rows = key.find("outside below") != std::string::npos ? (titled(f) + columns - 1) / columns : 0;
    const Target targets[] = {{".png", style::png_terminal(rows)}, {".svg", style::svg_terminal(rows)}};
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
