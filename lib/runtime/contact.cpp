// Contact forces: an AABB broad phase with neighbour lists, the analytic peg/hole model for
// mating cylinder pairs, and lib/collision's mesh penetration for everything else.
#include "contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "tcc/collision/penetration.h"
#include "tcc/collision/triangle_bvh.h"

namespace tcc::runtime {

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kNeighbourMargin = 0.05;  // m: neighbour lists cover this much motion

struct Aabb {
  Vec3 min = Vec3::Constant(1e300), max = Vec3::Constant(-1e300);
  bool empty() const { return min.x() > max.x(); }
  void Add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool Overlaps(const Aabb& o, double margin) const {
    return !empty() && !o.empty() && (min.array() - margin <= o.max.array()).all() &&
           (o.min.array() <= max.array() + margin).all();
  }
};

Aabb Transformed(const Aabb& local, const Pose& pose) {
  Aabb out;
  if (local.empty()) return out;
  for (int i = 0; i < 8; ++i) {
    Vec3 c((i & 1) ? local.max.x() : local.min.x(), (i & 2) ? local.max.y() : local.min.y(),
           (i & 4) ? local.max.z() : local.min.z());
    out.Add(pose.Apply(c));
  }
  return out;
}

Aabb LocalAabb(const ContactBody& b) {
  Aabb box;
  if (b.mesh) {
    for (const Vec3& v : b.mesh->vertices) box.Add(v);
  }
  for (const CylinderGeom& c : b.cylinders) {
    double r = c.radius + (c.hole ? c.chamfer : 0);
    for (int i = 0; i < 8; ++i) {
      Vec3 p((i & 1) ? r : -r, (i & 2) ? r : -r, (i & 4) ? c.z1 : c.z0);
      box.Add(c.frame.Apply(p));
    }
  }
  return box;
}

}  // namespace

CylinderGeom CylinderOf(const bundle::Part& part, const bundle::Cylinder& c,
                        const ContactParams& params) {
  CylinderGeom g;
  auto f = part.features.find(c.feature);
  if (f != part.features.end()) g.frame = f->second;
  g.radius = c.radius;
  g.z0 = c.z_min;
  g.z1 = c.z_max;
  g.hole = c.hole;
  g.blind = c.blind;
  g.chamfer = c.hole ? (c.chamfer >= 0 ? c.chamfer : params.chamfer) : 0;
  return g;
}

