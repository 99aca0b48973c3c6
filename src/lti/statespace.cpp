#include "src/lti/statespace.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace boresight::lti {

using Eigen::MatrixXd;

void StateSpace::check() const {
    const auto n = A.rows();
    if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != C.rows() || D.cols() != B.cols())
        throw std::invalid_argument("state-space model has inconsistent matrix sizes");
}

namespace {

/// exp([[A, B], [0, 0]] t) = [[Phi(t), Gamma(t)], [0, I]] with Gamma(t) = int_0^t e^{As} ds B.
void expBlock(const MatrixXd& A, const MatrixXd& B, double t, MatrixXd& Phi, MatrixXd& Gamma) {
    const auto n = A.rows(), m = B.cols();
    MatrixXd M = MatrixXd::Zero(n + m, n + m);
    M.topLeftCorner(n, n) = A * t;
    M.topRightCorner(n, m) = B * t;
    MatrixXd E = M.exp();
    Phi = E.topLeftCorner(n, n);
    Gamma = E.topRightCorner(n, m);
}

}  // namespace

namespace {

/// Drop states that influence neither other states nor outputs (e.g. an
/// integrator with zero gain): they do not change any transfer function.
StateSpace dropDisconnectedStates(const StateSpace& sys) {
    std::vector<int> keep;
    std::vector<bool> alive(sys.states(), true);
    for (bool changed = true; changed;) {
        changed = false;
        for (int i = 0; i < sys.states(); ++i) {
            if (!alive[i]) continue;
            bool used = sys.C.col(i).cwiseAbs().maxCoeff() > 0;
            for (int j = 0; j < sys.states() && !used; ++j)
                if (j != i && alive[j] && sys.A(j, i) != 0) used = true;
            if (!used) {
                alive[i] = false;
                changed = true;
            }
        }
    }
    for (int i = 0; i < sys.states(); ++i)
        if (alive[i]) keep.push_back(i);
    StateSpace r;
    r.dt = sys.dt;
    const int n = static_cast<int>(keep.size());
    r.A.resize(n, n);
    r.B.resize(n, sys.numInputs());
    r.C.resize(sys.numOutputs(), n);
    r.D = sys.D;
    for (int a = 0; a < n; ++a) {
        r.B.row(a) = sys.B.row(keep[a]);
        r.C.col(a) = sys.C.col(keep[a]);
        for (int b = 0; b < n; ++b) r.A(a, b) = sys.A(keep[a], keep[b]);
    }
    return r;
}

/// Diagonal similarity balancing (Parlett-Reinsch, powers of 2): returns d
/// with A_bal = D^-1 A D, which conditions the eigenproblem of badly scaled
/// models (structure states in m, controller states in N m).
Eigen::VectorXd balance(const MatrixXd& A) {
    const int n = static_cast<int>(A.rows());
    Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
    MatrixXd B = A;
    for (int sweep = 0; sweep < 100; ++sweep) {
        bool done = true;
        for (int i = 0; i < n; ++i) {
            double c = 0, r = 0;
            for (int j = 0; j < n; ++j)
                if (j != i) {
                    c += std::abs(B(j, i));
                    r += std::abs(B(i, j));
                }
            if (c == 0 || r == 0) continue;
            double f = 1;
            const double s = c + r;
            while (c < r / 2) {
                c *= 2;
                r /= 2;
                f *= 2;
            }
            while (c >= r * 2) {
                c /= 2;
                r *= 2;
                f /= 2;
            }
            if ((c + r) < 0.95 * s) {
                done = false;
                d(i) *= f;
                B.row(i) /= f;
                B.col(i) *= f;
            }
        }
        if (done) break;
    }
    return d;
}

}  // namespace

StateSpace discretizeZoh(const StateSpace& c, double T, double tau) {
    return discretizeZoh(c, T, std::vector<double>(c.numInputs(), tau));
}

