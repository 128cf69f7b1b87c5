#include "robot/robot_description.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "temp_files.h"

namespace romie::robot {
namespace {

const std::string kRomieDir = ROMIE_SOURCE_DIR "/robot";

TEST(RobotDescription, ReadsRomieFromItsUrdfAndParameters) {
  const RobotDescription r = load_robot(kRomieDir + "/romie.yaml");
  EXPECT_EQ(r.name, "romie");
  EXPECT_NEAR(r.total_mass(), 156.3, 1e-9);
  EXPECT_DOUBLE_EQ(r.geometry.wheel_radius, 0.20);
  EXPECT_DOUBLE_EQ(r.geometry.track_width, 1.00);
  EXPECT_DOUBLE_EQ(r.wheel_max_torque, 120);
  EXPECT_DOUBLE_EQ(r.limits.max_wheel_speed, 8);
  EXPECT_DOUBLE_EQ(r.limits.max_speed, 1.2);
  EXPECT_EQ(r.left_wheels.size(), 2u);
  EXPECT_EQ(r.right_wheels.size(), 2u);
  // base, four wheels, auger: mast, lidar, XRF and bracket are merged into the base
  ASSERT_EQ(r.bodies.size(), 6u);
  const std::vector<std::string>& merged = r.bodies[0].merged;
  for (const char* link : {"mast", "lidar_link", "xrf_analyser", "auger_bracket"})
    EXPECT_NE(std::find(merged.begin(), merged.end(), link), merged.end()) << link;
  EXPECT_NEAR(r.bodies[0].mass, 118 + 1.5 + 0.8 + 3 + 2, 1e-9);
  // lidar 0.25 (chassis top) + 0.30 (mast) above base_link, 0.5 m forward
  EXPECT_NEAR(r.lidar.mount.translation().x(), 0.50, 1e-12);
  EXPECT_NEAR(r.lidar.mount.translation().z(), 0.55, 1e-12);
  EXPECT_EQ(r.lidar.beams, 360);
  EXPECT_DOUBLE_EQ(r.auger.stroke_m, 0.55);
  EXPECT_DOUBLE_EQ(r.auger.feed_speed_mps, 0.1);
  EXPECT_FALSE(r.bodies[r.auger.body].touches_ground);
  // wheels' outer faces at 0.50 + 0.08 m, chassis front at 0.60 m, auger's back at -0.81 m
  EXPECT_NEAR(r.footprint.half_width(), 0.58, 1e-6);  // rpy 1.5707963 is pi/2 to 3e-8
  EXPECT_NEAR(r.footprint.front, 0.60, 1e-9);
  EXPECT_NEAR(r.footprint.rear, -0.81, 1e-9);
  EXPECT_NEAR(r.footprint.circumscribed_radius, std::hypot(0.60, 0.58), 1e-6);  // the wheels' outer corners
}

TEST(RobotDescription, ReadsTheRayCastWheelsParameters) {
  const RobotDescription r = load_robot(ROMIE_SOURCE_DIR "/robot/romie.yaml");
  EXPECT_EQ(r.raycast_wheels.suspension_stiffness_npm, 60000);
  EXPECT_EQ(r.raycast_wheels.suspension_damping_ratio, 1.0);
  EXPECT_EQ(r.raycast_wheels.contact_iterations, 20);
}

TEST(RobotDescription, MergedInertiaUsesTheParallelAxisTheorem) {
  const RobotDescription r = load_robot(kRomieDir + "/romie.yaml");
  const Body& base = r.bodies[0];
  // the XRF box (3 kg) sits 0.225 m above and 0.25 m behind the chassis centre of mass: its share
  // of Iyy about the merged centre must exceed its own 0.02125
  EXPECT_GT(base.inertia(1, 1), 15.045 + 0.02125 + 3 * 0.2 * 0.2);
  EXPECT_LT(base.com.x(), 0.0);  // XRF and bracket behind, mast ahead: net mass behind the centre
  EXPECT_NEAR(base.inertia(0, 1), base.inertia(1, 0), 1e-12);
}

// ROMIE's files copied into a scratch directory, the URDF edited by `edit`
class BrokenRobot : public ::testing::Test {
 protected:
  std::string urdf = testing::read_file(kRomieDir + "/romie.urdf");
  std::string params = testing::read_file(kRomieDir + "/romie.yaml");
  testing::TempDir dir;

