// Figures through gnuplot: a small description (series of points, lines, error bars) rendered to
// PNG and SVG with readable axes, written atomically like every other output.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sizetopo::compare {

enum class SeriesStyle { points, lines, errorbars, steps, points3d };

struct Series {
    std::string title;
    std::vector<double> x, y, yerr;  ///< yerr only for errorbars
    std::vector<double> z, colour;   ///< points3d: z and the colour value (palette)
    std::vector<double> size;        ///< points3d: point size per point (e.g. radius)
    SeriesStyle style = SeriesStyle::points;
    int dash = 1;                    ///< gnuplot dash type for lines (1 solid, 2 dashed, ...)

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
    bool log_x = false;
    std::optional<std::pair<double, double>> x_range, y_range;
    std::vector<Series> series;
    std::string key = "top left";    ///< gnuplot key placement
};

/// The gnuplot script for `f` (data inline), with `terminal` e.g. "pngcairo size 1000,700".
std::string gnuplot_script(const Figure& f, const std::string& terminal, const std::string& output);
/// Renders BASE.png and BASE.svg (temporaries renamed on success); returns false, writing
/// nothing, when no series has data. Throws an I/O error naming the file when gnuplot fails.
bool render(const Figure& f, const std::string& base);
/// True when the file starts like a PNG, or is an SVG document (used by tests and by compare).
bool looks_like_png(const std::string& path);
bool looks_like_svg(const std::string& path);

}  // namespace sizetopo::compare
