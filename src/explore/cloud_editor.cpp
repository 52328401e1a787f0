// SPDX-License-Identifier: MIT
#include "explore/cloud_editor.h"

#include <algorithm>

namespace hx::explore {

void CloudEditor::open(ContactCloud cloud, Origin origin, std::string name, std::vector<Segment> truth,
                       bool solid) {
  cloud_ = std::move(cloud);
  origin_ = origin;
  name_ = std::move(name);
  truth_ = std::move(truth);
  solid_ = solid;
  selection_.clear();
  history_.clear();
  done_ = 0;
  recorder_ = nullptr;
  analyse();
}

void CloudEditor::appendContacts(const std::vector<ContactPoint>& contacts) {
  if (contacts.size() > cloud_.size()) cloud_.appendContacts(contacts, cloud_.size());
}

void CloudEditor::select(const std::vector<std::size_t>& indices, bool add) {
  if (!add) selection_.clear();
  for (std::size_t index : indices) {
    if (index < cloud_.size() && !cloud_.isDeleted(index)) selection_.push_back(index);
  }
  std::sort(selection_.begin(), selection_.end());
  selection_.erase(std::unique(selection_.begin(), selection_.end()), selection_.end());
}

bool CloudEditor::deleteSelection() {
  if (selection_.empty()) return false;
  push(std::exchange(selection_, {}), "Delete");
  return true;
}

bool CloudEditor::clear() {
  std::vector<std::size_t> kept = cloud_.keptIndices();
  if (kept.empty()) return false;
  selection_.clear();
  push(std::move(kept), "Clear");
  return true;
}

void CloudEditor::push(std::vector<std::size_t> indices, const std::string& verb) {
  history_.resize(done_);  // a new step drops what was undone
  const std::string text =
      verb + " " + std::to_string(indices.size()) + (indices.size() == 1 ? " point" : " points");
  history_.push_back({std::move(indices), text});
  ++done_;
  apply(history_.back().indices, CloudEdit::kDelete);
}

void CloudEditor::undo() {
  if (!canUndo()) return;
  --done_;
  apply(history_[done_].indices, CloudEdit::kRestore);
}

void CloudEditor::redo() {
  if (!canRedo()) return;
  ++done_;
  apply(history_[done_ - 1].indices, CloudEdit::kDelete);
}

void CloudEditor::apply(const std::vector<std::size_t>& indices, CloudEdit edit) {
  if (edit == CloudEdit::kDelete) {
    cloud_.remove(indices);
    std::erase_if(selection_,
                  [&](std::size_t i) { return std::binary_search(indices.begin(), indices.end(), i); });
  } else {
    cloud_.restore(indices);
  }
  analyse();
  if (recorder_ && origin_ == Origin::kSession) recorder_(indices, edit);
}

void CloudEditor::analyse() {
  const std::vector<Vector3> kept = cloud_.keptPositions();
  plane_ = fitPlane(kept);
  box_ = solid_ ? fitUprightBox(kept) : BoxFit{};
}

std::optional<TruthError> CloudEditor::truthError() const {
  if (truth_.empty() || cloud_.keptCount() == 0) return std::nullopt;
  return explore::truthError(cloud_.keptPositions(), truth_);
}

std::vector<Rgb> CloudEditor::colours(const std::vector<std::size_t>& indices, Colouring colouring) const {
  // The plane's signed distances are per kept point, in kept order: cloud index -> rank.
  const bool by_distance = colouring == Colouring::kBySignedDistance;
  std::vector<std::size_t> kept_rank;
  if (by_distance && plane_.valid) {
    kept_rank.assign(cloud_.size(), 0);
    std::size_t rank = 0;
    for (std::size_t i = 0; i < cloud_.size(); ++i) {
      if (!cloud_.isDeleted(i)) kept_rank[i] = rank++;
    }
  }
  std::vector<Rgb> colours;
  colours.reserve(indices.size());
  for (std::size_t index : indices) {
    if (std::binary_search(selection_.begin(), selection_.end(), index)) {
      colours.push_back(kSelectedColour);
    } else if (!by_distance) {
      colours.push_back(fingerColour(cloud_.point(index).finger));
    } else if (index < kept_rank.size() && kept_rank[index] < plane_.signed_distances_m.size()) {
      colours.push_back(signedDistanceColour(plane_.signed_distances_m[kept_rank[index]], plane_.sigma_m));
    } else {
      colours.push_back(signedDistanceColour(0.0, 0.0));  // no plane yet
    }
  }
  return colours;
}

}  // namespace hx::explore