  static std::string replace(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  static int line_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
  // load and return the error; fails the test if it loads
  InputError load_error() {
    dir.write("romie.urdf", urdf);
    const std::string path = dir.write("romie.yaml", params);
    try {
      load_robot(path);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "loaded without error";
    return InputError("", 0, "");
  }
};

TEST_F(BrokenRobot, MalformedXmlNamesTheLine) {
  urdf = urdf.substr(0, urdf.find("<joint name=\"wheel_rear_left_joint\"")) + "<joint name=\"x\" type=\"fixed\">\n<parent link=\"base_link\"/>\n";
  const InputError e = load_error();
  EXPECT_EQ(e.where(), dir.path("romie.urdf"));
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("malformed XML"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, MeshCollisionIsRejectedAtItsLink) {
  const std::string wheel = "<link name=\"wheel_front_left\">";
  const std::size_t at = urdf.find(wheel);
  const std::size_t cyl = urdf.find("<collision>", at);
  urdf.replace(urdf.find("<geometry><cylinder radius=\"0.20\" length=\"0.16\"/></geometry>", cyl), 61,
               "<geometry><mesh filename=\"tyre.stl\"/></geometry>");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(urdf, wheel));
  EXPECT_NE(std::string(e.what()).find("link 'wheel_front_left'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("mesh"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, WheelWithoutMotorLimitsIsRejectedAtItsJoint) {
  const std::string joint = "<joint name=\"wheel_rear_right_joint\" type=\"continuous\">";
  const std::size_t at = urdf.find(joint);
  urdf.replace(urdf.find("<limit effort=\"120\" velocity=\"8\"/>", at), 34, "");
  const InputError e = load_error();
  EXPECT_EQ(e.where(), dir.path("romie.urdf"));
  EXPECT_EQ(e.line(), line_of(urdf, joint));
  EXPECT_NE(std::string(e.what()).find("wheel_rear_right_joint"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, MovingLinkWithoutMassIsRejected) {
  const std::string link = "<link name=\"wheel_rear_left\">";
  const std::size_t at = urdf.find(link);
  const std::size_t from = urdf.find("<inertial>", at), to = urdf.find("</inertial>", at) + 11;
  urdf.erase(from, to - from);
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(urdf, link));
  EXPECT_NE(std::string(e.what()).find("positive mass"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, FloatingJointIsRejected) {
  urdf = replace(urdf, "<joint name=\"xrf_joint\" type=\"fixed\">", "<joint name=\"xrf_joint\" type=\"floating\">");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(urdf, "<joint name=\"xrf_joint\""));
  EXPECT_NE(std::string(e.what()).find("not supported"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, UrdfdomsOwnReasonIsPassedOn) {
  urdf = replace(urdf, "<child link=\"xrf_analyser\"/>", "<child link=\"no_such_link\"/>");
  const InputError e = load_error();
  EXPECT_NE(std::string(e.what()).find("invalid URDF"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, UnknownWheelJointNamesTheParameterLine) {
  params = replace(params, "right: [wheel_front_right_joint", "right: [wheel_front_rihgt_joint");
  const InputError e = load_error();
  EXPECT_EQ(e.where(), dir.path("romie.yaml"));
  EXPECT_EQ(e.line(), line_of(params, "right: ["));
  EXPECT_NE(std::string(e.what()).find("wheel_front_rihgt_joint"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, SwappedSidesAreRejected) {
  params = replace(params, "left: [wheel_front_left_joint", "left: [wheel_front_right_joint");
  const InputError e = load_error();
  EXPECT_NE(std::string(e.what()).find("right (-y)"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, LidarOnAMovingJointIsRejected) {
  params = replace(params, "link: lidar_link", "link: auger");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(params, "link: auger"));
  EXPECT_NE(std::string(e.what()).find("lidar.link"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, TypoInAParameterKeyIsAnError) {
  params = replace(params, "max_accel_mps2:", "max_acel_mps2:");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(params, "max_acel_mps2"));
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, TopSpeedAboveWhatTheWheelsAllowIsAnError) {
  params = replace(params, "max_speed_mps: 1.2", "max_speed_mps: 2.5");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(params, "max_speed_mps: 2.5"));
  EXPECT_NE(std::string(e.what()).find("faster than the wheels"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, NanParameterIsAnError) {
  params = replace(params, "max_yaw_rate_radps: 0.8", "max_yaw_rate_radps: .nan");
  const InputError e = load_error();
  EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
}

TEST_F(BrokenRobot, ASuspensionWithoutStiffnessIsAnError) {
  params = replace(params, "suspension_stiffness_npm: 60000", "suspension_stiffness_npm: 0");
  const InputError e = load_error();
  EXPECT_EQ(e.line(), line_of(params, "suspension_stiffness_npm: 0"));
  EXPECT_NE(std::string(e.what()).find("raycast_wheels.suspension_stiffness_npm"), std::string::npos) << e.what();
}

TEST(RobotDescriptionFiles, MissingFilesAreNamed) {
  try {
    load_robot("/nonexistent/robot.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/nonexistent/robot.yaml");
  }
  testing::TempDir dir;
  const std::string params = dir.write("r.yaml", "urdf: missing.urdf\n");
  try {
    load_robot(params);
    FAIL();
  } catch (const InputError& e) {  // the parameter file's line that names it, and the name as written
    EXPECT_EQ(e.where(), params);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.message(), "urdf: missing.urdf: cannot open file");
  }
}

}  // namespace
}  // namespace romie::robot

namespace romie::robot {
namespace {

// the classes of bad robots a mutation fuzzer found, each refused at load with its file and line
class BadUrdf : public ::testing::Test {
 protected:
  // romie.urdf edited by `edit`, with romie.yaml beside it
  std::string robot_with(const std::function<std::string(std::string)>& edit) {
    const std::string urdf = edit(testing::read_file(ROMIE_SOURCE_DIR "/robot/romie.urdf"));
    std::string params = testing::read_file(ROMIE_SOURCE_DIR "/robot/romie.yaml");
    dir_.write("romie.urdf", urdf);
    return dir_.write("romie.yaml", params);
  }
  // the error load_robot throws for it
  InputError error_of(const std::function<std::string(std::string)>& edit) {
    const std::string params = robot_with(edit);
    try {
      load_robot(params);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "it loaded";
    return InputError("", 0, "");
  }
  std::string urdf() const { return dir_.path("romie.urdf"); }
  testing::TempDir dir_;
};

std::string before_end(std::string urdf, const std::string& text) { return urdf.replace(urdf.rfind("</robot>"), 8, text + "</robot>"); }

TEST_F(BadUrdf, DeepNestingIsRefusedBeforeAnyParserRecursesIntoIt) {
  const InputError e = error_of([](std::string u) {
    std::string deep;
    for (int i = 0; i < 50000; ++i) deep += "<a>\n";
    return before_end(u, deep);
  });
  EXPECT_EQ(e.where(), urdf());
  EXPECT_NE(e.message().find("nest deeper than 64"), std::string::npos) << e.what();
  EXPECT_GT(e.line(), 200);
}

TEST_F(BadUrdf, AChainOfThousandsOfLinksIsRefused) {
  const InputError e = error_of([](std::string u) {
    std::string chain;
    for (int i = 0; i < 10000; ++i)
      chain += "<link name=\"c" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"" +
               (i == 0 ? std::string("base_link") : "c" + std::to_string(i - 1)) + "\"/><child link=\"c" + std::to_string(i) + "\"/></joint>\n";
    return before_end(u, chain);
  });
  EXPECT_EQ(e.where(), urdf());
  EXPECT_NE(e.message().find("more than 512 links and joints"), std::string::npos) << e.what();
}

TEST_F(BadUrdf, ImpossibleInertiasAndFarOffsetsAreRefusedWithTheirLink) {
  const InputError tri = error_of([&](std::string u) {
    const std::size_t at = u.find("ixx=\"");
    return u.replace(at, u.find('"', at + 5) - at + 1, "ixx=\"1e20\"");
  });
  EXPECT_NE(tri.message().find("triangle inequality"), std::string::npos) << tri.what();
  EXPECT_GT(tri.line(), 0);
  const InputError far = error_of([&](std::string u) {
    const std::size_t j = u.find("<joint");
    const std::size_t at = u.find("xyz=\"", j);
    return u.replace(at, u.find('"', at + 5) - at + 1, "xyz=\"1e308 0 0\"");
  });
  EXPECT_NE(far.message().find("within 50 m"), std::string::npos) << far.what();
  EXPECT_NE(far.message().find("joint '"), std::string::npos) << far.what();
  EXPECT_GT(far.line(), 0);
}

TEST_F(BadUrdf, UrdfdomsOwnRefusalsGetTheLineOfTheElementTheyName) {
  const InputError dup = error_of([](std::string u) { return before_end(u, "<link name=\"base_link\"/>\n"); });
  EXPECT_NE(dup.message().find("not unique"), std::string::npos) << dup.what();
  EXPECT_GT(dup.line(), 200);  // the second base_link, at the end
  const InputError roots = error_of([](std::string u) { return before_end(u, "<link name=\"floating\"/>\n"); });
  EXPECT_NE(roots.message().find("root"), std::string::npos) << roots.what();
  EXPECT_GT(roots.line(), 0);
}

}  // namespace
}  // namespace romie::robot
