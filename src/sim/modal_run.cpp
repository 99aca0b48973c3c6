#include "src/sim/modal_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "src/common/error.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/modes.hpp"
#include "src/linear/servo_model.hpp"
#include "src/sim/contributions.hpp"
#include "src/sim/run_recorder.hpp"
#include "wind/frozen_aero.hpp"

namespace boresight::sim {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Largest speed (m/s) of a load point of the stations for a unit generalized
/// speed j, from the station inputs' columns (B = J^T, so the station's
/// velocity and angular velocity are B^T u): |v| + |w| times the station's
/// lever arm (dish panels).
double stationSpeed(const Eigen::MatrixXd& B, int firstInput, const std::vector<wind::FrozenAeroLoads::Station>& st,
                    int j) {
    double best = 0;
    for (std::size_t s = 0; s < st.size(); ++s) {
        const int c = firstInput + 6 * static_cast<int>(s);
        best = std::max(best, B.block(j, c, 1, 3).norm() + B.block(j, c + 3, 1, 3).norm() * st[s].leverArm);
    }
    return best;
}

/// The linearised aerodynamic damping of the mean wind: D_aero = -d f / d u
/// with f = B_w L(w_mean - v_P), v_P = v_S + w_S x r at every load point
/// (v_S, w_S = the station's rows of B^T u), by central differences of the
/// frozen-geometry loads (the formulas of the nonlinear force element).
Eigen::MatrixXd aeroDamping(const wind::FrozenAeroLoads& aero, const wind::WindField& wind,
                            const wind::AeroSettings& settings, const Eigen::MatrixXd& B, int firstInput) {
    const int nu = static_cast<int>(B.rows());
    const int ns = static_cast<int>(aero.stations().size());
    const int nl = aero.numLoads();
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(nu, nu);
    if (!settings.relativeVelocity || ns == 0) return D;
    const Eigen::MatrixXd Bw = B.middleCols(firstInput, nl);
    std::vector<SimTK::Vec3> vel(static_cast<std::size_t>(ns)), omega(static_cast<std::size_t>(ns));
    Eigen::VectorXd Lp(nl), Lm(nl);
    constexpr double kStationSpeedStep = 1e-3;   // m/s: small against any wind, large against rounding
    for (int j = 0; j < nu; ++j) {
        const double speed = stationSpeed(B, firstInput, aero.stations(), j);
        if (!(speed > 0)) continue;
        const double h = kStationSpeedStep / speed;
        for (int sign : {1, -1}) {
            for (int s = 0; s < ns; ++s)
                for (int i = 0; i < 3; ++i) {
                    vel[static_cast<std::size_t>(s)][i] = sign * h * B(j, firstInput + 6 * s + i);
                    omega[static_cast<std::size_t>(s)][i] = sign * h * B(j, firstInput + 6 * s + 3 + i);
                }
            aero.calcMeanLoads(wind, settings, vel.data(), sign > 0 ? Lp.data() : Lm.data(), omega.data());
        }
        D.col(j) = -Bw * ((Lp - Lm) / (2 * h));
    }
    return D;
}

/// The elastic part of the output-point stations' inputs (a dish on a
/// superelement's output points): a force f (site frame) at output point k
/// also does the virtual work of the Craig-Bampton displacement, the
/// generalized force scale_j T_k(:, j) . (R_FG f) on mode body j
/// (model::applyOutputPointForce), added to the station's force columns of B.
/// The same columns then give the point's velocity B^T u with its elastic
/// part, for the aerodynamic damping.
void addElasticLoadColumns(const model::BuiltSystem& sys, const SimTK::State& s,
                           const std::vector<wind::FrozenAeroLoads::Station>& stations, int firstInput,
                           Eigen::MatrixXd& B) {
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const wind::FrozenAeroLoads::Station& st = stations[i];
        if (st.superelement < 0) continue;
        const model::SuperelementInfo& se = sys.superelements[static_cast<std::size_t>(st.superelement)];
        const SimTK::Rotation R_GF = sys.matter.getMobilizedBody(se.reference).getBodyRotation(s) * se.X_LF.R();
        const Eigen::MatrixXd& T = se.realisation.outputShapes;
        const int col = firstInput + 6 * static_cast<int>(i);
        for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
            const int c = static_cast<int>(j), k = st.output;
            const SimTK::Vec3 t_G = R_GF * SimTK::Vec3(T(6 * k, c), T(6 * k + 1, c), T(6 * k + 2, c));
            const int u = sys.matter.getMobilizedBody(se.modeBodies[j]).getFirstUIndex(s);
            for (int d = 0; d < 3; ++d) B(u, col + d) += se.realisation.modes[j].scale * t_G[d];
        }
    }
}

