// The pass's driver raises each event when it is due, in the order asked for; a resumed run
// raises only what its checkpoint's step had left to write; a failing event reaches the
// failure hook with its step and stops the run there; the state check keeps what it saw.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/run_driver.hpp"
#include "geometry/shapes.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

// A tool moving at 1 m/s along x from x = 0, far above one drifting particle: the tool's
// travel at step s is s * dt exactly as the driver computes it.
struct Rig {
  Model model = bare_model();
  Data data;
  Scene scene;  // the paper's bin, for the state check
  Rig() {
    ToolModel tool;
    tool.name = "plate";
    tool.geometry = std::make_shared<ToolGeometry>(box_mesh(Vec3(0, -0.05, 0), Vec3(0.05, 0.05, 0.01)));
    tool.start = Vec3(0.0, 0.0, 0.4);
    tool.velocity = Vec3(1.0, 0.0, 0.0);
    model.tools.push_back(tool);
    model.dt = 1e-3;
    data.particles.add(Vec3(0.5, 0.0, 0.1), 0.01, 2760.0, 1e4, 1e4, 0.5);
    data.particles.set_velocity(0, Vec3(2.0, 0.0, 0.0));
  }
};

}  // namespace

TEST(RunDriver, EventsComeWhenDueInTheOrderAskedFor) {
  Rig rig;
  RunStateCheck check(rig.scene);
  RunDriver run(rig.model, rig.data, check, 0, 10);
  std::vector<std::string> log;
  auto note = [&](const char* what) { return [&log, what](const RunMoment& m) { log.push_back(what + std::to_string(m.step)); }; };
  run.every_steps_and_last(3, note("threes@"));
  run.every_steps(4, note("fours@"));
  double next = 0.0045;  // reached at step 5 (travel 0.005)
  run.at_travel([&] { return next; }, [&](const RunMoment& m) {
    log.push_back("travel@" + std::to_string(m.step));
    EXPECT_NEAR(m.tip, 0.005, 1e-12);
    EXPECT_NEAR(m.tip_before, 0.004, 1e-12);
    EXPECT_FALSE(m.resumed);
    next = 1e9;
  });
  run.every_seconds(1e9, note("clock@"));
  run.every_seconds(0.0, note("never@"));
  run.go(nullptr);
  const std::vector<std::string> expected = {"threes@3", "fours@4", "travel@5", "threes@6", "fours@8",
                                             "threes@9", "threes@10"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(rig.data.step, 10u);
}

TEST(RunDriver, AResumedRunRaisesOnlyTheTravelEventsItsStepLeft) {
  Rig rig;
  run_steps(rig.model, rig.data, 5);  // as a checkpoint of step 5 would restore it
  RunStateCheck check(rig.scene);
  RunDriver run(rig.model, rig.data, check, 5, 8);
  std::vector<std::string> log;
  run.every_steps_and_last(1, [&](const RunMoment& m) { log.push_back("step@" + std::to_string(m.step)); });
  bool due = true;  // (a frame whose write failed before the checkpoint)
  run.at_travel([&] { return due ? 0.0 : 1e9; }, [&](const RunMoment& m) {
    log.push_back(std::string(m.resumed ? "resumed-" : "") + "travel@" + std::to_string(m.step));
    due = false;
  });
  run.go(nullptr);
  const std::vector<std::string> expected = {"resumed-travel@5", "step@6", "step@7", "step@8"};
  EXPECT_EQ(log, expected);
}

TEST(RunDriver, AFailingEventStopsTheRunThroughTheHook) {
  Rig rig;
  RunStateCheck check(rig.scene);
  RunDriver run(rig.model, rig.data, check, 0, 10);
  run.every_steps(2, [](const RunMoment& m) {
    if (m.step == 4) throw std::runtime_error("disk full");
  });
  std::uint64_t failed_at = 0;
  run.when_an_event_fails([&](const RunMoment& m, const std::exception& e) {
    failed_at = m.step;
    throw std::logic_error(std::string("stopped: ") + e.what());
  });
  try {
    run.go(nullptr);
    FAIL() << "the run went on";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "stopped: disk full");
  }
  EXPECT_EQ(failed_at, 4u);
  EXPECT_EQ(rig.data.step, 4u);
}

TEST(RunDriver, TheStateCheckKeepsWhatItSaw) {
  Rig rig;
  RunStateCheck check(rig.scene, 2);
  RunDriver run(rig.model, rig.data, check, 0, 9);
  run.go(nullptr);
  EXPECT_EQ(check.checks(), 4u);  // steps 2, 4, 6, 8
  EXPECT_EQ(check.last_sound_step(), 8u);
  EXPECT_NEAR(check.fastest_speed(), 2.0, 1e-12);  // no force acts: the particle drifts at 2 m/s
  // Sent through the end wall at x = 1.5 m: the check stops the run at its next look.
  rig.data.particles.position[0].x() = 1.45;
  RunDriver on(rig.model, rig.data, check, 9, 80);
  EXPECT_THROW(on.go(nullptr), UnstableRun);
  // 2 mm a step: at step 38 it is at 1.508 m, inside the wall's reach of 1.5 m + r; at 40, 1.512 m.
  EXPECT_EQ(check.last_sound_step(), 38u);
}
