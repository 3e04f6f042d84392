#include "dodge/evaluation/observation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <variant>

#include "dodge/physics/errors.h"
#include "spheres.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

using testing::Spheres;

TEST(Observation, PresetSizes) {
  EXPECT_EQ(ObservationPreset("dodgedrone-v1").Size(), 55u);
  EXPECT_EQ(ObservationPreset("teacher-v1").Size(), 105u);
  EXPECT_EQ(ObservationPreset("student-v1").Size(), 75u);
  EXPECT_FALSE(ObservationPreset("dodgedrone-v1").Privileged());
  EXPECT_TRUE(ObservationPreset("teacher-v1").Privileged());
  EXPECT_FALSE(ObservationPreset("student-v1").Privileged());
  EXPECT_THROW(ObservationPreset("teacher-v2"), InputError);
}

TEST(Observation, DodgeDroneLayoutValueByValue) {
  // Static spheres listed s0 (12 m away: beyond the 10 m clip), s1 (3 m), s2 (11 m), then one
  // moving sphere m3 at 5 m. DodgeDrone: moving first, stable sort on min(distance, 10).
  const Scenario s =
      Spheres({{{12, 0, 1}, 0.5}, {{0, 3, 1}, 0.25}, {{0, -11, 1}, 1.0}}, {{{5, 0, 1}, {0, 1, 0}}});
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const CollisionWorld world(WorldObjects(s), vehicle);
  const ObservationLayout layout = ObservationPreset("dodgedrone-v1");
  ObservationBuilder b(layout, s, world);
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 1);
  q.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  q.v_WB = Eigen::Vector3d(1, 2, 3);
  std::vector<double> o(b.size());
  b.Build(q, 2.0, o.data());
  EXPECT_EQ(o[0], 3.0);
  EXPECT_EQ(o[1], 0.0);
  const Eigen::Matrix3d R = q.q_WB.toRotationMatrix();
  for (int k = 0; k < 9; ++k)
    EXPECT_DOUBLE_EQ(o[static_cast<size_t>(3 + k)], R(k % 3, k / 3)) << k;  // column-major
  EXPECT_EQ(o[12], 1.0);
  EXPECT_EQ(o[14], 3.0);
  // Slot 0: s1 (3 m); slot 1: m3 at t = 2 is at (5, 2, 1), 5.39 m; then the clipped ones in list
  // order: m3 is moving so it comes first overall, but both beyond-range statics keep file order.
  auto slot = [&](size_t k) {
    return Eigen::Vector4d(o[15 + 4 * k], o[16 + 4 * k], o[17 + 4 * k], o[18 + 4 * k]);
  };
  EXPECT_TRUE(slot(0).isApprox(Eigen::Vector4d(0, 3, 0, 0.25)));
  EXPECT_TRUE(slot(1).isApprox(Eigen::Vector4d(5, 2, 0, 0.5)));
  EXPECT_TRUE(slot(2).isApprox(Eigen::Vector4d(12, 0, 0, 0.5)));  // true value beyond range
  EXPECT_TRUE(slot(3).isApprox(Eigen::Vector4d(0, -11, 0, 1.0)));
  for (size_t k = 4; k < 10; ++k)
    EXPECT_EQ(slot(k), Eigen::Vector4d(10, 10, 10, 0)) << k;  // padding
}