struct ModalModel {
    linear::Equilibrium eq;                  // the run's start (its forces at t = 0)
    linear::Equilibrium lin;                 // the structure alone there (structureAlone)
    std::unique_ptr<wind::FrozenAeroLoads> aero;
    Eigen::VectorXd aeroLoads0;              // frozen loads at t = 0 (the equilibrium includes them)
    int windInput = -1;                      // first held input of the wind stations
    std::vector<int> heldSource;             // per kept held input: its index in (wind loads, torque-step loads)
    int torqueStepInput = -1;                // first held input of the torque-step stations
    linear::ModalPlant modal;
    linear::DrivenModalModel discrete;
    int encAz = -1, encEl = -1, rateAz = -1, rateEl = -1, losXel = -1, losEl = -1;
};

ModalModel buildModalModel(const PreparedCase& p, RunSetup& setup, RunResult& result) {
    const TelescopeSystem& tel = *p.telescope;
    const model::BuiltSystem& sys = tel.built();
    ModalModel mm;
    // The equilibrium the nonlinear run starts from.
    mm.eq = findRunEquilibrium(tel, setup);
    const AxisCommands startCmd = setup.commands(0.0);
    const linear::AxisPose pose{startCmd.position[0], startCmd.position[1]};
    // The structure alone (no run bound: no drive torque, wind or torque
    // step) at that configuration, for the linearisation.
    mm.lin = structureAlone(tel, mm.eq);
    const linear::Equilibrium& lin = mm.lin;
    const linear::MechanicalModel mech = linear::linearizeMechanics(sys, lin.state);
    try {
        result.modes = calcRunModes(tel, lin, mech);
    } catch (const RunError& e) {
        result.warnings.push_back(std::string("no modes to mark on the spectra: ") + e.what());
    }

    linear::PlantRequest request;
    request.pose = pose;
    request.lineOfSight = true;
    if (p.wind) {
        mm.aero = std::make_unique<wind::FrozenAeroLoads>(sys, lin.state);
        for (const auto& st : mm.aero->stations()) request.loads.push_back({st.name, st.body, st.p_BS});
    }
    const std::size_t windStations = request.loads.size();
    for (std::size_t i = 0; i < setup.torqueSteps.size(); ++i)
        request.loads.push_back({"torque_step" + std::to_string(i), setup.torqueSteps[i].body, SimTK::Vec3(0)});
    linear::SecondOrderPlant plant = linear::makeSecondOrderPlant(sys, lin, mech, request);
    if (plant.losCommandJacobian.isZero() || !std::count(plant.outputs.begin(), plant.outputs.end(), "los.xel"))
        throw InputError(sys.spec().file, "bs:optics", "the modal solver needs the line of sight of the model's optics");
    const int drives = static_cast<int>(std::count(plant.inputs.begin(), plant.inputs.end(), "az.torque") +
                                        std::count(plant.inputs.begin(), plant.inputs.end(), "el.torque"));
    const int firstLoad = drives;   // station inputs follow the drive torques
    if (windStations > 0) {
        addElasticLoadColumns(sys, lin.state, mm.aero->stations(), firstLoad, plant.B);
        mm.windInput = 0;
        mm.aeroLoads0.resize(mm.aero->numLoads());
        mm.aero->calcLoads(*p.wind->field, 0.0, p.wind->aero, nullptr, mm.aeroLoads0.data());
        plant.D += aeroDamping(*mm.aero, *p.wind->field, p.wind->aero, plant.B, firstLoad);
    }
    if (!setup.torqueSteps.empty()) mm.torqueStepInput = static_cast<int>(6 * windStations);

    linear::ModalReductionOptions ro;
    ro.cutoffHz = p.spec.modal.cutoffHz;
    mm.modal = linear::reduceModal(plant, ro);
    const std::vector<linear::DriveStage> stages = {
        {plant.input("az.torque"), setup.lag[0], setup.delayFraction[0]},
        {plant.input("el.torque"), setup.lag[1], setup.delayFraction[1]}};
    mm.discrete = linear::discretizeDriven(mm.modal, setup.samplePeriod, stages);
    // Held inputs that can be nonzero: the forces of every wind station, the
    // moments of dish and bluff elements, the moments of torque steps.
    {
        std::vector<int> keep;
        const int nHeld = static_cast<int>(mm.discrete.heldInputs.size());
        for (int j = 0; j < nHeld; ++j) {
            const int station = j / 6, component = j % 6;
            const bool moment = component >= 3;
            bool active;
            if (station < static_cast<int>(windStations)) active = !moment || mm.aero->stations()[station].moment;
            else active = moment;
            if (active) keep.push_back(j);
        }
        mm.heldSource = keep;
        mm.discrete.keepHeldInputs(keep);
    }
    mm.encAz = plant.output("az.encoder");
    mm.encEl = plant.output("el.encoder");
    mm.rateAz = plant.output("az.motor_rate");
    mm.rateEl = plant.output("el.motor_rate");
    mm.losXel = plant.output("los.xel");
    mm.losEl = plant.output("los.el");

    ModalRunInfo& info = result.modal;
    info.cutoffHz = ro.cutoffHz;
    info.modes = mm.modal.numModes();
    info.truncatedModes = mm.modal.truncatedModes;
    for (bool r : mm.modal.rigidBody) info.rigidBodyModes += r;
    for (int i = 0; i < mm.modal.numModes(); ++i) info.highestKeptHz = std::max(info.highestKeptHz, mm.modal.frequencyHz(i));
    for (int i = 0; i < mm.modal.allFrequenciesHz.size(); ++i)
        if (mm.modal.allFrequenciesHz(i) >= ro.cutoffHz) {
            info.lowestTruncatedHz = mm.modal.allFrequenciesHz(i);
            break;
        }
    info.loadStations = static_cast<int>(request.loads.size());
    info.maxEigenvalueShift = mm.modal.maxEigenvalueShift;
    return mm;
}

