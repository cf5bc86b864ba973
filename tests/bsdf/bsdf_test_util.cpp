#include "bsdf_test_util.h"

#include <cstdio>
#include <fstream>

namespace pbr::test {

namespace {

double gammaSeries(double a, double x) {
    double sum = 1.0 / a, term = sum;
    for (int n = 1; n < 10000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double gammaContinuedFraction(double a, double x) {
    const double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-15) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chiSquarePValue(double chi2, int dof) {
    if (chi2 <= 0.0) return 1.0;
    double a = 0.5 * dof, x = 0.5 * chi2;
    return x < a + 1.0 ? 1.0 - gammaSeries(a, x) : gammaContinuedFraction(a, x);
}

ChiSquareResult chiSquareTest(const std::function<bool(Pcg32&, glm::vec3&)>& sampler,
                              const std::function<double(glm::vec3)>& pdf, int sampleCount,
                              int thetaBins, uint64_t seed, const std::string& dumpName,
                              double alpha) {
    const int phiBins = 2 * thetaBins;
    const double dTheta = M_PI / thetaBins, dPhi = 2.0 * M_PI / phiBins;
    std::vector<double> observed(static_cast<size_t>(thetaBins * phiBins), 0.0);
    std::vector<double> expected(observed.size(), 0.0);
    ChiSquareResult result;

    Pcg32 rng(seed);
    for (int i = 0; i < sampleCount; ++i) {
        glm::vec3 w;
        if (!sampler(rng, w)) continue;
        double len = glm::length(glm::dvec3(w));
        if (!(std::abs(len - 1.0) < 1e-3)) continue;  // not a direction: counts as a failure
        double theta = std::acos(std::clamp(static_cast<double>(w.z) / len, -1.0, 1.0));
        double phi = std::atan2(static_cast<double>(w.y), static_cast<double>(w.x));
        if (phi < 0.0) phi += 2.0 * M_PI;
        int ti = std::min(thetaBins - 1, static_cast<int>(theta / dTheta));
        int pi = std::min(phiBins - 1, static_cast<int>(phi / dPhi));
        observed[static_cast<size_t>(ti * phiBins + pi)] += 1.0;
        ++result.validSamples;
    }

    // Gauss-Legendre, 5x5 nodes per cell in (theta, phi) with the sin(theta) Jacobian. The nodes
    // lie strictly inside the cells: a rule with nodes on the cell edges (Simpson) evaluates the
    // pdf *at* theta = pi/2, where a reflection pdf jumps to 0, and so gives the first row below
    // the horizon expected samples it can never receive (that false mass was 0.2% at GGX alpha 1).
    const int nodes = 5;
    const double gaussX[nodes] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                  0.9061798459386640};
    const double gaussW[nodes] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                  0.4786286704993665, 0.2369268850561891};
    for (int ti = 0; ti < thetaBins; ++ti) {
        for (int pi = 0; pi < phiBins; ++pi) {
            double sum = 0.0;
            for (int a = 0; a < nodes; ++a) {
                double theta = (ti + 0.5 + 0.5 * gaussX[a]) * dTheta;
                for (int b = 0; b < nodes; ++b) {
                    double phi = (pi + 0.5 + 0.5 * gaussX[b]) * dPhi;
                    sum += gaussW[a] * gaussW[b] * pdf(directionFromAngles(theta, phi)) *
                           std::sin(theta);
                }
            }
            double integral = sum * (0.5 * dTheta) * (0.5 * dPhi);
            expected[static_cast<size_t>(ti * phiBins + pi)] = integral * sampleCount;
            result.pdfIntegral += integral;
        }
    }

    // Pearson's chi-square over cells sorted by expected count, merging the small ones (pbrt).
    std::vector<size_t> order(observed.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });
    double pooledExpected = 0.0, pooledObserved = 0.0;
    int pooledCells = 0;
    double chi2 = 0.0;
    int dof = 0;
    for (size_t idx : order) {
        if (expected[idx] == 0.0) {
            if (observed[idx] > sampleCount * 1e-5) {
                // Samples where the pdf says none can be: an outright failure.
                chi2 = INFINITY;
            }
            continue;
        }
        if (expected[idx] < 5.0) {
            pooledExpected += expected[idx];
            pooledObserved += observed[idx];
            ++pooledCells;
        } else if (pooledCells > 0 && pooledExpected < 5.0) {
            // Too little to stand alone yet: add this cell to the pool.
            pooledExpected += expected[idx];
            pooledObserved += observed[idx];
            ++pooledCells;
        } else {
            double diff = observed[idx] - expected[idx];
            chi2 += diff * diff / expected[idx];
            ++dof;
        }
    }
    if (pooledCells > 0) {
        double diff = pooledObserved - pooledExpected;
        chi2 += diff * diff / pooledExpected;
        ++dof;
    }
    // Degrees of freedom: cells minus one (the total count is fixed).
    result.dof = std::max(dof - 1, 1);
    result.chi2 = chi2;
    result.pValue = std::isinf(chi2) ? 0.0 : chiSquarePValue(chi2, result.dof);

    if (result.pValue < alpha) {
        result.dumpPath = dumpName + ".txt";
        std::ofstream out(result.dumpPath);
        out << "# chi2 = " << chi2 << " dof = " << result.dof << " p = " << result.pValue
            << "\n# rows theta bins, columns phi bins; observed then expected\n";
        for (int pass = 0; pass < 2; ++pass) {
            const std::vector<double>& table = pass == 0 ? observed : expected;
            out << (pass == 0 ? "observed\n" : "expected\n");
            for (int ti = 0; ti < thetaBins; ++ti) {
                for (int pi = 0; pi < phiBins; ++pi)
                    out << table[static_cast<size_t>(ti * phiBins + pi)] << ' ';
                out << '\n';
            }
        }
    }
    return result;
}

}  // namespace pbr::test
