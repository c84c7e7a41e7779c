// The simulator's sensors (the force/torque sensor, collision detection), the built-in ends of
// activities, grasping and recognition, fault injection, and the world file.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tcc/support/strings.h"

#include "node_read.h"
#include "sim_backend.h"

namespace tcc::runtime {

namespace {

using model::Pose;
using model::Vec3;

}  // namespace

void SimBackend::UpdateSensors(double t) {
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  contact_result_ = ContactResult{};
  bool screwing = mode_ == Mode::kScrew;
  if (held_ >= 0 && in_feeder_[held_] &&
      (part_pose_[held_].position - bundle_.parts[held_].start.position).norm() >
          k_.feeder_clearance) {
    in_feeder_[held_] = false;  // out of the feeder: from now on it touches what it meets
  }
  if (held_ >= 0 && !screwing && !in_feeder_[held_]) {
    Vec3 dither = Vec3::Zero();
    if (mode_ == Mode::kForce && dither_amp_ > 0) {
      // The tool's dither torques about the task frame's x and y (seed 001); what of them the
      // sensor measures is what the bore's walls take (ContactModel::Compute).
      double phase = 2 * std::numbers::pi * dither_freq_ * t;
      dither = task_frame_.rotation *
               Vec3(dither_amp_ * std::sin(phase), dither_amp_ * std::cos(phase), 0);
    }
    contact_dither_ = dither;
    if (compliant_ && slip_fresh_) {
      // In a bore: SlipStep computed the contacts where the part now is (without the walls'
      // friction, which is its own).
      contact_result_ = slip_contact_;
      table_contact_ = false;
    } else {
      contact_result_ =
          contact_.Compute(held_, compliant_ ? Vec3::Zero() : vel_, s_.tcp.position, dt_, dither);
      const bool on_parts = contact_result_.touching;
      AddTable(held_, &contact_result_);
      table_contact_ = contact_result_.touching && !on_parts;
    }
  }
  slip_fresh_ = false;
  // The gripper and wrist meet the cell too (not the part they hold, nor the part they are
  // about to take); not while they work at a feeder, which is not in the cell.
  tool_touches_.clear();
  const int ignore = held_ >= 0 ? held_ : PartIndex(act_.part);
  const bool at_feeder = ignore >= 0 && in_feeder_[ignore];
  if ((s_.moving || mode_ == Mode::kForce) && !at_feeder) {
    ContactResult tool = contact_.Compute(tool_, vel_, s_.tcp.position, dt_, Vec3::Zero(), ignore);
    AddTable(tool_, &tool);
    if (tool.touching) {
      tool_touches_ = tool.others.empty() ? "the table" : contact_.name(tool.others.front());
      contact_result_.force += tool.force;
      contact_result_.torque += tool.torque;
      contact_result_.stiffness += tool.stiffness;
      contact_result_.touching = true;
      contact_result_.max_depth = std::max(contact_result_.max_depth, tool.max_depth);
    }
  }
  force = -contact_result_.force;  // what the tool exerts on the surroundings
  torque = -contact_result_.torque;
  if (compliant_) {
    // Along the axis the wrist feels the fingers' spring, whatever the part meets.
    force += axis_ * (k_.grasp_stiffness * lag_ - force.dot(axis_));
  }
  if (held_ < 0 && mode_ == Mode::kForce && act_.skill == "press") {
    // A press with the closed gripper: once the tool is on the task's part, it carries the part
    // down onto what supports it (seats it), and the force builds from that contact.
    // On the part: the closed fingers (wider than a hole through it) within its bounding box.
    int part = PartIndex(act_.part);
    if (part >= 0 && !bundle_.parts[part].fixed && !in_feeder_[part] && TcpOutsideBox(part) == 0) {
      held_ = part;
      driven_ = true;
      handled_[part] = true;
      grip_ = s_.tcp.Inverse() * part_pose_[part];
      contact_.ResetHistory();
    }
  }
  if (held_ < 0 && mode_ == Mode::kForce) {
    // Nothing held nor pressed (a press on no part): the tool touches the task frame's xy plane.
    Vec3 z = task_frame_.rotation * Vec3::UnitZ();
    double depth = (task_frame_.position - s_.tcp.position).dot(z);
    if (depth > 0) {
      double k = ContactParams{}.stiffness;
      force -= z * (k * depth);
      contact_result_.touching = true;
      contact_result_.stiffness += k * z * z.transpose();
    }
  }
  s_.in_contact = contact_result_.touching;
  if (screwing) {
    // Only a screw whose thread bites resists the bit.
    double resist = held_ >= 0 && screw_in_hole_ ? k_.screw_run_torque : 0.0;
    if (seat_angle_ >= 0) resist += k_.screw_seat_stiffness * (screw_angle_ - seat_angle_);
    torque += axis_ * resist;
  }
  if (s_.time <= spike_until_) {
    double f = k_.spike_factor * bundle_.robot.max_force;
    force += (vel_.norm() > 1e-9 ? Vec3(vel_.normalized()) : Vec3(-Vec3::UnitZ())) * f;
  }
  bool phantom = s_.time <= phantom_until_;
  if (phantom)
    force += (vel_.norm() > 1e-9 ? Vec3(vel_.normalized()) : Vec3(-Vec3::UnitZ())) * 50.0;
  // A contact that pushes against the motion; a part lifted off its support is not a collision.
  bool opposing = contact_result_.force.dot(vel_) < 0;
  // The gripper and wrist touch nothing on purpose: any contact of theirs in a free move is one.
  const bool free_move = act_.skill == "move_cartesian";
  s_.collision = phantom || (free_move &&
                             ((s_.in_contact && opposing && held_ >= 0) || !tool_touches_.empty()));
  s_.collision_with.clear();
  if (phantom) {
    s_.collision_with = "an injected obstacle";
  } else if (s_.collision && !tool_touches_.empty()) {
    s_.collision_with = tool_touches_ + " (the gripper or wrist)";
  } else if (s_.collision && !contact_result_.others.empty()) {
    s_.collision_with = contact_.name(contact_result_.others.front());
  } else if (s_.collision && table_contact_) {
    s_.collision_with = "the table";
  }
  s_.force = force;
  s_.torque = torque;
  s_.wrench_valid = !dropout_;
  s_.velocity = vel_;
  s_.moving = vel_.norm() > 1e-9;
  s_.goal_distance = goal_ ? (s_.tcp.position - goal_->position).norm() : 0;
  s_.holding = held_ >= 0 ? bundle_.parts[held_].name : "";
}

StepResult SimBackend::Completion(double t) {
  const std::string& skill = act_.skill;
  double f_axis = std::abs(s_.force.dot(axis_));
  switch (mode_) {
    case Mode::kMove:
      if (guarded_ && s_.wrench_valid && f_axis >= threshold_) return StepResult::Ended("contact");
      if (t >= move_.duration()) {
        mode_ = Mode::kIdle;
        vel_.setZero();
        return StepResult::Ended("reached");
      }
      return StepResult::Running();
    case Mode::kForce:
      if (s_.wrench_valid && s_.force.norm() > max_force_)
        return StepResult::Ended("force_exceeded");
      if (skill == "cylinder_insert") {
        // Inserted: seated against what stops it (the bottom, a collar, a shoulder), the
        // measured force at the commanded one (seed 001 Fig. 7's plateau), near the length; or
        // half a millimetre past the length with nothing stopping it (a through hole).
        // How far the part went (the tool goes further while the fingers give).
        const double travelled =
            (s_.tcp.position - start_position_).dot(axis_) - (compliant_ ? lag_ : 0.0);
        const bool at_force = s_.wrench_valid && std::abs(f_axis - std::abs(f_des_)) <=
                                                     k_.seat_band * std::abs(f_des_);
        if (at_force && travelled >= length_ - kDepthTolerance / 2) {
          if (seated_since_ < 0) seated_since_ = s_.time;
          if (s_.time - seated_since_ >= k_.seat_time - 1e-9) return StepResult::Ended("inserted");
        } else {
          seated_since_ = -1;
        }
        if (!at_force && travelled >= length_ + 5e-4) return StepResult::Ended("inserted");
      }
      if (skill == "press" && s_.wrench_valid && f_axis >= 0.95 * std::abs(f_des_))
        return StepResult::Ended("pressed");
      if (t >= timeout_) return StepResult::Ended("timeout");
      return StepResult::Running();
    case Mode::kScrew:
      if (s_.wrench_valid && std::abs(s_.torque.dot(axis_)) >= threshold_)
        return StepResult::Ended("tightened");
      if (t >= timeout_) return StepResult::Ended("timeout");
      return StepResult::Running();
    case Mode::kTimed:
      if (s_.time + 1e-12 >= timed_end_) {
        mode_ = Mode::kIdle;
        return StepResult::Ended(FinishTimed());
      }
      return StepResult::Running();
    default:
      return StepResult::Running();
  }
}

std::string SimBackend::FinishTimed() {
  const std::string& skill = act_.skill;
  if (skill == "gripper") return Grip(Str(act_, "action") == "close");
  if (skill == "tool_change") {
    if (held_ >= 0) return "failed";
    s_.tool = Str(act_, "tool");
    return "done";
  }
  // recognize
  int i = PartIndex(Str(act_, "part"));
  if (i < 0 || missing_[i]) return "not_found";
  double noise = Num(act_, "noise", 0);
  Pose p = part_pose_[i];
  if (noise > 0) p.position += Vec3(Gaussian(), Gaussian(), Gaussian()) * noise;
  recognized_ = p;
  return "found";
}

std::string SimBackend::Str(const Activity& a, const char* key) {
  auto it = a.config.find(key);
  return it == a.config.end() ? std::string() : it->second.str;
}

double SimBackend::Num(const Activity& a, const char* key, double fallback) {
  auto it = a.config.find(key);
  if (it == a.config.end()) return fallback;
  return it->second.type.kind == model::ValueKind::kInt ? static_cast<double>(it->second.i)
                                                        : it->second.s;
}

std::string SimBackend::Grip(bool close) {
  if (gripper_fail_) {
    gripper_fail_ = false;
    s_.gripper = "failed";
    return "failed";
  }
  if (!close && (act_.hand != 0 || held_ < 0) && !steadied_.empty()) {
    // The other hand lets go (or, with nothing in the moving arm, the hold ends).
    steadied_.clear();
    contact_.ResetHistory();
    if (act_.hand != 0) return "done";
  }
  if (!close) {
    if (act_.hand != 0) return "done";
    if (held_ >= 0) {
      int released = held_;
      contact_.SetPose(held_, part_pose_[held_]);
      held_ = -1;
      Drop(released);
    }
    s_.gripper = "open";
    return "done";
  }
  s_.gripper = "closed";
  int best = -1;
  double best_distance = k_.grasp_tolerance;
  for (size_t i = 0; i < bundle_.parts.size(); ++i) {
    const Part& p = bundle_.parts[i];
    if (p.fixed || static_cast<int>(i) == held_) continue;
    if (std::find(steadied_.begin(), steadied_.end(), static_cast<int>(i)) != steadied_.end())
      continue;
    auto g = p.features.find("grasp");
    Vec3 point = part_pose_[i].Apply(g != p.features.end() ? g->second.position : Vec3::Zero());
    double d = (point - s_.tcp.position).norm();
    // The gripper also takes the part when the TCP is at (or in) its bounding box.
    const double out = TcpOutsideBox(static_cast<int>(i));
    if (std::isfinite(out)) d = g == p.features.end() ? out : std::min(d, out);
    bool preferred = p.name == act_.part;
    if (d < best_distance || (preferred && d <= best_distance)) {
      best = static_cast<int>(i);
      best_distance = d;
    }
  }
  // Nothing in reach: the fingers close on air (a press makes a fist so); nothing is held.
  if (best < 0) return "done";
  if (act_.hand != 0) {
    // Another hand grips the part and holds it where it is; the moving arm stays free.
    steadied_.push_back(best);
    s_.gripper = "open";
    return "done";
  }
  held_ = best;
  handled_[best] = true;
  grip_ = s_.tcp.Inverse() * part_pose_[best];
  contact_.ResetHistory();
  return "done";
}

double SimBackend::Gaussian() {
  // Box-Muller on mt19937_64's exactly specified output, so the noise is the same everywhere.
  constexpr double kScale = 1.0 / 18446744073709551616.0;
  double u1 = (static_cast<double>(rng_()) + 1.0) * kScale;
  double u2 = static_cast<double>(rng_()) * kScale;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

void SimBackend::Inject(FaultKind kind) {
  switch (kind) {
    case FaultKind::kCollision:
      phantom_until_ = s_.time + k_.spike_time;
      break;
    case FaultKind::kForceSpike:
      spike_until_ = s_.time + k_.spike_time;
      break;
    case FaultKind::kSensorDropout:
      dropout_ = true;
      break;
    case FaultKind::kGripperFail:
      gripper_fail_ = true;
      break;
    default:
      break;
  }
}

void SimBackend::ClearFaults() {
  dropout_ = false;
  phantom_until_ = -1;
  spike_until_ = -1;
}

std::unique_ptr<Backend> MakeSimBackend(const Bundle& bundle, const SimOptions& options) {
  return std::make_unique<SimBackend>(bundle, options);
}

SimStats GetSimStats(const Backend& backend) {
  if (const auto* sim = dynamic_cast<const SimBackend*>(&backend)) return sim->stats();
  return {};
}

std::optional<WorldFile> ReadWorld(const model::Node& root, const Bundle& bundle,
                                   DiagnosticEngine& diags) {
  size_t before = diags.error_count();
  Reader r(diags, kInputStyle);
  WorldFile w;
  ObjReader o(r, root, {"parts"});
  const Node* parts = o.Required("parts");
  if (parts && !parts->is_mapping()) {
    r.Report(DiagCode::kRunnerInputInvalid, *parts,
             "expected a mapping of part names, not " + WithArticle(parts->KindName()));
  } else if (parts) {
    std::vector<std::string> names;
    for (const Part& p : bundle.parts) names.push_back(p.name);
    for (size_t i = 0; i < parts->keys.size(); ++i) {
      const std::string& name = parts->keys[i].scalar;
      if (!bundle.FindPart(name)) {
        std::string guess = ClosestMatch(name, names);
        r.Report(DiagCode::kRunnerInputInvalid, parts->keys[i],
                 "the bundle has no part " + Quote(name) +
                     (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        continue;
      }
      ObjReader p(r, parts->items[i], {"pose", "missing"});
      WorldPart wp;
      wp.loc = parts->keys[i].loc;
      if (const Node* v = p.Get("pose")) {
        Pose pose;
        if (r.Pose(*v, &pose)) wp.pose = pose;
      }
      if (const Node* v = p.Get("missing")) r.Bool(*v, &wp.missing);
      w.parts[name] = wp;
    }
  }
  if (diags.error_count() != before) return std::nullopt;
  return w;
}

}  // namespace tcc::runtime