/// Splits each statistics sample into the parts of contributions.hpp: per
/// retained mode c_i eta_i + c'_i eta_i' of the four outputs the channels
/// are made of (los.xel, los.el, az and el encoder), the static correction
/// (the rest of the plant's outputs: its feedthrough of the held inputs and
/// drive torques), and the command (what is left: y0 and the command terms).
class ContributionSplitter {
public:
    ContributionSplitter(const ModalModel& mm)
        : m_(mm.discrete.modes), acc_(m_ + 2), part_(static_cast<std::size_t>((m_ + 2) * kSpectrumChannels)) {
        rows_ = {mm.losXel, mm.losEl, mm.encAz, mm.encEl};
        C_.resize(4, 2 * m_);
        for (int r = 0; r < 4; ++r) C_.row(r) = mm.discrete.Cx.row(rows_[r]);
    }
    /// One sample: modal state x, plant outputs y (perturbations), the
    /// channel totals as recorded, cos of the commanded elevation.
    void add(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const double* total, double cosEl) {
        constexpr int C = kSpectrumChannels;
        double modal[4] = {0, 0, 0, 0};
        for (int i = 0; i < m_; ++i) {
            double q[4];
            for (int r = 0; r < 4; ++r) {
                q[r] = C_(r, 2 * i) * x(2 * i) + C_(r, 2 * i + 1) * x(2 * i + 1);
                modal[r] += q[r];
            }
            fill(&part_[static_cast<std::size_t>(i * C)], q, cosEl);
        }
        double st[4];
        for (int r = 0; r < 4; ++r) st[r] = y(rows_[r]) - modal[r];
        fill(&part_[static_cast<std::size_t>(m_ * C)], st, cosEl);
        double* cmd = &part_[static_cast<std::size_t>((m_ + 1) * C)];
        for (int c = 0; c < C; ++c) {
            double rest = total[c];
            for (int j = 0; j <= m_; ++j) rest -= part_[static_cast<std::size_t>(j * C + c)];
            cmd[c] = rest;
        }
        acc_.add(part_.data(), total);
    }
    const ContributionAccumulator& accumulator() const { return acc_; }

private:
    /// The six channels from (los.xel, los.el, az encoder, el encoder) parts.
    static void fill(double* out, const double* q, double cosEl) {
        const double ctrlXel = q[2] * cosEl, ctrlEl = q[3];
        out[0] = q[0];
        out[1] = q[1];
        out[2] = ctrlXel;
        out[3] = ctrlEl;
        out[4] = q[0] - ctrlXel;
        out[5] = q[1] - ctrlEl;
    }
    int m_;
    ContributionAccumulator acc_;
    std::vector<double> part_;
    std::array<int, 4> rows_{};
    Eigen::MatrixXd C_;
};

