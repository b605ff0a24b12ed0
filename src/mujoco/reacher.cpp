// The two-target Reacher on MuJoCo 2.2.
#include "psd/env/reacher.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <mutex>
#include <stdexcept>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"

namespace psd::env {

namespace {

// MuJoCo's default error handler exits the process; ours throws instead.
[[noreturn]] void throw_mujoco_error(const char* message) { throw std::runtime_error(std::string("MuJoCo: ") + message); }

void install_error_handler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_error = throw_mujoco_error; });
}

}  // namespace

struct Reacher::Model {
  mjModel* m = nullptr;
  int fingertip = -1, red = -1, yellow = -1;
  ~Model() {
    if (m) mj_deleteModel(m);
  }
};

struct ReacherState : EnvState {
  mjData* d = nullptr;
  ~ReacherState() override {
    if (d) mj_deleteData(d);
  }
};

std::string Reacher::mjcf(const ReacherSpec& s) {
  return fmt::format(R"(<mujoco model="psd_two_target_reacher">
  <compiler angle="radian" inertiafromgeom="true"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom contype="0" conaffinity="0" friction="1 0.1 0.1" rgba="0.7 0.7 0 1"/>
  </default>
  <option gravity="0 0 -9.81" integrator="RK4" timestep="0.01"/>
  <size njmax="50" nconmax="10" nstack="20000"/>
  <worldbody>
    <geom name="ground" type="plane" pos="0 0 0" size="1 1 10" rgba="0.9 0.9 0.9 1"/>
    <body name="body0" pos="0 0 0.01">
      <geom name="link0" type="capsule" fromto="0 0 0 0.1 0 0" size="0.01" rgba="0 0.4 0.6 1"/>
      <joint name="joint0" type="hinge" axis="0 0 1" pos="0 0 0" limited="false"/>
      <body name="body1" pos="0.1 0 0">
        <joint name="joint1" type="hinge" axis="0 0 1" pos="0 0 0" limited="true" range="-3.0 3.0"/>
        <geom name="link1" type="capsule" fromto="0 0 0 0.1 0 0" size="0.01" rgba="0 0.4 0.6 1"/>
        <body name="fingertip" pos="0.11 0 0">
          <site name="fingertip" pos="0 0 0" size="0.01"/>
        </body>
      </body>
    </body>
    <site name="target_red" pos="{} {} 0.01" size="0.009" rgba="0.9 0.1 0.1 1"/>
    <site name="target_yellow" pos="{} {} 0.01" size="0.009" rgba="0.9 0.8 0.1 1"/>
  </worldbody>
  <actuator>
    <motor joint="joint0" ctrllimited="true" ctrlrange="-1 1" gear="200"/>
    <motor joint="joint1" ctrllimited="true" ctrlrange="-1 1" gear="200"/>
  </actuator>
</mujoco>
)",
                     s.red[0], s.red[1], s.yellow[0], s.yellow[1]);
}

ReacherSpec symmetric_reacher_layout(double angle_degrees, double radius) {
  if (!(angle_degrees > 0 && angle_degrees < 180) || !(radius > 0 && radius <= 0.21))
    throw InvalidArgument("symmetric_reacher_layout: the angle must be in (0, 180) degrees and the radius in (0, 0.21]");
  const double a = angle_degrees * 3.14159265358979323846 / 180.0;
  ReacherSpec s;
  s.red = {radius * std::cos(a), radius * std::sin(a)};
  s.yellow = {radius * std::cos(a), -radius * std::sin(a)};
  return s;
}

Reacher::Reacher(ReacherSpec spec) : spec_(spec), model_(std::make_unique<Model>()) {
  for (const auto* t : {&spec_.red, &spec_.yellow}) {
    const double r = std::hypot((*t)[0], (*t)[1]);
    if (r < 0.02 || r > 0.21) throw InvalidArgument(fmt::format("Reacher: target ({}, {}) is outside the reachable annulus 0.02..0.21", (*t)[0], (*t)[1]));
  }
  if (spec_.episode_steps < 1) throw InvalidArgument("Reacher: episode_steps must be >= 1");
  install_error_handler();
  // compile the MJCF from memory through the virtual file system
  const std::string xml = mjcf(spec_);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "psd_reacher.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) throw std::runtime_error("MuJoCo VFS: cannot add the model file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  model_->m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model_->m) throw std::runtime_error(std::string("MuJoCo could not load the Reacher model: ") + error);
  model_->fingertip = mj_name2id(model_->m, mjOBJ_SITE, "fingertip");
  model_->red = mj_name2id(model_->m, mjOBJ_SITE, "target_red");
  model_->yellow = mj_name2id(model_->m, mjOBJ_SITE, "target_yellow");
  PSD_ASSERT(model_->fingertip >= 0 && model_->red >= 0 && model_->yellow >= 0, "Reacher sites missing");
}