TEST(Observation, TeacherAndStudentUseSurfaceDistanceAndPad) {
  const Scenario s = Spheres({{{12, 0, 1}, 0.5}, {{0, 3, 1}, 0.25}}, {{{5, 0, 1}, {0, 1, 0}}});
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const CollisionWorld world(WorldObjects(s), vehicle);
  const ObservationLayout teacher = ObservationPreset("teacher-v1");
  ObservationBuilder b(teacher, s, world);
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 1);
  std::vector<double> o(b.size());
  b.Build(q, 0.0, o.data());
  // Walls: y_min - y, y_max - y, z_min - z, z_max - z.
  EXPECT_EQ(o[21], -10.0);
  EXPECT_EQ(o[22], 10.0);
  EXPECT_EQ(o[23], -1.0);
  EXPECT_EQ(o[24], 9.0);
  // Slot 0: s1 (3 m centre, radius 0.25): the point of its surface nearest the body (a rotor
  // disc, slightly off the centre line), in body axes.
  const double* slot0 = o.data() + 25;
  const Eigen::Vector3d closest(slot0[0], slot0[1], slot0[2]);
  EXPECT_NEAR((closest - Eigen::Vector3d(0, 3, 0)).norm(), 0.25, 1e-9);
  EXPECT_NEAR((closest - Eigen::Vector3d(0, 2.75, 0)).norm(), 0.0, 0.02);
  const double reach = 3.0 - 0.25 - slot0[3];  // body reach toward +y
  EXPECT_GT(reach, 0.0);
  EXPECT_LT(reach, 0.25);
  EXPECT_EQ(slot0[4], 0.25);
  // Slot 1: the moving sphere, relative velocity (0, 1, 0).
  const double* slot1 = slot0 + 8;
  EXPECT_NEAR(slot1[5], 0.0, 1e-12);
  EXPECT_NEAR(slot1[6], 1.0, 1e-12);
  // s0 is 11.5 m from the surface: beyond 10 m, padded.
  const double* slot2 = slot1 + 8;
  EXPECT_EQ(std::vector<double>(slot2, slot2 + 8), (std::vector<double>{10, 0, 0, 10, 0, 0, 0, 0}));
}

// Two builders sharing a NearestMemo: the second asking the same question (pose, time, count)
// reads the first one's answer, which is what makes the shared query the same bits; another
// instant, or another count, searches again.
TEST(Observation, SharedNearestMemoAnswersOnlyTheSameQuery) {
  const Scenario s = Spheres({{{12, 0, 1}, 0.5}, {{0, 3, 1}, 0.25}}, {{{5, 0, 1}, {0, 1, 0}}});
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const CollisionWorld world(WorldObjects(s), vehicle);
  const ObservationLayout teacher = ObservationPreset("teacher-v1");
  ObservationBuilder a(teacher, s, world), b(teacher, s, world), alone(teacher, s, world);
  NearestMemo memo;
  a.ShareNearest(&memo);
  b.ShareNearest(&memo);
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 1);
  std::vector<double> oa(a.size()), ob(b.size()), o(alone.size());
  a.Build(q, 0.0, oa.data());
  b.Build(q, 0.0, ob.data());
  alone.Build(q, 0.0, o.data());
  EXPECT_EQ(oa, o);
  EXPECT_EQ(ob, o);
  ASSERT_EQ(memo.world, &world);
  ASSERT_FALSE(memo.nearest.empty());
  // The stored answer is what b reads: mark its first object's distance.
  memo.nearest[0].distance += 1.0;
  b.Build(q, 0.0, ob.data());
  EXPECT_NE(ob, o);
  // At another instant the memo does not match and is replaced by a fresh search.
  memo.nearest[0].distance += 1.0;
  a.Build(q, 0.5, oa.data());
  b.Build(q, 0.5, ob.data());
  alone.Build(q, 0.5, o.data());
  EXPECT_EQ(oa, o);
  EXPECT_EQ(ob, o);
  EXPECT_EQ(memo.t, 0.5);
}

