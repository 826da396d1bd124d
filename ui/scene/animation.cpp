#include "ui/scene/animation.h"

#include "core/model/rotation.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace mw::ui {
namespace {

constexpr double kInsertBase = 1.2; // seconds per part, plus its path length at kSpeed
constexpr double kSpeed = 250.0;    // mm per second
constexpr double kScrewTime = 0.45; // seconds per screw
constexpr double kLidTime = 1.2;    // closing the lids
constexpr float kScrewLead = 25.0f; // mm a screw starts above its hole

double smooth(double u) { return u * u * (3.0 - 2.0 * u); }

double pathLength(const std::vector<Vec3>& path) {
  double l = 0;
  for (size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

} // namespace

int AssemblyTimeline::stepAt(double t) const {
  for (size_t i = 0; i < steps.size(); ++i)
    if (t >= steps[i].start && t < steps[i].end) return int(i);
  return -1;
}

std::string faceName(const Enclosure& e, int face) {
  if (face < 0 || size_t(face) >= e.faces().size()) return "outside";
  const Vec3 n = e.faces()[size_t(face)].normal;
  if (n.z() > 0.9) return "top";
  if (n.z() < -0.9) return "bottom";
  if (n.x() > 0.9) return "right";
  if (n.x() < -0.9) return "left";
  if (n.y() < -0.9) return "front";
  if (n.y() > 0.9) return "back";
  return "lid " + std::to_string(face);
}

int entryLid(const Enclosure& e, const std::vector<Vec3>& path) {
  if (path.size() < 2) return -1;
  const Vec3 d = path[1] - path[0];
  if (d.norm() < 1e-9) return -1;
  int best = -1;
  double score = -2;
  for (int f : e.lidFaces()) {
    const double s = -e.faces()[size_t(f)].normal.dot(d.normalized());
    if (s > score) {
      score = s;
      best = f;
    }
  }
  return best;
}

AssemblyTimeline buildTimeline(const Device& device, const Design& design) {
  AssemblyTimeline tl;
  double t = 0;
  for (const Placement& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size()) continue;
    const Component& c = device.components[size_t(p.component)];
    AnimStep s;
    s.kind = AnimStep::Insert;
    s.component = p.component;
    s.start = t;
    s.end = t + kInsertBase + pathLength(p.path) / kSpeed;
    const int lid = entryLid(device.enclosure, p.path);
    s.text = "Insert " + (c.name.empty() ? c.id : c.name) + " from the " + faceName(device.enclosure, lid) +
             (lid >= 0 && faceName(device.enclosure, lid).rfind("lid", 0) == 0 ? "" : " lid");
    if (c.slide) s.text += ", then slide it into place";
    t = s.end;
    tl.steps.push_back(std::move(s));
    if (!c.fasteners.empty()) {
      AnimStep f;
      f.kind = AnimStep::Screws;
      f.component = p.component;
      f.start = t;
      f.end = t + kScrewTime * double(c.fasteners.size());
      const size_t n = c.fasteners.size();
      f.text = "Drive " + std::to_string(n) + (n == 1 ? " screw" : " screws") + " into " +
               (c.name.empty() ? c.id : c.name);
      t = f.end;
      tl.steps.push_back(std::move(f));
    }
  }
  AnimStep lids;
  lids.kind = AnimStep::CloseLids;
  lids.start = t;
  lids.end = t + kLidTime;
  const auto lf = device.enclosure.lidFaces();
  if (lf.size() == 1)
    lids.text = "Close the " + faceName(device.enclosure, lf[0]) + " lid";
  else
    lids.text = "Close the " + std::to_string(lf.size()) + " lids";
  tl.steps.push_back(lids);
  tl.duration = lids.end;
  return tl;
}

void AnimationState::advance(const AssemblyTimeline& tl, double dt) {
  if (!playing) return;
  time += dt * double(speed);
  if (time >= tl.duration) {
    time = tl.duration;
    playing = false;
  }
}

Vec3 alongPath(const std::vector<Vec3>& path, double u) {
  if (path.empty()) return Vec3::Zero();
  if (path.size() == 1) return path[0];
  const double total = pathLength(path);
  if (total <= 0) return path.back();
  double want = std::clamp(u, 0.0, 1.0) * total;
  for (size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (want <= seg && seg > 0) return path[i - 1] + (want / seg) * (path[i] - path[i - 1]);
    want -= seg;
  }
  return path.back();
}

void resetPose(Scene& scene) {
  for (auto& it : scene.items) {
    it.transform = glm::mat4(1.0f);
    // refreshHighlights decides which sweeps and corridors show
    it.visible = it.role != ItemRole::Sweep && it.role != ItemRole::Corridor;
  }
  for (auto& p : scene.paths) (void)p;
  ++scene.revision;
}

void poseScene(Scene& scene, const Device& device, const Design& design, const AssemblyTimeline& tl,
               double time, float explode) {
  // Per component: insertion step, screw step.
  std::map<int, const AnimStep*> insert, screws;
  const AnimStep* lids = nullptr;
  for (const auto& s : tl.steps) {
    if (s.kind == AnimStep::Insert)
      insert[s.component] = &s;
    else if (s.kind == AnimStep::Screws)
      screws[s.component] = &s;
    else
      lids = &s;
  }
  const Aabb eb = device.enclosure.bounds();
  const glm::vec3 centre = toGlm(0.5 * (eb.lo + eb.hi));
  std::map<int, glm::vec3> offset;
  std::map<int, bool> shown;
  for (const Placement& p : design.placements) {
    auto it = insert.find(p.component);
    if (it == insert.end()) continue;
    const AnimStep& s = *it->second;
    glm::vec3 off(0.0f);
    bool vis = time >= s.start;
    if (time < s.end && vis) {
      const double u = smooth((time - s.start) / std::max(1e-9, s.end - s.start));
      off = toGlm(alongPath(p.path, u) - p.position);
    }
    if (explode > 0.0f) off += explode * (toGlm(p.position) - centre);
    offset[p.component] = off;
    shown[p.component] = vis;
  }
  for (auto& it : scene.items) {
    if (it.owner < 0) {
      if (it.role == ItemRole::Enclosure) {
        float a = 0.22f;
        if (lids && time > lids->start) {
          const float u = float(std::clamp((time - lids->start) / (lids->end - lids->start), 0.0, 1.0));
          a = 0.22f + 0.38f * u;
        }
        it.color.a = a;
      }
      continue;
    }
    // The final layout's sweeps and corridors do not move with the animation.
    if (it.role == ItemRole::Sweep || it.role == ItemRole::Corridor) {
      it.visible = false;
      continue;
    }
    if (it.role == ItemRole::Mount) { // printed with the enclosure: always there
      it.visible = true;
      it.transform = glm::mat4(1.0f);
      continue;
    }
    const glm::vec3 off = offset.count(it.owner) ? offset[it.owner] : glm::vec3(0.0f);
    bool vis = shown.count(it.owner) ? shown[it.owner] : true;
    glm::vec3 extra(0.0f);
    if (it.role == ItemRole::Fastener) {
      auto sc = screws.find(it.owner);
      if (sc != screws.end()) {
        const AnimStep& s = *sc->second;
        const Component& c = device.components[size_t(it.owner)];
        const double per = (s.end - s.start) / double(std::max<size_t>(1, c.fasteners.size()));
        const double t0 = s.start + per * it.sub;
        vis = vis && time >= t0;
        const float u = float(std::clamp((time - t0) / per, 0.0, 1.0));
        const glm::vec3 d = glm::length(it.b - it.a) > 0 ? glm::normalize(it.b - it.a) : glm::vec3(0, 0, -1);
        extra = -d * (1.0f - u) * kScrewLead;
      }
    }
    it.visible = vis;
    it.transform = glm::translate(glm::mat4(1.0f), off + extra);
  }
  ++scene.revision;
}

} // namespace mw::ui
