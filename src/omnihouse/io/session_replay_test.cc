// SPDX-License-Identifier: MIT
// Issue 4 §5 "Replay": a survey recorded into a session and replayed from it (the recorded images
// and commands behind the robot/ interfaces) gives the same WallData to the last bit.

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/recorded_session.h"
#include "omnihouse/io/session_file.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/calibrated_rig.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::io {
namespace {

TEST(SessionReplay, GivesTheSameWallDataToTheLastBit) {
  testing::TempDir tmp;
  // The default (imperfect) unit, calibrated as `omnihouse survey` calibrates it.
  const sim::Hardware unit = sim::DefaultHardware();
  const auto calibrated = omnihouse::testing::CalibrateRigFromScene(unit);
  ASSERT_TRUE(calibrated);
  RigFile calibration;
  calibration.rig = calibrated->rig;
  calibration.lower_table = calibrated->lower_table;
  calibration.upper_table = calibrated->upper_table;
  // As `omnihouse survey` does: the rig as read back from its file (tables kept to 1e-4 px).
  const std::string rig_path = (tmp.path() / "rig-calibrated.json").string();
  ASSERT_TRUE(WriteRigFile(rig_path, calibration));
  const auto read_rig = ReadRigFile(rig_path);
  ASSERT_TRUE(read_rig) << read_rig.error();
  const RigFile& rig = *read_rig;
  const std::string dir = (tmp.path() / "session").string();

  // Record: the box room, dropping some frames so that re-captures are replayed too.
  const sim::Room room = omnihouse::testing::SharedBox();
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.hardware = unit.vehicle;
  sim::SimulatedVehicle vehicle(room, vehicle_options);
  const sim::Renderer renderer(unit, sim::RenderOptions{});
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.drop_probability = 0.1;
  sim::SimulatedCameraPair cameras(renderer, room, vehicle, camera_options);
  const navigation::Perception perception(*rig.lower_table, rig.rig, navigation::BodyBox{}, {});
  auto writer = SessionWriter::Create(dir, rig);
  ASSERT_TRUE(writer) << writer.error();
  navigation::SurveyLoop recorded(perception, navigation::SurveyOptions{});
  const auto live = navigation::RunSurvey(recorded, vehicle, cameras,
                                          [&](const navigation::CycleRecord& r, const robot::ImagePair& images) {
                                            const auto ok = writer->Append(r, images);
                                            return ok ? std::string() : ok.error();
                                          });
  ASSERT_TRUE(live.sink_error.empty()) << live.sink_error;
  ASSERT_EQ(live.stop, navigation::StopReason::kBackAtStart);

  // Replay from the files alone: the session's own rig, images and commands.
  const auto session = ReadSession(dir);
  ASSERT_TRUE(session) << session.error();
  ASSERT_EQ(static_cast<int>(session->cycles.size()), live.cycles);
  int failures = 0;
  for (const auto& c : session->cycles) failures += c.capture_failures;
  EXPECT_GT(failures, 0) << "the recording should include lost frames";
  const navigation::Perception replay_perception(*session->rig.lower_table, session->rig.rig, navigation::BodyBox{}, {});
  RecordedVehicle replay_vehicle(*session);
  RecordedCameraPair replay_cameras(*session);
  navigation::SurveyLoop replayed(replay_perception, navigation::SurveyOptions{});
  const auto again = navigation::RunSurvey(replayed, replay_vehicle, replay_cameras, nullptr);
  EXPECT_EQ(replay_vehicle.problem(), "");
  EXPECT_EQ(replay_cameras.problem(), "");
  EXPECT_TRUE(replay_vehicle.finished());
  EXPECT_EQ(again.stop, live.stop);
  EXPECT_EQ(again.cycles, live.cycles);
  ASSERT_EQ(again.wall_data.size(), live.wall_data.size());
  for (size_t k = 0; k < live.wall_data.size(); ++k) {
    ASSERT_EQ(again.wall_data[k].size(), live.wall_data[k].size()) << "wall " << k;
    for (size_t i = 0; i < live.wall_data[k].size(); ++i) {
      // Bit for bit: exact equality of every coordinate.
      EXPECT_EQ(again.wall_data[k][i].x(), live.wall_data[k][i].x()) << "wall " << k << " point " << i;
      EXPECT_EQ(again.wall_data[k][i].y(), live.wall_data[k][i].y()) << "wall " << k << " point " << i;
    }
  }
}

}  // namespace
}  // namespace omnihouse::io
