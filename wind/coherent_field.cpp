#include "wind/coherent_field.hpp"
#include "wind/wind_synth.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <random>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::wind {
namespace {

// Above the frequency where even the closest pair has a coherence below this,
// the components are generated independently (no Cholesky): e^-27.6 = 1e-12.
constexpr double kNegligibleCoherenceExponent = 27.6;
constexpr double kCoincidentM = 1e-6;  // points closer than this are the same point

}  // namespace

void checkCoherentOptions(const CoherentOptions& o) {
    static const char* names[3] = {"u", "v", "w"};
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(o.coherence.decay[c]) || o.coherence.decay[c] <= 0)
            throw InputError("", "--coherence-decay",
                             std::string("the coherence decay of ") + names[c] +
                                 " must be a positive number (0 would make the points fully coherent)");
    if (!std::isfinite(o.coherence.scaleM) || o.coherence.scaleM < 0)
        throw InputError("", "--coherence-scale", "the coherence scale must be positive (0: the IEC default)");
    if (o.profile == ProfileLaw::Power && (!std::isfinite(o.shearExponent) || o.shearExponent < 0 || o.shearExponent > 1))
        throw InputError("", "--shear-exponent", "must be between 0 and 1");
    resolveSpectrumModel(o.synth);
}

ProfileSettings calcProfileSettings(const CoherentOptions& o) {
    ProfileSettings p;
    p.law = o.profile;
    p.shearExponent = o.shearExponent;
    p.roughnessM = o.synth.roughnessM;
    p.referenceHeightM = o.synth.heightM;
    return p;
}

SpectrumModel resolveModelAtHeight(const CoherentOptions& o, double z) {
    SpectrumModel m = resolveSpectrumModel(o.synth);  // at the reference height
    const double zRef = o.synth.heightM;
    const double ratio = calcLengthScale(o.synth.lengthLaw, z, o.synth.roughnessM) /
                         calcLengthScale(o.synth.lengthLaw, zRef, o.synth.roughnessM);
    m.meanSpeedMs *= calcProfileFactor(calcProfileSettings(o), z);
    m.heightM = z;
    if (m.meanSpeedMs > 0) m.turbulenceIntensity = m.sigma[0] / m.meanSpeedMs;
    for (int c = 0; c < 3; ++c)
        if (!(m.kind == SpectrumKind::Davenport && c == 0)) m.lengthM[c] *= ratio;
    return m;
}

double calcCoherenceScale(const CoherentOptions& o) {
    return o.coherence.scaleM > 0 ? o.coherence.scaleM : 8.1 * 0.7 * std::min(o.synth.heightM, 60.0);
}

double calcTargetCoherence(const CoherentOptions& o, double uRef, int c, double r, double f) {
    const double a = f * r / uRef, b = 0.12 * r / calcCoherenceScale(o);
    return std::exp(-o.coherence.decay[c] * std::sqrt(a * a + b * b));
}

