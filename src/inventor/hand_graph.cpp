// SPDX-License-Identifier: MIT
#include "inventor/hand_graph.h"

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetMatrixAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoTransformation.h>

#include <map>
#include <numbers>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"
#include "hand/kinematics.h"
#include "inventor/coin.h"
#include "inventor/sb_convert.h"

namespace hx::inventor {

namespace {

SoMaterial* skin() {
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(0.86f, 0.69f, 0.58f);
  material->specularColor.setValue(0.15f, 0.12f, 0.1f);
  material->shininess = 0.2f;
  return material;
}

// A capsule from the frame origin along +x: Coin's cylinder stands on y, so turn y onto x.
SoSeparator* makeCapsule(double length_m, double radius_m) {
  auto* capsule = new SoSeparator;
  capsule->addChild(skin());
  auto* joint_ball = new SoSphere;
  joint_ball->radius = static_cast<float>(radius_m);
  capsule->addChild(joint_ball);
  auto* along_x = new SoTransform;
  along_x->rotation.setValue(SbVec3f(0, 0, 1), static_cast<float>(-std::numbers::pi / 2));
  along_x->translation.setValue(static_cast<float>(length_m / 2), 0, 0);
  capsule->addChild(along_x);
  auto* bone = new SoCylinder;
  bone->radius = static_cast<float>(radius_m);
  bone->height = static_cast<float>(length_m);
  bone->parts = SoCylinder::SIDES;
  capsule->addChild(bone);
  auto* to_end = new SoTransform;
  to_end->translation.setValue(0, static_cast<float>(length_m / 2), 0);
  capsule->addChild(to_end);
  auto* end_ball = new SoSphere;
  end_ball->radius = static_cast<float>(radius_m);
  capsule->addChild(end_ball);
  return capsule;
}

SoSeparator* makeBox(const Vector3& min_m, const Vector3& max_m) {
  auto* box = new SoSeparator;
  box->addChild(skin());
  auto* centre = new SoTransform;
  centre->translation = toSb(0.5 * (min_m + max_m));
  box->addChild(centre);
  auto* cube = new SoCube;
  const Vector3 size = max_m - min_m;
  cube->width = static_cast<float>(size.x());
  cube->height = static_cast<float>(size.y());
  cube->depth = static_cast<float>(size.z());
  box->addChild(cube);
  return box;
}

}  // namespace

SoSeparator* makeFingertipMark(double radius_m) {
  auto* mark = new SoSeparator;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(0.2f, 0.45f, 0.95f);
  material->emissiveColor.setValue(0.05f, 0.1f, 0.3f);
  mark->addChild(material);
  auto* ball = new SoSphere;
  ball->radius = static_cast<float>(radius_m);
  mark->addChild(ball);
  return mark;
}

namespace {

bool isRigid(const SbMatrix& matrix) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = matrix[c][r];
  }
  return isRotation(M.topLeftCorner<3, 3>(), 1e-5) && M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9);
}

struct GraphWalker {
  const hand::HandSidecar& sidecar;
  const std::filesystem::path& name;
  std::map<std::string, int> joint_index;
  std::vector<hand::Frame> frames;

  struct State {
    int parent = -1;
    Transform3 since_parent = Transform3::Identity();
    bool rigid = true;
    std::string last_non_rigid;
  };

  [[noreturn]] void fail(const std::string& message) const { throw FileError({name, {}, {}}, message); }

  void walk(SoNode* node, State& state) {
    if (node->isOfType(SoSeparator::getClassTypeId())) {
      State inner = state;
      auto* group = static_cast<SoGroup*>(node);
      for (int i = 0; i < group->getNumChildren(); ++i) walk(group->getChild(i), inner);
      return;
    }
    if (node->isOfType(SoGroup::getClassTypeId())) {
      auto* group = static_cast<SoGroup*>(node);
      for (int i = 0; i < group->getNumChildren(); ++i) walk(group->getChild(i), state);
      return;
    }
    if (!node->isOfType(SoTransformation::getClassTypeId())) return;
    SoGetMatrixAction action(SbViewportRegion(1, 1));
    action.apply(node);
    const std::string node_name = node->getName().getString();
    if (node_name.empty() || !node->isOfType(SoTransform::getClassTypeId())) {
      if (!isRigid(action.getMatrix())) {
        state.rigid = false;
        state.last_non_rigid = node->getTypeId().getName().getString();
      } else {
        state.since_parent = state.since_parent * toTransform(action.getMatrix());
      }
      return;
    }
    addFrame(static_cast<SoTransform*>(node), node_name, action.getMatrix(), state);
  }