// Three spheres behind the drone are nearer than the two others. With `behind: 1` one slot holds
// the nearest of those two, whose nearest point is 0.44 m behind: the first query (the 2 nearest)
// finds only spheres behind, the second (4) finds it. Two slots take a third query (8, which the
// world cannot fill). With `behind: 0` only the farthest counts.
TEST(Observation, ObstaclesBehindAreLeftOutWhenAsked) {
  const Scenario s = Spheres({{Eigen::Vector3d(-3, 0, 5), 0.5},
                              {Eigen::Vector3d(-3.2, 0.5, 5), 0.5},
                              {Eigen::Vector3d(-3.4, -0.5, 5), 0.5},
                              {Eigen::Vector3d(6, 0, 5), 0.5},
                              {Eigen::Vector3d(-0.5, 0, 9), 0.5}},
                             {});
  const CollisionWorld world(WorldObjects(s), VehicleParams::Preset("dodgedrone"));
  auto first_slot_x = [&](const std::string& extra, int count) {
    const ObservationLayout l = ParseObservationLayout(
        std::string("[{component: obstacles, count: " + std::to_string(count) +
                    ", fields: [relative_position_world]" + extra + "}]"),
        "t");
    ObservationBuilder b(l, s, world);
    std::vector<double> o(b.size());
    QuadState<double> x;
    x.p_WB = Eigen::Vector3d(0, 0, 5);
    b.Build(x, 0.0, o.data());
    std::vector<double> xs;
    for (int k = 0; k < count; ++k) xs.push_back(o[3 * static_cast<size_t>(k)]);
    return xs;
  };
  EXPECT_DOUBLE_EQ(first_slot_x("", 1)[0], -3.0);
  EXPECT_DOUBLE_EQ(first_slot_x(", behind: 1", 1)[0], -0.5);
  const std::vector<double> two = first_slot_x(", behind: 1", 2);  // the two, nearest first
  EXPECT_DOUBLE_EQ(two[0], -0.5);
  EXPECT_DOUBLE_EQ(two[1], 6.0);
  const std::vector<double> none = first_slot_x(", behind: 0", 3);  // only the one ahead; padded
  EXPECT_DOUBLE_EQ(none[0], 6.0);
  EXPECT_DOUBLE_EQ(none[1], 0.0);
}