CoherentSeries synthesizeCoherentOutputs(const CoherentOptions& o, const std::vector<std::array<double, 2>>& points,
                                         const std::vector<CoherentOutput>& outputs) {
    checkCoherentOptions(o);
    if (points.empty()) throw InputError("", "points", "no points to generate the wind at");
    for (const CoherentOutput& q : outputs)
        if (q.node >= points.size() || !std::isfinite(q.delayS))
            throw InputError("", "points", "an output refers to no generation point or has a non-finite delay");
    const std::size_t P = points.size();
    CoherentSeries r;
    r.points = points;
    r.rateHz = o.synth.rateHz;
    const std::size_t N = static_cast<std::size_t>(std::llround(o.synth.durationS * o.synth.rateHz));
    const std::size_t M = nextSmooth(N);
    r.samples = N;
    r.fftLength = M;
    r.meanSpeedRefMs = resolveSpectrumModel(o.synth).meanSpeedMs;
    const double uRef = r.meanSpeedRefMs;
    const double z0 = o.synth.roughnessM;
    for (const auto& p : points) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
            throw InputError("", "points", "a point has a non-finite coordinate");
        if (p[1] <= z0)
            throw InputError("", "points", "a point at height " + std::to_string(p[1]) +
                                               " m is not above the roughness length");
        r.models.push_back(resolveModelAtHeight(o, p[1]));
    }
    Eigen::MatrixXd dist(P, P);
    double rMin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < P; ++i)
        for (std::size_t j = 0; j < P; ++j) {
            dist(i, j) = std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]);
            if (i != j) {
                if (dist(i, j) < kCoincidentM)
                    throw InputError("", "points", "points " + std::to_string(i) + " and " + std::to_string(j) +
                                                       " coincide in the plane normal to the wind");
                rMin = std::min(rMin, dist(i, j));
            }
        }
    const double df = o.synth.rateHz / double(M);
    const std::size_t kmax = (M - 1) / 2;
    std::mt19937_64 gen(o.synth.seed);
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::Unscaled);
    std::vector<std::complex<double>> spec(P * M), out(M);
    Eigen::MatrixXd S(P, P);
    Eigen::VectorXd sqrtS(P), cosPhi(P), sinPhi(P), re(P), im(P);
    Eigen::LLT<Eigen::MatrixXd> llt(P);
    for (int c = 0; c < 3; ++c) {
        const double a = o.coherence.decay[c];
        r.independentAboveHz[c] = P > 1 ? kNegligibleCoherenceExponent * uRef / (a * rMin) : 0.0;
        std::fill(spec.begin(), spec.end(), std::complex<double>(0, 0));
        for (std::size_t k = 1; k <= kmax; ++k) {
            const double f = double(k) * df;
            for (std::size_t i = 0; i < P; ++i) {
                sqrtS(i) = std::sqrt(calcModelPsd(r.models[i], c, f));
                const double phase = double(gen() >> 11) * 0x1.0p-53 * 2.0 * units::kPi;
                cosPhi(i) = std::cos(phase);
                sinPhi(i) = std::sin(phase);
            }
            // x_i(t) = sum_k sum_j H_ij(f_k) sqrt(2 df) cos(2 pi f_k t + phi_jk), H H^T = S(f_k).
            const double amp = 0.5 * std::sqrt(2.0 * df);
            if (P == 1 || f > r.independentAboveHz[c]) {
                re = sqrtS.cwiseProduct(cosPhi);
                im = sqrtS.cwiseProduct(sinPhi);
            } else {
                for (std::size_t j = 0; j < P; ++j)
                    for (std::size_t i = j; i < P; ++i)
                        S(i, j) = sqrtS(i) * sqrtS(j) * (i == j ? 1.0 : calcTargetCoherence(o, uRef, c, dist(i, j), f));
                llt.compute(S);
                if (llt.info() == Eigen::Success) {
                    re.noalias() = llt.matrixL() * cosPhi;
                    im.noalias() = llt.matrixL() * sinPhi;
                } else {
                    // Numerically semi-definite (points nearly coherent): a pivoted LDL^T, D clamped at 0.
                    S.triangularView<Eigen::StrictlyUpper>() = S.transpose().triangularView<Eigen::StrictlyUpper>();
                    Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
                    Eigen::VectorXd d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
                    Eigen::MatrixXd H = ldlt.transpositionsP().transpose() * (Eigen::MatrixXd(ldlt.matrixL()) * d.asDiagonal());
                    re.noalias() = H * cosPhi;
                    im.noalias() = H * sinPhi;
                }
            }
            for (std::size_t i = 0; i < P; ++i) {
                spec[i * M + k] = std::complex<double>(amp * re(i), amp * im(i));
                spec[i * M + M - k] = std::conj(spec[i * M + k]);
            }
        }
        const std::size_t Q = outputs.empty() ? P : outputs.size();
        r.values[c].resize(Q * N);
        std::vector<std::complex<double>> shifted(M);
        for (std::size_t q = 0; q < Q; ++q) {
            const std::size_t i = outputs.empty() ? q : outputs[q].node;
            const std::complex<double>* src = spec.data() + i * M;
            const double delay = outputs.empty() ? 0.0 : outputs[q].delayS;
            if (delay != 0.0) {
                // x(t - delay): each frequency turned by e^{-i 2 pi f delay} (exact, circular in the period M / rate).
                shifted.assign(M, std::complex<double>(0, 0));
                for (std::size_t k = 1; k <= kmax; ++k) {
                    shifted[k] = src[k] * std::polar(1.0, -2.0 * units::kPi * double(k) * df * delay);
                    shifted[M - k] = std::conj(shifted[k]);
                }
                src = shifted.data();
            }
            fft.inv(out.data(), src, static_cast<Eigen::Index>(M));
            for (std::size_t n = 0; n < N; ++n) r.values[c][q * N + n] = out[n].real();
        }
    }
    return r;
}

CoherentSeries synthesizeCoherent(const CoherentOptions& o, const std::vector<std::array<double, 2>>& points) {
    return synthesizeCoherentOutputs(o, points, {});
}

