#include "mujoco_util.h"

#include <array>
#include <stdexcept>

namespace naokick::sim {

std::string ModelPath(const std::string& file_name) {
  return std::string(NAOKICK_MODEL_DIR) + "/" + file_name;
}

ModelPtr LoadModel(const std::string& path) {
  std::array<char, 1024> error{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (m == nullptr) {
    throw std::runtime_error("cannot load MuJoCo model '" + path + "': " +
                             (error[0] != '\0' ? std::string(error.data()) : "unknown error"));
  }
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw std::runtime_error("mj_makeData failed (out of memory?)");
  return DataPtr(d);
}

bool HasWarnings(const mjData* d) noexcept {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) return true;
  }
  return false;
}

std::string DescribeWarnings(const mjData* d) {
  // names in mjtWarning order (mjmodel.h, MuJoCo 2.2)
  static constexpr std::array<const char*, mjNWARNING> kNames = {
      "INERTIA", "CONTACTFULL", "CNSTRFULL", "VGEOMFULL", "BADQPOS",
      "BADQVEL", "BADQACC",     "BADCTRL"};
  std::string text;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      if (!text.empty()) text += ", ";
      text += std::string(kNames[static_cast<std::size_t>(i)]) + " x" +
              std::to_string(d->warning[i].number) + " (last info " +
              std::to_string(d->warning[i].lastinfo) + ")";
    }
  }
  return text;
}

}  // namespace naokick::sim
