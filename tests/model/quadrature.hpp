// Gauss-Legendre quadrature for the model tests (nodes by Newton iteration on P_n).
#pragma once
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace sizetopo::model::testing {

/// Nodes and weights of the n-point Gauss-Legendre rule on [-1, 1].
inline std::pair<std::vector<double>, std::vector<double>> gauss_legendre(int n) {
    std::vector<double> x(n), w(n);
    for (int i = 0; i < n; ++i) {
        double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = z;
            for (int k = 2; k <= n; ++k) { const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k; p0 = p1; p1 = p2; }
            dp = n * (z * p1 - p0) / (z * z - 1);
            const double dz = p1 / dp;
            z -= dz;
            if (std::fabs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2 / ((1 - z * z) * dp * dp);
    }
    return {x, w};
}

/// Composite Gauss-Legendre integral of f over [a, b]: `panels` panels of 20 points.
template <class F>
double integrate(F f, double a, double b, int panels = 16) {
    static const auto rule = gauss_legendre(20);
    double total = 0;
    const double h = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
        const double lo = a + p * h;
        for (std::size_t i = 0; i < rule.first.size(); ++i)
            total += 0.5 * h * rule.second[i] * f(lo + 0.5 * h * (rule.first[i] + 1));
    }
    return total;
}

}  // namespace sizetopo::model::testing