std::vector<SimTK::Vec3> readPointsFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "", "cannot open the points file");
    std::string line;
    std::size_t lineNo = 0;
    bool header = false;
    std::vector<SimTK::Vec3> pts;
    auto trim = [](std::string t) {
        const auto a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
        return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const std::string where = "line " + std::to_string(lineNo);
        std::vector<std::string> fields;
        std::stringstream ss(t);
        std::string f;
        while (std::getline(ss, f, ',')) fields.push_back(trim(f));
        if (!t.empty() && t.back() == ',') fields.push_back("");
        if (!header) {
            if (fields.size() != 3 || fields[0] != "x" || fields[1] != "y" || fields[2] != "z")
                throw InputError(path, where, "the first line must be the header 'x,y,z', got '" + t + "'");
            header = true;
            continue;
        }
        if (fields.size() != 3)
            throw InputError(path, where, "expected 3 values x,y,z, got " + std::to_string(fields.size()));
        SimTK::Vec3 p;
        for (int k = 0; k < 3; ++k) {
            std::size_t used = 0;
            double v = 0;
            try {
                v = std::stod(fields[k], &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != fields[k].size() || !std::isfinite(v))
                throw InputError(path, where, std::string("'") + fields[k] + "' (" + "xyz"[k] + ") is not a finite number");
            p[k] = v;
        }
        if (!(p[2] > 0)) throw InputError(path, where, "z (height above the ground) must be positive");
        pts.push_back(p);
        if (pts.size() > 2000) throw InputError(path, where, "more than 2000 points");
    }
    if (!header) throw InputError(path, "line " + std::to_string(lineNo), "no header 'x,y,z' and no points");
    if (pts.empty()) throw InputError(path, "line " + std::to_string(lineNo), "the file has no points (only the header)");
    return pts;
}

PointsField synthesizeAtPoints(const CoherentOptions& o, const std::vector<SimTK::Vec3>& points) {
    checkCoherentOptions(o);
    PointsField pf;
    pf.points = points;
    const double d = o.synth.directionRad;
    pf.along = SimTK::Vec3(-std::sin(d), -std::cos(d), 0);
    pf.lateral = SimTK::Vec3(std::cos(d), -std::sin(d), 0);
    const double uRef = resolveSpectrumModel(o.synth).meanSpeedMs;
    const ProfileSettings prof = calcProfileSettings(o);
    std::vector<std::array<double, 2>> nodes;
    std::vector<CoherentOutput> outs;
    for (const SimTK::Vec3& p : points) {
        const double y = ~p * pf.lateral, z = p[2];
        std::size_t k = 0;
        while (k < nodes.size() && std::hypot(nodes[k][0] - y, nodes[k][1] - z) >= kCoincidentM) ++k;
        if (k == nodes.size()) nodes.push_back({y, z});
        pf.node.push_back(k);
        pf.delayS.push_back(uRef > 0.1 ? (~p * pf.along) / uRef : 0.0);
        pf.meanSpeedMs.push_back(uRef * calcProfileFactor(prof, z));
        outs.push_back({k, pf.delayS.back()});
    }
    pf.series = synthesizeCoherentOutputs(o, nodes, outs);
    return pf;
}

