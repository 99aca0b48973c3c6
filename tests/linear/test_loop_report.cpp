// The margins table: one layout per output (the `margins` command with units
// in the cells, the tour with units in the row names), the same figures and
// decimals in both, and non-finite values spelled out.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "src/linear/loop_report.hpp"

namespace boresight::linear {
namespace {

LoopAnalysis loop(const std::string& axis, double pmDeg, double gmDb, double bwHz, double fcHz) {
    LoopAnalysis a;
    a.axis = axis;
    a.margins.phaseMarginDeg = pmDeg;
    a.margins.gainMarginDb = gmDb;
    a.bandwidthHz = bwHz;
    a.margins.gainCrossoverHz = fcHz;
    return a;
}

MarginsTable twoElevations() {
    MarginsTable t;
    t.elevationsDeg = {20, 60};
    t.az = {loop("az", 72.94, 12.44, 1.594, 0.912), loop("az", 73.2, 12.5, 1.57, 0.9)};
    t.el = {loop("el", 63.6, std::numeric_limits<double>::infinity(), 1.18, 0.7),
            loop("el", -0.04, 25.0, 1.18, std::nan(""))};
    return t;
}

TEST(MarginsTable, CommandLayoutHasUnitsInCells) {
    EXPECT_EQ(marginsMarkdown(twoElevations(), MarginsLayout::UnitsInCells),
              "| metric | AZ @EL20 | AZ @EL60 | EL @EL20 | EL @EL60 |\n"
              "|---|---|---|---|---|\n"
              "| phase margin | 72.9 deg | 73.2 deg | 63.6 deg | -0.0 deg |\n"
              "| gain margin | 12.4 dB | 12.5 dB | inf | 25.0 dB |\n"
              "| position-loop bandwidth | 1.59 Hz | 1.57 Hz | 1.18 Hz | 1.18 Hz |\n"
              "| crossover | 0.91 Hz | 0.90 Hz | 0.70 Hz | n/a |\n");
}

TEST(MarginsTable, TourLayoutHasUnitsInNamesAndThreeRows) {
    EXPECT_EQ(marginsMarkdown(twoElevations(), MarginsLayout::UnitsInNames),
              "| metric | AZ @EL20 | AZ @EL60 | EL @EL20 | EL @EL60 |\n"
              "|---|---|---|---|---|\n"
              "| phase margin [deg] | 72.9 | 73.2 | 63.6 | 0.0 |\n"
              "| gain margin [dB] | 12.4 | 12.5 | inf | 25.0 |\n"
              "| bandwidth [Hz] | 1.59 | 1.57 | 1.18 | 1.18 |\n");
}

TEST(MarginsTable, MetricsReadTheAnalysis) {
    const LoopAnalysis a = loop("az", 1, 2, 3, 4);
    std::vector<double> got;
    for (const MarginMetric& m : marginMetrics()) got.push_back(m.get(a));
    EXPECT_EQ(got, (std::vector<double>{1, 2, 3, 4}));
    const MarginsTable t = twoElevations();
    EXPECT_EQ(t.at("az", 1).margins.phaseMarginDeg, 73.2);
    EXPECT_EQ(t.at("el", 0).bandwidthHz, 1.18);
}

}  // namespace
}  // namespace boresight::linear
