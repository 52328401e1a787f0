# SPDX-License-Identifier: MIT
# Fitted shapes: the plane, the upright box, superquadrics (Ceres) and their decomposition,
# their surfaces, and how far a surface is from the truth (nanoflann).
find_package(Ceres REQUIRED)
find_package(nanoflann REQUIRED)
hx_module(shape
  SOURCES superquadric.cpp radial_jacobian.cpp superquadric_fit.cpp decomposition.cpp shape_fit.cpp plane_and_box.cpp
          nearest_points.cpp surface_metrics.cpp shape_json.cpp
  PUBLIC_LINKS hx::core nlohmann_json::nlohmann_json
  PRIVATE_LINKS Ceres::ceres nanoflann::nanoflann)