TEST(Observation, MetadataLayoutsAreChecked) {
  const std::string list = std::string(R"([
    {component: goal_velocity, value: [3, 0, 0], size: 3},
    {component: rotation_matrix, order: column_major, frame: R_WB, size: 9},
    {component: velocity, frame: world},
    {component: obstacles, count: 10, fields: [relative_position_world, diameter], sort: clipped_centre_distance,
     clip_range: 10, tie_order: scene_list, beyond_range: true_value, padding: [10, 10, 10, 0], candidates: all}])");
  const ObservationLayout l = ParseObservationLayout(list, "p.json");
  EXPECT_EQ(l.Size(), 55u);
  const auto& obstacles = std::get<component::Obstacles>(l.components[3]);
  EXPECT_EQ(obstacles.fields[1], ObstacleField::kDiameter);
  EXPECT_FALSE(obstacles.pad_beyond_range);
  auto error = [](const std::string& text) {
    try {
      ParseObservationLayout(std::string(text), "p.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(
      error("[{component: position, size: 4}]"),
      HasSubstr("p.json[0].size: the component declares 4 values; the benchmark computes 3"));
  EXPECT_THAT(error("[{component: lidar}]"), HasSubstr("unknown component 'lidar'"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [speed]}]"),
              HasSubstr("unknown obstacle field 'speed'"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [radius], padding: [1, 2]}]"),
              HasSubstr("expected 1 values (one slot), found 2"));
  EXPECT_THAT(error("nonsense-v9"), HasSubstr("observation preset 'nonsense-v9'"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 300}]"),
              HasSubstr("p.json[0].count: expected a whole number of obstacle slots (1 to 256)"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, speeds: [3, -1]}]"),
              HasSubstr("p.json[0].speeds: expected a list of speeds >= 0"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, obstacle_velocities: maybe}]"),
              HasSubstr("obstacle_velocities: expected true, false or estimated, found 'maybe'"));
  // An interval for velocities that are not estimated is refused, not ignored.
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, obstacle_velocities: false, "
                    "velocity_interval: 0.1}]"),
              HasSubstr("velocity_interval: only with obstacle_velocities: estimated"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [radius], velocity_interval: 0.1}]"),
              HasSubstr("velocity_interval: only with the estimated_velocity_world or "
                        "previous_centre_world field"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [estimated_velocity_world], "
                    "velocity_interval: 0}]"),
              HasSubstr("velocity_interval: expected a positive time (s)"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, model: planner}]"),
              HasSubstr("p.json[0].model: expected reactive or lookahead, found 'planner'"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, behind: -1}]"),
              HasSubstr("p.json[0].behind: expected a distance >= 0 (m)"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [radius], behind: x}]"),
              HasSubstr("p.json[0].behind: expected a number"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [radius], "
                    "sort: clipped_centre_distance, behind: 1}]"),
              HasSubstr("p.json[0].behind: only with sort: surface_distance"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, clip: 0}]"),
              HasSubstr("p.json[0].clip: expected a positive clearance"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, heading_step_deg: x}]"),
              HasSubstr("p.json[0].heading_step_deg: expected a number"));
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, climbs: 7, climb_step_deg: 40}]"),
              HasSubstr("climb angles within +-90 degrees"));
  // Unknown keys are refused, not ignored (a misspelt or newer key would change the layout
  // silently), and the plugin format's descriptive keys hold only the implemented value.
  EXPECT_THAT(error("[{component: candidate_clearance, count: 4, obstacle_velocity: false}]"),
              HasSubstr("p.json[0].obstacle_velocity: unknown key for component "
                        "'candidate_clearance' (known: count, speeds"));
  EXPECT_THAT(error("[{component: position, frame: world}]"),
              HasSubstr("p.json[0].frame: unknown key for component 'position' (it takes none"));
  EXPECT_THAT(error("[{component: rotation_matrix, frame: R_BW}]"),
              HasSubstr("p.json[0].frame: the benchmark implements only 'R_WB', found 'R_BW'"));
  EXPECT_THAT(error("[{component: obstacles, count: 2, fields: [radius], candidates: dynamic}]"),
              HasSubstr("p.json[0].candidates: the benchmark implements only 'all'"));
}