StateSpace discretizeZoh(const StateSpace& c, double T, const std::vector<double>& delays) {
    c.check();
    if (!(T > 0)) throw std::invalid_argument("discretizeZoh: sample period must be > 0");
    const int n = c.states(), m = c.numInputs(), p = c.numOutputs();
    if (static_cast<int>(delays.size()) != m) throw std::invalid_argument("discretizeZoh: one delay per input");
    MatrixXd Phi, GammaFull;
    expBlock(c.A, c.B, T, Phi, GammaFull);
    // Per input: whole samples d, fraction f, buffer length L = d + (f > 0).
    std::vector<int> d(m), L(m), first(m);
    std::vector<double> f(m);
    int N = n;
    for (int j = 0; j < m; ++j) {
        if (delays[j] < 0) throw std::invalid_argument("discretizeZoh: delay must be >= 0");
        d[j] = static_cast<int>(std::floor(delays[j] / T + 1e-12));
        f[j] = delays[j] / T - d[j];
        if (f[j] < 1e-12) f[j] = 0;
        if (f[j] > 1 - 1e-12) {
            f[j] = 0;
            ++d[j];
        }
        L[j] = d[j] + (f[j] > 0 ? 1 : 0);
        first[j] = N;  // buffer slot s of input j (s = 0..L-1) holds u_j[k-1-s]
        N += L[j];
    }
    StateSpace s;
    s.dt = T;
    s.inputs = c.inputs;
    s.outputs = c.outputs;
    s.A = MatrixXd::Zero(N, N);
    s.B = MatrixXd::Zero(N, m);
    s.C = MatrixXd::Zero(p, N);
    s.D = MatrixXd::Zero(p, m);
    s.A.topLeftCorner(n, n) = Phi;
    s.C.leftCols(n) = c.C;
    for (int j = 0; j < m; ++j) {
        Eigen::VectorXd Ga = Eigen::VectorXd::Zero(n), Gb = GammaFull.col(j);
        if (f[j] > 0) {
            MatrixXd PhiRest, GammaRest, PhiFirst, GammaFirst;
            const MatrixXd bj = c.B.col(j);
            expBlock(c.A, bj, (1 - f[j]) * T, PhiRest, GammaRest);  // last (1-f)T: u[k-d]
            expBlock(c.A, bj, f[j] * T, PhiFirst, GammaFirst);      // first fT: u[k-d-1]
            Ga = PhiRest * GammaFirst;
            Gb = GammaRest;
        }
        // u_j[k-d] enters through Gb, u_j[k-d-1] through Ga.
        if (d[j] == 0) s.B.block(0, j, n, 1) += Gb;
        else s.A.block(0, first[j] + d[j] - 1, n, 1) += Gb;
        if (f[j] > 0) s.A.block(0, first[j] + d[j], n, 1) += Ga;
        if (L[j] > 0) {
            s.B(first[j], j) = 1;
            for (int k = 1; k < L[j]; ++k) s.A(first[j] + k, first[j] + k - 1) = 1;
        }
        // Feedthrough: y[k] sees the input applied at t_k.
        if (c.D.col(j).norm() > 0) {
            const int slot = f[j] > 0 ? d[j] : d[j] - 1;  // u[k-d-1] (f > 0) or u[k-d]
            if (slot < 0) s.D.col(j) = c.D.col(j);
            else s.C.col(first[j] + slot) += c.D.col(j);
        }
    }
    return s;
}

