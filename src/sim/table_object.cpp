// SPDX-License-Identifier: MIT
#include "sim/table_object.h"

#include "inventor/model_mesh.h"

namespace hx::sim {

TriangleMesh placeOnTable(TriangleMesh mesh, double size_m, const TablePose& pose,
                          const Vector3& up_in_file) {
  const Matrix3 up_to_z = Eigen::Quaterniond::FromTwoVectors(up_in_file, Vector3::UnitZ()).toRotationMatrix();
  Vector3 low = Vector3::Constant(1e300), high = Vector3::Constant(-1e300);
  for (Vector3& v : mesh.vertices) {
    v = up_to_z * v;
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  const double scale = size_m / (high - low).maxCoeff();
  const Vector3 footprint_centre(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), low.z());
  const Matrix3 turn = Eigen::AngleAxisd(pose.yaw_rad, Vector3::UnitZ()).toRotationMatrix();
  for (Vector3& v : mesh.vertices)
    v = turn * (scale * (v - footprint_centre)) + Vector3(pose.x_m, pose.y_m, 0.0);
  return mesh;
}

TriangleMesh modelOnTable(const std::filesystem::path& file, double size_m, const TablePose& pose,
                          const Vector3& up_in_file) {
  return placeOnTable(inventor::readModelMesh(file), size_m, pose, up_in_file);
}

shape::Superquadric superquadricOnTable(const Vector3& size_m, const Eigen::Vector2d& epsilon,
                                        const TablePose& pose) {
  shape::Superquadric sq;
  sq.size_m = size_m;
  sq.epsilon = epsilon;
  sq.T_cloud_sq.linear() = Eigen::AngleAxisd(pose.yaw_rad, Vector3::UnitZ()).toRotationMatrix();
  sq.T_cloud_sq.translation() = Vector3(pose.x_m, pose.y_m, size_m.z());
  return sq;
}

}  // namespace hx::sim
