// SPDX-License-Identifier: MIT
#include "explore/touch_guide.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/units.h"
#include "shape/superquadric.h"

namespace hx::explore {

namespace {

/// The hand comes in at this pitch, as the simulated person's and the paper's did.
constexpr double kApproachPitchRad = 40.0 * std::numbers::pi / 180.0;

/// The outward normal of the fitted shape at p: the gradient of the radial distance to its
/// nearest primitive, by central differences.
Vector3 extentNormal(const shape::ShapeFit& fit, const Vector3& p) {
  const shape::Primitive* nearest = nullptr;
  double best = 1e300;
  for (const shape::Primitive& primitive : fit.primitives) {
    if (primitive.cavity) continue;
    const double d = std::abs(primitive.distance(p));
    if (d < best) best = d, nearest = &primitive;
  }
  if (nearest == nullptr) return Vector3::UnitZ();
  const shape::Superquadric sq = nearest->superquadric();
  constexpr double kStep_m = 1e-4;
  Vector3 gradient;
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3 step = kStep_m * Vector3::Unit(axis);
    gradient[axis] = shape::radialDistance(sq, p + step) - shape::radialDistance(sq, p - step);
  }
  return gradient.norm() > 0.0 ? Vector3(gradient.normalized()) : Vector3::UnitZ();
}

std::string millimetres(double metres) {
  std::ostringstream text;
  text.precision(1);
  text << std::fixed << mToMm(metres) << " mm";
  return text.str();
}

}  // namespace

Vector3 HandReach::wristFor(const Vector3& p_world, const Vector3& from) const {
  return p_world + wrist_distance_m *
                       (std::cos(kApproachPitchRad) * from + std::sin(kApproachPitchRad) * Vector3::UnitZ());
}

double HandReach::wristInsidePx(const Vector3& p_wrist_world) const {
  const Vector3 p_left = T_world_left.inverse() * p_wrist_world;
  const auto uv_left = rig.left.project(p_left);
  const auto uv_right = rig.right.project(rig.T_right_left * p_left);
  if (!uv_left || !uv_right) return -std::numeric_limits<double>::infinity();
  return std::min(rig.left.insideBy(*uv_left), rig.right.insideBy(*uv_right));
}

std::optional<Vector3> HandReach::approachFrom(const Vector3& p_world, const Vector3& normal_world) const {
  Vector3 facing(normal_world.x(), normal_world.y(), 0.0);
  facing = facing.norm() > 0.3 ? Vector3(facing.normalized()) : Vector3::UnitX();
  const Vector3 left_world = T_world_left.translation();
  const Vector3 right_world = T_world_left * (rig.T_right_left.inverse().translation());
  const double hides = std::cos(degToRad(forearm_hides_deg));
  // A band near an image's edge is soon lost (most lost frames of the 3D sessions were within
  // 40 px of one), so a further turn is worth it when it brings the wrist this much further in.
  constexpr double kWorthTurning_px = 20.0;
  std::optional<Vector3> best;
  double best_inside_px = -std::numeric_limits<double>::infinity();
  for (const double turn_deg : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0}) {
    const Vector3 from = Eigen::AngleAxisd(degToRad(turn_deg), Vector3::UnitZ()) * facing;
    const Vector3 p_wrist = wristFor(p_world, from);
    // The forearm runs on from the wrist away from the fingertip.
    const Vector3 forearm = (p_wrist - p_world).normalized();
    const auto hidden = [&](const Vector3& camera) {
      return (camera - p_wrist).normalized().dot(forearm) > hides;
    };
    if (hidden(left_world) || hidden(right_world)) continue;
    const double inside_px = wristInsidePx(p_wrist);
    if (!best || inside_px > best_inside_px + kWorthTurning_px) best = from, best_inside_px = inside_px;
  }
  return best;
}