void fillContributions(const ModalModel& mm, const model::BuiltSystem& sys, const ContributionAccumulator& acc,
                       Contributions& out) {
    constexpr int C = kSpectrumChannels;
    const int m = mm.discrete.modes;
    out = Contributions();
    out.samples = acc.samples();
    for (int c = 0; c < C; ++c) out.variance[c] = acc.variance(c);
    for (int j = 0; j < m + 2; ++j) {
        ContributionPart part;
        if (j < m) {
            const double f = mm.modal.frequencyHz(j);
            part.kind = mm.modal.rigidBody[static_cast<std::size_t>(j)] || std::abs(f) < kAxisModeHz ? PartKind::Axis
                                                                                                   : PartKind::Mode;
            part.mode = j;
            part.frequencyHz = f;
            const double w2 = mm.modal.omega2(j);
            part.dampingRatio = w2 > 0 ? mm.modal.damping(j) / (2 * std::sqrt(w2)) : 0.0;
            const linear::ModeShapeDescription d = linear::describeModeShape(sys, mm.lin.state, mm.modal.Phi.col(j));
            part.dominantPart = d.dominantPart;
            part.motion = d.label;
        } else {
            part.kind = j == m ? PartKind::StaticCorrection : PartKind::Command;
        }
        for (int c = 0; c < C; ++c) {
            part.share[c] = acc.share(j, c);
            part.ownShare[c] = acc.ownShare(j, c);
            out.sumOwnShares[c] += part.ownShare[c];
        }
        out.parts.push_back(std::move(part));
    }
    std::stable_sort(out.parts.begin(), out.parts.begin() + m, [](const ContributionPart& a, const ContributionPart& b) {
        return a.frequencyHz < b.frequencyHz;
    });
}

}  // namespace