// Estimated obstacle velocities: the centre's displacement over the last interval, from
// positions only. Oracles: the closed-form paths of a constant-velocity and a circling sphere.
TEST(Observation, EstimatedVelocitiesComeFromPositionsAnIntervalApart) {
  ObstacleSpec circler{"c", Shape::Sphere(0.4), "", {}, {}, nullptr};
  circler.motion_spec.type = MotionSpec::Type::kPeriodic;
  circler.motion_spec.position = Eigen::Vector3d(5, 0, 3);
  circler.motion_spec.amplitude = Eigen::Vector3d(0, 2, 1);
  circler.motion_spec.angular_frequency = Eigen::Vector3d(0, 3, 3);
  circler.motion_spec.phase = Eigen::Vector3d(0, 0.3, 0.3 + M_PI / 2);
  circler.motion = MakeMotion(circler.motion_spec, circler.id);
  Scenario sc = Spheres({}, {{{3, -2, 3}, {0, 2, 0}}});
  sc.obstacles.push_back(circler);
  const CollisionWorld world(WorldObjects(sc), VehicleParams::Preset("dodgedrone"));
  const ObservationLayout layout = ParseObservationLayout(
      std::string("[{component: obstacles, count: 2, sort: clipped_centre_distance, "
                  "tie_order: scene_list, fields: [estimated_velocity_world, velocity_world], "
                  "velocity_interval: 0.05}]"),
      "t");
  EXPECT_TRUE(layout.Privileged());  // velocity_world (the oracle's truth) is
  EXPECT_FALSE(ParseObservationLayout(std::string("[{component: obstacles, count: 2, "
                                                  "fields: [estimated_velocity_world]}]"),
                                      "t")
                   .Privileged());
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 3);
  ObservationBuilder b(layout, sc, world);
  std::vector<double> o(b.size());
  auto centre = [&](double t) {  // the circler's closed form
    return Eigen::Vector3d(5, 2 * std::sin(3 * t + 0.3), 3 + std::sin(3 * t + 0.3 + M_PI / 2));
  };
  for (double t : {0.0, 0.03, 0.05, 0.7, 2.0}) {
    b.Build(q, t, o.data());
    // Slot order: the mover (2.5 m or so), then the circler (5 m or so) at every t here.
    const Eigen::Vector3d mover(o[0], o[1], o[2]), circling(o[6], o[7], o[8]);
    if (t < 0.05) {
      EXPECT_EQ(mover, Eigen::Vector3d::Zero()) << t;  // nothing seen an interval before
      EXPECT_EQ(circling, Eigen::Vector3d::Zero()) << t;
      continue;
    }
    EXPECT_NEAR((mover - Eigen::Vector3d(0, 2, 0)).norm(), 0.0, 1e-9) << t;
    const Eigen::Vector3d oracle = (centre(t) - centre(t - 0.05)) / 0.05;
    EXPECT_NEAR((circling - oracle).norm(), 0.0, 1e-9) << t;
    // Off the true velocity by the path's curvature over the interval, and no more.
    const Eigen::Vector3d truth(o[9], o[10], o[11]);
    EXPECT_GT((circling - truth).norm(), 1e-3) << t;
    EXPECT_LT((circling - truth).norm(), 0.5 * 0.05 * 3 * 3 * std::sqrt(5.0)) << t;
  }

  // previous_centre_world: the centre an interval before (the centre now before that), from
  // which a policy computes the same estimate.
  const ObservationLayout centres = ParseObservationLayout(
      std::string("[{component: obstacles, count: 2, sort: clipped_centre_distance, "
                  "tie_order: scene_list, fields: [centre_world, previous_centre_world, "
                  "estimated_velocity_world], velocity_interval: 0.05}]"),
      "t");
  EXPECT_FALSE(centres.Privileged());
  ObservationBuilder bc(centres, sc, world);
  std::vector<double> oc(bc.size());
  for (double t : {0.0, 0.03, 0.05, 0.7, 2.0}) {
    bc.Build(q, t, oc.data());
    for (size_t slot = 0; slot < 2; ++slot)
      for (size_t i = 0; i < 3; ++i)
        EXPECT_EQ((oc[9 * slot + i] - oc[9 * slot + 3 + i]) / 0.05, oc[9 * slot + 6 + i])
            << t << " slot " << slot;
  }
  EXPECT_EQ(Eigen::Vector3d(oc[9], oc[10], oc[11]), centre(2.0));
}

// Feature components are the policy's: the evaluator does not build them.
TEST(Observation, BuilderRefusesFeatureComponents) {
  const Scenario sc = Spheres({{{6, 1.5, 3.5}, 0.8}}, {});
  const CollisionWorld world(WorldObjects(sc), VehicleParams::Preset("dodgedrone"));
  const ObservationLayout l = ParseObservationLayout(
      std::string("[{component: position}, {component: candidate_clearance, count: 8}]"), "t");
  EXPECT_TRUE(l.HasFeatures());
  try {
    ObservationBuilder b(l, sc, world);
    FAIL() << "built a feature component";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("candidate_clearance is a feature component, computed by the "
                                    "policy"));
  }
}