std::string HandReach::whyNot(const Vector3& p_world, const Vector3& normal_world,
                              const std::optional<Transform3>& T_world_wrist) const {
  if (p_world.z() < table_clearance_m) return "too close to the table";
  if (normal_world.z() < lowest_normal_z) return "the surface faces down";
  const std::optional<Vector3> from = approachFrom(p_world, normal_world);
  if (!from) return "the forearm would hide the band from the cameras";
  const Vector3 p_wrist_world = wristFor(p_world, *from);
  if (T_world_wrist && (p_wrist_world - T_world_wrist->translation()).norm() > arm_reach_m)
    return "beyond an arm's reach";
  if (wristInsidePx(p_wrist_world) < image_margin_px) return "the band would leave the cameras' view";
  return {};
}

TouchGuide::TouchGuide(const hand::HandModel& model, HandReach reach, const TouchGuideOptions& options)
    : reach_(std::move(reach)), options_(options), surface_(model, options.surface) {}

void TouchGuide::fitExtent(const ExplorationSession& session) {
  const std::vector<ContactPoint>& contacts = session.contacts();
  if (contacts.size() < options_.min_contacts_for_extent) return;
  if (spread_ && static_cast<double>(contacts.size()) <
                     (1.0 + options_.refit_growth) * static_cast<double>(contacts_at_fit_))
    return;
  std::vector<Vector3> points;
  points.reserve(contacts.size());
  Vector3 mean = Vector3::Zero();
  for (const ContactPoint& contact : contacts) {
    points.push_back(contact.p_world);
    mean += contact.p_world / static_cast<double>(contacts.size());
  }
  // One ring, or one face, fixes no solid: its thinnest spread must be a real one.
  Matrix3 scatter = Matrix3::Zero();
  for (const Vector3& p : points)
    scatter += (p - mean) * (p - mean).transpose() / static_cast<double>(points.size());
  spread_ = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Matrix3>(scatter).eigenvalues()[0])) >=
            options_.min_extent_spread_m;
  contacts_at_fit_ = contacts.size();
  if (!spread_ || !options_.extent_candidates) return;
  shape::ShapeFitOptions fit_options;
  fit_options.support = shape::HalfSpace{Vector3::UnitZ(), 0.0};
  fit_options.previous = extent_;
  try {
    extent_ = shape::fitShape(points, shape::ShapeKind::kSuperquadric, fit_options);
  } catch (const std::invalid_argument&) {
    // Coplanar contacts (one face touched): the edge's candidates stand in until they are not.
  }
}

void TouchGuide::placeCandidates(const ExplorationSession& session) {
  candidates_.clear();
  const std::vector<ContactPoint>& contacts = session.contacts();
  if (extent_ && options_.extent_candidates) {
    for (const Vector3& p : extent_->outerSurfaceSamples(options_.extent_samples, 1))
      candidates_.push_back({p, extentNormal(*extent_, p), std::nullopt});
  }
  // The edge of what is known: beside the contacts, along their surface (square to the mean's
  // gradient), where the surface surely goes on, known or not.
  const surface::GpSurface& gp = surface_.surface();
  const std::size_t stride = std::max<std::size_t>(1, contacts.size() / options_.edge_contacts);
  for (std::size_t i = 0; i < contacts.size(); i += stride) {
    const Vector3& p = contacts[i].p_world;
    constexpr double kStep_m = 0.002;
    Vector3 gradient;
    for (int axis = 0; axis < 3; ++axis)
      gradient[axis] = gp.predict(p + kStep_m * Vector3::Unit(axis)).mean_m -
                       gp.predict(p - kStep_m * Vector3::Unit(axis)).mean_m;
    if (!gradient.allFinite() || gradient.norm() < 1e-9) continue;
    const Vector3 normal = gradient.normalized();
    const Vector3 u =
        (std::abs(normal.z()) < 0.9 ? Vector3::UnitZ() : Vector3::UnitX()).cross(normal).normalized();
    const Vector3 v = normal.cross(u);
    for (const Vector3& side : {u, Vector3(-u), v, Vector3(-v)})
      candidates_.push_back({p + options_.edge_offset_m * side, normal,
                             p + (options_.edge_offset_m + options_.beyond_offset_m) * side});
  }
}

