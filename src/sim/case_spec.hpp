#pragma once
// A run case: what to simulate and how (YAML, docs/case-format.md).
#include <optional>
#include <string>
#include <vector>

#include "src/common/yaml_util.hpp"

namespace boresight::sim {

enum class CaseType { Tracking, Scan, Both };

/// Test excitations: small command offsets and external torques.
struct Excitation {
    enum class Kind { CommandSine, CommandStep, TorqueStep };
    Kind kind = Kind::CommandSine;
    std::string axis;              // command_*: "az" / "el"
    std::string link;              // torque_step: the link the torque acts on
    double axisVector[3] = {0, 0, 1};  // torque_step: torque direction in the link frame (unit)
    double amplitude = 0;          // rad (commands) or N m (torque)
    double frequencyHz = 0;        // command_sine
    double timeS = 0;              // start time (steps) / start of the sine
};

struct IntegratorSettings {
    std::string method = "rk3";    // see docs/case-format.md
    double accuracy = 1e-4;
    double maxStepS = 0;           // 0: the control sample period
};

/// Which solver runs the case (docs/modal.md).
enum class Solver {
    Nonlinear,   // the multibody model integrated in time (Simbody)
    Modal        // the linear modal model at the case's equilibrium, discretised exactly per mode
};
/// "nonlinear" / "modal" (case files, summary.json).
const char* solverName(Solver s);
/// Solver of a name; false if unknown.
bool parseSolverName(const std::string& name, Solver& out);

struct ModalSettings {
    double cutoffHz = 40;          // modes below are kept, the rest enter by their static correction
};

struct OutputSettings {
    double rateHz = 0;             // time-series rate; 0 = control sample rate
    double framesHz = 25;          // body coordinates for rendering; 0 = none
    bool aeroChannels = true;      // wind cases: the aero_<body>_* force and moment channels (docs/case-format.md)
};

struct CaseSpec {
    std::string file;              // path of the case file ("" if built in code)
    std::string name;
    CaseType type = CaseType::Tracking;
    std::string modelPath, controlPath;   // resolved relative to the case file
    std::vector<std::string> overrides;   // model --set overrides
    std::vector<std::string> controlOverrides;  // control_overrides: KEYPATH=VALUE / KEYPATH*=FACTOR of the controller file
    double azimuth = 0, elevation = 0;    // rad
    double durationS = 10;                // 0 for scan cases: the scan's duration
    double settlingS = 0;
    OutputSettings output;
    IntegratorSettings integrator;
    Solver solver = Solver::Nonlinear;
    ModalSettings modal;
    unsigned long long seed = 1;
    std::vector<Excitation> excitations;
    std::optional<YamlNode> wind, scan;   // sections parsed by their modules
    std::string yamlText;                 // the file as read (for the resolved copy)
};

/// Load and validate a case file; InputError with file/key/line on any problem.
CaseSpec loadCase(const std::string& path);
CaseSpec parseCase(const YamlNode& root, const std::string& baseDir);

const char* caseTypeName(CaseType t);

}  // namespace boresight::sim