  void addFrame(SoTransform* transform, const std::string& frame_name, const SbMatrix& matrix, State& state) {
    if (!state.rigid) {
      fail("frame '" + frame_name + "' lies below a non-rigid " + state.last_non_rigid +
           "; frames must be reached through rotations and translations only");
    }
    const auto joint = joint_index.find(frame_name);
    const bool is_joint = joint != joint_index.end();
    if (transform->center.getValue() != SbVec3f(0, 0, 0) ||
        transform->scaleFactor.getValue() != SbVec3f(1, 1, 1)) {
      fail("frame '" + frame_name +
           "' has a centre or a scale factor; expected translation and rotation only");
    }
    if (!isRigid(matrix)) fail("frame '" + frame_name + "' is not a rigid transform");
    for (const hand::Frame& frame : frames) {
      if (frame.name == frame_name) fail("two Transform nodes are named '" + frame_name + "'");
    }
    if (frames.empty() && frame_name != sidecar.root_frame) {
      fail("the first frame is '" + frame_name + "'; expected the root frame '" + sidecar.root_frame + "'");
    }
    if (!frames.empty() && state.parent < 0) fail("frame '" + frame_name + "' is not below the root frame");
    frames.push_back(
        {frame_name, state.parent, state.since_parent * toTransform(matrix), is_joint ? joint->second : -1});
    state.parent = static_cast<int>(frames.size()) - 1;
    state.since_parent = Transform3::Identity();
  }
};

}  // namespace

Transform3 toTransform(const SbMatrix& matrix) {
  Transform3 T = Transform3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.matrix()(r, c) = matrix[c][r];
    T.matrix()(r, 3) = matrix[3][r];
  }
  // Coin works in single precision: re-orthonormalise so the result is a rotation to double
  // precision (the change is below 1e-7).
  const Eigen::JacobiSVD<Matrix3> svd(T.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  return T;
}

NodeRef<SoSeparator> makeHandGraph(const hand::HumanHand& human) {
  ensureCoinInitialized();
  const hand::HandModel& model = human.model;
  auto root = makeNode<SoSeparator>();
  root->setName("hand");
  std::vector<SoSeparator*> separators;
  for (std::size_t i = 0; i < model.frames().size(); ++i) {
    const hand::Frame& frame = model.frames()[i];
    auto* separator = new SoSeparator;
    auto* transform = new SoTransform;
    transform->setName(coinName(frame.name).c_str());
    transform->translation = toSb(Vector3(frame.offset.translation()));
    transform->rotation = toSb(Quaternion(frame.offset.linear()));
    separator->addChild(transform);
    for (const hand::SegmentShape& segment : human.segments) {
      if (segment.frame == static_cast<int>(i))
        separator->addChild(makeCapsule(segment.length_m, segment.radius_m));
    }
    if (human.palm.frame == static_cast<int>(i))
      separator->addChild(makeBox(human.palm.min_m, human.palm.max_m));
    for (hand::Finger finger : hand::kAllFingers) {
      if (model.fingertipFrame(finger) == static_cast<int>(i)) separator->addChild(makeFingertipMark(0.002));
    }
    (frame.parent < 0 ? root.get() : separators[frame.parent])->addChild(separator);
    separators.push_back(separator);
  }
  return root;
}

void writeHandModel(const hand::HumanHand& human, const std::filesystem::path& inventor_file) {
  const auto graph = makeHandGraph(human);
  std::string text = toInventorText(graph.get());
  writeFileAtomically(inventor_file, text);
  writeFileAtomically(
      hand::sidecarPathFor(inventor_file),
      hand::sidecarText(human.model, human.dimensions, human.rest_pose, inventor_file.filename().string()));
}

hand::HandModel handModelFromGraph(SoNode* root, const hand::HandSidecar& sidecar,
                                   const std::filesystem::path& name) {
  GraphWalker walker{sidecar, name, {}, {}};
  for (std::size_t j = 0; j < sidecar.joints.size(); ++j)
    walker.joint_index[sidecar.joints[j].name] = static_cast<int>(j);
  GraphWalker::State state;
  walker.walk(root, state);
  if (walker.frames.empty())
    walker.fail("no named Transform nodes; expected the root frame '" + sidecar.root_frame + "'");
  std::vector<bool> found(sidecar.joints.size(), false);
  for (const hand::Frame& frame : walker.frames) {
    if (frame.joint >= 0) found[frame.joint] = true;
  }
  for (std::size_t j = 0; j < found.size(); ++j) {
    if (!found[j])
      walker.fail("the sidecar names the joint '" + sidecar.joints[j].name +
                  "', but no Transform has that name");
  }
  std::array<int, hand::kFingerCount> tips{};
  for (hand::Finger finger : hand::kAllFingers) {
    const std::string& tip = sidecar.fingertip_frames[static_cast<int>(finger)];
    int index = -1;
    for (std::size_t i = 0; i < walker.frames.size(); ++i) {
      if (walker.frames[i].name == tip) index = static_cast<int>(i);
    }
    if (index < 0)
      walker.fail(std::string("the ") + hand::fingerName(finger) + " fingertip frame '" + tip +
                  "' is missing");
    tips[static_cast<int>(finger)] = index;
  }
  try {
    return hand::HandModel(std::move(walker.frames), sidecar.joints, tips,
                           hand::configurationVectors(sidecar));
  } catch (const std::invalid_argument& e) {
    walker.fail(e.what());
  }
}

