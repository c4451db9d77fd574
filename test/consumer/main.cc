// Builds against the installed library and runs one tick of a default engine.
#include <naokick/kick_engine.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  naokick::KickEngine engine(naokick::KickEngineConfig{}, argv[1]);
  naokick::RobotState state;
  state.joint_angles_rad = engine.StandPose();
  const naokick::JointCommand cmd = engine.Tick(state, naokick::KickRequest{});
  std::printf("consumer: status %s, com height %.4f m\n",
              std::string(naokick::StatusName(cmd.status)).c_str(), engine.com_height_m());
  return cmd.status == naokick::KickStatus::kIdle ? 0 : 1;
}