MatingResult MateCylinders(const CylinderGeom& peg, const Pose& peg_body, const CylinderGeom& hole,
                           const Pose& hole_body, const ContactParams& params) {
  MatingResult out;
  const Pose hw = hole_body * hole.frame;
  const Pose hinv = hw.Inverse();
  const Pose pw = peg_body * peg.frame;
  const Vec3 e0 = hinv.Apply(pw.Apply(Vec3(0, 0, peg.z0)));
  const Vec3 e1 = hinv.Apply(pw.Apply(Vec3(0, 0, peg.z1)));
  const Vec3 d = e1 - e0;
  const double len = d.norm();
  if (len < 1e-9 || std::abs(d.z()) / len < params.align_cos) return out;
  const double zlo = std::min(e0.z(), e1.z()), zhi = std::max(e0.z(), e1.z());
  const double b0 = hole.z0, b1 = hole.z1, w = hole.chamfer;
  const double rp = peg.radius, rh = hole.radius;
  if (zhi < b0 - params.capture_margin || zlo > b1 + params.capture_margin) return out;
  auto axis_at = [&](double z) -> Vec3 { return e0 + (z - e0.z()) / d.z() * d; };
  auto lateral = [&](double z) -> Vec3 {
    Vec3 p = axis_at(z);
    return Vec3(p.x(), p.y(), 0);
  };
  const double reach = rh + w + rp + params.capture_margin;
  const Vec3 mid = lateral(std::clamp(0.5 * (b0 + b1), zlo, zhi));
  if (lateral(std::clamp(b0, zlo, zhi)).norm() > reach &&
      lateral(std::clamp(b1, zlo, zhi)).norm() > reach && mid.norm() > reach) {
    return out;
  }
  out.active = true;
  out.off_axis = std::max(Vec3(e0.x(), e0.y(), 0).norm(), Vec3(e1.x(), e1.y(), 0).norm());
  out.clearance = rh - rp;
  out.entered = zhi > b0 && zlo < b1;
  out.axis = hw.rotation * Vec3::UnitZ();
  std::vector<ContactPoint> pts;
  auto add = [&](const Vec3& p, const Vec3& n, double depth, int id) {
    pts.push_back(ContactPoint{hw.Apply(p), hw.rotation * n, depth, -1, id});
  };
  bool face = false;
  struct End {
    double b, s;
    bool open;
    int id;
  } ends[] = {{b0, 1, true, 0}, {b1, -1, !hole.blind, 1}};
  for (const End& end : ends) {
    if (!end.open) continue;
    const double x = end.s * ((end.s > 0 ? zhi : zlo) - end.b);
    const bool crossing = end.s * ((end.s > 0 ? zlo : zhi) - end.b) < 0;
    if (x <= 0 || !crossing) continue;
    const Vec3 e = lateral(end.b);
    const double em = e.norm();
    const Vec3 ehat = em > 1e-9 ? Vec3(e / em) : Vec3::Zero();
    if (em + rp > rh + w + 1e-12) {
      face = true;
      add(axis_at(end.b), Vec3(0, 0, -end.s), x, end.id * 10);
      continue;
    }
    if (x >= w && rp < rh) continue;  // inside the bore: the walls below
    const double interference = em + rp - (rh + w - x);
    if (interference > 0) {
      Vec3 n =
          em > 1e-9 ? Vec3(Vec3(-ehat.x(), -ehat.y(), -end.s).normalized()) : Vec3(0, 0, -end.s);
      add(axis_at(end.b) + rp * ehat, n, interference / kSqrt2, end.id * 10 + 1);
    }
  }
  if (!face && rp < rh) {
    const double za = std::max(zlo, b0 + w);
    const double zb = std::min(zhi, b1 - (hole.blind ? 0.0 : w));
    if (za < zb) {
      out.engaged = zb - za;
      const double zs[2] = {za, zb};
      for (int k = 0; k < 2; ++k) {
        const Vec3 e = lateral(zs[k]);
        const double em = e.norm();
        const double interference = em + rp - rh;
        if (interference > 0 && em > 1e-9) {
          add(axis_at(zs[k]) + rp * e / em, -e / em, interference, 20 + k);
        }
      }
    }
    if (hole.blind && zhi > b1 && zlo < b1) add(axis_at(b1), Vec3(0, 0, -1), zhi - b1, 30);
  }
  out.points = std::move(pts);
  return out;
}

std::optional<double> PegDepth(const CylinderGeom& peg, const Pose& peg_body,
                               const CylinderGeom& hole, const Pose& hole_body,
                               const ContactParams& params) {
  const Pose hinv = (hole_body * hole.frame).Inverse();
  const Pose pw = peg_body * peg.frame;
  const Vec3 e0 = hinv.Apply(pw.Apply(Vec3(0, 0, peg.z0)));
  const Vec3 e1 = hinv.Apply(pw.Apply(Vec3(0, 0, peg.z1)));
  const Vec3 d = e1 - e0;
  if (d.norm() < 1e-9 || std::abs(d.z()) / d.norm() < params.align_cos) return std::nullopt;
  const Vec3 tip = e0.z() > e1.z() ? e0 : e1;
  if (Vec3(tip.x(), tip.y(), 0).norm() > hole.radius + hole.chamfer + params.capture_margin)
    return std::nullopt;
  if (tip.z() < hole.z0 - 0.01 || tip.z() > hole.z1 + params.capture_margin) return std::nullopt;
  return tip.z() - hole.z0;
}

