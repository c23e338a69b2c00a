// hist:FILE — reads a measured d_s histogram (CSV, e.g. from `localstats`) for the empirical gap
// law. Bins: columns ds_lo_over_r0 and ds_hi_over_r0 (edges), or ds_over_r0 (centres of
// equal-width bins). Weights: pdf or density (times the bin width), or count.
#include <cmath>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {

std::unique_ptr<GapLaw> make_histogram_gap(const std::string& path) {
    const io::CsvTable t = io::read_csv(path);
    if (t.rows.empty()) data_error(t.source, "the gap histogram has no rows");
    std::vector<double> edges, widths;
    if (t.has("ds_lo_over_r0") && t.has("ds_hi_over_r0")) {
        const auto lo = t.numbers("ds_lo_over_r0"), hi = t.numbers("ds_hi_over_r0");
        for (std::size_t i = 0; i + 1 < lo.size(); ++i)
            if (std::fabs(hi[i] - lo[i + 1]) > 1e-9 * std::max(1.0, std::fabs(hi[i])))
                data_error(t.source, "column ds_lo_over_r0, row " + std::to_string(i + 2) +
                                         ": bins must be contiguous (ds_lo of a row = ds_hi of the previous)");
        edges = lo;
        edges.push_back(hi.back());
    } else if (t.has("ds_over_r0")) {
        const auto centre = t.numbers("ds_over_r0");
        if (centre.size() < 2) data_error(t.source, "column ds_over_r0: need at least two bin centres to infer the width");
        const double width = centre[1] - centre[0];
        for (std::size_t i = 0; i < centre.size(); ++i) {
            if (i > 0 && std::fabs(centre[i] - centre[i - 1] - width) > 1e-6 * std::fabs(width))
                data_error(t.source, "column ds_over_r0, row " + std::to_string(i + 1) +
                                         ": bin centres must be equally spaced (or give ds_lo_over_r0, ds_hi_over_r0)");
            edges.push_back(centre[i] - 0.5 * width);
        }
        edges.push_back(centre.back() + 0.5 * width);
        if (edges.front() < 0 && edges.front() > -1e-12) edges.front() = 0;
    } else {
        data_error(t.source, "missing column 'ds_over_r0' (or 'ds_lo_over_r0' and 'ds_hi_over_r0') of the gap histogram");
    }
    std::vector<double> weights;
    if (t.has("count")) {
        weights = t.numbers("count");
    } else {
        const std::string column = t.has("pdf") ? "pdf" : t.has("density") ? "density" : "";
        if (column.empty()) data_error(t.source, "missing column 'pdf' (or 'density' or 'count') of the gap histogram");
        weights = t.numbers(column);
        for (std::size_t i = 0; i < weights.size(); ++i) weights[i] *= edges[i + 1] - edges[i];
    }
    return make_histogram_gap(std::move(edges), std::move(weights), t.source);
}

}  // namespace sizetopo::model