RunResult simulateModal(const PreparedCase& p, const ProgressCallback& progress, Contributions* contributions) {
    const auto wall0 = std::chrono::steady_clock::now();
    if (contributions) *contributions = Contributions();
    if (p.scan)
        throw InputError(p.spec.file, "solver",
                         "the modal solver is linear about one pose; scan cases run with the nonlinear solver");
    const TelescopeSystem& tel = *p.telescope;
    const model::BuiltSystem& sys = tel.built();
    const model::DriveInfo& dAz = sys.requireDrive("az");
    const model::DriveInfo& dEl = sys.requireDrive("el");
    RunSetup setup = makeRunSetup(p);
    RunRecorder recorder(p, sys.defaultState().getNQ());
    RunResult& result = recorder.result();
    result.solver = Solver::Modal;
    if (p.wind) {
        result.windDescription = p.wind->description;
        result.windRmsSpeedMs = p.wind->rmsSpeedMs;
    }
    const double T = setup.samplePeriod;
    std::string divergence;

    ModalModel mm;
    try {
        mm = buildModalModel(p, setup, result);
        sys.system.realize(mm.eq.state, SimTK::Stage::Velocity);  // a copied State is not realized
    } catch (const RunError& e) {
        result.status = RunStatus::Diverged;
        result.error = std::string("modal model: ") + e.what();
        result.wallS = secondsSince(wall0);
        return recorder.finish();
    }
    const std::array<double, 2> hold{{mm.eq.holdingTorqueAz, mm.eq.holdingTorqueEl}};
    result.holdingTorque = hold;
    const Eigen::VectorXd& y0 = mm.discrete.y0;
    result.initialPeXel = y0(mm.losXel);
    result.initialPeEl = y0(mm.losEl);
    const control::ControlConfig& control = *p.control;
    setup.controllers = {
        linear::makeController(sys, control, "az", linear::axisInertia(sys, mm.eq.state, dAz)),
        linear::makeController(sys, control, "el", linear::axisInertia(sys, mm.eq.state, dEl))};
    std::array<std::array<double, kMaxControllerStates>, 2> xc{};
    const AxisCommands cmd0 = setup.commands(0.0);
    for (int k = 0; k < 2; ++k) {
        const bool preloaded = setup.controllers[k].preloadTorque(hold[k], xc[k].data());
        setup.controllers[k].preloadReference(setup.controllerInputs(k, 0.0, cmd0), xc[k].data());
        if (!preloaded)
            result.warnings.push_back(std::string(k ? "el" : "az") +
                                      ": neither the velocity nor the position loop integrates (ki = 0), so the "
                                      "controller cannot start at the holding torque: the run starts with a "
                                      "transient and the axis holds with a steady position error");
    }
    for (const auto& w : p.warnings) result.warnings.push_back(w);
    result.modal.linearizeS = secondsSince(wall0);
    {
        std::ostringstream ss;
        ss << "modal: " << result.modal.modes << " modes below " << result.modal.cutoffHz << " Hz ("
           << result.modal.rigidBodyModes << " rigid-body), " << result.modal.truncatedModes
           << " truncated with static correction; exact per-mode zero-order hold at " << T << " s with the drive "
           << "lag and delay";
        result.integratorDescription = ss.str();
    }

    linear::DrivenModalStepper stepper(mm.discrete);
    std::unique_ptr<ContributionSplitter> splitter;
    if (contributions) splitter = std::make_unique<ContributionSplitter>(mm);
    const Eigen::VectorXd& y = stepper.getOutputs();
    const int nHeld = static_cast<int>(mm.discrete.heldInputs.size());
    Eigen::VectorXd held = Eigen::VectorXd::Zero(nHeld), command = Eigen::VectorXd::Zero(2);
    const int nAll = (mm.aero ? mm.aero->numLoads() : 0) + 6 * static_cast<int>(setup.torqueSteps.size());
    Eigen::VectorXd heldAll = Eigen::VectorXd::Zero(nAll);   // every station input, before compression
    // Torque commands of the last d + 1 samples per axis (ring), at the holding torque before the start.
    std::array<std::vector<double>, 2> history;
    for (int k = 0; k < 2; ++k) history[k].assign(static_cast<std::size_t>(setup.delaySamples[k] + 1), hold[k]);
    const int nLoads = mm.aero ? mm.aero->numLoads() : 0;
    Eigen::VectorXd loads(nLoads);
    std::unique_ptr<wind::WindSampler> sampler;
    std::vector<SimTK::Vec3> windAtPoints;
    // The recorded loads per body (at the output samples, the wind at t).
    Eigen::VectorXd recordLoads(nLoads);
    std::vector<double> groupLoads;
    if (mm.aero) {
        sampler = p.wind->field->makeSampler(mm.aero->windPoints());
        windAtPoints.resize(mm.aero->windPoints().size());
        groupLoads.resize(6 * mm.aero->loadGroups().size());
    }
    // Frames: q = q0 + N(q0) p at the frozen configuration (as linear::perturbPositions).
    const SimTK::Vector& qEq = mm.eq.state.getQ();
    const int nq = qEq.size();
    Eigen::VectorXd q0(nq), qFrame(nq), positions(mm.discrete.Phi.rows());
    for (int i = 0; i < nq; ++i) q0(i) = qEq[i];
    Eigen::MatrixXd Nq;
    if (p.frameEvery > 0) {
        const int nu = static_cast<int>(mm.discrete.Phi.rows());
        Nq.resize(nq, nu);
        SimTK::Vector e(nu, 0.0), dq;
        for (int j = 0; j < nu; ++j) {
            e[j] = 1;
            sys.matter.multiplyByN(mm.eq.state, false, e, dq);
            for (int i = 0; i < nq; ++i) Nq(i, j) = dq[i];
            e[j] = 0;
        }
    }
    const Eigen::Matrix2d& Jcmd = mm.modal.losCommandJacobian;
    const AxisCommands startCmd = setup.commands(0.0);

    std::vector<SimTK::Vec3> stepAxis_G;   // torque-step axes at the frozen pose (dead loads)
    for (const TorqueStep& st : setup.torqueSteps)
        stepAxis_G.push_back(sys.matter.getMobilizedBody(st.body).getBodyRotation(mm.eq.state) * st.axis_B);
    const long last = static_cast<long>(std::floor(p.spec.durationS / T + 1e-9));
    const double chunk = std::max(T, std::min(1.0, p.spec.durationS / 50));
    double nextProgress = chunk;
    long k = 0;
    for (; k <= last; ++k) {
        const double t = k * T;
        SampleValues v;
        v.t = t;
        v.cmd = setup.commands(t);
        v.encoder = {y0(mm.encAz) + y(mm.encAz), y0(mm.encEl) + y(mm.encEl)};
        v.motorRate = {y(mm.rateAz), y(mm.rateEl)};
        const double dAzCmd = v.cmd.position[0] - startCmd.position[0];
        const double dElCmd = v.cmd.position[1] - startCmd.position[1];
        v.pe.xel = y0(mm.losXel) + y(mm.losXel) + Jcmd(0, 0) * dAzCmd + Jcmd(0, 1) * dElCmd;
        v.pe.el = y0(mm.losEl) + y(mm.losEl) + Jcmd(1, 0) * dAzCmd + Jcmd(1, 1) * dElCmd;
        for (int a = 0; a < 2; ++a) {
            control::AxisInputs in = setup.controllerInputs(a, t, v.cmd);
            in.encoder = setup.measuredEncoder(a, k, v.encoder[a]);
            in.motorRate = setup.measuredRate(a, k, v.motorRate[a]);
            v.torqueCommand[a] = setup.controllers[a].step(in, xc[a].data(), nullptr);
            std::vector<double>& h = history[a];
            const std::size_t cap = h.size();
            h[static_cast<std::size_t>(k % static_cast<long>(cap))] = v.torqueCommand[a] + setup.torqueNoiseAt(a, k);
            // The command that takes effect in this period: sample k - d.
            command(a) = h[static_cast<std::size_t>((k + 1) % static_cast<long>(cap))] - hold[a];
            const bool immediate = setup.delayFraction[a] == 0 && !(setup.lag[a] > 0);
            v.torque[a] = hold[a] + (immediate ? command(a) : stepper.getDriveTorques()(a));
        }
        std::string why;
        if (!y.allFinite()) why = "the modal state is not finite";
        else why = RunRecorder::runawayReason(v);
        if (nLoads > 0 && (recorder.wantsChannels(k) || !why.empty())) {
            sampler->sample(t, windAtPoints.data());
            mm.aero->calcLoadsFromWind(windAtPoints.data(), p.wind->aero, nullptr, recordLoads.data());
            mm.aero->calcGroupLoads(recordLoads.data(), groupLoads.data());
            v.aeroLoads = groupLoads.data();
        }
        recorder.record(k, v, !why.empty());
        if (splitter && why.empty() && t >= p.spec.settlingS - 1e-9 * T) {
            // The channels exactly as the recorder forms them.
            const double cosEl = std::cos(v.cmd.position[1]);
            const double ctrlXel = (v.encoder[0] - v.cmd.position[0]) * cosEl, ctrlEl = v.encoder[1] - v.cmd.position[1];
            const double total[kSpectrumChannels] = {v.pe.xel, v.pe.el, ctrlXel, ctrlEl, v.pe.xel - ctrlXel,
                                                     v.pe.el - ctrlEl};
            splitter->add(stepper.getState(), y, total, cosEl);
        }
        if (recorder.wantsFrame(k)) {
            stepper.calcPositions(positions);
            qFrame = q0;
            qFrame.noalias() += Nq * positions;
            recorder.addFrame(t, qFrame.data());
        }
        if (!why.empty()) {
            std::ostringstream ss;
            ss << "diverged at t = " << t << " s: " << why;
            divergence = ss.str();
            ++k;
            break;
        }
        if (k == last) continue;
        // Loads held over [t, t + T): the wind at the middle of the period
        // (second-order accurate for the period's mean load).
        const double tm = t + 0.5 * T;
        if (nLoads > 0) {
            sampler->sample(tm, windAtPoints.data());
            mm.aero->calcLoadsFromWind(windAtPoints.data(), p.wind->aero, nullptr, loads.data());
            heldAll.segment(0, nLoads) = loads - mm.aeroLoads0;
        }
        for (std::size_t i = 0; i < setup.torqueSteps.size(); ++i) {
            const TorqueStep& st = setup.torqueSteps[i];
            const SimTK::Vec3& axis_G = stepAxis_G[i];
            const double on = (tm >= st.time ? st.torque : 0.0) - (0.0 >= st.time ? st.torque : 0.0);
            for (int c = 0; c < 3; ++c) heldAll(mm.torqueStepInput + 6 * static_cast<int>(i) + 3 + c) = on * axis_G[c];
        }
        for (int j = 0; j < nHeld; ++j) held(j) = heldAll(mm.heldSource[static_cast<std::size_t>(j)]);
        stepper.step(held, command);
        if (progress && (k + 1) * T >= nextProgress - 1e-12) {
            progress((k + 1) * T, p.spec.durationS, secondsSince(wall0));
            nextProgress += chunk;
        }
    }
    result.samples = k;
    result.simulatedS = std::min(p.spec.durationS, (k - 1) * T);
    result.integratorSteps = k;
    result.integratorRejected = 0;
    if (!divergence.empty()) {
        result.status = RunStatus::Diverged;
        result.error = divergence;
    }
    if (contributions && divergence.empty()) fillContributions(mm, sys, splitter->accumulator(), *contributions);
    result.wallS = secondsSince(wall0);
    return recorder.finish();
}

}  // namespace boresight::sim
