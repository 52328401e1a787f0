// SPDX-License-Identifier: MIT
/// @file Where Coin's own traversal puts a named node: the accumulated matrix at its first
/// occurrence below `graph`, inclusive.
#pragma once

#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetMatrixAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <gtest/gtest.h>

#include <string>

#include "inventor/hand_graph.h"

namespace hx::testing {

inline Transform3 coinPoseOf(SoNode* graph, const std::string& name) {
  SoSearchAction search;
  search.setName(name.c_str());
  search.setInterest(SoSearchAction::FIRST);
  search.apply(graph);
  EXPECT_NE(search.getPath(), nullptr) << name;
  if (search.getPath() == nullptr) return Transform3::Identity();
  SoGetMatrixAction matrix(SbViewportRegion(1, 1));
  matrix.apply(search.getPath());
  return inventor::toTransform(matrix.getMatrix());
}

}  // namespace hx::testing