FieldCheck calcFieldCheck(const CoherentOptions& o, const PointsField& pf, const std::vector<double>& freqs,
                          std::size_t maxPairs) {
    FieldCheck fc;
    const CoherentSeries& s = pf.series;
    const std::size_t N = s.samples, P = pf.points.size();
    const double df = s.rateHz / double(N);
    Eigen::FFT<double> fft;
    std::vector<std::vector<std::complex<double>>> X[3];
    std::vector<double> x(N);
    for (int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < P; ++q) {
            double mean = 0;
            for (std::size_t n = 0; n < N; ++n) mean += s.fluct(c, q, n);
            mean /= double(N);
            for (std::size_t n = 0; n < N; ++n) x[n] = s.fluct(c, q, n) - mean;
            std::vector<std::complex<double>> out;
            fft.fwd(out, x);
            X[c].push_back(std::move(out));
        }
    const double norm = 2.0 / (double(N) * s.rateHz);
    const double fTop = 0.25 * s.rateHz;
    for (std::size_t q = 0; q < P; ++q) {
        const SpectrumModel& m = s.models[pf.node[q]];
        for (int c = 0; c < 3; ++c)
            for (double lo = 0.01; lo < fTop; lo *= 2) {
                BandCheck b;
                b.point = q;
                b.component = c;
                b.lowHz = lo;
                b.highHz = std::min(2 * lo, fTop);
                for (std::size_t k = 1; k < (N + 1) / 2; ++k) {
                    const double f = double(k) * df;
                    if (f < b.lowHz || f >= b.highHz) continue;
                    b.achieved += norm * std::norm(X[c][q][k]);
                    b.target += calcModelPsd(m, c, f);
                    ++b.bins;
                }
                if (b.bins == 0) continue;
                b.achieved /= double(b.bins);
                b.target /= double(b.bins);
                fc.bands.push_back(b);
            }
    }
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < P && pairs < maxPairs; ++a)
        for (std::size_t b = a + 1; b < P && pairs < maxPairs; ++b, ++pairs) {
            const auto& na = s.points[pf.node[a]];
            const auto& nb = s.points[pf.node[b]];
            const double r = std::hypot(na[0] - nb[0], na[1] - nb[1]);
            const double tau = pf.delayS[a] - pf.delayS[b];
            for (int c = 0; c < 3; ++c)
                for (double f0 : freqs) {
                    CoherenceCheck cc;
                    cc.a = a;
                    cc.b = b;
                    cc.component = c;
                    cc.separationM = r;
                    cc.fHz = f0;
                    double sab = 0, saa = 0, sbb = 0, num = 0, den = 0;
                    for (std::size_t k = 1; k < (N + 1) / 2; ++k) {
                        const double f = double(k) * df;
                        if (std::abs(f - f0) > 0.1 * f0) continue;
                        sab += std::real(X[c][a][k] * std::conj(X[c][b][k]) * std::polar(1.0, 2.0 * units::kPi * f * tau));
                        saa += std::norm(X[c][a][k]);
                        sbb += std::norm(X[c][b][k]);
                        const double Sa = calcModelPsd(s.models[pf.node[a]], c, f);
                        const double Sb = calcModelPsd(s.models[pf.node[b]], c, f);
                        num += std::sqrt(Sa * Sb) * (r < kCoincidentM ? 1.0 : calcTargetCoherence(o, s.meanSpeedRefMs, c, r, f));
                        den += std::sqrt(Sa * Sb);
                        ++cc.bins;
                    }
                    if (cc.bins == 0 || !(saa > 0) || !(sbb > 0) || !(den > 0)) continue;
                    cc.achieved = sab / std::sqrt(saa * sbb);
                    cc.target = num / den;
                    fc.coherence.push_back(cc);
                }
        }
    return fc;
}

// ---------------------------------------------------------------------------

namespace {
std::vector<double> gridAxis(double lo, double hi, double step) {
    const std::size_t n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil((hi - lo) / step - 1e-9)) + 1);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = i + 1 == n ? hi : lo + double(i) * step;
    return v;
}
void locateOnAxis(const std::vector<double>& axis, double x, std::size_t& i, double& frac) {
    x = std::min(axis.back(), std::max(axis.front(), x));
    const auto it = std::upper_bound(axis.begin(), axis.end(), x);
    i = std::min<std::size_t>(axis.size() - 2, it == axis.begin() ? 0 : std::size_t(it - axis.begin()) - 1);
    frac = (x - axis[i]) / (axis[i + 1] - axis[i]);
    frac = std::min(1.0, std::max(0.0, frac));
}
}  // namespace

CoherentWind::CoherentWind(const CoherentOptions& options, const CoherentWindSettings& settings)
    : o_(options), s_(settings), profile_(calcProfileSettings(options)) {
    auto bad = [](const char* key, const std::string& why) { throw InputError("", key, why); };
    if (!std::isfinite(s_.spacingM) || s_.spacingM <= 0) bad("grid_spacing_m", "must be positive");
    if (!std::isfinite(s_.widthM) || s_.widthM <= 0) bad("grid_width_m", "must be positive");
    if (!std::isfinite(s_.bottomM) || s_.bottomM <= o_.synth.roughnessM)
        bad("grid_bottom_m", "must be above the roughness length");
    if (!std::isfinite(s_.topM) || s_.topM <= s_.bottomM) bad("grid_top_m", "must be above grid_bottom_m");
    ys_ = gridAxis(-0.5 * s_.widthM, 0.5 * s_.widthM, s_.spacingM);
    zs_ = gridAxis(s_.bottomM, s_.topM, s_.spacingM);
    ny_ = ys_.size();
    nz_ = zs_.size();
    if (ny_ * nz_ > 2000) bad("grid_spacing_m", "the grid would have " + std::to_string(ny_ * nz_) +
                                                   " nodes, more than 2000: choose a coarser spacing");
    std::vector<std::array<double, 2>> nodes;
    for (std::size_t iz = 0; iz < nz_; ++iz)
        for (std::size_t iy = 0; iy < ny_; ++iy) nodes.push_back({ys_[iy], zs_[iz]});
    series_ = synthesizeCoherent(o_, nodes);
    const double target = s_.fromAzimuth + units::kPi;
    along_ = SimTK::Vec3(std::cos(target), std::sin(target), 0);
    lateral_ = SimTK::Vec3(-along_[1], along_[0], 0);
}

