#include "src/sim/servo.hpp"

#include <cmath>
#include <limits>

namespace boresight::sim {

double DriveStage::applied(int k, double t) const {
    if (lag[k] <= 0) return input[k];
    return input[k] + (torqueAtSwitch[k] - input[k]) * std::exp(-(t - switchTime[k]) / lag[k]);
}

void DriveStage::setInput(int k, double t, double value) {
    torqueAtSwitch[k] = applied(k, t);
    switchTime[k] = t;
    input[k] = value;
}

void DriveForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                           SimTK::Vector& mobilityForces) const {
    const double t = s.getTime();
    for (int k = 0; k < 2; ++k)
        if (stage_->drives[k]) sys_.addDriveTorque(s, *stage_->drives[k], stage_->applied(k, t), mobilityForces);
}

ServoEventHandler::ServoEventHandler(const model::BuiltSystem& sys, std::shared_ptr<DriveStage> stage,
                                     std::array<control::AxisController, 2> controllers, std::array<double, 2> delays,
                                     double T, CommandSource commands, SampleObserver observer)
    : sys_(sys), stage_(std::move(stage)), controllers_(std::move(controllers)), T_(T),
      commands_(std::move(commands)), observer_(std::move(observer)) {
    for (int k = 0; k < 2; ++k) {
        // Same rounding as lti::discretizeZoh.
        d_[k] = static_cast<int>(std::floor(delays[k] / T + 1e-12));
        f_[k] = delays[k] / T - d_[k];
        if (f_[k] < 1e-12) f_[k] = 0;
        if (f_[k] > 1 - 1e-12) {
            f_[k] = 0;
            ++d_[k];
        }
    }
}

std::array<bool, 2> ServoEventHandler::preload(const std::array<double, 2>& hold, double t0) {
    std::array<bool, 2> ok{{true, true}};
    for (int k = 0; k < 2; ++k) {
        ok[k] = controllers_[k].preloadTorque(hold[k]);
        history_[k].assign(d_[k] + 2, hold[k]);  // commands of samples -d-2 .. -1
        stage_->input[k] = hold[k];
        stage_->torqueAtSwitch[k] = hold[k];
        stage_->switchTime[k] = t0;
    }
    sample_ = static_cast<long>(std::ceil(t0 / T_ - 1e-9));
    switched_ = {sample_ - 1, sample_ - 1};
    return ok;
}

SimTK::Real ServoEventHandler::getNextEventTime(const SimTK::State&, bool) const {
    // Everything due up to now has been handled, so the earliest pending
    // sample or delayed-command switch is the next event.
    double next = sampleTime(sample_);
    for (int k = 0; k < 2; ++k) {
        if (f_[k] <= 0) continue;
        const long j = switched_[k] + 1;
        if (j < sample_) next = std::min(next, sampleTime(j) + f_[k] * T_);
    }
    return next;
}

void ServoEventHandler::handleEvent(SimTK::State& s, SimTK::Real, bool& shouldTerminate) const {
    const double t = s.getTime();
    const double eps = 1e-9 * T_;
    sys_.system.realize(s, SimTK::Stage::Velocity);
    // Delayed commands whose fraction of a sample has elapsed.
    auto commandOf = [&](int k, long j) {
        // history_ holds the commands of samples sample_-size .. sample_-1
        const long base = sample_ - static_cast<long>(history_[k].size());
        return j < base ? history_[k].front() : history_[k][j - base];
    };
    for (int k = 0; k < 2; ++k) {
        while (f_[k] > 0 && switched_[k] + 1 < sample_ && sampleTime(switched_[k] + 1) + f_[k] * T_ <= t + eps) {
            const long j = ++switched_[k];
            stage_->setInput(k, t, commandOf(k, j - d_[k]));
        }
    }
    while (sampleTime(sample_) <= t + eps) {
        const long kSample = sample_;
        const AxisCommands cmd = commands_(sampleTime(kSample));
        std::array<double, 2> tau{{0, 0}};
        for (int k = 0; k < 2; ++k) {
            const model::DriveInfo& d = *stage_->drives[k];
            control::AxisInputs in;
            in.command = cmd.position[k];
            in.commandRate = cmd.rate[k];
            in.commandAcc = cmd.acc[k];
            in.encoder = sys_.encoderAngle(s, d);
            in.motorRate = sys_.motorRate(s, d);
            tau[k] = controllers_[k].step(in);
            history_[k].push_back(tau[k]);
            while (static_cast<int>(history_[k].size()) > d_[k] + 2) history_[k].pop_front();
        }
        ++sample_;
        for (int k = 0; k < 2; ++k) {
            if (f_[k] == 0) {
                switched_[k] = kSample;
                stage_->setInput(k, t, commandOf(k, kSample - d_[k]));
            }
        }
        if (observer_ && !observer_(s, kSample, cmd, tau)) shouldTerminate = true;
    }
}

}  // namespace boresight::sim
