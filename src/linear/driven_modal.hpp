#pragma once
// Exact discretisation of a modal plant whose drive-torque inputs come through
// the drive stage of the servo (servo.hpp): a first-order lag per drive, and
// a transport delay whose fraction of a period makes the lag's input switch
// inside the period (docs/modal.md, "Drive stage").
//
// Over one period [t_k, t_k + T) the other inputs (wind loads, external
// torques) are held. Drive j has the applied torque tau_j (the lag state) and
// the lag input r_j; r_j switches to the new command at f_j T (0 <= f_j < 1):
//   tau_j' = (r_j - tau_j) / lag_j     (lag_j = 0: tau_j = r_j)
//   eta_i'' + d_i eta_i' + w2_i eta_i = (Bm u)_i + sum_j b_ij tau_j
// The period is cut at the switching instants; on each piece every mode,
// augmented with a unit lag per drive, is advanced exactly by the matrix
// exponential of
//   [[0, 1, 0, 0], [-w2, -d, 1, 0], [0, 0, -1/lag, 1/lag], [0, 0, 0, 0]]
// (state eta, eta', the lagged and the held modal force of the drive), and
// each lag exactly by exp(-h/lag). No approximation beyond the held inputs.
#include <Eigen/Dense>

#include <vector>

#include "src/linear/modal_plant.hpp"

namespace boresight::linear {

/// The drive stage of one plant input (a drive torque).
struct DriveStage {
    int input = -1;                 // index of the plant input
    double lagS = 0;                // first-order lag time constant, s (0 = none)
    double switchFraction = 0;      // the new command acts from switchFraction * T, 0 <= f < 1
};

struct DrivenModalModel {
    double samplePeriod = 0;
    int modes = 0;
    std::vector<DriveStage> drives;
    std::vector<int> heldInputs;              // plant inputs that are not drives, in order
    struct Piece {
        double duration = 0;                  // s
        std::vector<int> switching;           // drives whose input switches at the start
        Eigen::VectorXd a11, a12, a21, a22;   // mode transition over the piece
        Eigen::VectorXd g1, g2;               // response to a held modal force
        std::vector<Eigen::VectorXd> rf1, rf2, ri1, ri2;  // per drive: response to its lag state / lag input
        std::vector<double> decay;            // per drive: exp(-duration / lag) (0 without lag)
    };
    std::vector<Piece> pieces;
    Eigen::MatrixXd Bheld;                    // modes x held inputs
    Eigen::MatrixXd Bdrive;                   // modes x drives
    Eigen::MatrixXd Cx;                       // outputs x 2 modes (eta_1, eta_1', ...)
    Eigen::MatrixXd Dheld, Ddrive;            // static correction: outputs x held inputs / drives
    Eigen::MatrixXd Phi;                      // dofs x modes
    Eigen::MatrixXd Rheld, Rdrive;            // residual positions: dofs x held inputs / drives
    Eigen::VectorXd y0;
    std::vector<std::string> outputs;
};

/// Discretise at period T (> 0). std::invalid_argument for a drive input out
/// of range or twice, a negative lag or a fraction outside [0, 1).
DrivenModalModel discretizeDriven(const ModalPlant& plant, double T, const std::vector<DriveStage>& drives);

/// Advances a DrivenModalModel; buffers sized at construction, step()
/// allocates nothing. One per run.
class DrivenModalStepper {
public:
    explicit DrivenModalStepper(DrivenModalModel model);
    /// Structure at the equilibrium, lag states and inputs at `torque`
    /// (perturbations, one per drive; default 0).
    void reset();
    /// One period: `held` (held inputs, in DrivenModalModel::heldInputs order)
    /// over the whole period, `command` (one per drive) the lag input from
    /// its switching instant on. Returns the outputs (perturbations about y0)
    /// at the end of the period.
    const Eigen::VectorXd& step(const Eigen::VectorXd& held, const Eigen::VectorXd& command);
    const Eigen::VectorXd& getOutputs() const { return y_; }
    /// Applied drive torques (lag states, perturbations) now.
    const Eigen::VectorXd& getDriveTorques() const { return tau_; }
    const Eigen::VectorXd& getState() const { return x_; }
    /// Position perturbation of the whole structure now (allocates p if needed).
    void calcPositions(Eigen::VectorXd& p) const;
    const DrivenModalModel& getModel() const { return model_; }

private:
    DrivenModalModel model_;
    Eigen::VectorXd x_, g_, y_, tau_, r_, heldLast_;
};

}  // namespace boresight::linear
