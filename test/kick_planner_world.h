#pragma once
// The planner and what it plans with, from the compiled default configuration and models/nao.urdf:
// the fixture base of the KickPlanner tests (kick_planner_test.cc, kick_planner_geometry_test.cc).
#include <array>
#include <string>

#include <gtest/gtest.h>

#include "naokick/arm_p_controller.h"
#include "naokick/kick_engine_config.h"
#include "naokick/kick_planner.h"
#include "naokick/kick_state_machine.h"
#include "naokick/nao_leg_ik.h"
#include "naokick/robot_model.h"
#include "naokick/stance.h"
#include "naokick/whole_body_ik.h"

namespace naokick {

class KickPlannerWorld : public ::testing::Test {
 protected:
  // without the foot prediction (tracking.check, on by default): it only refuses plans, so each
  // property of the accepted plans checked here holds with it too; kick_planner_tracking_test.cc
  // turns it on and tests it, kick_sim runs it end to end. With it every accepted plan costs
  // about 2 ms more (ten times that under the sanitizers).
  KickEngineConfig config_ = [] {
    KickEngineConfig c;
    c.tracking.check = false;
    c.Validate();
    return c;
  }();
  RobotModel model_{std::string(NAOKICK_MODEL_DIR) + "/nao.urdf"};
  NaoLegIK ik_{model_};
  ArmPController arms_{config_.arms, Limits()};
  Stance stance_{config_.stance, model_, ik_, arms_};
  WholeBodyIK body_{config_.body, model_, ik_, stance_};
  KickPlanner planner_{config_, stance_, body_, Limits()};
  KickStateMachine machine_{config_.phases};

  std::array<JointLimits, kNumJoints> Limits() const {
    std::array<JointLimits, kNumJoints> l{};
    for (int j = 0; j < kNumJoints; ++j) l[static_cast<std::size_t>(j)] = model_.limits(j);
    return l;
  }
};

}  // namespace naokick