FrequencyResponder::FrequencyResponder(const StateSpace& full) : dt_(full.dt), D_(full.D) {
    full.check();
    const StateSpace sys = dropDisconnectedStates(full);
    if (sys.states() > 0) {
        const Eigen::VectorXd d = balance(sys.A);
        const MatrixXd Ab = d.cwiseInverse().asDiagonal() * sys.A * d.asDiagonal();
        Eigen::EigenSolver<MatrixXd> es(Ab, true);
        if (es.info() == Eigen::Success) {
            const Eigen::MatrixXcd V = es.eigenvectors();
            Eigen::PartialPivLU<Eigen::MatrixXcd> lu(V);
            const Eigen::MatrixXcd Vinv = lu.inverse();
            // Accept the modal form if V is well conditioned and reproduces A.
            const double cond = V.norm() * Vinv.norm();
            const Eigen::MatrixXcd R = Ab.cast<std::complex<double>>() * V - V * es.eigenvalues().asDiagonal();
            if (std::isfinite(cond) && cond < 1e8 && R.norm() < 1e-9 * std::max(1.0, Ab.norm()) * V.norm()) {
                diagonal_ = true;
                lambda_ = es.eigenvalues();
                // A = D Ab D^-1 = (D V) L (D V)^-1
                Bm_ = Vinv * (d.cwiseInverse().asDiagonal() * sys.B).cast<std::complex<double>>();
                Cm_ = (sys.C * d.asDiagonal()).cast<std::complex<double>>() * V;
                return;
            }
        }
    }
    if (sys.states() == 0) return;
    Eigen::HessenbergDecomposition<MatrixXd> hd(sys.A);
    const MatrixXd Q = hd.matrixQ();
    H_ = hd.matrixH();
    Bq_ = Q.transpose() * sys.B;
    Cq_ = sys.C * Q;
}

