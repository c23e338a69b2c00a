// Figures through gnuplot: a small description (series of points, lines, error bars, labels)
// rendered to PNG and SVG in the style of compare/style.hpp, written atomically like every other
// output. The description is what the tests inspect (cases in the key, colours, data ranges).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sizetopo::compare {

enum class SeriesStyle { points, lines, errorbars, steps, points3d, labels };

struct Series {
    std::string title;
    std::vector<double> x, y, yerr;  ///< yerr only for errorbars
    std::vector<double> z, colour;   ///< points3d: z and the colour value (palette)
    std::vector<double> size;        ///< points3d: point size per point (e.g. radius)
    SeriesStyle style = SeriesStyle::points;
    std::vector<std::string> text;   ///< labels: one text per point
    int dash = 1;                    ///< gnuplot dash type for lines (1 solid, 2 dashed, ...)
    std::string rgb;                 ///< "#RRGGBB"; empty: gnuplot's own sequence
    int point_type = 7;              ///< gnuplot point type (7 filled circle)
    double point_size = 1.7, line_width = 2.5;
    std::string options;             ///< extra gnuplot options of this series (e.g. a label's alignment)
    bool key_only = false;           ///< an entry of the key only (no data): explains a line or marker style

    static Series of(std::string title, SeriesStyle style, std::vector<double> x, std::vector<double> y,
                     std::vector<double> yerr = {}) {
        Series s;
        s.title = std::move(title);
        s.style = style;
        s.x = std::move(x);
        s.y = std::move(y);
        s.yerr = std::move(yerr);
        return s;
    }
};

struct Figure {
    std::string title, xlabel, ylabel, zlabel, colour_label;
    std::string caption;             ///< for the report: what it shows, which cases, N, seeds, options
    bool log_x = false;
    std::optional<std::pair<double, double>> x_range, y_range;  ///< a NaN bound: gnuplot's autoscale
    std::vector<Series> series;
    std::string key = "outside below center horizontal maxcols 2 box";  ///< gnuplot key placement (style::key_outside)
    bool log_y = false;
};

/// The gnuplot script for `f` (data inline), with `terminal` e.g. style::png_terminal().
std::string gnuplot_script(const Figure& f, const std::string& terminal, const std::string& output);
/// Renders BASE.png and BASE.svg (style::png_terminal, svg_terminal; temporaries renamed on
/// success); returns false, writing
/// nothing, when no series has data. Throws an I/O error naming the file when gnuplot fails.
bool render(const Figure& f, const std::string& base);
/// True when the file starts like a PNG, or is an SVG document (used by tests and by compare).
bool looks_like_png(const std::string& path);
bool looks_like_svg(const std::string& path);

}  // namespace sizetopo::compare
