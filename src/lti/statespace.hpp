#pragma once
// Linear time-invariant state-space models, continuous or discrete, and the
// operations the control analysis needs: zero-order-hold discretisation with a
// (fractional) input delay, interconnection, and frequency response.
#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace boresight::lti {

/// x' = A x + B u, y = C x + D u (dt == 0), or x[k+1] = A x[k] + B u[k],
/// y[k] = C x[k] + D u[k] (dt > 0, sample period in s).
struct StateSpace {
    Eigen::MatrixXd A, B, C, D;
    double dt = 0;
    std::vector<std::string> inputs, outputs;  // names, optional

    int states() const { return static_cast<int>(A.rows()); }
    int numInputs() const { return static_cast<int>(B.cols()); }
    int numOutputs() const { return static_cast<int>(C.rows()); }
    /// Throws std::invalid_argument on inconsistent sizes.
    void check() const;
};

/// Zero-order-hold discretisation of a continuous model with sample period T
/// and an input transport delay tau >= 0 (any value: tau = (d + f) T with
/// integer d and 0 <= f < 1). The delayed inputs are carried as extra states
/// (d + 1 past samples per input when f > 0, d when f == 0), so that
/// x[k+1] = Phi x[k] + Gamma_a u[k-d-1] + Gamma_b u[k-d] holds exactly for a
/// piecewise-constant u. Exact (matrix exponential), no Pade approximation.
StateSpace discretizeZoh(const StateSpace& continuous, double T, double inputDelay = 0.0);
/// Same with one delay per input.
StateSpace discretizeZoh(const StateSpace& continuous, double T, const std::vector<double>& inputDelays);

/// Fast repeated frequency response of one model. Diagonalises A once
/// (O(n) per evaluation) when its eigenvectors are well conditioned, and
/// otherwise reduces it to Hessenberg form (O(n^2) per evaluation); both are
/// exact up to rounding.
class FrequencyResponder {
public:
    explicit FrequencyResponder(const StateSpace& sys);
    /// SISO response from input `in` to output `out` at f (Hz).
    std::complex<double> operator()(int in, int out, double frequencyHz) const;
    bool diagonal() const { return diagonal_; }

private:
    double dt_;
    bool diagonal_ = false;
    Eigen::VectorXcd lambda_;
    Eigen::MatrixXcd Bm_, Cm_;         // modal: Bm = V^-1 B, Cm = C V
    Eigen::MatrixXd H_, Bq_, Cq_, D_;  // Hessenberg: H = Q' A Q, Bq = Q' B, Cq = C Q
};

/// Series connection: first's outputs feed second's inputs (sizes must match).
StateSpace series(const StateSpace& first, const StateSpace& second);

/// Frequency response matrix G(jw) (continuous) or G(e^{jwT}) (discrete) at
/// frequency f (Hz).
Eigen::MatrixXcd frequencyResponse(const StateSpace& sys, double frequencyHz);

/// SISO frequency response from input `in` to output `out` at many frequencies.
std::vector<std::complex<double>> frequencyResponse(const StateSpace& sys, int in, int out,
                                                    const std::vector<double>& frequenciesHz);

/// Keep only the given inputs and outputs (indices).
StateSpace select(const StateSpace& sys, const std::vector<int>& inputs, const std::vector<int>& outputs);

/// Logarithmically spaced frequencies, n points from f0 to f1 (Hz).
std::vector<double> logspace(double f0, double f1, int n);

/// Spectral radius (discrete) or largest real part of the eigenvalues
/// (continuous), ignoring states that influence neither other states nor
/// outputs (e.g. an integrator with zero gain).
double stabilityIndicator(const StateSpace& sys);
bool isStable(const StateSpace& sys);

/// Eigenvalues (after dropping disconnected states and balancing).
Eigen::VectorXcd eigenvalues(const StateSpace& sys);

}  // namespace boresight::lti