std::complex<double> FrequencyResponder::operator()(int in, int out, double fHz) const {
    using cd = std::complex<double>;
    const int n = static_cast<int>(H_.rows());
    const double w = 2 * M_PI * fHz;
    const cd z = dt_ > 0 ? std::exp(cd(0, w * dt_)) : cd(0, w);
    if (n == 0 && !diagonal_) return D_(out, in);
    if (diagonal_) {
        cd acc = D_(out, in);
        for (int i = 0; i < lambda_.size(); ++i) acc += Cm_(out, i) * Bm_(i, in) / (z - lambda_(i));
        return acc;
    }
    // Solve (z I - H) x = b for upper Hessenberg H: elimination with pivoting
    // between neighbouring rows only, O(n^2).
    Eigen::MatrixXcd M = -H_.cast<cd>();
    M.diagonal().array() += z;
    Eigen::VectorXcd b = Bq_.col(in).cast<cd>();
    for (int i = 0; i + 1 < n; ++i) {
        if (std::abs(M(i + 1, i)) > std::abs(M(i, i))) {
            M.row(i).segment(i, n - i).swap(M.row(i + 1).segment(i, n - i));
            std::swap(b(i), b(i + 1));
        }
        if (M(i + 1, i) != cd(0)) {
            const cd l = M(i + 1, i) / M(i, i);
            M.row(i + 1).segment(i, n - i) -= l * M.row(i).segment(i, n - i);
            b(i + 1) -= l * b(i);
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        cd acc = b(i);
        for (int k = i + 1; k < n; ++k) acc -= M(i, k) * b(k);
        b(i) = acc / M(i, i);
    }
    return (Cq_.row(out).cast<cd>() * b)(0) + D_(out, in);
}

StateSpace series(const StateSpace& a, const StateSpace& b) {
    a.check();
    b.check();
    if (a.numOutputs() != b.numInputs()) throw std::invalid_argument("series: size mismatch");
    if (a.dt != b.dt) throw std::invalid_argument("series: sample times differ");
    const int na = a.states(), nb = b.states();
    StateSpace s;
    s.dt = a.dt;
    s.inputs = a.inputs;
    s.outputs = b.outputs;
    s.A = MatrixXd::Zero(na + nb, na + nb);
    s.A.topLeftCorner(na, na) = a.A;
    s.A.bottomLeftCorner(nb, na) = b.B * a.C;
    s.A.bottomRightCorner(nb, nb) = b.A;
    s.B = MatrixXd::Zero(na + nb, a.numInputs());
    s.B.topRows(na) = a.B;
    s.B.bottomRows(nb) = b.B * a.D;
    s.C = MatrixXd::Zero(b.numOutputs(), na + nb);
    s.C.leftCols(na) = b.D * a.C;
    s.C.rightCols(nb) = b.C;
    s.D = b.D * a.D;
    return s;
}

Eigen::MatrixXcd frequencyResponse(const StateSpace& sys, double fHz) {
    const double w = 2 * M_PI * fHz;
    const std::complex<double> z = sys.dt > 0 ? std::exp(std::complex<double>(0, w * sys.dt)) : std::complex<double>(0, w);
    const int n = sys.states();
    Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<std::complex<double>>();
    Eigen::MatrixXcd X = M.partialPivLu().solve(sys.B.cast<std::complex<double>>());
    return sys.C.cast<std::complex<double>>() * X + sys.D.cast<std::complex<double>>();
}

std::vector<std::complex<double>> frequencyResponse(const StateSpace& sys, int in, int out,
                                                    const std::vector<double>& f) {
    StateSpace s = select(sys, {in}, {out});
    std::vector<std::complex<double>> r;
    r.reserve(f.size());
    const int n = s.states();
    const Eigen::MatrixXcd A = s.A.cast<std::complex<double>>();
    const Eigen::VectorXcd b = s.B.col(0).cast<std::complex<double>>();
    const Eigen::RowVectorXcd c = s.C.row(0).cast<std::complex<double>>();
    for (double fHz : f) {
        const double w = 2 * M_PI * fHz;
        const std::complex<double> z =
            s.dt > 0 ? std::exp(std::complex<double>(0, w * s.dt)) : std::complex<double>(0, w);
        Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - A;
        r.push_back((c * M.partialPivLu().solve(b))(0) + s.D(0, 0));
    }
    return r;
}

StateSpace select(const StateSpace& sys, const std::vector<int>& in, const std::vector<int>& out) {
    StateSpace s;
    s.dt = sys.dt;
    s.A = sys.A;
    s.B.resize(sys.states(), in.size());
    s.D.resize(out.size(), in.size());
    s.C.resize(out.size(), sys.states());
    for (std::size_t j = 0; j < in.size(); ++j) {
        s.B.col(j) = sys.B.col(in[j]);
        if (!sys.inputs.empty()) s.inputs.push_back(sys.inputs[in[j]]);
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        s.C.row(i) = sys.C.row(out[i]);
        if (!sys.outputs.empty()) s.outputs.push_back(sys.outputs[out[i]]);
        for (std::size_t j = 0; j < in.size(); ++j) s.D(i, j) = sys.D(out[i], in[j]);
    }
    return s;
}

std::vector<double> logspace(double f0, double f1, int n) {
    std::vector<double> f(n);
    for (int i = 0; i < n; ++i) f[i] = f0 * std::pow(f1 / f0, n > 1 ? double(i) / (n - 1) : 0.0);
    return f;
}

double stabilityIndicator(const StateSpace& full) {
    // States that influence nothing (a zero-gain integrator) do not make a
    // loop unstable.
    const StateSpace sys = dropDisconnectedStates(full);
    if (sys.states() == 0) return sys.dt > 0 ? 0.0 : -1.0;
    const Eigen::VectorXd d = balance(sys.A);  // badly scaled models give garbage eigenvalues otherwise
    Eigen::EigenSolver<MatrixXd> es(d.cwiseInverse().asDiagonal() * sys.A * d.asDiagonal(), false);
    double v = sys.dt > 0 ? 0.0 : -1e300;
    for (int i = 0; i < es.eigenvalues().size(); ++i) {
        const auto l = es.eigenvalues()(i);
        v = sys.dt > 0 ? std::max(v, std::abs(l)) : std::max(v, l.real());
    }
    return v;
}

Eigen::VectorXcd eigenvalues(const StateSpace& full) {
    const StateSpace sys = dropDisconnectedStates(full);
    if (sys.states() == 0) return Eigen::VectorXcd();
    const Eigen::VectorXd d = balance(sys.A);
    Eigen::EigenSolver<MatrixXd> es(d.cwiseInverse().asDiagonal() * sys.A * d.asDiagonal(), false);
    return es.eigenvalues();
}

bool isStable(const StateSpace& sys) {
    const double v = stabilityIndicator(sys);
    return sys.dt > 0 ? v < 1.0 : v < 0.0;
}

}  // namespace boresight::lti
