#include "studies/fit.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace eulerlab::fit {

namespace {

std::vector<double> logs(const std::vector<double>& v, const char* what) {
    std::vector<double> out;
    out.reserve(v.size());
    for (double x : v) {
        if (!(x > 0.0)) throw std::invalid_argument(std::string("fit::power: non-positive ") + what);
        out.push_back(std::log(x));
    }
    return out;
}
}  // namespace

Line line(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) throw std::invalid_argument("fit::line: x and y differ in length");
    Line l;
    l.points = x.size();
    const Eigen::Index n = Eigen::Index(x.size());
    if (n < 2) return l;
    // Centred design [1, x - mean]: the columns are orthogonal, which keeps the normal
    // matrix well conditioned when x spans only a few units far from zero (log dt).
    const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n), yv(y.data(), n);
    const double mx = xv.mean();
    Eigen::MatrixXd a(n, 2);
    a.col(0).setOnes();
    a.col(1) = xv.array() - mx;
    if (a.col(1).squaredNorm() == 0.0) return l;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    const Eigen::Vector2d beta = qr.solve(yv);
    l.slope = beta(1);
    l.intercept = beta(0) - beta(1) * mx;
    if (n < 3) return l;
    const double ssr = (yv - a * beta).squaredNorm();
    const double s2 = ssr / double(n - 2);
    const Eigen::Matrix2d cov = s2 * (a.transpose() * a).inverse();
    // Back from the centred intercept a = b0 - mx b1: var(a) = var(b0) + mx² var(b1) - 2 mx cov(b0, b1).
    l.se_slope = std::sqrt(cov(1, 1));
    l.se_intercept = std::sqrt(cov(0, 0) + mx * mx * cov(1, 1) - 2.0 * mx * cov(0, 1));
    return l;
}

double Power::at(double dt) const { return c * std::pow(dt, p); }
double Power::dt_for(double err) const { return std::pow(err / c, 1.0 / p); }

Power power(const std::vector<double>& dt, const std::vector<double>& err) {
    const Line l = line(logs(dt, "dt"), logs(err, "error"));
    Power pw;
    pw.points = l.points;
    pw.p = l.slope;
    pw.se_p = l.se_slope;
    pw.log_c = l.intercept;
    pw.se_log_c = l.se_intercept;
    pw.c = std::exp(l.intercept);
    pw.se_c = pw.c * l.se_intercept;
    return pw;
}

std::vector<double> local_slopes(const std::vector<double>& dt, const std::vector<double>& err) {
    const std::vector<double> lx = logs(dt, "dt"), ly = logs(err, "error");
    std::vector<double> s;
    for (std::size_t i = 0; i + 1 < lx.size(); ++i) s.push_back((ly[i + 1] - ly[i]) / (lx[i + 1] - lx[i]));
    return s;
}

}  // namespace eulerlab::fit