struct ContactModel::Impl {
  std::vector<ContactBody> bodies;
  ContactParams params;
  std::vector<Pose> poses;
  std::vector<Aabb> local, world;
  // Per body; null without a mesh. Bodies with the same mesh share one (the cache's).
  std::vector<std::shared_ptr<const collision::CollisionMesh>> meshes;
  // Remembers which pairs are apart, so that most steps skip the exact penetration test.
  collision::PenetrationMemo memo;
  // Per moving body (the held part, the tool): the contacts' depths last cycle and this one,
  // for the dampers, and the bodies near its AABB when its list was built.
  struct Moving {
    std::map<long, double> prev_depth, next_depth;
    bool list_valid = false;
    Vec3 list_position = Vec3::Zero();
    std::vector<int> neighbours;
  };
  std::map<int, Moving> movers;
  Moving* current = nullptr;  // the one Compute works for
  size_t narrow_calls = 0;

  void BuildNeighbours(int moving, const Aabb& box) {
    Moving& mv = movers[moving];
    mv.neighbours.clear();
    for (int j = 0; j < static_cast<int>(bodies.size()); ++j) {
      if (j != moving && !bodies[j].tool && box.Overlaps(world[j], kNeighbourMargin))
        mv.neighbours.push_back(j);
    }
    mv.list_valid = true;
    mv.list_position = poses[moving].position;
  }

  bool record = true;  // false: a trial pose, which neither uses nor keeps the history

  double Force(long key, double depth, double dt) {
    if (!record) return std::max(0.0, params.stiffness * depth);
    auto it = current->prev_depth.find(key);
    double rate = it == current->prev_depth.end() ? 0 : (depth - it->second) / dt;
    current->next_depth[key] = depth;
    return std::max(0.0, params.stiffness * depth + params.damping * rate);
  }

  // Adds one analytic pair's forces; `sign` is -1 when the moving body holds the hole.
  void AddMating(const MatingResult& m, int other, int pair, double sign, const Vec3& velocity,
                 const Vec3& ref, double dt, const Vec3& applied_torque, ContactResult* out) {
    double normal_sum = 0;
    for (const ContactPoint& p : m.points) {
      long key = (static_cast<long>(other) << 20) | (pair << 8) | p.id;
      double f = Force(key, p.depth, dt);
      Vec3 force = sign * f * p.normal;
      out->force += force;
      out->torque += (p.point - ref).cross(force);
      out->max_depth = std::max(out->max_depth, p.depth);
      out->touching = true;
      out->stiffness += params.stiffness * p.normal * p.normal.transpose();
      if ((p.id % 10) == 1 || p.id == 20 || p.id == 21) normal_sum += f;
    }
    // The tool's torque across the axis (the dither) tilts the peg until the walls stop it;
    // beyond the compliance's share the walls take it as a couple: N at each end of the
    // engaged length. Short engagements press hardest: the entry spike of an insertion.
    const Vec3 across = applied_torque - applied_torque.dot(m.axis) * m.axis;
    if (m.engaged > 0 && m.clearance > 0 && across.norm() > 0) {
      const double compliance = params.tool_rotational_stiffness * 2 * m.clearance / m.engaged;
      const double taken = std::max(0.0, across.norm() - compliance);
      if (taken > 0) {
        normal_sum += 2 * taken / m.engaged;
        out->wall_torque += across * (taken / across.norm());
        out->torque -= across * (taken / across.norm());  // the walls push back on the peg
        out->touching = true;
      }
    }
    out->wall_normal += normal_sum;
    double drag = params.friction * normal_sum;
    if (drag > 0) {
      double v_axial = sign * velocity.dot(m.axis);  // the peg's velocity along the hole axis
      const double u = std::tanh(v_axial / params.slip_velocity);
      out->force += -sign * drag * u * m.axis;
      out->friction_slope +=
          (drag / params.slip_velocity) * (1 - u * u) * m.axis * m.axis.transpose();
      out->touching = true;
    }
    out->mated = true;
    out->engaged = std::max(out->engaged, m.engaged);
    if (m.entered && m.clearance < params.loose_clearance) out->tight_entry = true;
  }

  // The region of an active bore: the analytic model owns the contacts inside it.
  struct Bore {
    Pose frame;  // world; z along the hole
    double radius = 0, z0 = 0, z1 = 0;
  };