CoherentWind::Where CoherentWind::locate(const SimTK::Vec3& p) const {
    Where w;
    const double x = ~p * along_, y = ~p * lateral_, z = p[2] - s_.groundZ;
    if (s_.frozenTurbulence && series_.meanSpeedRefMs > 0.1) w.delayS = x / series_.meanSpeedRefMs;
    w.meanMs = series_.meanSpeedRefMs * calcProfileFactor(profile_, z);
    locateOnAxis(ys_, y, w.iy, w.fy);
    locateOnAxis(zs_, z, w.iz, w.fz);
    return w;
}

SimTK::Vec3 CoherentWind::at(const Where& w, double t) const {
    const std::size_t N = series_.samples;
    double ts = (t - w.delayS) * series_.rateHz;
    ts = std::min(double(N - 1), std::max(0.0, ts));
    std::size_t n = std::min<std::size_t>(N - 2, static_cast<std::size_t>(ts));
    const double ft = ts - double(n);
    const std::size_t i00 = w.iz * ny_ + w.iy, i01 = i00 + 1, i10 = i00 + ny_, i11 = i10 + 1;
    const double c00 = (1 - w.fy) * (1 - w.fz), c01 = w.fy * (1 - w.fz), c10 = (1 - w.fy) * w.fz, c11 = w.fy * w.fz;
    double q[3];
    for (int c = 0; c < 3; ++c) {
        const double* v = series_.values[c].data();
        auto node = [&](std::size_t i) { return (1 - ft) * v[i * N + n] + ft * v[i * N + n + 1]; };
        q[c] = c00 * node(i00) + c01 * node(i01) + c10 * node(i10) + c11 * node(i11);
    }
    SimTK::Vec3 vel = (w.meanMs + q[0]) * along_ + q[1] * lateral_ + SimTK::Vec3(0, 0, q[2]);
    if (s_.rampS > 0 && t < s_.rampS) {
        const double x = std::max(0.0, t / s_.rampS);
        vel *= x * x * (3 - 2 * x);
    }
    return vel;
}

double CoherentWind::calcRmsHorizontalSpeed(const SimTK::Vec3& p) const {
    Where w = locate(p);
    w.delayS = 0;
    double acc = 0;
    const std::size_t N = series_.samples;
    for (std::size_t n = 0; n < N; ++n) {
        double q[3];
        for (int c = 0; c < 3; ++c) {
            const double* v = series_.values[c].data();
            const std::size_t i00 = w.iz * ny_ + w.iy;
            q[c] = (1 - w.fy) * (1 - w.fz) * v[i00 * N + n] + w.fy * (1 - w.fz) * v[(i00 + 1) * N + n] +
                   (1 - w.fy) * w.fz * v[(i00 + ny_) * N + n] + w.fy * w.fz * v[(i00 + ny_ + 1) * N + n];
        }
        const double a = w.meanMs + q[0];
        acc += a * a + q[1] * q[1];
    }
    return std::sqrt(acc / double(N));
}

SimTK::Vec3 CoherentWind::velocity(const SimTK::Vec3& p, double t) const { return at(locate(p), t); }

SimTK::Vec3 CoherentWind::meanVelocity(const SimTK::Vec3& p) const {
    return series_.meanSpeedRefMs * calcProfileFactor(profile_, p[2] - s_.groundZ) * along_;
}

class CoherentWind::Sampler : public WindSampler {
public:
    Sampler(const CoherentWind& w, const std::vector<SimTK::Vec3>& points) : w_(w) {
        for (const SimTK::Vec3& p : points) where_.push_back(w.locate(p));
    }
    void sample(double t, SimTK::Vec3* out) const override {
        for (std::size_t i = 0; i < where_.size(); ++i) out[i] = w_.at(where_[i], t);
    }

private:
    const CoherentWind& w_;
    std::vector<Where> where_;
};

std::unique_ptr<WindSampler> CoherentWind::makeSampler(std::vector<SimTK::Vec3> points) const {
    return std::make_unique<Sampler>(*this, points);
}

}  // namespace boresight::wind
