// hist:FILE — reads a measured d_s histogram (CSV) for the empirical gap law: localstats'
// pdf_ds_over_r0.csv (--distributions DIR) as it is, or any table with bins in columns
// ds_lo_over_r0 and ds_hi_over_r0 (edges) or ds_over_r0 (centres of equal-width bins), and
// weights in count, or pdf or density (times the bin width).
#include <algorithm>
#include <cmath>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {

std::unique_ptr<GapLaw> make_histogram_gap(const std::string& path) {
    const io::CsvTable t = io::read_csv(path);
    if (t.rows.empty()) data_error(t.source, "the gap histogram has no rows");
    std::vector<double> edges;
    // Bin edges from two columns of lower and upper edges; bins must be contiguous.
    auto edges_from = [&](const std::string& lo_column, const std::string& hi_column) {
        const auto lo = t.numbers(lo_column), hi = t.numbers(hi_column);
        for (std::size_t i = 0; i + 1 < lo.size(); ++i)
            if (std::fabs(hi[i] - lo[i + 1]) > 1e-9 * std::max(1.0, std::fabs(hi[i])))
                data_error(t.source, "line " + std::to_string(t.line_of(i + 1)) + ", column " + lo_column + ": bins must be contiguous (" +
                                         lo_column + " of a row = " + hi_column + " of the previous)");
        edges = lo;
        edges.push_back(hi.back());
    };
    if (t.has("ds_lo_over_r0") && t.has("ds_hi_over_r0")) {
        edges_from("ds_lo_over_r0", "ds_hi_over_r0");
    } else if (t.has("lo") && t.has("hi")) {
        // localstats --distributions: pdf_ds_over_r0.csv (columns lo, hi, value, count, pdf, cdf)
        const std::string quantity = t.meta("quantity");
        if (!quantity.empty() && quantity != "ds_over_r0")
            data_error(t.source, "this is the distribution of '" + quantity +
                                     "', not of the gap ds_over_r0 (localstats writes that to pdf_ds_over_r0.csv)");
        edges_from("lo", "hi");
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
        data_error(t.source, "missing column 'ds_over_r0' (or 'ds_lo_over_r0' and 'ds_hi_over_r0', or localstats' 'lo' and 'hi') of the gap histogram");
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
