// SPDX-License-Identifier: MIT
#include "shape/shape_json.h"

#include <algorithm>

#include "core/units.h"

namespace hx::shape {
namespace {

/// Micrometres and millionths: a fit is not known better, and files stay readable.
double millimetres(double metres) { return roundTo(mToMm(metres), 1e-3); }

}  // namespace

nlohmann::ordered_json primitiveJson(const Primitive& primitive) {
  Quaternion q(primitive.T_cloud_primitive.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two quaternions of a turn
  const Vector3& t = primitive.T_cloud_primitive.translation();
  nlohmann::ordered_json json;
  json["kind"] = primitive.kind == Primitive::Kind::kPlane ? "plane"
                 : primitive.kind == Primitive::Kind::kBox ? "box"
                                                           : "superquadric";
  json["size_mm"] = {millimetres(primitive.size_m.x()), millimetres(primitive.size_m.y()),
                     millimetres(primitive.size_m.z())};
  json["epsilon"] = {roundTo(primitive.epsilon[0], 1e-6), roundTo(primitive.epsilon[1], 1e-6)};
  json["t_mm"] = {millimetres(t.x()), millimetres(t.y()), millimetres(t.z())};
  json["q_wxyz"] = {roundTo(q.w(), 1e-9), roundTo(q.x(), 1e-9), roundTo(q.y(), 1e-9), roundTo(q.z(), 1e-9)};
  // A hollow taken out of the other primitives; solids say nothing, as before there were cavities.
  if (primitive.cavity) json["cavity"] = true;
  return json;
}

nlohmann::ordered_json shapeFitJson(const ShapeFit& fit) {
  nlohmann::ordered_json json;
  json["shape"] = shapeKindName(fit.kind);
  json["primitives"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < fit.primitives.size(); ++k) {
    nlohmann::ordered_json primitive = primitiveJson(fit.primitives[k]);
    primitive["points"] = std::count(fit.parts.begin(), fit.parts.end(), static_cast<int>(k));
    json["primitives"].push_back(primitive);
  }
  json["rms_mm"] = millimetres(fit.rms_m);
  json["inliers"] = fit.inlierCount();
  json["points"] = fit.residuals_m.size();
  json["outliers"] = fit.residuals_m.size() - fit.inlierCount();
  json["quality"] = roundTo(fit.quality, 1e-4);
  return json;
}

}  // namespace hx::shape
