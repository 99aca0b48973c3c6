#include "support/dish_model.hpp"

#include <cmath>
#include <sstream>

namespace boresight::testing {

std::string dishModel(const DishModelOptions& o) {
    std::ostringstream ss;
    ss.precision(17);
    ss << R"(<robot name="dish" xmlns:bs="https://boresight.dev/urdf">
  <link name="site"/>
  <link name="az_structure"><inertial><mass value="1e5"/><inertia ixx="1e6" iyy="1e6" izz="1e6" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="el_structure"><inertial><mass value=")"
       << o.elevationMass << "\"/><inertia ixx=\"" << o.elevationInertia << "\" iyy=\"" << o.elevationInertia
       << "\" izz=\"" << o.elevationInertia << R"(" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="az" type="continuous"><parent link="site"/><child link="az_structure"/><axis xyz="0 0 1"/></joint>
  <joint name="el" type="continuous"><parent link="az_structure"/><child link="el_structure"/><origin xyz="0 0 5"/><axis xyz="0 -1 0"/></joint>
)";
    for (const char* axis : {"az", "el"}) {
        ss << "  <bs:drive joint=\"" << axis << "\" axis=\"" << axis << "\" motor_inertia=\"" << o.motorInertia
           << "\" stiffness=\"" << o.driveStiffness << "\"";
        if (o.torqueLimit > 0) ss << " torque_limit=\"" << o.torqueLimit << "\"";
        ss << "/>\n";
    }
    ss << R"(  <bs:superelement name="bus" link="el_structure">
    <origin rpy="0 1.5707963267948966 0"/>
    <interface node="hub"/>
    <modes count="12"/>
)";
    if (o.dampingRatio >= 0) ss << "    <damping ratio=\"" << o.dampingRatio << "\"/>\n";
    ss << "    <node name=\"hub\" xyz=\"0 0 -0.5\"/>\n";
    for (int a = 0; a < kDishRibs; ++a)
        for (int k = 1; k <= kDishRings; ++k) {
            const double r = 0.5 * kDishDiameter * k / kDishRings, phi = 2 * M_PI * a / kDishRibs;
            ss << "    <node name=\"n" << a << "_" << k << "\" xyz=\"" << r * std::cos(phi) << " " << r * std::sin(phi)
               << " " << r * r / (4 * kDishFocalLength) << "\"/>\n";
        }
    std::ostringstream sec;
    sec.precision(17);
    sec << "<section area=\"" << 1e-2 * o.stiffness << "\" iy=\"" << 4e-5 * o.stiffness << "\" iz=\""
        << 4e-5 * o.stiffness << "\" j=\"" << 8e-5 * o.stiffness
        << "\"/><material young=\"2.1e11\" shear=\"8.1e10\" density=\"" << 7850 / o.stiffness << "\"/>";
    const std::string section = sec.str();
    for (int a = 0; a < kDishRibs; ++a)
        for (int k = 1; k <= kDishRings; ++k) {
            const std::string from = k == 1 ? std::string("hub") : "n" + std::to_string(a) + "_" + std::to_string(k - 1);
            ss << "    <beam name=\"rib" << a << "_" << k << "\" from=\"" << from << "\" to=\"n" << a << "_" << k
               << "\">" << section << "</beam>\n";
            ss << "    <beam name=\"hoop" << a << "_" << k << "\" from=\"n" << a << "_" << k << "\" to=\"n"
               << (a + 1) % kDishRibs << "_" << k << "\">" << section << "</beam>\n";
        }
    for (int a = 0; a < kDishRibs; ++a)
        for (int k = 1; k <= kDishRings; ++k)
            ss << "    <output name=\"m1_" << a << "_" << k << "\" node=\"n" << a << "_" << k << "\"/>\n";
    if (o.hubOutput) ss << "    <output name=\"hub\" node=\"hub\"/>\n";
    ss << R"(  </bs:superelement>
  <bs:optics spacing="3">
    <m1 link="el_structure" focal_length="4" diameter="8"><origin rpy="0 1.5707963267948966 0"/>)";
    if (o.surface)
        ss << (o.surfaceXml.empty() ? std::string("<surface superelement=\"bus\" outputs=\"m1_*\"/>") : o.surfaceXml);
    ss << R"(</m1>
    <m2 link="el_structure" diameter="1"><origin xyz="3 0 0" rpy="0 -1.5707963267948966 0"/></m2>
    <receiver link="el_structure"><origin xyz="-1 0 0"/></receiver>
  </bs:optics>
)" << o.extraXml
       << "</robot>\n";
    return ss.str();
}

DishModelOptions servoDishOptions() {
    DishModelOptions o;
    o.elevationMass = 5e3;
    o.elevationInertia = 5e4;
    o.motorInertia = 1e5;
    o.driveStiffness = 1e11;
    o.torqueLimit = 1e8;
    o.dampingRatio = 0.01;
    return o;
}

const char* const kDishControl = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 1.5, ki: 0.3}
    velocity: {kp: 1.0e7, ki: 1.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
  el:
    position: {kp: 1.5, ki: 0.3}
    velocity: {kp: 5.0e6, ki: 1.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
)";

}  // namespace boresight::testing