LoadedHand loadHandModel(const std::filesystem::path& inventor_file) {
  auto graph = readInventorFile(inventor_file);
  const hand::HandSidecar sidecar = hand::readHandSidecar(hand::sidecarPathFor(inventor_file));
  return {handModelFromGraph(graph.get(), sidecar, inventor_file), graph, sidecar.rest_pose};
}

hand::HumanHand openSessionHand(const std::filesystem::path& inventor_file) {
  if (inventor_file.empty()) return hand::makeHumanHand();
  const LoadedHand loaded = loadHandModel(inventor_file);
  const hand::HandSidecar sidecar = hand::readHandSidecar(hand::sidecarPathFor(inventor_file));
  const auto fail = [&](const std::string& why) {
    throw FileError({inventor_file, std::nullopt, std::nullopt},
                    why + "; sessions use the human hand of a size (write one with hx hand scale)");
  };
  if (!sidecar.dimensions) fail("its sidecar names no hand size (dimensions_mm)");
  hand::HumanHand human = hand::makeHumanHand(*sidecar.dimensions);
  if (loaded.model.dof() != human.model.dof()) {
    fail("not a human hand: " +
         expectedGot(std::to_string(human.model.dof()) + " joints", std::to_string(loaded.model.dof())));
  }
  // The same frames within a micrometre: the fingertips in the reference poses agree.
  double worst_m = 0.0;
  std::string worst;
  for (const auto& [name, theta] : human.model.configurations()) {
    if (!loaded.model.configurations().count(name)) fail("it has no configuration '" + name + "'");
    const auto expected = hand::fingertipPoses(human.model, theta);
    const auto found = hand::fingertipPoses(loaded.model, loaded.model.configuration(name));
    for (hand::Finger finger : hand::kAllFingers) {
      const int f = static_cast<int>(finger);
      const double off_m = (expected[f].translation() - found[f].translation()).norm();
      if (off_m > worst_m) {
        worst_m = off_m;
        worst = std::string(hand::fingerName(finger)) + " tip in '" + name + "'";
      }
    }
  }
  if (worst_m > 1e-6) {
    std::ostringstream why;
    why << "not the human hand of its size (" << mToMm(sidecar.dimensions->length_m) << " x "
        << mToMm(sidecar.dimensions->breadth_m) << " mm): the " << worst << " is " << mToMm(worst_m)
        << " mm off";
    fail(why.str());
  }
  return human;
}

HandPoser::HandPoser(SoNode* graph, const hand::HandModel& model) : model_(model) {
  for (int j = 0; j < model.dof(); ++j) {
    const hand::Joint& joint = model.joints()[j];
    const std::string node_name = coinName(model.frames()[model.frameOfJoint(j)].name);
    SoSearchAction search;
    search.setName(node_name.c_str());
    search.setType(SoTransform::getClassTypeId());
    search.setInterest(SoSearchAction::FIRST);
    search.apply(graph);
    if (search.getPath() == nullptr) {
      throwInvalidArgument("hx::inventor::HandPoser()",
                           "the graph has no Transform named '" + node_name + "'");
    }
    auto* node = static_cast<SoTransform*>(search.getPath()->getTail());
    float x = 0, y = 0, z = 0, w = 1;
    node->rotation.getValue().getValue(x, y, z, w);
    joint_nodes_.emplace_back(node);
    rest_rotations_.emplace_back(Quaternion(w, x, y, z).normalized());
    axes_.push_back(joint.axis);
  }
}

void HandPoser::setJointAngles(const hand::JointVector& theta) {
  if (theta.size() != static_cast<int>(joint_nodes_.size())) {
    throwInvalidArgument(
        "hx::inventor::HandPoser::setJointAngles()",
        expectedGot(std::to_string(joint_nodes_.size()) + " joint angles", std::to_string(theta.size())));
  }
  const hand::JointVector angles = model_.withMimics(theta);
  for (std::size_t j = 0; j < joint_nodes_.size(); ++j) {
    const Quaternion q =
        rest_rotations_[j] * Quaternion(Eigen::AngleAxisd(angles[static_cast<int>(j)], axes_[j]));
    joint_nodes_[j]->rotation = toSb(q);
  }
}

}  // namespace hx::inventor