bool TouchGuide::askedBefore(const Vector3& p_world) const {
  // Asked for, and touched at least once since: the person had their chance there. Asked again
  // before any touch (a window asks every second), the advice stands.
  return std::any_of(asked_.begin(), asked_.end(), [&](const AskedPlace& asked) {
    return touches_ > asked.touches && (asked.p_world - p_world).norm() < options_.ask_once_within_m;
  });
}

const TouchAdvice& TouchGuide::update(const ExplorationSession& session) {
  surface_.update(session);
  touches_ = session.counters().touches;
  advice_ = {};
  const std::vector<ContactPoint>& contacts = session.contacts();
  if (contacts.empty()) {
    candidates_.clear();
    advice_.text = "Touch the object anywhere";
    return advice_;
  }
  fitExtent(session);
  placeCandidates(session);
  const std::optional<Transform3>& T_world_wrist = session.lastWristPose();
  std::size_t reachable = 0, known = 0;
  for (GuideCandidate& candidate : candidates_) {
    candidate.sd_m = surface_.surface().predict(candidate.p_world).sd_m();
    const std::optional<Vector3>& beyond = candidate.beyond_world;
    candidate.beyond_sd_m =
        beyond && beyond->z() >= reach_.table_clearance_m ? surface_.surface().predict(*beyond).sd_m() : 0.0;
    candidate.reachable = reach_.whyNot(candidate.p_world, candidate.normal_world, T_world_wrist).empty();
    candidate.known = candidate.sd_m <= options_.tolerance_m;
    reachable += candidate.reachable;
    known += candidate.reachable && candidate.known;
  }
  advice_.patch_only = !spread_;
  advice_.known_share = reachable > 0 ? static_cast<double>(known) / static_cast<double>(reachable) : 0.0;
  // The least sure reachable candidate, with what lies beyond it; among those about as unsure
  // (within 5 %), the one farthest from every contact: the widest gap first.
  const auto unsure = [](const GuideCandidate& candidate) { return candidate.sd_m + candidate.beyond_sd_m; };
  double most_unsure = 0.0;
  for (const GuideCandidate& candidate : candidates_)
    if (candidate.reachable && !candidate.known && !askedBefore(candidate.p_world))
      most_unsure = std::max(most_unsure, unsure(candidate));
  const GuideCandidate* chosen = nullptr;
  double widest_gap = -1.0;
  for (const GuideCandidate& candidate : candidates_) {
    if (!candidate.reachable || candidate.known || unsure(candidate) < 0.95 * most_unsure) continue;
    if (askedBefore(candidate.p_world)) continue;
    double gap = 1e300;
    for (const ContactPoint& contact : contacts)
      gap = std::min(gap, (contact.p_world - candidate.p_world).norm());
    if (gap > widest_gap) widest_gap = gap, chosen = &candidate;
  }
  const std::string tolerance = millimetres(options_.tolerance_m);
  if (reachable > 0 && (chosen == nullptr || advice_.known_share >= options_.known_share) &&
      !advice_.patch_only) {
    advice_.kind = TouchAdvice::Kind::kKnown;
    advice_.text = "The object is known within " + tolerance + " wherever the hand reaches";
    return advice_;
  }
  if (chosen == nullptr) {
    advice_.kind = TouchAdvice::Kind::kAnywhere;
    advice_.text = "Nothing the hand can reach is left unknown around the touched patch: touch another part";
    return advice_;
  }
  advice_.kind = TouchAdvice::Kind::kHere;
  asked_.push_back({chosen->p_world, touches_});
  advice_.p_world = chosen->p_world;
  advice_.normal_world = chosen->normal_world;
  advice_.sd_m = chosen->sd_m;
  std::ostringstream text;
  if (advice_.patch_only)
    text << "Known only near the touched patch; touch next at the marker (unsure by "
         << millimetres(chosen->sd_m) << ")";
  else
    text << "Touch next at the marker (unsure by " << millimetres(chosen->sd_m) << "); "
         << static_cast<int>(std::lround(100.0 * advice_.known_share)) << " % known within " << tolerance;
  advice_.text = text.str();
  return advice_;
}

}  // namespace hx::explore