  bool Analytic(int moving, int j, const Vec3& velocity, const Vec3& ref, double dt,
                const Vec3& applied_torque, ContactResult* out, std::vector<Bore>* bores,
                bool* mesh_needed) {
    bool any = false;
    int pair = 0;
    for (const CylinderGeom& a : bodies[moving].cylinders) {
      for (const CylinderGeom& b : bodies[j].cylinders) {
        ++pair;
        if (a.hole == b.hole) continue;
        MatingResult m = a.hole ? MateCylinders(b, poses[j], a, poses[moving], params)
                                : MateCylinders(a, poses[moving], b, poses[j], params);
        if (!m.active) continue;
        any = true;
        AddMating(m, j, pair, a.hole ? -1.0 : 1.0, velocity, ref, dt, applied_torque, out);
        const CylinderGeom& h = a.hole ? a : b;
        // The moving body is a shaft no wider than the bore it is in: its mesh can touch the
        // hole's part only where the analytic model already does (the bore's walls, bottom).
        if (!a.hole && a.extent + m.off_axis < h.radius + h.chamfer) *mesh_needed = false;
        // Radially the bore's own surface (the meshes' facets lie within 0.1 mm of it), so that
        // a collar or a head resting on the entry face is the meshes'; along the axis the
        // capture margin, deeper than any contact's penetration at the bottom.
        constexpr double kFacets = 1e-4;
        bores->push_back(Bore{(a.hole ? poses[moving] : poses[j]) * h.frame,
                              h.radius + h.chamfer + kFacets, h.z0 - params.capture_margin,
                              h.z1 + params.capture_margin});
      }
    }
    return any;
  }

  // The meshes' contact, except where an active bore's analytic model already accounts for it
  // (the walls and the bottom, which the meshes resolve too coarsely): a collar, a shoulder, a
  // head or whatever closes a through hole still stops the part.
  void Mesh(int moving, int j, const Vec3& ref, double dt, const std::vector<Bore>& bores,
            ContactResult* out) {
    if (!meshes[moving] || !meshes[j]) return;
    ++narrow_calls;
    uint64_t pair = static_cast<uint64_t>(moving) << 32 | static_cast<uint32_t>(j);
    std::optional<collision::Penetration> p =
        memo.Query(pair, *meshes[moving], poses[moving], *meshes[j], poses[j]);
    if (!p) return;
    for (const Bore& b : bores) {
      Vec3 local = b.frame.Inverse().Apply(p->point);
      if (std::hypot(local.x(), local.y()) < b.radius && local.z() > b.z0 && local.z() < b.z1)
        return;
    }
    double depth = std::max(p->depth, 1e-7);
    // The normal points from the first mesh (the moving one) into the second.
    Vec3 force = -Force(static_cast<long>(j) << 20 | 0xff, depth, dt) * p->normal;
    out->force += force;
    out->torque += (p->point - ref).cross(force);
    Vec3 n = p->normal.normalized();
    out->stiffness += params.stiffness * n * n.transpose();
    out->max_depth = std::max(out->max_depth, depth);
    out->touching = true;
  }
};

ContactModel::ContactModel(std::vector<ContactBody> bodies, const ContactParams& params)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.bodies = std::move(bodies);
  m.params = params;
  size_t n = m.bodies.size();
  m.poses.assign(n, Pose{});
  m.local.resize(n);
  m.world.resize(n);
  m.meshes.resize(n);
  for (size_t i = 0; i < n; ++i) {
    m.local[i] = LocalAabb(m.bodies[i]);
    m.world[i] = m.local[i];
    const model::Mesh* mesh = m.bodies[i].mesh;
    if (!mesh || mesh->triangles.empty()) continue;
    m.meshes[i] = collision::MeshCache::Shared().Get(*mesh);
    for (CylinderGeom& c : m.bodies[i].cylinders) {
      if (c.hole) continue;
      const Pose inv = c.frame.Inverse();
      double reach = 0;
      for (const Vec3& v : mesh->vertices) {
        const Vec3 local = inv.Apply(v);
        reach = std::max(reach, std::hypot(local.x(), local.y()));
      }
      c.extent = reach;
    }
  }
}

