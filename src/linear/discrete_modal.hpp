#pragma once
// Exact zero-order-hold discretisation of a modal plant, one 2x2 block per
// mode, and a stepper that advances all modes one sample period without heap
// allocation (docs/modal.md).
//
// Mode i, state x_i = (eta_i, eta_i'), input held over [t_k, t_k + T):
//   x_i[k+1] = Ad_i x_i[k] + gamma_i (Bm u[k])_i,
//   exp([[0, 1, 0], [-w2, -d, 1], [0, 0, 0]] T) = [[Ad_i, gamma_i], [0, 1]]
// (matrix exponential; w2 = 0 gives the exact double integrator). Outputs at
// the end of the period, with the input that was held over it:
//   y[k+1] = Cx x[k+1] + Dstatic u[k].
#include <Eigen/Dense>

#include <string>
#include <vector>

#include "src/linear/modal_plant.hpp"

namespace boresight::linear {

struct DiscreteModalModel {
    double samplePeriod = 0;                 // s
    // Per mode: Ad = [[a11, a12], [a21, a22]], gamma = (g1, g2).
    Eigen::VectorXd a11, a12, a21, a22, g1, g2;  // m
    Eigen::MatrixXd Bm;                      // m x nIn
    Eigen::MatrixXd Cx;                      // nOut x 2m, columns (eta_1, eta_1', eta_2, ...)
    Eigen::MatrixXd Dstatic;                 // nOut x nIn
    Eigen::MatrixXd Phi;                     // nu x m (to reconstruct positions)
    Eigen::MatrixXd residualPositions;       // nu x nIn
    Eigen::VectorXd y0;
    std::vector<std::string> inputs, outputs;

    int numModes() const { return static_cast<int>(a11.size()); }
    int numInputs() const { return static_cast<int>(Bm.cols()); }
    int numOutputs() const { return static_cast<int>(Cx.rows()); }
    int input(const std::string& name) const;
    int output(const std::string& name) const;
    /// Steady-state outputs for a constant input (the discrete DC gain
    /// times u), for models without rigid-body modes (throws RunError
    /// otherwise: a held force on a free axis has no steady state).
    Eigen::VectorXd calcSteadyOutputs(const Eigen::VectorXd& u) const;
};

/// exp([[0, 1, 0], [-omega2, -damping, 1], [0, 0, 0]] h): one mode over h
/// with a held unit modal force; [[Ad, gamma], [0, 1]].
Eigen::Matrix3d calcModeTransition(double omega2, double damping, double h);

/// Discretise every retained mode at sample period T (s, > 0).
DiscreteModalModel discretizeModal(const ModalPlant& plant, double T);

/// Advances the discrete modal model; all buffers are sized at construction,
/// step() allocates nothing. Not thread-safe; one per run (copies are
/// independent).
class ModalStepper {
public:
    explicit ModalStepper(DiscreteModalModel model);

    /// State back to the equilibrium (x = 0, outputs = Dstatic * 0 = 0).
    void reset();
    /// Advance one period with u (numInputs) held; returns the outputs
    /// (perturbations about y0) at the end of the period.
    const Eigen::VectorXd& step(const Eigen::VectorXd& u);
    /// Outputs after the last step (perturbations; add getModel().y0 for
    /// absolute values).
    const Eigen::VectorXd& getOutputs() const { return y_; }
    /// Modal state (eta_1, eta_1', eta_2, ...).
    const Eigen::VectorXd& getState() const { return x_; }
    /// Set the modal state (size 2 numModes); the outputs become Cx x (no
    /// input held yet).
    void setState(const Eigen::VectorXd& x);
    /// Position perturbation p (u-space, nu) of the whole structure after the
    /// last step: Phi eta + residualPositions u (allocates p if needed).
    void calcPositions(Eigen::VectorXd& p) const;
    const DiscreteModalModel& getModel() const { return model_; }
    long getStepCount() const { return steps_; }

private:
    DiscreteModalModel model_;
    Eigen::VectorXd x_, g_, y_, uLast_;
    long steps_ = 0;
};

}  // namespace boresight::linear
