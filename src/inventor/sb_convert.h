// SPDX-License-Identifier: MIT
/// @file Our Eigen types as Coin's: points, rotations and rigid transforms (metres, floats).
#pragma once

#include <Inventor/SbRotation.h>
#include <Inventor/SbVec3f.h>

#include "core/transform.h"

class SoTransform;

namespace hx::inventor {

SbVec3f toSb(const Vector3& p);
SbRotation toSb(const Quaternion& q);
/// Sets `node`'s translation and rotation to `T_parent_child`; its scale and centre stay.
void setTransform(SoTransform& node, const Transform3& T_parent_child);

}  // namespace hx::inventor
