// The wind force element allocates nothing per evaluation, with dish loads at
// a superelement's output points (elastic recovery, generalized forces on the
// modes) as with the rigid layouts; nor do the modal solver's frozen loads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "support/count_allocations.hpp"
#include "support/dish_model.hpp"
#include "wind/aero.hpp"
#include "wind/frozen_aero.hpp"

namespace boresight::wind {
namespace {

using SimTK::Vec3;

std::string model(const std::string& layout) {
    testing::DishModelOptions o;
    std::ostringstream ss;
    ss.precision(17);
    ss << "  <bs:aero link=\"el_structure\" model=\"dish\" area=\"" << M_PI * 16 << "\" length=\"8\" " << layout
       << "><coefficients angle_deg=\"0 90 180\" cx=\"-1.4 0.1 1.2\" cn=\"0 0.35 0\" cm=\"0 0.05 0\"/></bs:aero>\n";
    o.extraXml = ss.str();
    return testing::dishModel(o);
}

TEST(AeroAllocations, ForceElementAndFrozenLoadsAllocateNothing) {
#ifdef BORESIGHT_TEST_ASAN
    ASSERT_NE(kAllocationHookInstalled, 0) << "the sanitizer's allocation hook could not be installed";
#endif
    for (const char* layout : {"superelement=\"bus\" outputs=\"m1_*\"", "rings=\"4\" sectors=\"8\"", ""}) {
        const model::ModelSpec spec = model::loadModelSpecFromString(model(layout), "dish.urdf", ".");
        const auto sys = model::buildSystem(spec);
        SimTK::State s = sys->defaultState();
        sys->matter.getMobilizedBody(sys->linkBodies.at("el_structure")).setOneQ(s, 0, 0.4);
        sys->matter.getMobilizedBody(sys->linkBodies.at("el_structure")).setOneU(s, 0, 0.01);
        const model::SuperelementInfo& se = sys->superelements.at(0);
        for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
            sys->matter.getMobilizedBody(se.modeBodies[j]).setOneQ(s, 0, 1e-4 * std::sin(j + 1.0));
            sys->matter.getMobilizedBody(se.modeBodies[j]).setOneU(s, 0, 1e-2 * std::cos(j + 1.0));
        }
        sys->system.realize(s, SimTK::Stage::Velocity);
        const UniformWind wind(Vec3(-12, 4, 1));
        AeroInput in;
        in.wind = &wind;
        AeroForce f(*sys, [&](const SimTK::State&) { return &in; });
        SimTK::Vector_<SimTK::SpatialVec> F(sys->matter.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
        SimTK::Vector_<Vec3> particles;
        SimTK::Vector mob(s.getNU(), 0.0);
        FrozenAeroLoads frozen(*sys, s);
        std::vector<Vec3> windAt(frozen.windPoints().size(), Vec3(-12, 4, 1)), vel(frozen.stations().size(), Vec3(0.01));
        std::vector<double> loads(static_cast<std::size_t>(frozen.numLoads()));
        f.calcForce(s, F, particles, mob);
        gAllocations = 0;
        gCountAllocations = true;
        for (int k = 0; k < 100; ++k) {
            f.calcForce(s, F, particles, mob);
            frozen.calcLoadsFromWind(windAt.data(), in.settings, vel.data(), loads.data());
        }
        gCountAllocations = false;
        EXPECT_EQ(gAllocations, 0) << layout;
        EXPECT_TRUE(std::isfinite(F[sys->linkBodies.at("el_structure")][1].norm())) << layout;
    }
    // The counter itself works.
    gAllocations = 0;
    gCountAllocations = true;
    std::vector<double>* v = new std::vector<double>(100);
    gCountAllocations = false;
    delete v;
    EXPECT_GE(gAllocations, 1);
}

}  // namespace
}  // namespace boresight::wind
