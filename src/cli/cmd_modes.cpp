// boresight modes: modal analysis about the static equilibrium at a pose.
#include <iostream>

#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/linear/modes_io.hpp"

namespace boresight::cli {
namespace {

struct ModesArgs {
    ModelOptions model;
    double elevationDeg = 90;
    double azimuthDeg = 0;
    std::string drives = "locked";
    bool noGravity = false;
    int count = 20;
    std::string json;
    bool shapes = false;
};

void run(const ModesArgs& a) {
    model::ModelSpec spec = a.model.load();
    model::BuildOptions bo;
    bo.gravity = !a.noGravity;
    auto sys = model::buildSystem(spec, bo);
    linear::ModalOptions opt;
    opt.pose.azimuth = units::degToRad(a.azimuthDeg);
    opt.pose.elevation = units::degToRad(a.elevationDeg);
    opt.drives = a.drives == "free" ? linear::DriveCondition::Free : linear::DriveCondition::Locked;
    opt.gravity = !a.noGravity;
    linear::ModalResult r = linear::computeModes(*sys, opt);
    linear::addPointingGains(*sys, r, opt.pose);
    std::ostream& text = a.json == "-" ? std::cerr : std::cout;  // keep stdout pure JSON with --json -
    text << "Modes of " << spec.file << " at AZ " << a.azimuthDeg << " deg, EL " << a.elevationDeg
              << " deg, drives " << a.drives << (a.noGravity ? ", no gravity" : ", gravity on") << " ("
              << r.activeDofs.size() << " degrees of freedom)\n";
    for (const model::BalanceSpec& b : spec.balances)
        text << "Balance (bs:balance, line " << b.line << "): " << b.link << " " << formatGeneral(b.mass, 7)
             << " kg (file: " << formatGeneral(b.fileMass, 7) << " kg); mass centre of what the " << b.axis
             << " axis carries " << formatGeneral(b.residualOffset * 1e3, 3) << " mm from the axis\n";
    // How each superelement is realised (docs/model-format.md, "How a
    // superelement becomes bodies"): exactly, as a chain of the coordinates
    // coupled to the rigid motion and ground sliders for the others.
    for (const model::SuperelementInfo& se : sys->superelements) {
        const model::SuperelementRealisation& re = se.realisation;
        text << "Superelement " << se.name << " on " << se.link << ": " << re.modes.size() << " internal modes ("
             << formatGeneral(re.frequenciesHz.size() ? re.frequenciesHz(0) : 0.0, 4) << " to "
             << formatGeneral(re.frequenciesHz.size() ? re.frequenciesHz(re.frequenciesHz.size() - 1) : 0.0, 4)
             << " Hz fixed-interface), " << formatGeneral(re.mass, 6) << " kg; realised exactly: "
             << re.coupledModes << " coordinates coupled to the rigid motion (a chain from " << se.link << "), "
             << re.modes.size() - static_cast<std::size_t>(re.coupledModes) << " uncoupled\n";
    }
    text << linear::modesTable(r, a.count);
    if (!a.json.empty()) {
        nlohmann::json j = linear::modesToJson(r, opt, a.count);
        j["model"] = spec.file;
        if (a.shapes) linear::addShapesToJson(j, *sys, r);
        for (const model::SuperelementInfo& se : sys->superelements)
            j["superelements"].push_back({{"name", se.name},
                                          {"link", se.link},
                                          {"internal_modes", se.realisation.modes.size()},
                                          {"mass_kg", se.realisation.mass},
                                          {"participation", se.realisation.participation},
                                          {"coupling_scale", se.realisation.couplingScale},
                                          {"coupled_modes", se.realisation.coupledModes}});
        for (const model::BalanceSpec& b : spec.balances)
            j["balance"].push_back({{"link", b.link},
                                    {"axis", b.axis},
                                    {"mass_kg", b.mass},
                                    {"file_mass_kg", b.fileMass},
                                    {"carried_mass_kg", b.carriedMass},
                                    {"residual_offset_m", b.residualOffset}});
        writeOutput(a.json, j.dump(2) + "\n");
    }
}

CommandRegistrar reg(20, [](CLI::App& app) {
    auto args = std::make_shared<ModesArgs>();
    CLI::App* cmd = app.add_subcommand(
        "modes",
        "Modal analysis: linearise the structure about its static equilibrium under gravity at a pose and "
        "print natural frequencies, modal damping, the part holding most of each mode's kinetic energy and, for a "
        "telescope, each mode's pointing gain: the static line-of-sight change (XEL, EL) in arcsec for the mode "
        "shape scaled to 1 mm largest displacement (the RMS displacement of a body's material, or of a "
        "superelement output point).");
    args->model.addTo(*cmd);
    cmd->add_option("--elevation", args->elevationDeg, "Elevation of the pose, deg (default 90 = zenith)");
    cmd->add_option("--azimuth", args->azimuthDeg, "Azimuth of the pose, deg (default 0)");
    cmd->add_option("--drives", args->drives,
                    "locked: motor rotors held (locked-rotor modes, as structural tables quote); free: rotors free "
                    "(0 Hz rigid rotation about each axis)")
        ->check(CLI::IsMember({"locked", "free"}));
    cmd->add_flag("--no-gravity", args->noGravity, "Linearise without gravity (no geometric stiffness, no sag)");
    cmd->add_option("--count", args->count, "Number of modes to print and write (<= 0: all)");
    cmd->add_option("--json", args->json, "Write the modes as JSON to this file ('-' for stdout)");
    cmd->add_flag("--shapes", args->shapes,
                  "Include each mode's shape in the JSON: per body, mass-centre displacement and rotation in the "
                  "site frame, scaled so the largest displacement is 1");
    cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace boresight::cli