Reacher::~Reacher() = default;

std::unique_ptr<EnvState> Reacher::new_state() const {
  auto s = std::make_unique<ReacherState>();
  s->d = mj_makeData(model_->m);
  if (!s->d) throw std::runtime_error("MuJoCo: cannot allocate mjData");
  return s;
}

namespace {
void observe(const mjModel* /*m*/, const mjData* d, int tip, int red, int yellow, float* o) {
  o[0] = static_cast<float>(std::cos(d->qpos[0]));
  o[1] = static_cast<float>(std::cos(d->qpos[1]));
  o[2] = static_cast<float>(std::sin(d->qpos[0]));
  o[3] = static_cast<float>(std::sin(d->qpos[1]));
  o[4] = static_cast<float>(d->qvel[0]);
  o[5] = static_cast<float>(d->qvel[1]);
  o[6] = static_cast<float>(d->site_xpos[3 * tip] - d->site_xpos[3 * red]);
  o[7] = static_cast<float>(d->site_xpos[3 * tip + 1] - d->site_xpos[3 * red + 1]);
  o[8] = static_cast<float>(d->site_xpos[3 * tip] - d->site_xpos[3 * yellow]);
  o[9] = static_cast<float>(d->site_xpos[3 * tip + 1] - d->site_xpos[3 * yellow + 1]);
}
double distance(const mjData* d, int a, int b) {
  return std::hypot(d->site_xpos[3 * a] - d->site_xpos[3 * b], d->site_xpos[3 * a + 1] - d->site_xpos[3 * b + 1]);
}
}  // namespace

void Reacher::reset(EnvState& state, std::uint64_t seed, float* observation) const {
  auto& s = static_cast<ReacherState&>(state);
  mj_resetData(model_->m, s.d);
  Rng rng(seed);
  for (int i = 0; i < 2; ++i) s.d->qpos[i] = spec_.init_angle_noise * (2 * rng.uniform() - 1);
  for (int i = 0; i < 2; ++i) s.d->qvel[i] = spec_.init_velocity_noise * (2 * rng.uniform() - 1);
  s.t = 0;
  mj_kinematics(model_->m, s.d);
  observe(model_->m, s.d, model_->fingertip, model_->red, model_->yellow, observation);
}

StepOutcome Reacher::step(EnvState& state, const float* action, float* observation, double* features) const {
  auto& s = static_cast<ReacherState&>(state);
  for (int i = 0; i < 2; ++i) s.d->ctrl[i] = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
  for (int k = 0; k < 2; ++k) mj_step(model_->m, s.d);
  mj_kinematics(model_->m, s.d);  // positions of the new state, exactly
  ++s.t;
  features[0] += distance(s.d, model_->fingertip, model_->red);
  features[1] += distance(s.d, model_->fingertip, model_->yellow);
  observe(model_->m, s.d, model_->fingertip, model_->red, model_->yellow, observation);
  StepOutcome out;
  out.truncated = s.t >= spec_.episode_steps;
  return out;
}

bool Reacher::position(const EnvState& state, double* xy) const {
  const auto& s = static_cast<const ReacherState&>(state);
  xy[0] = s.d->site_xpos[3 * model_->fingertip];
  xy[1] = s.d->site_xpos[3 * model_->fingertip + 1];
  return true;
}

void Reacher::set_joints(EnvState& state, double q0, double q1, double dq0, double dq1) const {
  auto& s = static_cast<ReacherState&>(state);
  s.d->qpos[0] = q0;
  s.d->qpos[1] = q1;
  s.d->qvel[0] = dq0;
  s.d->qvel[1] = dq1;
  mj_kinematics(model_->m, s.d);
}

void Reacher::joints(const EnvState& state, double* q) const {
  const auto& s = static_cast<const ReacherState&>(state);
  q[0] = s.d->qpos[0];
  q[1] = s.d->qpos[1];
  q[2] = s.d->qvel[0];
  q[3] = s.d->qvel[1];
}

}  // namespace psd::env
