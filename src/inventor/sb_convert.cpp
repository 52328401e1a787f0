// SPDX-License-Identifier: MIT
#include "inventor/sb_convert.h"

#include <Inventor/nodes/SoTransform.h>

namespace hx::inventor {

SbVec3f toSb(const Vector3& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

SbRotation toSb(const Quaternion& q) {
  return {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
          static_cast<float>(q.w())};
}

void setTransform(SoTransform& node, const Transform3& T_parent_child) {
  node.translation = toSb(Vector3(T_parent_child.translation()));
  node.rotation = toSb(Quaternion(T_parent_child.linear()));
}

}  // namespace hx::inventor
