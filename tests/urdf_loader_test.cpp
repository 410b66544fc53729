#include <regex>

#include "subtask/urdf_loader.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

// A two-joint arm; tests replace parts of it to make each kind of bad input.
const std::string kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0 0 0.05"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <origin xyz="0 0 0.2" rpy="1.5707963267948966 0 0"/>
    <parent link="l1"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="2" effort="5"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0 0 0.1"/><mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="flange" type="fixed">
    <origin xyz="0 0 0.3"/><parent link="l2"/><child link="tip"/>
  </joint>
  <link name="tip">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

// The error message of parsing `xml`, or "" if it parsed.
std::string error_of(const std::string& xml, const UrdfChainOptions& options = {}) {
  try {
    parse_urdf(xml, "arm.urdf", options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, ReadsTheLwa4dChainInOrder) {
  const RobotModel& model = test::lwa4d();
  ASSERT_EQ(model.dof, 7);
  EXPECT_EQ(model.base_link, "arm_base_link");
  EXPECT_EQ(model.tip_link, "arm_flange_link");
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model.joint(i).name, "arm_" + std::to_string(i + 1) + "_joint");
  EXPECT_DOUBLE_EQ(model.joint(1).limits.upper, 2.12);
  EXPECT_DOUBLE_EQ(model.joint(2).limits.velocity, 0.4189);
  EXPECT_DOUBLE_EQ(model.joint(4).limits.effort, 20.7);
  double mass = 0.0;
  for (int i = 0; i < 7; ++i) mass += model.joint(i).body.mass;
  EXPECT_NEAR(mass, 11.95, 1e-12);
  EXPECT_TRUE(test::close(model.p_JE, Vector3(0, 0, 0.0824), 0, 1e-15));
}

TEST(UrdfLoader, MergesFixedChildrenIntoTheMovingBodyAndAppliesTheToolOffset) {
  UrdfChainOptions options;
  options.p_TE = Vector3(0, 0, 0.05);
  const RobotModel model = parse_urdf(kArm, "arm.urdf", options);
  ASSERT_EQ(model.dof, 2);
  const BodyInertia& body = model.joint(1).body;
  EXPECT_DOUBLE_EQ(body.mass, 1.0);
  EXPECT_TRUE(test::close(body.p_JC, Vector3(0, 0, 0.2), 0, 1e-15));  // (0.5*0.1 + 0.5*0.3) / 1
  // Parallel-axis theorem: 0.002 + 0.001 + 2 * 0.5 * 0.1^2 about x.
  EXPECT_NEAR(body.I_C(0, 0), 0.013, 1e-15);
  EXPECT_TRUE(test::close(model.p_JE, Vector3(0, 0, 0.35), 0, 1e-15));
}

TEST(UrdfLoader, AStopsChainAtANamedTipAndStartsAtANamedBase) {
  UrdfChainOptions options;
  options.base_link = "l1";
  options.tip_link = "l2";
  const RobotModel model = parse_urdf(kArm, "arm.urdf", options);
  EXPECT_EQ(model.dof, 1);
  EXPECT_EQ(model.joint(0).name, "j2");
}

TEST(UrdfLoader, RefusesAMissingFile) {
  try {
    load_urdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot open the URDF file");
  }
}

TEST(UrdfLoader, RefusesMalformedXml) {
  EXPECT_EQ(error_of("<robot name='x'><link name='a'>").rfind("arm.urdf: not valid XML", 0), 0u);
}

TEST(UrdfLoader, RefusesAnUnknownLink) {
  UrdfChainOptions options;
  options.tip_link = "gripper";
  EXPECT_EQ(error_of(kArm, options), "arm.urdf: unknown tip link 'gripper'");
  options = {};
  options.base_link = "world";
  EXPECT_EQ(error_of(kArm, options), "arm.urdf: unknown base link 'world'");
}

TEST(UrdfLoader, RefusesATreeThatIsNotAChain) {
  const std::string branched = replace(kArm, "</robot>", R"(
  <joint name="cam" type="fixed"><parent link="l1"/><child link="camera"/></joint>
  <link name="camera"/>
</robot>)");
  EXPECT_EQ(error_of(branched),
            "arm.urdf: the tree below 'base' is not a chain (leaves: tip, camera); name the tip link");
  UrdfChainOptions options;
  options.base_link = "l2";
  options.tip_link = "l1";
  EXPECT_EQ(error_of(kArm, options), "arm.urdf: link 'l1' is not below link 'l2'");
}

// Found by fuzz_urdf in an hour: urdfdom links a link once per joint that names it as the child,
// and the walks over such a graph took exponential time (a loop would never end).
TEST(UrdfLoader, RefusesALinkWithTwoParentsAndALoop) {
  const std::string second_parent = replace(kArm, "</robot>", R"(<joint name="again" type="fixed">
    <parent link="base"/><child link="l2"/></joint></robot>)");
  const std::string message = error_of(second_parent);
  EXPECT_NE(message.find("link 'l2' is the child of joints '"), std::string::npos) << message;
  EXPECT_NE(message.find("a URDF is a tree"), std::string::npos) << message;
  // a and b hang from each other, beside the tree from `base`.
  const std::string loop = replace(kArm, "</robot>", R"(<link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  UrdfChainOptions from_a;
  from_a.base_link = "a";
  EXPECT_NE(error_of(loop, from_a).find("the links below 'a' form a loop"), std::string::npos) << error_of(loop, from_a);
  UrdfChainOptions to_b;
  to_b.tip_link = "b";
  EXPECT_NE(error_of(loop, to_b).find("link 'b' is not below link 'base'"), std::string::npos) << error_of(loop, to_b);
}

TEST(UrdfLoader, RefusesJointsItCannotHandle) {
  const std::string prismatic =
      replace(kArm, R"(<joint name="j2" type="revolute">)", R"(<joint name="j2" type="prismatic">)");
  EXPECT_EQ(error_of(prismatic),
            "arm.urdf: joint 'j2' is prismatic; only revolute and fixed joints are supported");
  const std::string continuous =
      replace(kArm, R"(<joint name="j1" type="revolute">)", R"(<joint name="j1" type="continuous">)");
  EXPECT_EQ(error_of(continuous),
            "arm.urdf: joint 'j1' is continuous; only revolute and fixed joints are supported");
}

TEST(UrdfLoader, RefusesAJointWithoutAName) {
  EXPECT_EQ(error_of(replace(kArm, R"(<joint name="j2")", R"(<joint name="")")),
            "arm.urdf: a revolute joint of the chain has an empty name");
}

TEST(UrdfLoader, RefusesNonPositiveMass) {
  const std::string zero = replace(kArm, R"(<mass value="0.5"/>)", R"(<mass value="-0.5"/>)");
  EXPECT_EQ(error_of(zero), "arm.urdf: link 'l2' has non-positive mass -0.500000");
}

TEST(UrdfLoader, RefusesABodyWithoutMass) {
  const std::string massless = std::regex_replace(
      kArm, std::regex(R"(<link name="l1">[\s\S]*?</link>)"), R"(<link name="l1"/>)");
  EXPECT_EQ(error_of(massless),
            "arm.urdf: the body moved by joint 'j1' has no mass (give its link an <inertial> "
            "with mass > 0)");
}

TEST(UrdfLoader, RefusesAPhysicallyInvalidInertia) {
  // izz = 0.03 > ixx + iyy = 0.02 breaks the triangle inequality.
  const std::string bad = replace(kArm, R"(izz="0.005")", R"(izz="0.03")");
  const std::string message = error_of(bad);
  EXPECT_EQ(message.rfind("arm.urdf: link 'l1' has a physically invalid inertia", 0), 0u) << message;
  const std::string negative = replace(kArm, R"(ixx="0.01" ixy="0")", R"(ixx="-0.01" ixy="0")");
  EXPECT_NE(error_of(negative).find("physically invalid inertia"), std::string::npos);
}

// urdfdom would drop an <inertial> whose numbers do not parse, and read the arm without it.
TEST(UrdfLoader, RefusesANumberThatIsNotFiniteNamingWhere) {
  for (const char* value : {"abc", "nan", "", "inf", "1e400", "0.005 1"}) {
    EXPECT_EQ(error_of(replace(kArm, R"(izz="0.005")", std::string("izz=\"") + value + "\"")),
              std::string("arm.urdf: link 'l1': <inertia izz=\"") + value + "\">: not a finite number");
  }
  EXPECT_EQ(error_of(replace(kArm, R"(<origin xyz="0 0 0.2")", R"(<origin xyz="0 0")")),
            R"(arm.urdf: joint 'j2': <origin xyz="0 0">: not 3 finite numbers)");
  EXPECT_EQ(error_of(replace(kArm, R"(velocity="2")", R"(velocity="fast")")),
            R"(arm.urdf: joint 'j2': <limit velocity="fast">: not a finite number)");
}

// TinyXML, under urdfdom, recursed until the stack overflowed at 40,000 levels; tinyxml2 refuses
// more than 100 (TINYXML2_MAX_ELEMENT_DEPTH), checked first: 10 and 100 times past it, and more.
TEST(UrdfLoader, RefusesDeepNesting) {
  for (const int levels : {1000, 10000, 40000}) {
    std::string deep = "<robot name=\"arm\">";
    for (int i = 0; i < levels; ++i) deep += "<a>";
    for (int i = 0; i < levels; ++i) deep += "</a>";
    deep += "</robot>";
    const std::string message = error_of(deep);
    EXPECT_EQ(message.rfind("arm.urdf: not valid XML", 0), 0u) << message;
    EXPECT_NE(message.find("nesting is too deep"), std::string::npos) << levels << ": " << message;
  }
}

TEST(UrdfLoader, RefusesAFileOver16MiB) {
  try {
    load_urdf("/dev/zero");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: more than 16 MiB: not a URDF file");
  }
}

TEST(UrdfLoader, RefusesMissingLimits) {
  const std::string no_limit =
      replace(kArm, R"(<limit lower="-2" upper="2" velocity="2" effort="5"/>)", "");
  const std::string message = error_of(no_limit);
  EXPECT_EQ(message.rfind("arm.urdf: not a valid URDF", 0), 0u) << message;
  EXPECT_NE(message.find("limits"), std::string::npos) << message;
  const std::string no_range =
      replace(kArm, R"(<limit lower="-2" upper="2" velocity="2" effort="5"/>)",
              R"(<limit velocity="2" effort="5"/>)");
  EXPECT_EQ(error_of(no_range), "arm.urdf: joint 'j2' has no position range (lower 0.000000 must "
                                "be below upper 0.000000)");
  const std::string no_velocity = replace(kArm, R"(velocity="2" effort="5")", R"(effort="5")");
  EXPECT_NE(error_of(no_velocity).find("velocity"), std::string::npos) << error_of(no_velocity);
}

}  // namespace
}  // namespace subtask