ContactModel::~ContactModel() = default;

void ContactModel::SetPose(int body, const Pose& pose) {
  Impl& m = *impl_;
  m.poses[body] = pose;
  m.world[body] = Transformed(m.local[body], pose);
  if (!m.movers.count(body)) {
    for (auto& [b, mv] : m.movers) mv.list_valid = false;  // a static body moved: rebuild lists
  }
}

const Pose& ContactModel::pose(int body) const { return impl_->poses[body]; }
const std::string& ContactModel::name(int body) const { return impl_->bodies[body].name; }
int ContactModel::size() const { return static_cast<int>(impl_->bodies.size()); }
size_t ContactModel::narrow_phase_calls() const { return impl_->narrow_calls; }
size_t ContactModel::penetration_tests() const { return impl_->memo.stats().penetrations; }

double ContactModel::Bottom(int body) const {
  const Impl& m = *impl_;
  const Aabb& box = m.world[body];
  if (box.empty()) return std::numeric_limits<double>::infinity();
  const model::Mesh* mesh = m.bodies[body].mesh;
  if (box.min.z() > 0 || !mesh) return box.min.z();  // the box is exact enough above the table
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& v : mesh->vertices) lowest = std::min(lowest, m.poses[body].Apply(v).z());
  return lowest;
}

bool ContactModel::Inside(int body, const Vec3& point) const {
  const Impl& m = *impl_;
  if (!m.meshes[body]) return false;
  return collision::ContainsPoint(m.meshes[body]->bvh(), m.poses[body].Inverse().Apply(point));
}

bool ContactModel::MeshTouches(int body) {
  Impl& m = *impl_;
  if (!m.meshes[body]) return false;
  for (int j = 0; j < size(); ++j) {
    if (j == body || m.bodies[j].tool || !m.meshes[j] || !m.world[body].Overlaps(m.world[j], 1e-3))
      continue;
    ++m.narrow_calls;
    uint64_t pair = static_cast<uint64_t>(body) << 32 | static_cast<uint32_t>(j);
    if (m.memo.Query(pair, *m.meshes[body], m.poses[body], *m.meshes[j], m.poses[j])) return true;
  }
  return false;
}

bool ContactModel::HasMesh(int body) const { return impl_->meshes[body] != nullptr; }

void ContactModel::ResetHistory() {
  for (auto& [b, mv] : impl_->movers) {
    mv.prev_depth.clear();
    mv.next_depth.clear();
  }
}

ContactResult ContactModel::Compute(int moving, const Vec3& velocity, const Vec3& ref, double dt,
                                    const Vec3& applied_torque, int ignore, bool record) {
  Impl& m = *impl_;
  ContactResult out;
  const Aabb box = Transformed(m.local[moving], m.poses[moving]);
  if (box.empty()) return out;
  Impl::Moving& mv = m.movers[moving];
  if (!mv.list_valid ||
      (m.poses[moving].position - mv.list_position).norm() > kNeighbourMargin / 2) {
    m.BuildNeighbours(moving, box);
  }
  m.current = &mv;
  m.record = record;
  if (record) mv.next_depth.clear();
  for (int j : mv.neighbours) {
    if (j == ignore || !box.Overlaps(m.world[j], 1e-3)) continue;
    size_t before = out.others.size();
    bool touching_before = out.touching;
    out.touching = false;
    std::vector<Impl::Bore> bores;
    bool mesh_needed = true;
    m.Analytic(moving, j, velocity, ref, dt, applied_torque, &out, &bores, &mesh_needed);
    if (mesh_needed) m.Mesh(moving, j, ref, dt, bores, &out);
    if (out.touching && out.others.size() == before) out.others.push_back(j);
    out.touching |= touching_before;
  }
  if (record) mv.prev_depth.swap(mv.next_depth);
  return out;
}

}  // namespace tcc::runtime
