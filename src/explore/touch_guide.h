// SPDX-License-Identifier: MIT
/// @file Where to touch next. The session's contacts and free space make a Gaussian-process
/// surface (explore/touched_surface.h); a superquadric fitted to the contacts is the object's
/// likely extent. Points spread over that extent, and points beside the contacts (the edge of
/// the part they know), are the candidates: the guide asks for the one whose surface is least sure
/// (greatest sd of f) among those the hand can reach, and says when every reachable one is
/// known within the tolerance.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "explore/exploration_session.h"
#include "explore/touched_surface.h"
#include "shape/shape_fit.h"
#include "vision/stereo_rig.h"

namespace hx::explore {

/// Where a person's fingertip can touch with the band still in both cameras' view: above the
/// table, on a surface that does not face down, with the wrist (which rises behind the
/// fingertip as the hand comes in at 40 degrees) inside both images and not behind the forearm
/// as a camera sees it, within an arm's reach of where the wrist is now.
struct HandReach {
  vision::StereoRig rig;
  Transform3 T_world_left = Transform3::Identity();
  double table_clearance_m = 0.008;  ///< the fingertip no lower than this above the table
  double lowest_normal_z = -0.2;     ///< a surface facing further down is not reached
  double wrist_distance_m = 0.12;    ///< from the fingertip to the band
  double image_margin_px = 30.0;
  double arm_reach_m = 0.45;  ///< from the wrist now
  /// A camera looking along the forearm within this angle sees the forearm, not the band.
  double forearm_hides_deg = 40.0;

  /// The horizontal way the hand comes from to touch p_world (outward normal normal_world):
  /// where the surface faces (+x over a top), turned by up to 90 degrees so that neither camera
  /// looks along the forearm. Of those turns, the one that keeps the wrist furthest inside both
  /// images; a larger turn only for a clear gain. None when no way does.
  std::optional<Vector3> approachFrom(const Vector3& p_world, const Vector3& normal_world) const;
  /// Where the band would be, the hand coming from `from` and pointing 40 degrees down.
  Vector3 wristFor(const Vector3& p_world, const Vector3& from) const;
  /// How far inside both images the wrist at p_wrist_world is seen, in pixels from the nearest
  /// edge (negative outside, -infinity behind a camera).
  double wristInsidePx(const Vector3& p_wrist_world) const;
  /// Empty when the hand reaches p_world from T_world_wrist; else why not.
  std::string whyNot(const Vector3& p_world, const Vector3& normal_world,
                     const std::optional<Transform3>& T_world_wrist) const;
};

struct TouchGuideOptions {
  TouchedSurfaceOptions surface;
  /// A candidate is known when the sd of f there is within this.
  double tolerance_m = 0.003;
  /// The object is known when this share of the reachable candidates is.
  double known_share = 0.95;
  std::size_t extent_samples = 1200;
  /// No superquadric below this many contacts, or with contacts whose spread in their
  /// thinnest direction (sd) is below `min_extent_spread_m`: one ring fixes no solid.
  std::size_t min_contacts_for_extent = 40;
  double min_extent_spread_m = 0.01;
  /// The edge of the known surface: this far beside each of up to `edge_contacts` contacts.
  /// The guide ranks them by their sd and the sd `beyond_offset_m` further out the same way:
  /// the edge with the most unknown surface beyond it first (not one along the table).
  double edge_offset_m = 0.015;
  double beyond_offset_m = 0.03;
  std::size_t edge_contacts = 300;
  /// A place is asked for until a touch follows: where that touch found nothing, the guide
  /// asks elsewhere.
  double ask_once_within_m = 0.015;
  /// Whether the fitted superquadric's surface gives candidates too (else the edge alone).
  bool extent_candidates = false;
  /// The extent is fitted again once the contacts have grown by this share.
  double refit_growth = 0.25;
};

/// What the guide says, and where.
struct TouchAdvice {
  enum class Kind {
    kAnywhere,  ///< no contact yet
    kHere,      ///< touch at p_world, coming in against normal_world
    kKnown,     ///< every reachable part is known within the tolerance
  };
  Kind kind = Kind::kAnywhere;
  Vector3 p_world = Vector3::Zero();
  Vector3 normal_world = Vector3::UnitZ();  ///< the likely surface's outward normal there
  double sd_m = 0.0;                        ///< f's sd at p_world
  double known_share = 0.0;                 ///< of the reachable candidates
  /// All that is known lies in one small patch (one ring, one face): the rest is unknown.
  bool patch_only = false;
  std::string text;  ///< one line for the operator
};

/// One point of the likely surface, and how well it is known.
struct GuideCandidate {
  Vector3 p_world = Vector3::Zero();
  Vector3 normal_world = Vector3::UnitZ();
  /// Further out the same way from the contact it stands beside (none for the extent's).
  std::optional<Vector3> beyond_world;
  double sd_m = 0.0;
  /// f's sd at beyond_world; nought below the table, where no surface is to be found.
  double beyond_sd_m = 0.0;
  bool reachable = false;
  bool known = false;
};

class TouchGuide {
 public:
  /// `model` is the session's own; it must outlive the guide.
  TouchGuide(const hand::HandModel& model, HandReach reach, const TouchGuideOptions& options = {});

  /// Takes the session's new contacts and free space, and advises from the hand's pose now.
  const TouchAdvice& update(const ExplorationSession& session);
  const TouchAdvice& advice() const { return advice_; }
  /// Another tolerance (the person chose it), from the next update on.
  void setTolerance(double tolerance_m) { options_.tolerance_m = tolerance_m; }
  const TouchedSurface& surface() const { return surface_; }
  const std::vector<GuideCandidate>& candidates() const { return candidates_; }
  const HandReach& reach() const { return reach_; }
  const TouchGuideOptions& options() const { return options_; }

 private:
  void fitExtent(const ExplorationSession& session);
  void placeCandidates(const ExplorationSession& session);
  bool askedBefore(const Vector3& p_world) const;

  HandReach reach_;
  TouchGuideOptions options_;
  TouchedSurface surface_;
  /// Whether the contacts spread beyond one patch (see min_extent_spread_m), as last measured.
  bool spread_ = false;
  std::optional<shape::ShapeFit> extent_;  ///< fitted only for extent_candidates
  std::size_t contacts_at_fit_ = 0;
  std::vector<GuideCandidate> candidates_;
  TouchAdvice advice_;
  struct AskedPlace {
    Vector3 p_world = Vector3::Zero();
    long long touches = 0;  ///< the session's touches when it was asked for
  };
  std::vector<AskedPlace> asked_;
  long long touches_ = 0;  ///< the session's, at the last update
};

}  // namespace hx::explore