// Training archives with a custom layout write it as JSON: it reads back as the same layout.
TEST(Observation, LayoutJsonReadsBackAsTheSameLayout) {
  EXPECT_EQ(ObservationLayoutJson(ObservationPreset("teacher-v1")), "\"teacher-v1\"");
  // teacher-v1's components, written out by hand (the preset's own definition is not used).
  const std::string list = std::string(R"([
    {component: goal_velocity, value: [3, 0, 0]},
    {component: rotation_matrix, order: column_major},
    {component: position},
    {component: velocity, frame: world},
    {component: body_rates},
    {component: world_box_distance, faces: [y_min, y_max, z_min, z_max]},
    {component: obstacles, count: 10,
     fields: [closest_point_body, surface_distance, radius, relative_velocity_body],
     sort: surface_distance, clip_range: 10, beyond_range: pad, padding: [10, 0, 0, 10, 0, 0, 0, 0]}])");
  const ObservationLayout custom = ParseObservationLayout(list, "t.yaml");
  EXPECT_EQ(custom.Describe(), ObservationPreset("teacher-v1").Describe());
  // Every component kind and option, through JSON and back.
  ObservationLayout odd = custom;
  odd.name = "custom";
  std::get<component::GoalVelocity>(odd.components[0]).value = Eigen::Vector3d(0.1, -2.5, 1e-3);
  std::get<component::RotationMatrix>(odd.components[1]).column_major = false;
  std::get<component::Velocity>(odd.components[3]).body_frame = true;
  auto dd = std::get<component::Obstacles>(ObservationPreset("dodgedrone-v1").components[3]);
  dd.tie_order = component::Obstacles::TieOrder::kSceneList;
  odd.components.push_back(dd);
  auto dir = std::get<component::Obstacles>(odd.components[6]);
  dir.fields = {ObstacleField::kVelocityDirection, ObstacleField::kDiameter,
                ObstacleField::kRelativePositionBody, ObstacleField::kClosestPointWorld,
                ObstacleField::kVelocityWorld};
  dir.clamp_velocity_direction = true;
  dir.padding = std::vector<double>(dir.SlotSize(), 0.25);
  dir.count = 3;
  odd.components.push_back(dir);
  component::CandidateClearance fan;
  fan.count = 7;
  fan.speeds = {5, 2.5};
  fan.headings = 3;
  fan.heading_step_deg = 20;
  fan.climbs = 1;
  fan.climb_step_deg = 0;
  fan.clip = 2.5;
  fan.velocities = component::CandidateClearance::Velocities::kStill;
  odd.components.push_back(fan);
  fan.velocities = component::CandidateClearance::Velocities::kEstimated;
  fan.velocity_interval = 0.05;
  odd.components.push_back(fan);
  fan.model = component::CandidateClearance::Model::kLookahead;
  fan.behind = 1.5;
  odd.components.push_back(fan);
  dd = std::get<component::Obstacles>(odd.components[6]);
  dd.behind = 0.5;
  odd.components.push_back(dd);
  dir.fields.push_back(ObstacleField::kEstimatedVelocityWorld);
  dir.padding = std::vector<double>(dir.SlotSize(), 0.5);
  dir.velocity_interval = 0.04;
  odd.components.push_back(dir);
  odd.components.push_back(component::MotorSpeeds{});
  odd.components.push_back(component::PendingCommand{});
  component::PendingCommand presence;
  presence.presence = true;
  odd.components.push_back(presence);
  component::WorldBoxDistance all_faces;
  all_faces.faces = {0, 1, 2, 3, 4, 5};
  odd.components.push_back(all_faces);
  odd.components.push_back(component::Quaternion{});
  // Every component type is in the round trip.
  std::set<std::string> names;
  for (const ObservationComponent& c : odd.components) names.insert(Name(c));
  EXPECT_EQ(names.size(), std::variant_size_v<ObservationComponent>);
  const std::string json = ObservationLayoutJson(odd);
  const ObservationLayout back = ParseObservationLayout(std::string(json), "json");
  EXPECT_EQ(back.Describe(), odd.Describe()) << json;
  EXPECT_EQ(back.Size(), odd.Size());
  EXPECT_EQ(ObservationLayoutJson(back), json);
}

}  // namespace
}  // namespace dodge
