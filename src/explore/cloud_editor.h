// SPDX-License-Identifier: MIT
/// @file Inspecting and editing the cloud shown: selection, deletions as undoable steps, each
/// edit recorded into the session being written, the fits refreshed and the points coloured.
///
/// The window draws what this holds and turns mouse and menu into its calls; everything it
/// decides is here, where a plain test drives it.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "explore/analysis.h"
#include "explore/cloud_colours.h"
#include "explore/contact_cloud.h"

namespace hx::explore {

/// What an edit did to its points, as a session file records it.
enum class CloudEdit { kDelete, kRestore };

class CloudEditor {
 public:
  enum class Origin { kNone, kSession, kFile };
  /// Records an edit of a session's cloud: cloud index i is the session's contact i + 1.
  using EditRecorder = std::function<void(const std::vector<std::size_t>& indices, CloudEdit edit)>;

  /// Starts over with `cloud` (empty for a session about to start), named for the person. The
  /// true geometry is known in simulation only; a `solid` object gets an upright box fitted
  /// instead of a plane. No selection, no history and no recorder remain.
  void open(ContactCloud cloud, Origin origin, std::string name, std::vector<Segment> truth = {},
            bool solid = false);
  /// The session's contacts that the cloud does not hold yet, appended in order.
  void appendContacts(const std::vector<ContactPoint>& contacts);
  /// The cloud's points moved to where `contacts` now are (ContactCloud::moveContacts()).
  void moveContacts(const std::vector<ContactPoint>& contacts) { cloud_.moveContacts(contacts); }
  /// Every later edit goes to `recorder` too (none: edits stay in memory).
  void setEditRecorder(EditRecorder recorder) { recorder_ = std::move(recorder); }

  const ContactCloud& cloud() const { return cloud_; }
  Origin origin() const { return origin_; }
  const std::string& name() const { return name_; }
  const std::vector<Segment>& truth() const { return truth_; }

  /// The selected cloud indices, sorted, each once.
  const std::vector<std::size_t>& selection() const { return selection_; }
  /// Selects `indices` (kept points only), replacing the selection or added to it.
  void select(const std::vector<std::size_t>& indices, bool add);
  void clearSelection() { selection_.clear(); }

  /// Deletes the selection as one step that can be undone; false when nothing is selected.
  /// Edits throw what the recorder throws, after the edit is made in memory.
  bool deleteSelection();
  /// Deletes every kept point as one step; false when none is kept.
  bool clear();
  bool canUndo() const { return done_ > 0; }
  bool canRedo() const { return done_ < history_.size(); }
  /// What undo() and redo() would do ("Delete 12 points"), empty when they cannot.
  std::string undoText() const { return canUndo() ? history_[done_ - 1].text : std::string(); }
  std::string redoText() const { return canRedo() ? history_[done_].text : std::string(); }
  void undo();
  void redo();

  /// Fits the plane, or the box of a solid object, to the kept points.
  void analyse();
  const PlaneFit& plane() const { return plane_; }
  const BoxFit& box() const { return box_; }
  bool solid() const { return solid_; }
  /// The kept points' distances to the true geometry, when it is known and points are kept.
  std::optional<TruthError> truthError() const;

  /// One colour per cloud index, as of the last analyse(); the selected points stand out.
  std::vector<Rgb> colours(const std::vector<std::size_t>& indices, Colouring colouring) const;

 private:
  struct Step {
    std::vector<std::size_t> indices;
    std::string text;
  };
  void push(std::vector<std::size_t> indices, const std::string& verb);
  void apply(const std::vector<std::size_t>& indices, CloudEdit edit);

  ContactCloud cloud_;
  Origin origin_ = Origin::kNone;
  std::string name_;
  std::vector<Segment> truth_;
  bool solid_ = false;
  std::vector<std::size_t> selection_;
  std::vector<Step> history_;
  std::size_t done_ = 0;  // history_[0, done_) is applied
  EditRecorder recorder_;
  PlaneFit plane_;
  BoxFit box_;
};

}  // namespace hx::explore
