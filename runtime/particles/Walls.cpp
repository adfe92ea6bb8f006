// Walls: creation, kinematics (PHYSICS.md §2.4) and shared-node partners for end contacts (§3.2).
#include "particles/Walls.h"

#include <cmath>

namespace vbox {

void Walls::derive(WallSegment &w) {
  double dx = w.x2 - w.x1, dy = w.y2 - w.y1;
  w.len = std::sqrt(dx * dx + dy * dy);
  w.ex = dx / w.len;
  w.ey = dy / w.len;
}

bool Walls::create(int32_t id, double x1, double y1, double x2, double y2, double kn, double ks,
                   double fric) {
  if (find(id) >= 0 || (x1 == x2 && y1 == y2))
    return false;
  WallSegment w{};
  w.x1 = x1;
  w.y1 = y1;
  w.x2 = x2;
  w.y2 = y2;
  w.kn = kn;
  w.ks = ks;
  w.fric = fric;
  derive(w);
  segs_.push_back(w);
  ids_.push_back(id);
  travelled_.push_back(0.0);
  movedX_.push_back(0.0);
  movedY_.push_back(0.0);
  builtX1_.push_back(x1);
  builtY1_.push_back(y1);
  linkPartners();
  return true;
}

int32_t Walls::find(int32_t id) const {
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (ids_[i] == id)
      return static_cast<int32_t>(i);
  return -1;
}

WallSegment Walls::advanced(const WallSegment &w, double dt) {
  WallSegment moved = w;
  if (w.vx == 0.0 && w.vy == 0.0)
    return moved;
  moved.x1 += w.vx * dt;
  moved.y1 += w.vy * dt;
  moved.x2 += w.vx * dt;
  moved.y2 += w.vy * dt;
  return moved;
}

void Walls::advance(double dt) {
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    WallSegment &w = segs_[i];
    if (w.vx == 0.0 && w.vy == 0.0)
      continue;
    w = advanced(w, dt);
    travelled_[i] += std::sqrt(w.vx * w.vx + w.vy * w.vy) * dt;
    movedX_[i] += w.vx * dt;
    movedY_[i] += w.vy * dt;
  }
}

void Walls::linkPartners() {
  // Nodes closer than a millionth of the shorter wall count as one joint.
  auto same = [](double ax, double ay, double bx, double by, double tol) {
    return std::fabs(ax - bx) <= tol && std::fabs(ay - by) <= tol;
  };
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    WallSegment &w = segs_[i];
    w.partner1 = w.partner2 = -1;
    for (std::size_t j = 0; j < segs_.size(); ++j) {
      if (i == j)
        continue;
      const WallSegment &o = segs_[j];
      double tol = 1e-6 * std::fmin(w.len, o.len);
      if (w.partner1 < 0 && (same(w.x1, w.y1, o.x1, o.y1, tol) || same(w.x1, w.y1, o.x2, o.y2, tol)))
        w.partner1 = static_cast<int32_t>(j);
      if (w.partner2 < 0 && (same(w.x2, w.y2, o.x1, o.y1, tol) || same(w.x2, w.y2, o.x2, o.y2, tol)))
        w.partner2 = static_cast<int32_t>(j);
    }
  }
}

double Walls::maxDisplacementSinceBuild() const {
  double worst = 0.0;
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    double dx = segs_[i].x1 - builtX1_[i], dy = segs_[i].y1 - builtY1_[i];
    worst = std::fmax(worst, std::sqrt(dx * dx + dy * dy));
  }
  return worst;
}

void Walls::markBuilt() {
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    builtX1_[i] = segs_[i].x1;
    builtY1_[i] = segs_[i].y1;
  }
}

bool Walls::restore(std::vector<WallSegment> segments, std::vector<int32_t> ids,
                    std::vector<double> travelled, std::vector<double> builtX1,
                    std::vector<double> builtY1, std::vector<double> movedX,
                    std::vector<double> movedY) {
  std::size_t n = segments.size();
  if (ids.size() != n || travelled.size() != n || builtX1.size() != n || builtY1.size() != n ||
      movedX.size() != n || movedY.size() != n)
    return false;
  segs_ = std::move(segments);
  ids_ = std::move(ids);
  travelled_ = std::move(travelled);
  builtX1_ = std::move(builtX1);
  builtY1_ = std::move(builtY1);
  movedX_ = std::move(movedX);
  movedY_ = std::move(movedY);
  return true;
}

} // namespace vbox
