// The simulated cell: one control cycle per Step(), motions, the damping force controller of
// seed 001 (velocity proportional to the force error), screwing, grasping, recognition, faults.
#include "sim_backend.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "tcc/collision/tool_volumes.h"

namespace tcc::runtime {

namespace {

using model::Pose;
using model::Value;
using model::Vec3;

std::optional<Pose> PoseOf(const Activity& a, const char* key) {
  auto it = a.config.find(key);
  if (it == a.config.end() || it->second.type.kind != model::ValueKind::kPose) return std::nullopt;
  return it->second.pose;
}

// The default tool's gripper and wrist volumes (lib/collision, what lib/motion plans with) as
// one mesh in the TCP frame.
const model::Mesh& ToolMesh() {
  static const model::Mesh mesh = [] {
    model::Mesh m;
    const collision::ToolVolumes& v = collision::DefaultToolVolumes();
    for (const model::Mesh* part : {&v.gripper, &v.wrist}) {
      const uint32_t base = static_cast<uint32_t>(m.vertices.size());
      m.vertices.insert(m.vertices.end(), part->vertices.begin(), part->vertices.end());
      for (const auto& t : part->triangles)
        m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    m.min = v.gripper.min.cwiseMin(v.wrist.min);
    m.max = v.gripper.max.cwiseMax(v.wrist.max);
    return m;
  }();
  return mesh;
}

std::vector<ContactBody> Bodies(const Bundle& b, const SimOptions& o, const ContactParams& params) {
  std::vector<ContactBody> bodies;
  for (const Part& p : b.parts) {
    ContactBody body;
    body.name = p.name;
    auto m = o.meshes.find(p.name);
    if (m != o.meshes.end()) body.mesh = m->second;
    for (const Cylinder& c : p.cylinders) body.cylinders.push_back(CylinderOf(p, c, params));
    bodies.push_back(std::move(body));
  }
  ContactBody tool;
  tool.name = "the gripper";
  tool.mesh = &ToolMesh();
  tool.tool = true;
  bodies.push_back(std::move(tool));
  return bodies;
}

}  // namespace

SimBackend::SimBackend(const Bundle& bundle, const SimOptions& options)
    : bundle_(bundle),
      options_(options),
      dt_(1.0 / options.rate_hz),
      contact_(Bodies(bundle, options, ContactParams{}), ContactParams{}),
      rng_(options.seed) {
  for (size_t i = 0; i < bundle.parts.size(); ++i) {
    const Part& p = bundle.parts[i];
    Pose pose = p.start;
    bool missing = false;
    auto w = options.world.parts.find(p.name);
    if (w != options.world.parts.end()) {
      if (w->second.pose) pose = *w->second.pose;
      missing = w->second.missing;
    }
    part_pose_.push_back(pose);
    missing_.push_back(missing);
    in_feeder_.push_back(InFeeder(i, w != options.world.parts.end()));
    handled_.push_back(false);
    contact_.SetPose(static_cast<int>(i), in_feeder_.back() ? FeederPose(pose) : pose);
  }
  tool_ = static_cast<int>(bundle.parts.size());
  s_.tcp = bundle.robot.home;
  contact_.SetPose(tool_, s_.tcp);
}

// A movable part that a task handles and whose start pose is its assembled pose (the project
// gives no start layout) waits in a feeder: out of contact until it is grasped and carried
// SimConstants::feeder_clearance away from its start pose.
bool SimBackend::InFeeder(size_t i, bool in_world) const {
  const Part& p = bundle_.parts[i];
  if (p.fixed || in_world) return false;
  if ((p.start.position - p.assembled.position).norm() > 1e-9 ||
      p.start.rotation.angularDistance(p.assembled.rotation) > 1e-9) {
    return false;
  }
  for (const Task& t : bundle_.tasks) {
    // Only a task that brings the part into the cell takes it from a feeder; a part that is
    // held, pressed or recognised where it is starts in the cell.
    bool brings =
        t.type == "insert" || t.type == "place" || t.type == "screw" || t.type == "pick_and_place";
    if (t.part == p.name && brings) return true;
  }
  return false;
}

Pose SimBackend::FeederPose(const Pose& pose) {
  Pose far = pose;
  far.position.z() -= 1e3;
  return far;
}

int SimBackend::PartIndex(std::string_view name) const {
  for (size_t i = 0; i < bundle_.parts.size(); ++i) {
    if (bundle_.parts[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::optional<Pose> SimBackend::PartPose(std::string_view part) const {
  int i = PartIndex(part);
  if (i < 0) return std::nullopt;
  return part_pose_[i];
}

bool SimBackend::PartWaiting(std::string_view part) const {
  int i = PartIndex(part);
  return i >= 0 && in_feeder_[i] && i != held_;
}

bool SimBackend::PartHandled(std::string_view part) const {
  int i = PartIndex(part);
  return i >= 0 && handled_[i];
}

SimStats SimBackend::stats() const {
  return SimStats{cycles_, contact_.narrow_phase_calls(), contact_.penetration_tests()};
}

void SimBackend::SetTcp(const Pose& p) {
  s_.tcp = p;
  contact_.SetPose(tool_, p);
  if (held_ >= 0) {
    part_pose_[held_] = p * grip_;
    if (compliant_) part_pose_[held_].position -= axis_ * lag_;
    contact_.SetPose(held_, part_pose_[held_]);
  }
}

// The axial load on the part with the given lag: what resists it along the insertion (the
// bottom, a chamfer; not friction), and the walls' normal force. Leaves the part there. With
// \p record the contacts are this cycle's (the sensors take them); without, a trial.
std::pair<double, double> SimBackend::AxialLoad(double lag, bool record) {
  lag_ = lag;
  SetTcp(s_.tcp);
  ContactResult r =
      contact_.Compute(held_, Vec3::Zero(), s_.tcp.position, dt_, contact_dither_, -1, record);
  AddTable(held_, &r);
  if (record) {
    slip_contact_ = r;
    slip_fresh_ = true;
  }
  return {-r.force.dot(axis_), r.wall_normal};
}

// The part in the fingers, quasi-statically (it is light; the fingers are soft): it stays
// where it is while the grasp's push, less what resists it, is within the walls' static
// friction; past that it slips forward until the push balances the kinetic friction, and
// sticks again. The grasp's force then is what the wrist's sensor measures along the axis:
// a sawtooth between the two frictions while the part creeps in (stick-slip).
void SimBackend::SlipStep() {
  const double k = k_.grasp_stiffness;
  const double mu = ContactParams{}.friction;
  // Stuck: the part stays where it was while the TCP moved by its velocity.
  const double moved = vel_.dot(axis_) * dt_;
  double lag = lag_ + moved;
  auto [resist, normal] = AxialLoad(lag, true);
  const double push = k * lag - resist;
  if (std::abs(push) <= k_.static_friction * mu * normal) return;
  // Slips: the lag at which the push balances the kinetic friction, by bisection (the
  // resistance grows as the part goes in).
  const double sign = push > 0 ? 1.0 : -1.0;
  // The excess of the push over the kinetic friction is positive where the part still sticks
  // and not where it has slipped far enough; the contacts are springs, so it is nearly linear
  // in the lag: regula falsi (Illinois) finds the root in a few steps.
  auto excess = [&](double l) {
    auto [r, n] = AxialLoad(l, false);
    return sign * (k * l - r) - mu * n;
  };
  double a = lag, fa = std::abs(push) - mu * normal;
  double b = lag - push / k, fb = excess(b);
  double root = b;
  int side = 0;
  for (int i = 0; i < 12 && fa > 0 && fb < 0; ++i) {
    root = (a * fb - b * fa) / (fb - fa);
    const double f = excess(root);
    if (std::abs(f) < 1e-3 || std::abs(b - a) < 1e-8) break;  // 1 mN, 10 nm
    if (f > 0) {
      a = root, fa = f;
      if (side == 1) fb /= 2;
      side = 1;
    } else {
      b = root, fb = f;
      if (side == -1) fa /= 2;
      side = -1;
    }
  }
  AxialLoad(root, true);
}

BeginResult SimBackend::Begin(const Activity& a) {
  act_ = a;
  act_done_ = false;
  act_start_ = s_.time;
  start_position_ = s_.tcp.position;
  phantom_until_ = -1;
  goal_.reset();
  guarded_ = false;
  travelled_ = 0;
  contact_.ResetHistory();
  const Robot& rb = bundle_.robot;
  const std::string& skill = a.skill;
  if (skill == "move_cartesian" || skill == "guarded_cartesian") {
    guarded_ = skill == "guarded_cartesian";
    std::optional<Pose> goal = PoseOf(a, "goal");
    if (!goal) return BeginResult::Rejected("no goal pose");
    double speed =
        std::min(Num(a, "speed", guarded_ ? k_.guarded_speed : rb.max_speed), rb.max_speed);
    double acc = std::min(Num(a, "acceleration", rb.max_acceleration), rb.max_acceleration);
    if (speed <= 0 || acc <= 0)
      return BeginResult::Rejected("speed and acceleration must be positive");
    move_ = PathMove(s_.tcp, a.via, *goal, speed, acc, k_.angular_speed, k_.angular_acceleration);
    goal_ = goal;
    threshold_ = Num(a, "force_threshold", 0);
    Pose frame = PoseOf(a, "task_frame").value_or(Pose{});
    auto axis = a.config.find("axis");
    Vec3 local = axis != a.config.end() ? axis->second.v.normalized() : Vec3::UnitZ();
    axis_ = frame.rotation * local;
    mode_ = Mode::kMove;
    return BeginResult::Started();
  }
  if (skill == "cylinder_insert" || skill == "press") {
    std::optional<Pose> frame = PoseOf(a, "task_frame");
    if (!frame) return BeginResult::Rejected("no task_frame");
    task_frame_ = *frame;
    bool insert = skill == "cylinder_insert";
    f_des_ = Num(a, insert ? "insertion_force" : "force", 0);
    if (!insert) f_des_ = -std::abs(f_des_);  // press: a magnitude, against the frame's z
    length_ = Num(a, "insertion_length", 0);
    dither_amp_ = insert ? Num(a, "dither_amplitude", 0) : 0;
    dither_freq_ = Num(a, "dither_frequency", k_.dither_frequency);
    damping_ = Num(a, "damping", k_.damping);
    timeout_ = Num(a, "timeout", std::numeric_limits<double>::infinity());
    max_force_ = Num(a, "max_force", rb.max_force);
    if (damping_ <= 0) return BeginResult::Rejected("damping must be positive");
    axis_ = task_frame_.rotation * Vec3::UnitZ() * (f_des_ < 0 ? -1.0 : 1.0);
    mode_ = Mode::kForce;
    seated_since_ = -1;
    EndCompliance();
    s_.force_mode = true;
    return BeginResult::Started();
  }
  if (skill == "screw_in") {
    task_frame_ =
        PoseOf(a, "task_frame").value_or(Pose{s_.tcp.position, Eigen::Quaterniond::Identity()});
    threshold_ = Num(a, "torque", 0);
    screw_speed_ = Num(a, "speed", 2 * std::numbers::pi);
    timeout_ = Num(a, "timeout", std::numeric_limits<double>::infinity());
    pitch_ = Num(a, "pitch", k_.screw_pitch);
    if (screw_speed_ <= 0 || pitch_ <= 0)
      return BeginResult::Rejected("speed and pitch must be positive");
    screw_angle_ = 0;
    seat_angle_ = -1;
    axis_ = -(task_frame_.rotation * Vec3::UnitZ());
    if (held_ < 0) {
      // The bit takes the screw whose head it is on (a magnetic bit); it drives it, and lets
      // go of it when the drive stops.
      int screw = ScrewAtBit();
      if (screw >= 0) {
        held_ = screw;
        driven_ = true;
        handled_[screw] = true;
        grip_ = s_.tcp.Inverse() * part_pose_[screw];
      }
    }
    screw_in_hole_ = held_ >= 0 && InHole(held_);
    // A screw with a mesh seats where it meets what it fastens; without one, the cylinders'
    // depth (or a few turns) says where.
    seat_travel_ = held_ >= 0 && contact_.HasMesh(held_) ? std::numeric_limits<double>::infinity()
                                                         : SeatTravel();
    mode_ = Mode::kScrew;
    s_.force_mode = true;
    return BeginResult::Started();
  }
  double duration = 0;
  if (skill == "gripper") {
    std::string action = Str(a, "action");
    if (action != "open" && action != "close")
      return BeginResult::Rejected("gripper action must be open or close");
    duration = k_.gripper_time;
  } else if (skill == "tool_change") {
    duration = k_.tool_change_time;
  } else if (skill == "recognize") {
    if (PartIndex(Str(a, "part")) < 0)
      return BeginResult::Rejected("unknown part " + Str(a, "part"));
    duration = k_.recognize_time;
  } else {
    return BeginResult::Rejected("the simulator does not implement atomic skill '" + skill + "'");
  }
  timed_end_ = s_.time + duration;
  mode_ = Mode::kTimed;
  return BeginResult::Started();
}

int SimBackend::ScrewAtBit() const {
  int best = -1;
  double best_distance = k_.grasp_tolerance;
  for (size_t i = 0; i < bundle_.parts.size(); ++i) {
    const Part& p = bundle_.parts[i];
    auto head = p.features.find("head");
    if (p.fixed || head == p.features.end() || in_feeder_[i]) continue;
    double d = (part_pose_[i].Apply(head->second.position) - s_.tcp.position).norm();
    if (d < best_distance || (p.name == act_.part && d <= best_distance)) {
      best = static_cast<int>(i);
      best_distance = d;
    }
  }
  return best;
}

// A screw's thread bites when its tip is in a hole: by the cylinders, a shaft of the screw
// aligned with a hole of another part and reaching into it; by the meshes, the point just
// ahead of the tip is free while a ring around it, a little wider than the shank, is inside
// one other part's material.
bool SimBackend::InHole(int screw) const {
  const Part& p = bundle_.parts[screw];
  if (ShaftInHole(screw)) return true;
  auto m = options_.meshes.find(p.name);
  if (m == options_.meshes.end() || !m->second) return false;
  auto tip_feature = p.features.find("tip");
  const Pose& pose = part_pose_[screw];
  Vec3 tip =
      pose.Apply(tip_feature != p.features.end() ? tip_feature->second.position : Vec3::Zero());
  // The shank's radius: the widest vertex within 3 mm of the tip, across the drive axis.
  double shank = 0;
  for (const Vec3& v : m->second->vertices) {
    Vec3 d = pose.Apply(v) - tip;
    double along = d.dot(axis_);
    if (along > -3e-3 && along < 1e-3) shank = std::max(shank, (d - along * axis_).norm());
  }
  const Vec3 ahead = tip + axis_ * 1e-3;
  Vec3 u = axis_.unitOrthogonal(), w = axis_.cross(u);
  const double ring = shank + k_.hole_probe;
  for (size_t j = 0; j < bundle_.parts.size(); ++j) {
    const int body = static_cast<int>(j);
    if (body == screw || !contact_.HasMesh(body) || contact_.Inside(body, ahead)) continue;
    bool around = true;
    for (int k = 0; k < 8 && around; ++k) {
      double a = k * std::numbers::pi / 4;
      around = contact_.Inside(body, ahead + ring * (std::cos(a) * u + std::sin(a) * w));
    }
    if (around) return true;
  }
  return false;
}

// A part let go falls straight down (no toppling) until it touches something: a support
// under it, the table, or the entry of a tight fit, which its weight does not push it into.
void SimBackend::Drop(int part) {
  if (bundle_.parts[part].fixed || in_feeder_[part]) return;
  auto rests = [&](const Pose& at) {
    contact_.ResetHistory();
    contact_.SetPose(part, at);
    ContactResult r = contact_.Compute(part, Vec3(0, 0, -0.1), at.position, dt_);
    AddTable(part, &r);
    // Whatever it touches holds it: the contact normals of coarse meshes do not say reliably
    // which side supports it.
    return r.tight_entry || r.touching;
  };
  Pose p = part_pose_[part];
  double fallen = 0;
  while (fallen < k_.drop_limit && !rests(p)) {
    p.position.z() -= k_.drop_step;
    fallen += k_.drop_step;
  }
  if (fallen > 0) {
    // Between the last free step and the first resting one: where it first rests.
    double free = p.position.z() + k_.drop_step, resting = p.position.z();
    for (int i = 0; i < 8; ++i) {
      Pose mid = p;
      mid.position.z() = 0.5 * (free + resting);
      (rests(mid) ? resting : free) = mid.position.z();
    }
    p.position.z() = resting;
  }
  part_pose_[part] = p;
  contact_.SetPose(part, p);
  contact_.ResetHistory();
}

// The table: a spring under the work surface, like the parts' contacts.
void SimBackend::AddTable(int body, ContactResult* result) const {
  double depth = k_.table_height - contact_.Bottom(body);
  if (depth <= 0) return;
  const double k = ContactParams{}.stiffness;
  result->force += Vec3::UnitZ() * (k * depth);
  result->touching = true;
  result->stiffness += k * Vec3::UnitZ() * Vec3::UnitZ().transpose();
  result->max_depth = std::max(result->max_depth, depth);
}

std::optional<SimBackend::Mate> SimBackend::ShaftInHole(int part) const {
  const Part& p = bundle_.parts[part];
  ContactParams params;
  for (size_t j = 0; j < bundle_.parts.size(); ++j) {
    if (static_cast<int>(j) == part) continue;
    for (const Cylinder& pc : p.cylinders) {
      if (pc.hole) continue;
      for (const Cylinder& hc : bundle_.parts[j].cylinders) {
        if (!hc.hole) continue;
        std::optional<double> depth =
            PegDepth(CylinderOf(p, pc, params), part_pose_[part],
                     CylinderOf(bundle_.parts[j], hc, params), part_pose_[j], params);
        if (depth) return Mate{&pc, &hc, *depth};
      }
    }
  }
  return std::nullopt;
}

double SimBackend::TcpOutsideBox(int part) const {
  auto m = options_.meshes.find(bundle_.parts[part].name);
  if (m == options_.meshes.end() || !m->second) return std::numeric_limits<double>::infinity();
  const Vec3 local = part_pose_[part].Inverse().Apply(s_.tcp.position);
  return (local - m->second->max).cwiseMax(m->second->min - local).cwiseMax(Vec3::Zero()).norm();
}

double SimBackend::SeatTravel() const {
  if (held_ >= 0) {
    if (std::optional<Mate> m = ShaftInHole(held_)) {
      return std::max(
          0.0,
          std::min(m->shaft->z_max - m->shaft->z_min, m->hole->z_max - m->hole->z_min) - m->depth);
    }
  }
  return k_.screw_turns * Num(act_, "pitch", k_.screw_pitch);
}

StepResult SimBackend::Step() {
  ++cycles_;
  s_.time = static_cast<double>(cycles_) * dt_;
  const double t = s_.time - act_start_;
  switch (mode_) {
    case Mode::kMove:
      vel_ = move_.Velocity(t);
      SetTcp(move_.At(t));
      break;
    case Mode::kForce:
      ForceStep(t);
      break;
    case Mode::kScrew:
      ScrewStep();
      break;
    case Mode::kStop:
      StopStep();
      break;
    case Mode::kTimed:
    case Mode::kIdle:
      vel_.setZero();
      break;
  }
  UpdateSensors(t);
  if (act_done_ || mode_ == Mode::kStop || mode_ == Mode::kIdle) return StepResult::Running();
  StepResult result = Completion(t);
  if (!result.running()) {
    act_done_ = true;
    // A gripper action that ended in this cycle changed what is held: the sensors say so now,
    // not a cycle later (an exit call may be the run's last action).
    s_.holding = held_ >= 0 ? bundle_.parts[held_].name : "";
  }
  return result;
}

void SimBackend::ForceStep(double t) {
  const Eigen::Matrix3d r = task_frame_.rotation.toRotationMatrix();
  Vec3 f_task = s_.wrench_valid ? Vec3(r.transpose() * s_.force) : Vec3::Zero();
  Vec3 error = Vec3(0, 0, f_des_) - f_task;
  // Backward-Euler step of v = D (F_des - F(x, v)): the contact force next cycle is this one
  // plus K v dt (the springs) plus C (v - v_prev) (the dampers, C = K c / k, and the friction's
  // slope at the current velocity), so (I + D (K dt + C)) v = D (error + C v_prev). Stable for
  // any damping, contact stiffness and friction: a stuck peg creeps instead of chattering.
  const ContactParams params;
  Eigen::Matrix3d k_task = r.transpose() * contact_result_.stiffness * r;
  Eigen::Matrix3d c_task = k_task * (params.damping / params.stiffness) +
                           r.transpose() * contact_result_.friction_slope * r;
  if (compliant_) {
    // Along the axis the fingers' spring is what the tool pushes (the walls' friction, stick or
    // slip, is SlipStep's); across it the contacts as they are.
    const Vec3 a = task_frame_.rotation.conjugate() * axis_;
    const Eigen::Matrix3d along = a * a.transpose();
    const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - along;
    k_task = across * k_task * across + k_.grasp_stiffness * along;
    c_task = across * c_task * across;
  }
  Eigen::Matrix3d system = Eigen::Matrix3d::Identity() + damping_ * (k_task * dt_ + c_task);
  Vec3 v_prev = r.transpose() * vel_;
  Vec3 v_task = system.ldlt().solve(damping_ * (error + c_task * v_prev));
  Vec3 v = r * v_task;
  double vmax = bundle_.robot.max_speed;
  if (v.norm() > vmax) v *= vmax / v.norm();
  Vec3 dv = v - vel_;
  // In free space the tool speeds up within the robot's acceleration limit; in contact it
  // follows the controller's velocity (the arm moves micrometres, and the implicit step above
  // is stable only if the velocity it computes is the one applied).
  double dv_max = bundle_.robot.max_acceleration * dt_;
  if (!contact_result_.touching && dv.norm() > dv_max) dv *= dv_max / dv.norm();
  vel_ += dv;
  (void)t;
  // In a bore the part is held by the fingers' compliance and the walls' friction (SlipStep).
  if (!compliant_ && act_.skill == "cylinder_insert" && held_ >= 0 && contact_result_.mated &&
      contact_result_.engaged > 0) {
    compliant_ = true;
    lag_ = 0;
  }
  SetTcp(Pose{s_.tcp.position + vel_ * dt_, s_.tcp.rotation});
  if (compliant_) SlipStep();  // the part stays where it was, or slips
}

// The part's place in the fingers becomes its grasp again (the end of a compliant insertion).
void SimBackend::EndCompliance() {
  if (!compliant_) return;
  compliant_ = false;
  lag_ = 0;
  if (held_ >= 0) grip_ = s_.tcp.Inverse() * part_pose_[held_];
}

void SimBackend::ScrewStep() {
  double w = screw_speed_;
  if (seat_angle_ < 0 && screw_in_hole_) {
    // The thread bites: the screw advances by its pitch per turn, carrying the tool, until it
    // seats (its head on the part, or its tip at the bottom of a blind hole).
    double advance = pitch_ / (2 * std::numbers::pi) * w * dt_;
    travelled_ += advance;
    vel_ = axis_ * (advance / dt_);
    SetTcp(Pose{s_.tcp.position + axis_ * advance, s_.tcp.rotation});
    bool seated = travelled_ >= seat_travel_;
    if (!seated && contact_.HasMesh(held_)) {
      ContactResult table;
      AddTable(held_, &table);
      seated = table.touching || contact_.MeshTouches(held_);
    }
    if (seated) seat_angle_ = screw_angle_;
  } else {
    vel_.setZero();  // seated, or spinning on a screw that is not in a hole (or on nothing)
  }
  screw_angle_ += w * dt_;
  if (held_ >= 0) {
    // The bit turns the screw about the screw axis (in the TCP frame).
    Vec3 axis_tcp = s_.tcp.rotation.conjugate() * axis_;
    Pose turn{Vec3::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(w * dt_, axis_tcp))};
    Pose part_in_tcp = grip_;
    grip_ =
        Pose{turn.Apply(part_in_tcp.position), (turn.rotation * part_in_tcp.rotation).normalized()};
    SetTcp(s_.tcp);
  }
}

void SimBackend::BeginStop() {
  EndCompliance();
  if (driven_) {
    // The bit lets go of the screw (its thread holds it where it is), the press of the part.
    contact_.SetPose(held_, part_pose_[held_]);
    held_ = -1;
    driven_ = false;
    contact_.ResetHistory();
  }
  if (mode_ == Mode::kMove || mode_ == Mode::kForce || mode_ == Mode::kScrew) {
    mode_ = Mode::kStop;
    if (vel_.norm() < 1e-12) StopStep();
  } else {
    mode_ = Mode::kIdle;
  }
  s_.force_mode = false;
  screw_speed_ = 0;
}

void SimBackend::StopStep() {
  double speed = vel_.norm();
  double slower = std::max(0.0, speed - k_.stop_deceleration * dt_);
  if (speed > 0) vel_ *= slower / speed;
  if (slower > 0) SetTcp(Pose{s_.tcp.position + vel_ * dt_, s_.tcp.rotation});
  if (slower <= 0) {
    vel_.setZero();
    mode_ = Mode::kIdle;
  }
}

}  // namespace tcc::runtime
